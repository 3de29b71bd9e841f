//! `lagrange trajectory`: the chapter's Cartesian straight line (the Toolbox's
//! `ctraj`) solved into joint positions and velocities, written as a CSV that
//! `simulate --command` replays, and plotted.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use clap::Args;
use lagrange::kinematics::{
    IkError, IkOptions, Trapezoidal, interpolate_pose, inverse_kinematics, linspace, pose_velocity, puma_ikine_all,
};
use lagrange::{Data, Expressed, Model, Transform, forward_kinematics, frame_jacobian, frame_placement};
use nalgebra::{DMatrix, DVector, Vector3};

use crate::ikine::{IkineError, Pose, closed_form, parse_pose, resolve_frame};
use crate::source::{self, LoadArgs};

/// Options of `lagrange trajectory`.
#[derive(Args, Debug)]
pub struct PathArgs {
    /// Start pose of the frame, world: X,Y,Z [m] and optionally ROLL,PITCH,YAW [rad]
    /// (URDF's `rpy`); the identity orientation when no angles are given.
    #[arg(long, value_name = "X,Y,Z[,ROLL,PITCH,YAW]", value_parser = parse_pose, allow_hyphen_values = true)]
    pub from: Pose,
    /// End pose of the frame, as --from.
    #[arg(long, value_name = "X,Y,Z[,ROLL,PITCH,YAW]", value_parser = parse_pose, allow_hyphen_values = true)]
    pub to: Pose,
    /// Number of rows, from --from (t = 0) to --to (t = --duration).
    #[arg(long, default_value_t = 50, value_parser = clap::value_parser!(u32).range(2..))]
    pub steps: u32,
    /// \[s\] duration of the motion; the distance along the line follows the Toolbox's
    /// `ctraj` time scaling (trapezoidal velocity, blends of a third of the duration).
    #[arg(long, default_value_t = 5.0, value_parser = parse_duration)]
    pub duration: f64,
    /// The frame to move (a link or joint name). Default: the last body's link frame.
    #[arg(long, value_name = "NAME")]
    pub frame: Option<String>,
    /// Write `time,q:JOINT…,qd:JOINT…` here (one row per step; `simulate --command` replays it).
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Draw the joint positions against time and the frame's path here (PNG).
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

fn parse_duration(text: &str) -> Result<f64, String> {
    text.parse::<f64>()
        .ok()
        .filter(|d| d.is_finite() && *d > 0.0)
        .ok_or_else(|| format!("`{text}` is not a positive number of seconds"))
}

/// What went wrong in `trajectory`.
#[derive(Debug, thiserror::Error)]
pub enum PathError {
    /// Loading, the frame, or the solver's settings.
    #[error(transparent)]
    Ikine(#[from] IkineError),
    /// A pose of the line cannot be reached.
    #[error("step {step} of {steps}, the pose at ({:.5}, {:.5}, {:.5}) m, is out of reach: {why}", point.x, point.y, point.z)]
    OutOfReach {
        /// 1-based step.
        step: usize,
        /// Number of steps.
        steps: usize,
        /// [m, world] the frame's position asked for.
        point: Vector3<f64>,
        /// How far, from the closed form or the numerical solver.
        why: String,
    },
    /// Writing an output failed.
    #[error("cannot write {path}: {source}")]
    Write {
        /// The file.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// Drawing failed.
    #[error(transparent)]
    Plot(#[from] crate::plot::PlotError),
}

/// The solved line: per step the time, joint positions and velocities, and the frame's pose.
pub struct JointPath {
    /// \[s\] per row.
    pub time: Vec<f64>,
    /// [rad or m] per row.
    pub q: Vec<DVector<f64>>,
    /// [rad/s or m/s] per row.
    pub qd: Vec<DVector<f64>>,
    /// [m, world] the frame's origin per row, from forward kinematics of `q`.
    pub tool: Vec<Vector3<f64>>,
    /// Joint names.
    pub joints: Vec<String>,
}

/// Runs `lagrange trajectory`.
pub fn run(model_path: &Path, args: &PathArgs, load: &LoadArgs) -> Result<(), PathError> {
    let loaded = source::load(model_path, load).map_err(IkineError::from)?;
    for warning in loaded.warnings() {
        eprintln!("warning: {warning}");
    }
    let model = loaded.model();
    let frame = resolve_frame(model, args.frame.as_deref())?;
    let (x0, x1) = (args.from.0, args.to.0);
    let steps = args.steps as usize;
    let scaling = Trapezoidal::new(0.0, 1.0, args.duration);
    let time = linspace(args.duration, steps);
    let geometry = closed_form(&loaded, frame);
    let mut data = Data::new(model);
    let mut path = JointPath {
        time: time.clone(),
        q: Vec::new(),
        qd: Vec::new(),
        tool: Vec::new(),
        joints: model.joints().iter().map(|j| j.name.clone()).collect(),
    };
    for (k, &t) in time.iter().enumerate() {
        let sample = scaling.at(t);
        let target = interpolate_pose(&x0, &x1, sample.s);
        let out_of_reach = |why: String| PathError::OutOfReach { step: k + 1, steps, point: target.translation, why };
        if let Some(geometry) = &geometry {
            puma_ikine_all(geometry, &target).map_err(|e| out_of_reach(e.to_string()))?;
        }
        let seed = path.q.last().unwrap_or(&loaded.initial_q).clone();
        let q = solve_step(model, &mut data, frame, &target, &seed, k == 0).map_err(|e| out_of_reach(e.to_string()))?;
        let velocity = pose_velocity(&x0, &x1, sample.sd);
        path.qd.push(joint_velocity(model, &mut data, frame, &q, &velocity));
        forward_kinematics(model, &mut data, &q);
        path.tool.push(frame_placement(model, &data, frame).translation);
        path.q.push(q);
    }
    summarize(model, &model.frames()[frame].name, &path, &x0, &x1, args.duration);
    if let Some(file) = &args.csv {
        std::fs::write(file, to_csv(&path))
            .map_err(|source| PathError::Write { path: file.display().to_string(), source })?;
        eprintln!("wrote {}", file.display());
    }
    if let Some(file) = &args.plot {
        crate::path_plot::draw(&path, model.name(), &x0.translation, &x1.translation, file)?;
        eprintln!("wrote {}", file.display());
    }
    Ok(())
}

/// The step's joint positions: from the previous step's (one start, so the joint
/// path stays continuous), with the solver's random starts only for the first step
/// or when that single start fails.
fn solve_step(
    model: &Model,
    data: &mut Data,
    frame: usize,
    target: &Transform,
    seed: &DVector<f64>,
    first: bool,
) -> Result<DVector<f64>, IkError> {
    let options = IkOptions::default();
    let single = IkOptions { starts: 1, ..options };
    if !first && let Ok(solution) = inverse_kinematics(model, data, frame, target, seed, &single) {
        return Ok(solution.q);
    }
    inverse_kinematics(model, data, frame, target, seed, &options).map(|s| s.q)
}

/// [rad/s or m/s] q̇ = J⁺ [v; ω]: the least-squares (minimum-norm) joint velocity
/// moving the frame with `velocity` (world axes).
fn joint_velocity(
    model: &Model,
    data: &mut Data,
    frame: usize,
    q: &DVector<f64>,
    velocity: &lagrange::Motion,
) -> DVector<f64> {
    frame_jacobian(model, data, q, frame, Expressed::World);
    let j = DMatrix::from_column_slice(6, model.nv(), data.jacobian.as_slice());
    let twist = DVector::from_iterator(6, velocity.linear.iter().chain(velocity.angular.iter()).copied());
    j.svd(true, true).solve(&twist, 1e-12).unwrap_or_else(|_| DVector::zeros(model.nv()))
}

/// Prints what the run did and the checks a user wants: the frame's largest distance
/// from the line, the largest joint step between rows and the fastest joint.
fn summarize(model: &Model, frame: &str, path: &JointPath, x0: &Transform, x1: &Transform, duration: f64) {
    let segment = x1.translation - x0.translation;
    let off_line = path
        .tool
        .iter()
        .map(|p| {
            let s =
                ((p - x0.translation).dot(&segment) / segment.norm_squared().max(f64::MIN_POSITIVE)).clamp(0.0, 1.0);
            (p - (x0.translation + segment * s)).norm()
        })
        .fold(0.0, f64::max);
    let jump = path.q.windows(2).map(|w| (&w[1] - &w[0]).amax()).fold(0.0, f64::max);
    let (fastest, joint) = path
        .qd
        .iter()
        .flat_map(|qd| qd.iter().enumerate().map(|(j, v)| (v.abs(), j)))
        .fold((0.0, 0), |best, x| if x.0 > best.0 { x } else { best });
    println!(
        "{}: frame `{frame}` on the line from ({:.5}, {:.5}, {:.5}) m to ({:.5}, {:.5}, {:.5}) m, {:.4} m long, \
         {} rows over {duration} s (trapezoidal time scaling, blends {:.4} s)",
        model.name(),
        x0.translation.x,
        x0.translation.y,
        x0.translation.z,
        x1.translation.x,
        x1.translation.y,
        x1.translation.z,
        segment.norm(),
        path.time.len(),
        Trapezoidal::new(0.0, 1.0, duration).blend(),
    );
    println!("largest distance of the frame from the line: {off_line:.3e} m");
    println!("largest joint step between rows: {jump:.4} rad or m");
    println!("fastest joint: {} at {fastest:.4} rad/s or m/s", path.joints[joint]);
}

/// `time,q:J…,qd:J…`, one row per step.
fn to_csv(path: &JointPath) -> String {
    let mut out = String::from("time");
    for prefix in ["q", "qd"] {
        for j in &path.joints {
            let _ = write!(out, ",{prefix}:{j}");
        }
    }
    out.push('\n');
    for (k, t) in path.time.iter().enumerate() {
        let _ = write!(out, "{t:?}");
        for v in path.q[k].iter().chain(path.qd[k].iter()) {
            let _ = write!(out, ",{v:?}");
        }
        out.push('\n');
    }
    out
}
