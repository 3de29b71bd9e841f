//! Every built-in robot, the bundled UR5 and the importable CAD sample URDFs agree with
//! their rapier3d multibody twin within every fixed tolerance (`Tolerances::FIXED`: q̈
//! at rest and in motion, the convergence order, the trajectory error at the smallest
//! step), on a short study that keeps the debug run quick; the full 1 s study from
//! 1/240 s to 1/7680 s is `rapier_validation.rs` (release builds).

mod rapier_models;

use lagrange::{Data, forward_kinematics};
use lagrange_rapier::compare::{
    MIN_CONVERGENCE_ORDER, QDD_AT_REST_TOLERANCE, comparison_model, random_states, validate,
};
use lagrange_rapier::{RapierOptions, RapierRobot};

#[test]
fn every_model_agrees_with_rapier_on_a_short_study() {
    for case in rapier_models::cases() {
        let mut options = case.options();
        options.duration = 0.25;
        options.smallest_dt = 1.0 / 960.0;
        options.levels = 3;
        let v = validate(&case.model, &options, &mut |_, _| {}).unwrap_or_else(|e| panic!("{}: {e}", case.name));
        let motion: Vec<String> = v.in_motion.iter().map(|c| format!("{:.1e}", c.max_rel_error)).collect();
        eprintln!(
            "{:<60} q̈ at rest {:.1e}, in motion {}, order {:.3}, error at 1/960 s {:.1e} ({:.2} × our euler's)",
            case.name,
            v.qdd_max_rel_error_at_rest,
            motion.join(" / "),
            v.convergence_order,
            v.trajectory_max_error,
            v.trajectory_error_ratio
        );
        assert!(v.qdd_max_rel_error_at_rest <= QDD_AT_REST_TOLERANCE, "{}: {:?}", case.name, v.at_rest);
        for check in &v.in_motion {
            assert!(check.passed, "{}: in motion {check:?}", case.name);
        }
        assert!(v.convergence_order >= MIN_CONVERGENCE_ORDER, "{}: order {}", case.name, v.convergence_order);
        for run in &v.runs {
            assert!(run.trajectory.passed, "{}: {:?}", case.name, run.trajectory);
        }
        assert!(v.passed, "{}", case.name);
        // The torque run moves every robot, so the order is never left undefined.
        assert!(v.runs.iter().any(|r| r.name == "torques" && r.convergence.moved), "{}", case.name);
    }
}

#[test]
fn states_and_link_poses_round_trip_to_f32_precision() {
    for case in rapier_models::cases() {
        let model = comparison_model(&case.model);
        let mut robot = RapierRobot::new(&model, RapierOptions::default()).unwrap();
        let mut data = Data::new(&model);
        for (q, qd) in random_states(&model, 4, 1.0, 3) {
            robot.set_state(&q, &qd).unwrap();
            assert!((robot.q() - &q).amax() < 1e-6 * q.amax().max(1.0), "{}: q", case.name);
            assert!((robot.qd() - &qd).amax() < 1e-6, "{}: qd", case.name);
            forward_kinematics(&model, &mut data, &q);
            for i in 1..=model.nv() {
                let (rapier, ours) = (robot.link_pose(i), data.x_world_body[i]);
                let scale = ours.translation.norm().max(1.0);
                assert!((rapier.rotation - ours.rotation).amax() < 2e-5, "{}: body {i} rotation", case.name);
                assert!(
                    (rapier.translation - ours.translation).amax() < 2e-5 * scale,
                    "{}: body {i} at {:?}, ours {:?}",
                    case.name,
                    rapier.translation,
                    ours.translation
                );
            }
        }
    }
}

#[test]
fn rapier_damping_is_zero_and_armature_is_the_rotor_inertia() {
    let model = comparison_model(&lagrange::robots::builtin("puma560").unwrap().model);
    let robot = RapierRobot::new(&model, RapierOptions::default()).unwrap();
    let mb = robot.multibody();
    assert_eq!(mb.ndofs(), 6);
    assert!(mb.damping().iter().all(|d| *d == 0.0), "{:?}", mb.damping());
    for (k, joint) in model.joints().iter().enumerate() {
        let armature = joint.actuator.armature();
        assert!(armature > 0.0);
        assert!((mb.armature()[k] as f64 - armature).abs() < 1e-6 * armature, "{}", joint.name);
    }
}

#[test]
fn time_counts_steps_and_a_state_resets_it() {
    let model = comparison_model(&lagrange::robots::builtin("rr_payload").unwrap().model);
    let mut robot = RapierRobot::new(&model, RapierOptions::with_dt(0.01)).unwrap();
    for _ in 0..3 {
        robot.step().unwrap();
    }
    assert!((robot.time() - 0.03).abs() < 1e-12);
    assert!(robot.qd().amax() > 0.0, "gravity moves the arm");
    robot.set_state(&robot.q(), &robot.qd()).unwrap();
    assert_eq!(robot.time(), 0.0);
    assert!(RapierRobot::new(&model, RapierOptions { dt: 0.0, substeps: 1 }).is_err());
    assert!(RapierRobot::new(&model, RapierOptions { dt: 0.01, substeps: 0 }).is_err());
    assert!(robot.set_torques(&nalgebra::DVector::zeros(3)).is_err());
    // No colliders unless asked for.
    assert_eq!(robot.world().colliders.len(), 0);
    let body = robot.rigid_body(2);
    let world = robot.world_mut();
    world.colliders.insert_with_parent(
        rapier3d::geometry::ColliderBuilder::ball(0.05).density(0.0),
        body,
        &mut world.bodies,
    );
    assert_eq!(robot.world().colliders.len(), 1);
}
