//! Any URDF, xacro, Simscape Multibody XML or `*.robot.toml` with its meshes: the robot stands at the origin (a
//! planar arm in a vertical plane on a pedestal), every joint holding its initial
//! position with the computed-torque controller (or, with `--wave`, swinging);
//! the keys move the joints' targets, `M` lets the joints go free (zero torque) and
//! back, `G` switches gravity off and on, `F` `C` `A` `T` show link frames,
//! centres of mass, joint axes and torques.
//!
//! A PATH that cannot be read or imported is reported with the file, line and
//! column, and the viewer exits with status 1 before opening a window.

use std::path::PathBuf;

use bevy::math::DVec3;
use bevy::prelude::*;
use bevy_lagrange::{
    JointCommand, JointState, LagrangeDragPlugin, LagrangeGizmos, LagrangePlugin, LinkDrag, Robot, RobotAsset,
    RobotSimulation, robot_bounds,
};
use clap::Parser;
use lagrange::simulate::Command;
use lagrange_cad::Description;
use lagrange_cad::check::{RepairKind, RepairOptions, repair};
use lagrange_demos::app::{DemoSetup, demo_app, show_gizmos};
use lagrange_demos::args::HarnessArgs;
use lagrange_demos::autopilot::{Autopilot, AutopilotPlugin};
use lagrange_demos::camera::OrbitCamera;
use lagrange_demos::drive::{DRIVE_KEYS, Drivable};
use lagrange_demos::panel::PanelText;
use nalgebra::{DVector, Vector3};

/// The URDF / robot.toml viewer.
#[derive(Parser, Debug)]
#[command(
    about = "Show any URDF, xacro, Simscape Multibody XML or robot.toml with its meshes; drive its joints, switch gravity"
)]
struct Cli {
    /// A `.urdf`, `.xacro`, Simscape Multibody `.xml` or `.robot.toml` file (meshes are
    /// found from its folder or `package://` paths).
    path: PathBuf,
    /// Start with gravity off.
    #[arg(long)]
    no_gravity: bool,
    /// Start with the joints free (zero torque) instead of holding their positions.
    #[arg(long)]
    free: bool,
    /// Start at this named pose of a robot.toml (or zeros for a URDF).
    #[arg(long)]
    pose: Option<String>,
    /// Start at these joint positions [rad or m, model joint order], `Q1,Q2,...`
    /// (instead of zeros or `--pose`).
    #[arg(long, value_delimiter = ',', allow_negative_numbers = true, conflicts_with = "pose")]
    q: Option<Vec<f64>>,
    /// Wave every joint: sine position targets around the initial pose (until a
    /// key drives the robot).
    #[arg(long, conflicts_with = "free")]
    wave: bool,
    /// Apply a repair of `lagrange check` before showing the robot (mirror-twin,
    /// mesh-inertia, … or `all`; repeatable): an export whose inertias cannot be
    /// simulated as they are.
    #[arg(long, value_name = "NAME", value_parser = RepairKind::from_arg)]
    repair: Vec<Vec<RepairKind>>,
    /// How URDF `<mimic>` joints move: `coupled` (each follows its leader, the
    /// default) or `independent` (as free joints, Pinocchio's reading).
    #[arg(long, value_enum, default_value_t = Mimic::Coupled)]
    mimic: Mimic,
    /// Pull link LINK's centre of mass towards the point X,Y,Z [m, Bevy's world: y up]
    /// from the start, with the spring of a mouse drag (as if the user held it there;
    /// the render check's picture of a drag).
    #[arg(long, value_name = "LINK:X,Y,Z", value_parser = drag_arg, allow_hyphen_values = true)]
    drag: Option<(String, Vec3)>,
    #[command(flatten)]
    harness: HarnessArgs,
}

