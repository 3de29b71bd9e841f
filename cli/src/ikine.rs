//! `lagrange ikine`: the joint positions that put a frame at a pose. The built-in
//! Puma 560's end effector (link 6, no tool) has the closed form of all eight
//! configurations (the Toolbox's `ikine_a`); any other frame or robot is solved
//! numerically (Levenberg–Marquardt within the joint limits, seeded starts).

use std::path::Path;

use clap::Args;
use lagrange::Model;
use lagrange::kinematics::{
    IkError, IkMode, IkOptions, PumaGeometry, PumaOutOfReach, default_frame, inverse_kinematics,
    inverse_kinematics_all, puma_ikine_all, within_limits,
};
use lagrange::{Data, Transform};
use lagrange_cad::Description;
use lagrange_cad::format::Format;
use nalgebra::{DVector, Vector3};
use serde_json::json;

use crate::source::{self, LoadArgs};

/// Options of `lagrange ikine`.
#[derive(Args, Debug)]
pub struct IkineArgs {
    /// Target pose of the frame in the world: X,Y,Z [m] and optionally ROLL,PITCH,YAW
    /// [rad] (URDF's `rpy`: fixed axes X, Y, Z, R = Rz(yaw) Ry(pitch) Rx(roll));
    /// without angles the orientation is the identity (the Toolbox's `transl`).
    #[arg(long, value_name = "X,Y,Z[,ROLL,PITCH,YAW]", value_parser = parse_pose, allow_hyphen_values = true)]
    pub pose: Pose,
    /// The frame to place (a link or joint name). Default: the last body's link frame
    /// (the Puma 560's link 6, the Toolbox's end effector with no tool).
    #[arg(long, value_name = "NAME")]
    pub frame: Option<String>,
    /// List every solution: the Puma 560's eight configurations whatever the joint
    /// limits, each marked as within them or not; for a numerical solve every distinct
    /// solution found from the starts.
    #[arg(long)]
    pub all: bool,
    /// Reach the position only; the orientation is free (numerical).
    #[arg(long)]
    pub position_only: bool,
    /// Print `{"solutions": [[q…], …], "within_limits": [true, …], …}` on stdout.
    #[arg(long)]
    pub json: bool,
}

/// [m, rad] a pose given on the command line, in the world frame.
#[derive(Clone, Copy, Debug)]
pub struct Pose(pub Transform);

/// `X,Y,Z` or `X,Y,Z,ROLL,PITCH,YAW` as finite numbers; the error says what was expected.
pub fn parse_pose(text: &str) -> Result<Pose, String> {
    let expected = "expected X,Y,Z [m] or X,Y,Z,ROLL,PITCH,YAW [m, rad], e.g. 0.6,-0.5,0.67183";
    let values: Vec<f64> = text
        .split(',')
        .map(|part| {
            part.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| format!("`{}` in `{text}` is not a finite number; {expected}", part.trim()))
        })
        .collect::<Result<_, _>>()?;
    match values[..] {
        [x, y, z] => Ok(Pose(Transform::from_translation(Vector3::new(x, y, z)))),
        [x, y, z, roll, pitch, yaw] => {
            Ok(Pose(Transform::from_xyz_rpy(Vector3::new(x, y, z), Vector3::new(roll, pitch, yaw))))
        }
        _ => Err(format!("`{text}` has {} numbers; {expected}", values.len())),
    }
}

