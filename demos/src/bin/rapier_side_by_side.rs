//! Ours and rapier's Puma 560 side by side: the same model (friction, motors and
//! joint stops removed, as the comparisons of `lagrange_rapier` use it) released
//! from the same pose with no torques. On the left Lagrange's reduced-coordinate
//! simulator (RK4), on the right rapier3d 0.36's multibody (f32, semi-implicit
//! Euler substeps), both stepped at the same fixed rate; the panel shows how far
//! they drift apart. The rapier robot is drawn with the same meshes, in blue.

use bevy::prelude::*;
use bevy_lagrange::{
    JointCommand, JointState, LagrangePlugin, LagrangeSystems, Robot, RobotAsset, RobotLink, RobotSimulation,
};
use clap::Parser;
use lagrange_demos::app::{DemoSetup, demo_app};
use lagrange_demos::args::HarnessArgs;
use lagrange_demos::camera::OrbitCamera;
use lagrange_demos::panel::PanelText;
use lagrange_demos::trail::{Trail, TrailPlugin};
use lagrange_rapier::{RapierOptions, RapierRobot};
use nalgebra::DVector;

/// Ours and rapier's robot.
#[derive(Parser, Debug)]
#[command(about = "Lagrange's and rapier's Puma 560 falling side by side from the same pose")]
struct Cli {
    /// The built-in robot to compare.
    #[arg(long, default_value = "puma560")]
    robot: String,
    /// Rapier's substeps per step (its default is 4).
    #[arg(long, default_value_t = 4)]
    substeps: usize,
    #[command(flatten)]
    harness: HarnessArgs,
}

/// \[m\] how far each robot stands from the middle.
const HALF_GAP: f32 = 0.9;

/// The rapier side: its robot and the entities that show it.
#[derive(Resource)]
struct RapierSide {
    /// The multibody.
    robot: RapierRobot,
    /// Ghost link entities (body index, entity), made once our robot is spawned.
    links: Vec<(usize, Entity)>,
    /// The ghost's root (its rotation turns the model into Bevy's axes).
    root: Entity,
}

/// Marks our robot.
#[derive(Component)]
struct Ours;

fn main() -> AppExit {
    let cli = Cli::parse();
    let Some(mut asset) = RobotAsset::from_builtin(&cli.robot) else {
        eprintln!("error: no built-in robot `{}`; expected one of {}", cli.robot, lagrange::robots::names().join(", "));
        return AppExit::error();
    };
    asset.description.robot.model = lagrange_rapier::compare::comparison_model(asset.model());
    asset.description.initial_q = start_pose(&cli.robot, &asset.description.initial_q);
    let setup = DemoSetup {
        title: format!(
            "{}: Lagrange (left, RK4) and rapier3d (right, blue, {} substeps), no friction, no torques",
            cli.robot, cli.substeps
        ),
        camera: OrbitCamera::new(Vec3::new(0.0, 0.5, 0.0), 4.2, 0.0, 0.25),
        ground_size: 6.0,
    };
    let mut app = demo_app(&setup, &cli.harness);
    app.add_plugins(LagrangePlugin::new());
    let dt = app.world().resource::<Time<Fixed>>().timestep().as_secs_f64();
    let mut rapier = match RapierRobot::new(asset.model(), RapierOptions { dt, substeps: cli.substeps.max(1) }) {
        Ok(robot) => robot,
        Err(e) => {
            eprintln!("error: rapier cannot build `{}`: {e}", cli.robot);
            return AppExit::error();
        }
    };
    let n = asset.model().nv();
    if let Err(e) = rapier.set_state(&asset.description.initial_q, &DVector::zeros(n)) {
        eprintln!("error: {e}");
        return AppExit::error();
    }
    let up = up_rotation(asset.model().gravity());
    let handle = app.world_mut().resource_mut::<Assets<RobotAsset>>().add(asset);
    let root =
        app.world_mut().spawn((Transform::from_xyz(HALF_GAP, 0.0, 0.0).with_rotation(up), Visibility::default())).id();
    app.world_mut().spawn((
        Robot(handle),
        Transform::from_xyz(-HALF_GAP, 0.0, 0.0),
        JointCommand::default(),
        Ours,
        Trail::new(Color::srgb(1.0, 0.75, 0.2)),
    ));
    app.insert_resource(RapierSide { robot: rapier, links: Vec::new(), root })
        .add_systems(FixedUpdate, step_rapier.after(LagrangeSystems::Step))
        .add_systems(Update, drift.run_if(resource_exists::<PanelText>));
    if !cli.harness.headless {
        app.add_plugins(TrailPlugin).add_systems(Update, (build_ghost, move_ghost).chain());
    }
    app.run()
}

