//! The physics clock (pause, single step, time scale) and the plugin's messages (robot
//! spawned, joint limit reached).

use crate::common::{app, run_steps, steps, until_spawned};
use bevy::ecs::message::Messages;
use bevy::prelude::*;
use bevy_lagrange::prelude::*;
use nalgebra::Vector3;

fn puma(app: &mut App) -> Entity {
    let robot = app.world_mut().spawn(BuiltinRobot("puma560".into())).id();
    until_spawned(app, robot);
    robot
}

#[test]
fn pause_stops_the_physics_and_a_single_step_takes_exactly_one() {
    let mut app = app(LagrangePlugin::new(), 1e-3);
    let robot = puma(&mut app);
    run_steps(&mut app, robot, 10);
    app.world_mut().resource_mut::<LagrangeClock>().paused = true;
    let q = app.world().get::<JointState>(robot).unwrap().q.clone();
    for _ in 0..20 {
        app.update();
    }
    assert_eq!(steps(&app, robot), 10, "paused: no step");
    assert_eq!(app.world().get::<JointState>(robot).unwrap().q, q, "paused: the state stays");
    app.world_mut().resource_mut::<LagrangeClock>().step_once();
    for _ in 0..5 {
        app.update();
    }
    assert_eq!(steps(&app, robot), 11, "one single step");
    assert_ne!(app.world().get::<JointState>(robot).unwrap().q, q, "the falling arm moved");
    let mut clock = app.world_mut().resource_mut::<LagrangeClock>();
    clock.step_once();
    clock.step_once();
    for _ in 0..5 {
        app.update();
    }
    assert_eq!(steps(&app, robot), 13, "two single steps");
    app.world_mut().resource_mut::<LagrangeClock>().paused = false;
    app.update();
    assert_eq!(steps(&app, robot), 14, "running again");
    // Asked while running, a single step is nothing extra.
    app.world_mut().resource_mut::<LagrangeClock>().step_once();
    app.update();
    assert_eq!(steps(&app, robot), 15);
}

#[test]
fn time_scale_slows_the_physics() {
    let mut app = app(LagrangePlugin::new(), 1e-3);
    let robot = puma(&mut app);
    let start = app.world().get::<RobotSimulation>(robot).unwrap().state().time;
    app.world_mut().resource_mut::<LagrangeClock>().time_scale = 0.25;
    let before = steps(&app, robot);
    run_steps(&mut app, robot, before + 100);
    let time = app.world().get::<RobotSimulation>(robot).unwrap().state().time;
    let expected = start + 0.25e-3 * 100.0;
    assert!((time - expected).abs() < 1e-12, "simulated {time} s, expected {expected} s");
}

#[test]
fn messages_say_a_robot_spawned_and_a_joint_reached_its_limit() {
    let mut app = app(LagrangePlugin::new(), 1e-3);
    // Without gravity, the UR5's elbow driven by a large torque swings to its upper limit
    // (its limits are enforced: the simulator's stop holds it there).
    let mut asset = RobotAsset::load_file(&crate::common::assets().join("ur5/ur5_robot.urdf")).unwrap();
    asset.description.robot.model = asset.description.robot.model.with_gravity(Vector3::zeros());
    let elbow_index = 2;
    let limits = asset.model().joints()[elbow_index].limits.expect("the elbow has limits");
    assert!(limits.enforced);
    let upper = limits.upper;
    let handle = app.world_mut().resource_mut::<Assets<RobotAsset>>().add(asset);
    let robot = app.world_mut().spawn(Robot(handle)).id();
    until_spawned(&mut app, robot);
    let spawned: Vec<RobotSpawned> = app.world_mut().resource_mut::<Messages<RobotSpawned>>().drain().collect();
    assert_eq!(spawned, vec![RobotSpawned { robot, name: "ur5".into() }]);
    let elbow = app.world().get::<RobotJoints>(robot).unwrap().0[elbow_index];
    app.world_mut().entity_mut(elbow).insert(JointDrive(Drive::Torque(100.0)));
    let mut reached = Vec::new();
    for _ in 0..1500 {
        app.update();
        reached.extend(app.world_mut().resource_mut::<Messages<JointLimitReached>>().drain());
    }
    let q = app.world().get::<JointPosition>(elbow).unwrap().0;
    assert!((q - upper).abs() < 0.05, "the elbow is at its limit {upper}: {q}");
    assert!(!reached.is_empty(), "no message: q {q}, upper limit {upper}");
    let first = &reached[0];
    assert_eq!((first.robot, first.joint, first.limit), (robot, elbow, upper));
    assert!(first.position >= upper);
    assert_eq!(first.name, app.world().get::<Name>(elbow).unwrap().as_str());
    // Sent as the joint gets to its limit, not at every step it stays there.
    assert!(reached.len() < 20, "{} messages", reached.len());
    assert!(reached.iter().all(|m| m.joint == elbow), "{reached:?}");
}
