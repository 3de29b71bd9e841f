//! Inverse kinematics against forward kinematics on the built-in Puma 560: the closed
//! form's eight configurations reproduce the pose to 1e-12 and are distinct; the
//! numerical solver reaches random reachable poses (FK of random q within the limits)
//! to 1e-10 m and rad within the limits, in pose and position-only mode, and refuses
//! an unreachable pose with the remaining error, and solves at least 99.5 % of 1000 random
//! reachable poses (the failures printed); jtraj meets its boundary conditions.

use std::f64::consts::PI;

use lagrange::kinematics::*;
use lagrange::robots::builtin;
use lagrange::{Data, Model, Transform, forward_kinematics, frame_placement};
use nalgebra::{DVector, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn puma() -> (Model, usize) {
    let model = builtin("puma560").unwrap().model;
    let frame = model.frame_id("link6").unwrap();
    assert_eq!(default_frame(&model), frame, "the Toolbox's end effector is link 6's frame");
    (model, frame)
}

fn fk(model: &Model, frame: usize, q: &DVector<f64>) -> Transform {
    let mut data = Data::new(model);
    forward_kinematics(model, &mut data, q);
    frame_placement(model, &data, frame)
}

/// Seeded random configurations within the limits.
fn random_q(model: &Model, rng: &mut ChaCha8Rng) -> DVector<f64> {
    DVector::from_iterator(
        model.nv(),
        model.joints().iter().map(|j| {
            let l = j.limits.unwrap();
            rng.random_range(l.lower..l.upper)
        }),
    )
}

fn angle_distance(a: f64, b: f64) -> f64 {
    ((a - b + PI).rem_euclid(2.0 * PI) - PI).abs()
}

#[test]
fn the_eight_closed_form_solutions_reproduce_the_pose_and_are_distinct() {
    let (model, frame) = puma();
    let geometry = PumaGeometry::puma560();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    for _ in 0..20 {
        let target = fk(&model, frame, &random_q(&model, &mut rng));
        let solutions = puma_ikine_all(&geometry, &target).unwrap();
        for (config, q) in &solutions {
            let (dp, dr) = pose_error(&target, &fk(&model, frame, &DVector::from_row_slice(q)));
            assert!(
                dp.norm() < 1e-12 && dr.norm() < 1e-12,
                "{}: {:e} m, {:e} rad",
                config.name(),
                dp.norm(),
                dr.norm()
            );
        }
        for (a, (ca, qa)) in solutions.iter().enumerate() {
            for (cb, qb) in &solutions[a + 1..] {
                let gap = qa.iter().zip(qb).map(|(x, y)| angle_distance(*x, *y)).fold(0.0, f64::max);
                assert!(gap > 1e-3, "{} and {} coincide", ca.name(), cb.name());
            }
        }
    }
}

#[test]
fn a_wrist_centre_out_of_reach_is_refused_with_its_distance() {
    let geometry = PumaGeometry::puma560();
    // The chapter's (0.6, −0.5, 0) without the pedestal: 0.67183 m below the shoulder.
    let target = Transform::from_translation(Vector3::new(0.6, -0.5, 0.0));
    let error = puma_ikine_all(&geometry, &target).unwrap_err();
    // The reachable shell about the shoulder (0, 0, d₁): the arm's reach with the offset d₃ aside.
    let reach = (geometry.a2 + geometry.a3.hypot(geometry.d4)).hypot(geometry.d3);
    let expected = (target.translation - Vector3::new(0.0, 0.0, geometry.d1)).norm() - reach;
    assert!((error.distance - expected).abs() < 1e-12, "{} vs {expected}", error.distance);
    assert!(error.to_string().contains("out of the arm's reach"), "{error}");
    // Just inside the shell the closed form solves it.
    let inside = Vector3::new(0.0, 0.0, geometry.d1)
        + (target.translation - Vector3::new(0.0, 0.0, geometry.d1)) * ((reach - 1e-9) / (reach + expected));
    assert!(puma_ikine_all(&geometry, &Transform::from_translation(inside)).is_ok());
}

#[test]
fn numerical_ik_reaches_random_poses_within_the_limits() {
    let (model, frame) = puma();
    let mut data = Data::new(&model);
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let options = IkOptions::default();
    for _ in 0..10 {
        let target = fk(&model, frame, &random_q(&model, &mut rng));
        let solution = inverse_kinematics(&model, &mut data, frame, &target, &DVector::zeros(6), &options).unwrap();
        let (dp, dr) = pose_error(&target, &fk(&model, frame, &solution.q));
        assert!(dp.norm() < 1e-10 && dr.norm() < 1e-10, "{:e} m, {:e} rad", dp.norm(), dr.norm());
        assert!(within_limits(&model, &solution.q, 0.0), "{}", solution.q);
    }
}

#[test]
fn numerical_ik_solves_at_least_995_of_1000_random_reachable_poses() {
    let (model, frame) = puma();
    let mut data = Data::new(&model);
    let mut rng = ChaCha8Rng::seed_from_u64(1000);
    let options = IkOptions::default();
    let mut failures = Vec::new();
    for k in 0..1000 {
        let target = fk(&model, frame, &random_q(&model, &mut rng));
        match inverse_kinematics(&model, &mut data, frame, &target, &DVector::zeros(6), &options) {
            Ok(solution) => {
                let (dp, dr) = pose_error(&target, &fk(&model, frame, &solution.q));
                assert!(dp.norm() < 1e-10 && dr.norm() < 1e-10, "pose {k}: {:e} m, {:e} rad", dp.norm(), dr.norm());
                assert!(within_limits(&model, &solution.q, 0.0), "pose {k}: {}", solution.q);
            }
            Err(error) => failures.push(format!("pose {k}: {error}")),
        }
    }
    println!("numerical IK: {} of 1000 random reachable Puma 560 poses not solved", failures.len());
    for failure in &failures {
        println!("  {failure}");
    }
    assert!(failures.len() <= 5, "{} failures:\n{}", failures.len(), failures.join("\n"));
}

#[test]
fn position_only_ik_ignores_the_orientation() {
    let (model, frame) = puma();
    let mut data = Data::new(&model);
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let options = IkOptions { mode: IkMode::Position, ..IkOptions::default() };
    for _ in 0..10 {
        let reached = fk(&model, frame, &random_q(&model, &mut rng));
        // Any orientation: only the origin counts.
        let target = Transform::new(nalgebra::Matrix3::identity(), reached.translation);
        let solution = inverse_kinematics(&model, &mut data, frame, &target, &DVector::zeros(6), &options).unwrap();
        let error = (fk(&model, frame, &solution.q).translation - target.translation).norm();
        assert!(error < 1e-10 && solution.orientation_error == 0.0, "{error:e}");
        assert!(within_limits(&model, &solution.q, 0.0));
    }
}

#[test]
fn an_unreachable_pose_reports_the_remaining_error() {
    let (model, frame) = puma();
    let mut data = Data::new(&model);
    // The chapter's first point without the pedestal: the wrist centre is out of reach.
    let target = Transform::from_translation(Vector3::new(0.6, -0.5, 0.0));
    let distance = puma_ikine_all(&PumaGeometry::puma560(), &target).unwrap_err().distance;
    for mode in [IkMode::Position, IkMode::Pose] {
        let options = IkOptions { mode, starts: 4, ..IkOptions::default() };
        let error = inverse_kinematics(&model, &mut data, frame, &target, &DVector::zeros(6), &options).unwrap_err();
        let IkError::Unreachable { position_error, orientation_error, closest, .. } = &error else { panic!("{error}") };
        assert!(error.to_string().contains("cannot reach"), "{error}");
        // The errors reported are those of the closest configuration, within the limits.
        let (dp, dr) = pose_error(&target, &fk(&model, frame, closest));
        assert!((dp.norm() - position_error).abs() < 1e-15, "{mode:?}");
        assert!(within_limits(&model, closest, 0.0));
        if mode == IkMode::Position {
            // Position only: the arm stretches towards the point (q₂, q₃ within limits).
            assert!((position_error - distance).abs() < 1e-6, "{position_error} vs {distance}");
        } else {
            // The identity orientation there needs |q₅| ≈ 130° > 100°: the limits keep it further away.
            assert!((dr.norm() - orientation_error).abs() < 1e-15);
            assert!(*position_error > distance, "{position_error} vs {distance}");
        }
    }
}

#[test]
fn jtraj_meets_its_boundary_conditions() {
    let q0 = DVector::from_row_slice(&[0.1, -0.4, 0.9]);
    let q1 = DVector::from_row_slice(&[-1.0, 0.2, 0.5]);
    let qd0 = DVector::from_row_slice(&[0.3, 0.0, -0.2]);
    let qd1 = DVector::from_row_slice(&[0.0, 0.5, 0.1]);
    let time = linspace(2.0, 41);
    let path = jtraj(&q0, &q1, &qd0, &qd1, &time);
    let last = time.len() - 1;
    for (got, want) in [
        (&path.q[0], &q0),
        (&path.q[last], &q1),
        (&path.qd[0], &qd0),
        (&path.qd[last], &qd1),
        (&path.qdd[0], &DVector::zeros(3)),
        (&path.qdd[last], &DVector::zeros(3)),
    ] {
        assert!((got - want).amax() < 1e-12, "{got} vs {want}");
    }
}