/// What went wrong in `ikine` (and `trajectory`, which shares its frame and solver).
#[derive(Debug, thiserror::Error)]
pub enum IkineError {
    /// The model did not load.
    #[error(transparent)]
    Source(#[from] source::SourceError),
    /// `--frame` names no frame of the robot.
    #[error("--frame {frame}: robot `{robot}` has no such frame; its link frames are {links}")]
    UnknownFrame {
        /// The name given.
        frame: String,
        /// The robot.
        robot: String,
        /// Its link frames, comma-separated.
        links: String,
    },
    /// The robot has no moving joint.
    #[error("robot `{robot}` has no moving joint: there is nothing to solve for")]
    NothingToMove {
        /// The robot.
        robot: String,
    },
    /// The numerical solver found no solution.
    #[error(transparent)]
    Ik(#[from] IkError),
    /// The Puma 560's wrist centre is out of reach.
    #[error(transparent)]
    OutOfReach(#[from] PumaOutOfReach),
    /// The Puma 560's eight solutions are all outside the joint limits.
    #[error("none of the eight closed-form solutions is within the joint limits; `--all` lists them")]
    NoneWithinLimits,
}

/// The robot's frame to place: `--frame`, or [`default_frame`].
pub fn resolve_frame(model: &Model, frame: Option<&str>) -> Result<usize, IkineError> {
    if model.nv() == 0 {
        return Err(IkineError::NothingToMove { robot: model.name().to_string() });
    }
    let Some(name) = frame else { return Ok(default_frame(model)) };
    model.frame_id(name).ok_or_else(|| IkineError::UnknownFrame {
        frame: name.to_string(),
        robot: model.name().to_string(),
        links: model
            .frames()
            .iter()
            .filter(|f| f.kind == lagrange::FrameKind::Link)
            .map(|f| f.name.as_str())
            .collect::<Vec<_>>()
            .join(", "),
    })
}

/// The Puma 560's closed form when it applies: the built-in robot, fixed base, its
/// end effector.
pub fn closed_form(loaded: &Description, frame: usize) -> Option<PumaGeometry> {
    let model = loaded.model();
    let builtin_puma = matches!(loaded.format, Format::Builtin(_)) && loaded.name == "puma560";
    (builtin_puma && !model.has_floating_base() && frame == default_frame(model)).then(PumaGeometry::puma560)
}

/// One solution and whether it keeps the joint limits.
struct Solution {
    /// The Puma configuration's name, when from the closed form.
    configuration: Option<String>,
    q: DVector<f64>,
    within_limits: bool,
}

/// Runs `lagrange ikine`.
pub fn run(model_path: &Path, args: &IkineArgs, load: &LoadArgs) -> Result<(), IkineError> {
    let loaded = source::load(model_path, load)?;
    for warning in loaded.warnings() {
        eprintln!("warning: {warning}");
    }
    let model = loaded.model();
    let frame = resolve_frame(model, args.frame.as_deref())?;
    let target = &args.pose.0;
    let solutions = match closed_form(&loaded, frame).filter(|_| !args.position_only) {
        Some(geometry) => {
            let all: Vec<Solution> = puma_ikine_all(&geometry, target)?
                .iter()
                .map(|(configuration, q)| {
                    let q = DVector::from_row_slice(q);
                    Solution {
                        configuration: Some(configuration.name()),
                        within_limits: within_limits(model, &q, 0.0),
                        q,
                    }
                })
                .filter(|s| args.all || s.within_limits)
                .collect();
            if all.is_empty() {
                return Err(IkineError::NoneWithinLimits);
            }
            all
        }
        None => {
            let mode = if args.position_only { IkMode::Position } else { IkMode::Pose };
            let options = IkOptions { mode, ..IkOptions::default() };
            let mut data = Data::new(model);
            let found = if args.all {
                inverse_kinematics_all(model, &mut data, frame, target, &loaded.initial_q, &options)?
            } else {
                vec![inverse_kinematics(model, &mut data, frame, target, &loaded.initial_q, &options)?]
            };
            found.into_iter().map(|s| Solution { configuration: None, q: s.q, within_limits: true }).collect()
        }
    };
    print(model, &model.frames()[frame].name, &solutions, args.json);
    Ok(())
}

fn print(model: &Model, frame: &str, solutions: &[Solution], as_json: bool) {
    if as_json {
        let mut out = json!({
            "model": model.name(),
            "frame": frame,
            "joint_names": model.joints().iter().map(|j| j.name.clone()).collect::<Vec<_>>(),
            "solutions": solutions.iter().map(|s| s.q.as_slice().to_vec()).collect::<Vec<_>>(),
            "within_limits": solutions.iter().map(|s| s.within_limits).collect::<Vec<_>>(),
        });
        if solutions.iter().all(|s| s.configuration.is_some()) {
            out["configurations"] = json!(solutions.iter().map(|s| s.configuration.clone()).collect::<Vec<_>>());
        }
        println!("{out}");
        return;
    }
    let method = if solutions.iter().all(|s| s.configuration.is_some()) { "closed form" } else { "numerical" };
    println!(
        "{}: frame `{frame}`, {} solution(s) ({method}), joint positions [rad or m]:",
        model.name(),
        solutions.len()
    );
    let names: Vec<String> = model.joints().iter().map(|j| format!("{:>9}", j.name)).collect();
    println!("{:>6} {} {:>14}", "config", names.join(" "), "within limits");
    for s in solutions {
        let q: Vec<String> = s.q.iter().map(|v| format!("{v:>9.5}")).collect();
        let config = s.configuration.as_deref().unwrap_or("-");
        println!("{config:>6} {} {:>14}", q.join(" "), if s.within_limits { "yes" } else { "no" });
    }
}
