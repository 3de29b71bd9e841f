//! The bundled Solo-12 with a floating base and no joint torques, thrown tilted onto a
//! flight of three steps (static boxes 0.1 m apart in height) and the ground: it falls,
//! its legs fold and it tumbles down (contacts with the steps, the ground and its own
//! links solved by Lagrange).

use bevy::prelude::*;
use bevy_lagrange::{Collider, JointState, Robot, RobotAsset, StaticBody};
use clap::Parser;
use lagrange_demos::app::{DemoSetup, add_world, demo_app};
use lagrange_demos::args::HarnessArgs;
use lagrange_demos::bodies::BodyColor;
use lagrange_demos::camera::OrbitCamera;
use lagrange_demos::solo::{crouched, solo12};

/// \[m\] depth and rise of each step.
const STEP: (f32, f32) = (0.3, 0.1);

/// The Solo-12 falling onto steps.
#[derive(Parser, Debug)]
#[command(about = "Solo-12 without torques thrown onto three steps: a ragdoll")]
struct Cli {
    #[command(flatten)]
    harness: HarnessArgs,
}

fn main() -> AppExit {
    let cli = Cli::parse();
    let setup = DemoSetup {
        title: "Solo-12 ragdoll: no torques, falling onto steps".to_owned(),
        camera: OrbitCamera::new(Vec3::new(0.3, 0.2, 0.0), 2.0, 0.5, 0.35),
        ground_size: 6.0,
    };
    let solo = match solo12() {
        Ok(solo) => solo,
        Err(exit) => return exit,
    };
    let mut app = demo_app(&setup, &cli.harness);
    add_world(&mut app);
    let handle = app.world_mut().resource_mut::<Assets<RobotAsset>>().add(solo);
    let world = app.world_mut();
    // Tilted 0.5 rad about x and 0.3 rad about y, 0.6 m up over the top step, thrown
    // back down the flight at 0.8 m/s.
    let (sx, sy) = ((0.25_f64).sin(), (0.15_f64).sin());
    let (cx, cy) = ((0.25_f64).cos(), (0.15_f64).cos());
    let tilt = [sx * cy, cx * sy, -sx * sy, cx * cy];
    let mut qd = vec![0.0; 18];
    qd[0] = -0.8;
    world.spawn((
        Name::new("solo12"),
        Robot(handle),
        Transform::default(),
        JointState { q: crouched([0.75, 0.0, 0.6], tilt), qd },
    ));
    for k in 0..3 {
        let height = STEP.1 * (k + 1) as f32;
        world.spawn((
            Collider::cuboid(STEP.0, height, 1.0),
            StaticBody::default(),
            Transform::from_xyz(STEP.0 * (k as f32 + 0.5), height / 2.0, 0.0),
            BodyColor(Color::srgb(0.45, 0.5, 0.6)),
        ));
    }
    app.run()
}
