//! The chapter's Puma 560 fall (5.4): released at rest from qz, no torques, for
//! 10 s under gravity, then held. By default the Puma has the Robotics Toolbox's
//! friction (viscous and Coulomb); `--nofriction` (or the `N` key) is the
//! chapter's `p560.nofriction().fdyn(10, [], qz)`: Coulomb friction removed,
//! viscous kept. The path of the wrist is drawn.

use bevy::prelude::*;
use bevy_lagrange::{JointCommand, Robot, RobotAsset, RobotSimulation};
use clap::Parser;
use lagrange::Actuator;
use lagrange_demos::app::{DemoSetup, demo_app};
use lagrange_demos::args::HarnessArgs;
use lagrange_demos::camera::OrbitCamera;
use lagrange_demos::panel::PanelText;
use lagrange_demos::trail::{Trail, TrailPlugin};

/// \[s\] how long the fall lasts, as in the chapter.
const FALL_SECONDS: f64 = 10.0;

/// The Puma 560 falling from qz.
#[derive(Parser, Debug)]
#[command(about = "The chapter's 10 s fall of the Puma 560 from qz (with or without Coulomb friction)")]
struct Cli {
    /// Remove Coulomb friction, as the chapter's `p560.nofriction()`.
    #[arg(long)]
    nofriction: bool,
    #[command(flatten)]
    harness: HarnessArgs,
}

/// The two Pumas, and which one falls.
#[derive(Resource, Clone, Debug)]
struct Variants {
    /// The Toolbox's Puma 560.
    friction: Handle<RobotAsset>,
    /// The same without Coulomb friction.
    nofriction: Handle<RobotAsset>,
    /// Whether the one without Coulomb friction falls.
    without_coulomb: bool,
}

fn main() -> AppExit {
    let cli = Cli::parse();
    let setup = DemoSetup {
        title: "Puma 560: 10 s fall from qz under gravity, no torques (chapter 5.4)".to_owned(),
        camera: OrbitCamera::new(Vec3::new(0.0, 0.5, 0.0), 3.2, 0.5, 0.3),
        ground_size: 6.0,
    };
    let Some(full) = RobotAsset::from_builtin("puma560") else {
        eprintln!("error: the built-in robot `puma560` is missing");
        return AppExit::error();
    };
    let mut app = demo_app(&setup, &cli.harness);
    app.add_plugins(bevy_lagrange::LagrangePlugin::new());
    let mut bare = full.clone();
    bare.description.robot.model = full.model().map_actuators(Actuator::without_coulomb);
    let mut assets = app.world_mut().resource_mut::<Assets<RobotAsset>>();
    let variants =
        Variants { friction: assets.add(full), nofriction: assets.add(bare), without_coulomb: cli.nofriction };
    app.insert_resource(variants)
        .add_systems(Startup, spawn_puma)
        .add_systems(Update, (hold_after_fall, notes.run_if(resource_exists::<PanelText>)));
    if !cli.harness.headless {
        app.add_plugins(TrailPlugin).add_systems(Update, keys);
    }
    app.run()
}

/// The Puma at the origin, zero torques.
fn spawn_puma(mut commands: Commands, variants: Res<Variants>) {
    let handle = if variants.without_coulomb { variants.nofriction.clone() } else { variants.friction.clone() };
    commands.spawn((
        Robot(handle),
        Transform::default(),
        JointCommand::default(),
        Trail::new(Color::srgb(1.0, 0.8, 0.2)),
    ));
}

/// Stops the clock once the fall has lasted [`FALL_SECONDS`].
fn hold_after_fall(robots: Query<&RobotSimulation>, mut time: ResMut<Time<Virtual>>) {
    if robots.iter().any(|sim| sim.state().time >= FALL_SECONDS - 1e-9) && !time.is_paused() {
        time.pause();
    }
}

/// `R` restarts the fall, `N` switches Coulomb friction and restarts.
fn keys(
    keys: Res<ButtonInput<KeyCode>>,
    mut variants: ResMut<Variants>,
    mut robots: Query<(&mut Robot, &mut Trail)>,
    mut time: ResMut<Time<Virtual>>,
) {
    let switch = keys.just_pressed(KeyCode::KeyN);
    if !(switch || keys.just_pressed(KeyCode::KeyR)) {
        return;
    }
    if switch {
        variants.without_coulomb = !variants.without_coulomb;
    }
    let handle = if variants.without_coulomb { variants.nofriction.clone() } else { variants.friction.clone() };
    for (mut robot, mut trail) in &mut robots {
        // A new or the same handle: the plugin respawns the robot at qz.
        robot.0 = handle.clone();
        trail.points.clear();
    }
    time.unpause();
}

/// Which Puma falls, and the keys.
fn notes(variants: Res<Variants>, robots: Query<&RobotSimulation>, mut panel: ResMut<PanelText>) {
    let friction = if variants.without_coulomb {
        "p560.nofriction(): Coulomb friction removed, viscous kept (the chapter's run)"
    } else {
        "the Toolbox's Puma 560 with viscous and Coulomb friction (the joints may stick)"
    };
    let done = robots.iter().any(|sim| sim.state().time >= FALL_SECONDS - 1e-9);
    panel.notes = vec![friction.to_owned(), if done { "10 s done: held".to_owned() } else { String::new() }];
    panel.keys = vec!["N: with / without Coulomb friction (restarts)   R: restart".to_owned()];
}
