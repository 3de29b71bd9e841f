//! Joints as entities: named children of the robot, their state written only when it
//! changes, driven by name.

use crate::common::{app, run_steps, until_spawned};
use bevy::prelude::*;
use bevy_lagrange::prelude::*;
use lagrange_cad::Description;
use nalgebra::Vector3;

/// The Puma 560 spawned in `app` (with gravity, or without when `gravity` is false).
fn puma(app: &mut App, gravity: bool) -> Entity {
    let mut description = Description::builtin("puma560").unwrap();
    if !gravity {
        description.robot.model = description.robot.model.with_gravity(Vector3::zeros());
    }
    let handle = app.world_mut().resource_mut::<Assets<RobotAsset>>().add(RobotAsset::new(description));
    let robot = app.world_mut().spawn(Robot(handle)).id();
    until_spawned(app, robot);
    robot
}

/// The joint entity of `robot` named `name`.
fn joint_named(app: &mut App, robot: Entity, name: &str) -> Entity {
    let mut joints = app.world_mut().query::<(Entity, &Name, &RobotJoint)>();
    let found: Vec<Entity> =
        joints.iter(app.world()).filter(|(_, n, j)| n.as_str() == name && j.robot == robot).map(|(e, ..)| e).collect();
    assert_eq!(found.len(), 1, "joint `{name}`");
    found[0]
}

#[test]
fn every_joint_is_a_named_child_of_its_robot_with_its_state() {
    let mut app = app(LagrangePlugin::new(), 1e-3);
    let robot = puma(&mut app, true);
    run_steps(&mut app, robot, 50);
    let model = app.world().get::<RobotSimulation>(robot).unwrap().model().clone();
    let entities = app.world().get::<RobotJoints>(robot).unwrap().0.clone();
    assert_eq!(entities.len(), model.joints().len());
    let state = app.world().get::<JointState>(robot).unwrap().clone();
    let actuators = app.world().get::<Actuators>(robot).unwrap().clone();
    for (index, (&entity, joint)) in entities.iter().zip(model.joints()).enumerate() {
        let world = app.world();
        assert_eq!(world.get::<Name>(entity).unwrap().as_str(), joint.name);
        assert_eq!(world.get::<ChildOf>(entity).unwrap().parent(), robot);
        assert_eq!(*world.get::<RobotJoint>(entity).unwrap(), RobotJoint { robot, index, dof: model.idx_v(index) });
        assert_eq!(world.get::<JointPosition>(entity).unwrap().0, state.q[model.idx_q(index)]);
        assert_eq!(world.get::<JointVelocity>(entity).unwrap().0, state.qd[model.idx_v(index)]);
        assert_eq!(world.get::<JointEffort>(entity).unwrap().0, actuators.torque[model.idx_v(index)]);
        assert_eq!(world.get::<MotorCurrent>(entity).unwrap().0, actuators.current[model.idx_v(index)]);
    }
}

#[test]
fn a_drive_by_name_moves_that_joint_only() {
    let mut app = app(LagrangePlugin::new(), 1e-3);
    let robot = puma(&mut app, true);
    let q0 = app.world().get::<JointState>(robot).unwrap().q.clone();
    // Every joint held where it is, then the elbow (joint 3) sent 0.3 rad further by name.
    app.world_mut().get_mut::<JointCommand>(robot).unwrap().0 =
        q0.iter().map(|&q| Drive::Position { q, qd: 0.0 }).collect();
    app.update();
    let name = app.world().get::<RobotSimulation>(robot).unwrap().model().joints()[2].name.clone();
    let elbow = joint_named(&mut app, robot, &name);
    app.world_mut().entity_mut(elbow).insert(JointDrive(Drive::Position { q: q0[2] + 0.3, qd: 0.0 }));
    run_steps(&mut app, robot, 1500);
    let q = &app.world().get::<JointState>(robot).unwrap().q;
    for (k, (q, q0)) in q.iter().zip(&q0).enumerate() {
        let moved = q - q0;
        if k == 2 {
            assert!((moved - 0.3).abs() < 1e-2, "the elbow moved {moved} rad, not 0.3");
        } else {
            assert!(moved.abs() < 1e-2, "joint {k} moved {moved} rad");
        }
    }
    let commands = app.world().get::<RobotSimulation>(robot).unwrap().simulator().commands().to_vec();
    assert_eq!(commands[2], Drive::Position { q: q0[2] + 0.3, qd: 0.0 });
}

#[test]
fn joint_components_change_only_when_the_joint_moves() {
    // Without gravity and at rest nothing moves until a torque drives the elbow.
    let mut app = app(LagrangePlugin::new(), 1e-3);
    let robot = puma(&mut app, false);
    let entities = app.world().get::<RobotJoints>(robot).unwrap().0.clone();
    let positions = |app: &App| entities.iter().map(|&e| app.world().get::<JointPosition>(e).unwrap().0).collect();
    // When each joint's JointPosition was last written (change detection's own tick).
    let written = |app: &App| -> Vec<_> {
        entities.iter().map(|&e| app.world().entity(e).get_ref::<JointPosition>().unwrap().last_changed()).collect()
    };
    app.update();
    let (mut before, mut ticks): (Vec<f64>, _) = (positions(&app), written(&app));
    let (mut frames_changed, mut frames) = (0, 0);
    for step in 0..200 {
        if step == 100 {
            app.world_mut().entity_mut(entities[2]).insert(JointDrive(Drive::Torque(50.0)));
        }
        app.update();
        let (now, now_ticks): (Vec<f64>, _) = (positions(&app), written(&app));
        for k in 0..entities.len() {
            let (moved, flagged) = (now[k] != before[k], now_ticks[k] != ticks[k]);
            assert_eq!(flagged, moved, "step {step}, joint {k}: moved {moved}, change detection {flagged}");
            if step < 100 {
                assert!(!moved, "step {step}: joint {k} moved at rest");
            }
        }
        if step >= 100 {
            frames += 1;
            frames_changed += usize::from(now_ticks[2] != ticks[2]);
        }
        (before, ticks) = (now, now_ticks);
    }
    assert_eq!(frames_changed, frames, "the driven elbow moves, and is flagged, at every step");
}