/// `LINK:X,Y,Z` → (LINK, the point).
fn drag_arg(text: &str) -> Result<(String, Vec3), String> {
    let (link, point) = text.rsplit_once(':').ok_or("expected LINK:X,Y,Z, a link name and a point")?;
    let xyz: Vec<f32> = point
        .split(',')
        .map(|v| v.trim().parse::<f32>().map_err(|_| format!("`{v}` is not a number; expected LINK:X,Y,Z")))
        .collect::<Result<_, _>>()?;
    match xyz[..] {
        [x, y, z] if !link.is_empty() => Ok((link.to_string(), Vec3::new(x, y, z))),
        _ => Err(format!("`{text}`: expected LINK:X,Y,Z, a link name and three numbers")),
    }
}

/// `--mimic`.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
enum Mimic {
    /// Followers move with their leaders.
    Coupled,
    /// Followers move on their own.
    Independent,
}

/// The robot as loaded and the same without gravity.
#[derive(Resource, Clone, Debug)]
struct Variants {
    /// As the file says.
    with_gravity: Handle<RobotAsset>,
    /// Gravity zero.
    without_gravity: Handle<RobotAsset>,
    /// [m/s²] the file's gravity (model axes).
    gravity: Vector3<f64>,
}

/// The viewer's switches.
#[derive(Resource, Clone, Debug, Default)]
struct Switches {
    /// Gravity on.
    gravity: bool,
    /// Joints free (zero torque) instead of holding targets.
    free: bool,
    /// The state and commands to restore once the robot is rebuilt after a
    /// gravity switch.
    restore: Option<(Vec<f64>, Vec<f64>, Vec<Command>)>,
}

