//! The bundled Solo-12 quadruped with a floating base, dropped onto the ground from
//! 0.25 m in a crouch and standing under joint PD (kp 5 N m/rad, kd 0.1 N m s/rad,
//! position targets at the crouch). `Space` pushes its base sideways (20 N for 0.1 s);
//! `--push-at T` pushes it at simulated time T [s]. Contacts are drawn: a cyan ball at
//! each and an arrow of its force (1 cm per N).

use bevy::prelude::*;
use bevy_lagrange::{JointCommand, JointState, LagrangeSystems, Robot, RobotAsset, RobotContacts, RobotSimulation};
use clap::Parser;
use lagrange::Force;
use lagrange::simulate::{Command, Controller, Gains};
use lagrange_demos::app::{DemoSetup, add_world, demo_app};
use lagrange_demos::args::HarnessArgs;
use lagrange_demos::camera::OrbitCamera;
use lagrange_demos::panel::PanelText;
use lagrange_demos::solo::{CROUCH, crouched, solo12};
use nalgebra::Vector3;

/// \[N m/rad\], \[N m s/rad\] the joints' PD gains.
const GAINS: Gains = Gains { kp: 5.0, kd: 0.1 };
/// \[N\] the push, along the base's y axis.
const PUSH: f64 = 20.0;
/// \[s\] how long a push lasts.
const PUSH_SECONDS: f64 = 0.1;

/// The Solo-12 standing on the ground.
#[derive(Parser, Debug)]
#[command(about = "Solo-12 dropped onto the ground, standing under joint PD; Space pushes it")]
struct Cli {
    /// Push the base at this simulated time [s] (as `Space` does).
    #[arg(long, value_name = "T")]
    push_at: Option<f64>,
    #[command(flatten)]
    harness: HarnessArgs,
}

/// When the pushes start \[s, simulated\].
#[derive(Resource, Clone, Debug, Default)]
struct Pushes {
    /// The start of the last push asked for, if any.
    last: Option<f64>,
    /// A push asked for at this time, not started yet.
    scheduled: Option<f64>,
    /// Whether a push is being applied.
    active: bool,
}

fn main() -> AppExit {
    let cli = Cli::parse();
    let setup = DemoSetup {
        title: "Solo-12: floating base on the ground, joint PD at the crouch".to_owned(),
        camera: OrbitCamera::new(Vec3::new(0.0, 0.15, 0.0), 1.1, 0.7, 0.35),
        ground_size: 6.0,
    };
    let solo = match solo12() {
        Ok(solo) => solo,
        Err(exit) => return exit,
    };
    let mut app = demo_app(&setup, &cli.harness);
    add_world(&mut app);
    app.insert_resource(Pushes { scheduled: cli.push_at, ..default() });
    let handle = app.world_mut().resource_mut::<Assets<RobotAsset>>().add(solo);
    app.world_mut().spawn((
        Name::new("solo12"),
        Robot(handle),
        Transform::default(),
        JointState { q: crouched([0.0, 0.0, 0.25], [0.0, 0.0, 0.0, 1.0]), qd: vec![0.0; 18] },
        JointCommand(standing_commands()),
    ));
    app.add_systems(FixedUpdate, (pd_at_spawn, push).after(LagrangeSystems::Prepare).before(LagrangeSystems::Step))
        .add_systems(Update, (space_pushes, notes.run_if(resource_exists::<PanelText>)));
    app.run()
}

/// Zero force on the floating base, the crouch as every joint's position target.
fn standing_commands() -> Vec<Command> {
    let mut commands = vec![Command::Torque(0.0); 6];
    for _ in 0..4 {
        commands.extend(CROUCH.map(|q| Command::Position { q, qd: 0.0 }));
    }
    commands
}

/// The PD controller on each robot just spawned.
fn pd_at_spawn(mut robots: Query<&mut RobotSimulation, Added<RobotSimulation>>) {
    for mut sim in &mut robots {
        let gains = vec![GAINS; sim.model().nv()];
        if let Err(e) = sim.set_controller(Controller::Pd, &gains) {
            error!("the PD controller is refused: {e}");
        }
    }
}

/// `Space` asks for a push now.
fn space_pushes(keys: Option<Res<ButtonInput<KeyCode>>>, robots: Query<&RobotSimulation>, mut pushes: ResMut<Pushes>) {
    if keys.is_some_and(|k| k.just_pressed(KeyCode::Space))
        && let Some(sim) = robots.iter().next()
    {
        pushes.scheduled = Some(sim.state().time);
    }
}

/// Applies the push on the base for [`PUSH_SECONDS`] from when it was asked for.
fn push(mut robots: Query<&mut RobotSimulation>, mut pushes: ResMut<Pushes>) {
    for mut sim in &mut robots {
        let t = sim.state().time;
        if pushes.scheduled.is_some_and(|s| t >= s - 1e-9) {
            pushes.last = pushes.scheduled.take();
        }
        let on = pushes.last.is_some_and(|s| t < s + PUSH_SECONDS - 1e-9);
        if on == pushes.active {
            continue;
        }
        pushes.active = on;
        sim.clear_external_wrenches();
        let Some(base) = sim.model().frame_id("base_link") else { continue };
        if on {
            sim.add_external_wrench(base, Force::new(Vector3::new(0.0, PUSH, 0.0), Vector3::zeros()));
        }
    }
}

/// The base's height and the feet on the ground.
fn notes(robots: Query<(&JointState, &RobotContacts)>, pushes: Res<Pushes>, mut panel: ResMut<PanelText>) {
    let Some((joints, contacts)) = robots.iter().next() else { return };
    let lift: f64 = contacts.0.iter().map(|c| c.force.z).sum();
    panel.notes = vec![
        format!("base height {:.3} m, {} contacts carrying {lift:.1} N", joints.q[2], contacts.0.len()),
        if pushes.active { format!("pushed: {PUSH} N along the base's y") } else { String::new() },
    ];
    panel.keys = vec!["Space: push the base (20 N for 0.1 s)".to_owned()];
}
