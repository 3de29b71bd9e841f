//! The bundled UR5 (fixed base, collision meshes as convex hulls) sweeps a stack of
//! three boxes off a table: its shoulder pans through the stack on a scripted
//! trajectory (computed-torque tracking), its forearm pushes the boxes (contacts
//! solved by Lagrange), which fall onto the table and the ground (rapier's contacts).
//! The table is a static box, the boxes dynamic ones.

use std::path::Path;

use bevy::prelude::*;
use bevy_lagrange::{Collider, DynamicBody, JointCommand, JointState, Robot, RobotAsset, StaticBody};
use clap::Parser;
use lagrange::simulate::Command;
use lagrange_demos::app::{DemoSetup, add_world, demo_app};
use lagrange_demos::args::HarnessArgs;
use lagrange_demos::autopilot::{Autopilot, AutopilotPlugin};
use lagrange_demos::bodies::BodyColor;
use lagrange_demos::camera::OrbitCamera;
use lagrange_demos::panel::PanelText;

/// The UR5's URDF, from the repository's `assets/`.
const UR5_URDF: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../assets/ur5/ur5_robot.urdf");
/// \[rad\] the arm's pose: pan (swept), shoulder lifting the upper arm 0.5 rad, elbow
/// bringing the forearm down over the table, wrist up.
const POSE: [f64; 6] = [1.3, -0.5, 0.7, 1.37, 0.0, 0.0];
/// \[rad\] where the pan ends.
const PAN_END: f64 = -0.7;
/// \[s\] when the sweep starts, and how long it lasts.
const SWEEP: (f64, f64) = (0.2, 2.0);
/// \[m\] side of each box.
const BOX: f32 = 0.08;

/// The UR5 sweeping boxes.
#[derive(Parser, Debug)]
#[command(about = "A UR5 sweeps a stack of boxes off a table (robot–box contacts in Lagrange, box–box in rapier)")]
struct Cli {
    #[command(flatten)]
    harness: HarnessArgs,
}

fn main() -> AppExit {
    let cli = Cli::parse();
    let setup = DemoSetup {
        title: "UR5 sweeping boxes off a table".to_owned(),
        camera: OrbitCamera::new(Vec3::new(0.4, 0.25, -0.2), 2.0, 1.9, 0.45),
        ground_size: 6.0,
    };
    let ur5 = match RobotAsset::load_file(Path::new(UR5_URDF)) {
        Ok(ur5) => ur5,
        Err(e) => {
            eprintln!("error: cannot open {UR5_URDF}: {e}");
            return AppExit::error();
        }
    };
    let mut app = demo_app(&setup, &cli.harness);
    add_world(&mut app);
    app.add_plugins(AutopilotPlugin).add_systems(Update, notes.run_if(resource_exists::<PanelText>));
    let handle = app.world_mut().resource_mut::<Assets<RobotAsset>>().add(ur5);
    let world = app.world_mut();
    world.spawn((
        Name::new("ur5"),
        Robot(handle),
        Transform::default(),
        JointState { q: POSE.to_vec(), qd: vec![0.0; 6] },
        JointCommand(POSE.map(|q| Command::Position { q, qd: 0.0 }).to_vec()),
        Autopilot::new(sweep),
    ));
    // The table: 0.4 m × 0.6 m, 0.15 m high, in front of the arm (Bevy: y up, the
    // robot's y towards −z).
    world.spawn((
        Collider::cuboid(0.4, 0.15, 0.6),
        StaticBody::default(),
        Transform::from_xyz(0.6, 0.075, -0.1),
        BodyColor(Color::srgb(0.55, 0.4, 0.25)),
    ));
    let colors = [Color::srgb(0.85, 0.25, 0.2), Color::srgb(0.2, 0.6, 0.85), Color::srgb(0.95, 0.75, 0.2)];
    for (k, color) in colors.into_iter().enumerate() {
        let y = 0.15 + BOX * (k as f32 + 0.5) + 0.001 * k as f32;
        world.spawn((
            Collider::cuboid(BOX, BOX, BOX),
            DynamicBody::density(300.0),
            Transform::from_xyz(0.6, y, -0.2),
            BodyColor(color),
        ));
    }
    app.run()
}

/// The pan from [`POSE`]'s to [`PAN_END`] (a half cosine over the sweep), the other
/// joints held.
fn sweep(t: f64) -> Vec<Command> {
    let (start, length) = SWEEP;
    let s = ((t - start) / length).clamp(0.0, 1.0);
    let shape = 0.5 * (1.0 - (std::f64::consts::PI * s).cos());
    let rate = if (0.0..1.0).contains(&s) {
        0.5 * std::f64::consts::PI * (std::f64::consts::PI * s).sin() / length
    } else {
        0.0
    };
    let mut commands: Vec<Command> = POSE.map(|q| Command::Position { q, qd: 0.0 }).to_vec();
    commands[0] = Command::Position { q: POSE[0] + (PAN_END - POSE[0]) * shape, qd: (PAN_END - POSE[0]) * rate };
    commands
}

/// What the demo shows.
fn notes(bodies: Query<&Transform, With<DynamicBody>>, mut panel: ResMut<PanelText>) {
    let heights: Vec<String> = bodies.iter().map(|t| format!("{:.2}", t.translation.y)).collect();
    panel.notes = vec![format!("box heights [m]: {}", heights.join(", "))];
}