/// The start: the Puma's `qn` bent a little (so that it swings in 3D), or a
/// built-in's default pose moved 0.3 rad or m on every joint.
fn start_pose(name: &str, default: &DVector<f64>) -> DVector<f64> {
    match lagrange::robots::builtin(name).and_then(|r| r.pose("qn").cloned()) {
        Some(qn) => qn.map(|q| q + 0.2),
        None => default.map(|q| q + 0.3),
    }
}

/// The plugin's turn of a model into Bevy's axes: the model's up (against
/// `gravity`, +z without gravity) onto +Y.
fn up_rotation(gravity: nalgebra::Vector3<f64>) -> Quat {
    let g = Vec3::new(gravity.x as f32, gravity.y as f32, gravity.z as f32);
    let up = if g.length() > 0.0 { -g.normalize() } else { Vec3::Z };
    Quat::from_rotation_arc(up, Vec3::Y)
}

/// One rapier step per fixed step, once our robot is spawned (both start together).
fn step_rapier(mut side: ResMut<RapierSide>, ours: Query<&RobotSimulation, With<Ours>>) {
    let Some(sim) = ours.iter().next() else { return };
    let target = sim.state().time;
    let dt = side.robot.options().dt;
    while side.robot.time() + 0.5 * dt < target {
        if let Err(e) = side.robot.step() {
            error!("rapier: {e}");
            return;
        }
    }
}

/// Copies our robot's link visuals (same meshes, a blue material) under the
/// rapier root, once.
fn build_ghost(
    mut commands: Commands,
    mut side: ResMut<RapierSide>,
    links: Query<(&RobotLink, &Children)>,
    visuals: Query<(&Mesh3d, &Transform)>,
    ours: Query<Entity, (With<Ours>, With<RobotSimulation>)>,
    mut materials: ResMut<Assets<StandardMaterial>>,
) {
    let Some(ours) = ours.iter().next() else { return };
    if !side.links.is_empty() {
        return;
    }
    let blue = materials.add(StandardMaterial {
        base_color: Color::srgb(0.3, 0.55, 0.95),
        perceptual_roughness: 0.5,
        ..default()
    });
    let mut ghost = Vec::new();
    for (link, children) in links.iter().filter(|(l, _)| l.robot == ours) {
        let entity = commands.spawn((Transform::default(), Visibility::default(), ChildOf(side.root))).id();
        for child in children.iter() {
            if let Ok((mesh, transform)) = visuals.get(child) {
                commands.spawn((mesh.clone(), MeshMaterial3d(blue.clone()), *transform, ChildOf(entity)));
            }
        }
        ghost.push((link.body, entity));
    }
    side.links = ghost;
}

/// Puts the ghost links where rapier has its bodies.
fn move_ghost(side: Res<RapierSide>, mut transforms: Query<&mut Transform>) {
    for &(body, entity) in &side.links {
        if body == 0 {
            continue;
        }
        let Ok(mut transform) = transforms.get_mut(entity) else { continue };
        let x = side.robot.link_pose(body);
        let r = x.rotation;
        let m = Mat3::from_cols(
            Vec3::new(r[(0, 0)] as f32, r[(1, 0)] as f32, r[(2, 0)] as f32),
            Vec3::new(r[(0, 1)] as f32, r[(1, 1)] as f32, r[(2, 1)] as f32),
            Vec3::new(r[(0, 2)] as f32, r[(1, 2)] as f32, r[(2, 2)] as f32),
        );
        transform.translation = Vec3::new(x.translation.x as f32, x.translation.y as f32, x.translation.z as f32);
        transform.rotation = Quat::from_mat3(&m).normalize();
    }
}

/// How far apart the two are, on the panel.
fn drift(side: Res<RapierSide>, ours: Query<&JointState, With<Ours>>, mut panel: ResMut<PanelText>) {
    let Some(joints) = ours.iter().next() else { return };
    let theirs = side.robot.q();
    if theirs.len() != joints.q.len() {
        return;
    }
    let list = theirs.iter().map(|q| format!("{:7.1}", q.to_degrees())).collect::<Vec<_>>().join(" ");
    let worst = joints.q.iter().zip(theirs.iter()).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    panel.notes = vec![
        format!("rapier q [deg] {list}   (t = {:.3} s)", side.robot.time()),
        format!("largest |q_lagrange - q_rapier| = {:.4} deg", worst.to_degrees()),
    ];
    panel.keys = vec!["(no keys: both robots fall freely)".to_owned()];
}