fn main() -> AppExit {
    let cli = Cli::parse();
    let mut asset = match RobotAsset::load_file(&cli.path) {
        Ok(asset) => asset,
        Err(e) => {
            eprintln!("error: cannot open {}: {e}", cli.path.display());
            return AppExit::error();
        }
    };
    let repairs: Vec<RepairKind> = cli.repair.iter().flatten().copied().collect();
    if !repairs.is_empty() {
        let options = RepairOptions { repairs, ..RepairOptions::default() };
        match repair(&asset.description.robot, &options) {
            Ok((robot, applied)) => {
                for change in &applied {
                    eprintln!("repaired: {change}");
                }
                asset = RobotAsset::new(Description { robot, ..asset.description });
            }
            Err(e) => {
                eprintln!("error: the repaired {} cannot be built: {e}", cli.path.display());
                return AppExit::error();
            }
        }
    }
    if cli.mimic == Mimic::Independent {
        asset.description.robot.model = asset.model().without_couplings();
    }
    let had_visuals = !asset.description.robot.visuals.is_empty();
    let shown = fallback_geometry(&mut asset);
    let geometry = match shown {
        Shown::Visuals => "visual geometry",
        Shown::Collisions => "collision geometry (no visual mesh could be read)",
        Shown::Skeleton if had_visuals => "rods and balls (no visual or collision mesh could be read)",
        Shown::Skeleton => "rods and balls (it declares no visual geometry)",
    };
    if shown != Shown::Visuals && had_visuals {
        eprintln!("{}: showing its {geometry}", cli.path.display());
    }
    if let Some(pose) = &cli.pose {
        let Some(q) = asset.pose(pose).cloned() else {
            let known: Vec<&str> = asset.description.poses.iter().map(|(n, _)| n.as_str()).collect();
            eprintln!("error: {} has no pose `{pose}`; its poses: {}", cli.path.display(), known.join(", "));
            return AppExit::error();
        };
        asset.description.initial_q = q;
    }
    if let Some(q) = &cli.q {
        if q.len() != asset.model().nv() {
            eprintln!("error: --q has {} values but {} has {} joints", q.len(), cli.path.display(), asset.model().nv());
            return AppExit::error();
        }
        asset.description.initial_q = DVector::from_column_slice(q);
    }
    let drag = match &cli.drag {
        None => None,
        Some((link, target)) => {
            let model = asset.model();
            let Some(body) = (1..model.n_bodies()).find(|&b| model.body_name(b) == link) else {
                let names: Vec<&str> = (1..model.n_bodies()).map(|b| model.body_name(b)).collect();
                eprintln!(
                    "error: --drag: {} has no moving link `{link}`; its links: {}",
                    cli.path.display(),
                    names.join(", ")
                );
                return AppExit::error();
            };
            let com = model.inertia(body).com();
            let point = DVec3::new(com.x, com.y, com.z);
            Some(LinkDrag::critically_damped(
                body,
                point,
                *target,
                model.total_mass(),
                LagrangeDragPlugin::default().frequency,
            ))
        }
    };
    let bounds = robot_bounds(&asset, &asset.description.initial_q);
    let lift = mounting_height(asset.model(), bounds);
    let (focus, radius) = framing(&asset, bounds);
    let focus = focus + Vec3::Y * lift;
    let setup = DemoSetup {
        title: format!(
            "{} ({}): {} joints{}",
            asset.name(),
            cli.path.display(),
            asset.model().nv(),
            match asset.model().loops().len() {
                0 => String::new(),
                1 => ", 1 loop closed".to_string(),
                n => format!(", {n} loops closed"),
            }
        ),
        camera: OrbitCamera::new(focus, radius, 0.6, 0.3),
        ground_size: (radius * 1.5).clamp(4.0, 30.0).ceil(),
    };
    let mut app = demo_app(&setup, &cli.harness);
    app.add_plugins((LagrangePlugin::new(), AutopilotPlugin));
    // A mechanism with closed loops shows where they close.
    let has_loops = !asset.model().loops().is_empty();
    show_gizmos(&mut app, |gizmos| gizmos.loops |= has_loops);
    let gravity = asset.model().gravity();
    let mut weightless = asset.clone();
    weightless.description.robot.model = asset.model().with_gravity(Vector3::zeros());
    let initial = targets(&asset.description.initial_q);
    let wave = cli.wave.then(|| waving(asset.model(), &asset.description.initial_q));
    let mut assets = app.world_mut().resource_mut::<Assets<RobotAsset>>();
    let variants = Variants { with_gravity: assets.add(asset), without_gravity: assets.add(weightless), gravity };
    let switches = Switches { gravity: !cli.no_gravity, free: cli.free, restore: None };
    let command = if cli.free { JointCommand::default() } else { JointCommand(initial) };
    let handle = if switches.gravity { variants.with_gravity.clone() } else { variants.without_gravity.clone() };
    let rotation = display_fix(gravity, switches.gravity);
    let mut robot = app.world_mut().spawn((
        Robot(handle),
        Transform::from_xyz(0.0, lift, 0.0).with_rotation(rotation),
        command,
        Drivable::default(),
    ));
    if let Some(wave) = wave {
        robot.insert(wave);
    }
    if let Some(drag) = drag {
        robot.insert(drag);
    }
    app.insert_resource(variants)
        .insert_resource(switches)
        .insert_resource(Geometry(geometry))
        .add_systems(Update, restore_after_switch);
    if !cli.harness.headless {
        app.add_systems(Update, (keys, notes).chain());
    }
    app.run()
}

/// Which geometry is shown, for the panel.
#[derive(Resource, Clone, Copy, Debug)]
struct Geometry(&'static str);

/// What the viewer draws for a robot.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Shown {
    /// Its visuals (at least one can be drawn).
    Visuals,
    /// Its collision shapes, because none of its visuals can.
    Collisions,
    /// The plugin's rods and balls, because neither can.
    Skeleton,
}

/// Whether any of `asset`'s visuals can be drawn: a primitive, or a mesh that was read.
fn any_drawable(asset: &RobotAsset) -> bool {
    asset.description.robot.visuals.iter().enumerate().any(|(i, visual)| {
        !matches!(visual.geometry, lagrange_cad::Geometry::Mesh { .. })
            || asset.meshes.get(i).is_some_and(|m| !m.is_empty())
    })
}

/// Replaces visuals none of which can be drawn (mesh files missing, as in exports
/// that reference another machine's files) by the collision shapes, or by nothing
/// (the plugin then draws rods and balls).
fn fallback_geometry(asset: &mut RobotAsset) -> Shown {
    let visuals = &asset.description.robot.visuals;
    if visuals.is_empty() || any_drawable(asset) {
        return if visuals.is_empty() { Shown::Skeleton } else { Shown::Visuals };
    }
    let rebuilt = |visuals| {
        let mut description = asset.description.clone();
        description.robot.visuals = visuals;
        RobotAsset::new(description)
    };
    let collisions = rebuilt(asset.description.robot.collisions.clone());
    if !collisions.description.robot.visuals.is_empty() && any_drawable(&collisions) {
        *asset = collisions;
        Shown::Collisions
    } else {
        *asset = rebuilt(Vec::new());
        Shown::Skeleton
    }
}

/// \[m\] how high the base stands: for a model whose gravity runs along its base's z
/// axis (the URDF convention), so that the robot's lowest point at its initial pose
/// (`bounds`, [`robot_bounds`]) is on the ground (a humanoid whose URDF hangs from its
/// pelvis stands on its feet); else (a planar arm in a vertical plane) on a pedestal
/// taller than the arm's reach, so that it can hang down.
fn mounting_height(model: &lagrange::Model, bounds: Option<(Vec3, Vec3)>) -> f32 {
    let g = model.gravity();
    if g.norm() == 0.0 || g.z.abs() >= 0.9 * g.norm() {
        return bounds.map_or(0.0, |(lowest, _)| -lowest.y);
    }
    (reach(model) + 0.1) as f32
}

/// \[m\] a bound on how far the robot reaches from its base: the joint offsets
/// added up, plus the farthest centre of mass from its own body's origin.
fn reach(model: &lagrange::Model) -> f64 {
    model.joints().iter().map(|j| j.x_parent_joint.translation.norm()).sum::<f64>()
        + (1..model.n_bodies()).map(|i| model.inertia(i).com().norm()).fold(0.0, f64::max)
}

/// Sine position targets around `q0`: ±0.4 rad (±0.05 m) on every joint, each at
/// its own frequency, kept inside enforced limits.
fn waving(model: &lagrange::Model, q0: &DVector<f64>) -> Autopilot {
    let n = model.nv();
    let mut centre = q0.as_slice().to_vec();
    let mut amplitude = vec![0.0; n];
    for (k, joint) in model.joints().iter().enumerate() {
        let mut a = if joint.kind.is_rotational() { 0.4 } else { 0.05 };
        if let Some(limits) = joint.limits.filter(|l| l.enforced && l.upper > l.lower) {
            centre[k] = centre[k].clamp(limits.lower, limits.upper);
            a = f64::min(a, 0.45 * (limits.upper - limits.lower));
            centre[k] = centre[k].clamp(limits.lower + a, limits.upper - a);
        }
        amplitude[k] = a;
    }
    let omega = (0..n).map(|k| 0.8 + 0.3 * k as f64).collect();
    Autopilot::sines(centre, amplitude, omega, vec![0.0; n])
}

/// Position targets holding `q`.
fn targets(q: &DVector<f64>) -> Vec<Command> {
    q.iter().map(|&q| Command::Position { q, qd: 0.0 }).collect()
}

/// Where the camera looks and from how far: the middle of the robot's box at the
/// initial pose (`bounds`, in Bevy's axes, before the lift) and 2.2 times its diagonal
/// or 1.6 times the robot's reach, at least 0.25 m.
fn framing(asset: &RobotAsset, bounds: Option<(Vec3, Vec3)>) -> (Vec3, f32) {
    let Some((lo, hi)) = bounds else {
        return (Vec3::new(0.0, 0.5, 0.0), 2.5);
    };
    let spread = (hi - lo).length();
    ((lo + hi) / 2.0, (2.2 * spread).max(1.6 * reach(asset.model()) as f32).max(0.25))
}

/// The plugin's turn of a model into Bevy's axes: the model's up (against
/// `gravity`, +z without gravity) onto +Y.
fn up_rotation(gravity: Vector3<f64>) -> Quat {
    let g = Vec3::new(gravity.x as f32, gravity.y as f32, gravity.z as f32);
    let up = if g.length() > 0.0 { -g.normalize() } else { Vec3::Z };
    Quat::from_rotation_arc(up, Vec3::Y)
}

/// The robot entity's rotation that keeps the robot shown as with `gravity`
/// while the simulated model has none.
fn display_fix(gravity: Vector3<f64>, gravity_on: bool) -> Quat {
    if gravity_on { Quat::IDENTITY } else { up_rotation(gravity) * up_rotation(Vector3::zeros()).inverse() }
}

/// The viewer's keys: `G` gravity, `M` free / held joints, gizmo switches.
fn keys(
    keys: Res<ButtonInput<KeyCode>>,
    variants: Res<Variants>,
    mut switches: ResMut<Switches>,
    mut store: ResMut<GizmoConfigStore>,
    mut robots: Query<(&mut Robot, &mut Transform, &JointState, &mut JointCommand, &mut Drivable)>,
) {
    let gizmos = store.config_mut::<LagrangeGizmos>().1;
    gizmos.frames ^= keys.just_pressed(KeyCode::KeyF);
    gizmos.centers_of_mass ^= keys.just_pressed(KeyCode::KeyC);
    gizmos.joint_axes ^= keys.just_pressed(KeyCode::KeyA);
    gizmos.torques ^= keys.just_pressed(KeyCode::KeyT);
    gizmos.loops ^= keys.just_pressed(KeyCode::KeyL);
    for (mut robot, mut transform, joints, mut command, mut drivable) in &mut robots {
        if keys.just_pressed(KeyCode::KeyM) {
            switches.free = !switches.free;
            command.0 = if switches.free {
                vec![Command::Torque(0.0); joints.q.len()]
            } else {
                targets(&DVector::from_column_slice(&joints.q))
            };
            drivable.manual = true;
        }
        if keys.just_pressed(KeyCode::KeyG) {
            switches.gravity = !switches.gravity;
            switches.restore = Some((joints.q.clone(), joints.qd.clone(), command.0.clone()));
            robot.0 = if switches.gravity { variants.with_gravity.clone() } else { variants.without_gravity.clone() };
            transform.rotation = display_fix(variants.gravity, switches.gravity);
        }
    }
}

/// Once the robot is rebuilt with the other gravity, puts back its state and
/// commands (the plugin teleports it to a written `JointState`).
fn restore_after_switch(
    mut switches: ResMut<Switches>,
    mut robots: Query<(&RobotSimulation, &mut JointState, &mut JointCommand)>,
) {
    let Some((q, qd, commands)) = switches.restore.clone() else { return };
    for (sim, mut joints, mut command) in &mut robots {
        let has_gravity = sim.simulator().model().gravity().norm() > 0.0;
        if has_gravity == switches.gravity && joints.q.len() == q.len() {
            *joints = JointState { q: q.clone(), qd: qd.clone() };
            command.0 = commands.clone();
            switches.restore = None;
        }
    }
}

/// The switches and keys on the panel.
fn notes(switches: Res<Switches>, store: Res<GizmoConfigStore>, geometry: Res<Geometry>, mut panel: ResMut<PanelText>) {
    let gizmos = store.config::<LagrangeGizmos>().1;
    let on = |b: bool| if b { "on" } else { "off" };
    panel.notes = vec![
        format!("showing its {}", geometry.0),
        format!(
            "gravity {}   joints {}   frames {}  centres of mass {}  axes {}  torques {}  loops {}",
            on(switches.gravity),
            if switches.free { "free (zero torque)" } else { "held (computed torque)" },
            on(gizmos.frames),
            on(gizmos.centers_of_mass),
            on(gizmos.joint_axes),
            on(gizmos.torques),
            on(gizmos.loops),
        ),
    ];
    panel.keys = vec![
        DRIVE_KEYS.to_owned(),
        "G: gravity on/off   M: joints free/held   F C A T L: frames, centres of mass, axes, torques, loop closures"
            .to_owned(),
    ];
}
