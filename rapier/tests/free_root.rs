//! The rapier twin's free root: a floating Solo-12 set to a state reads back the same
//! q and v (f32), and at rest its q̈ after one step (base included, converted from
//! rapier's world-frame centre-of-mass accelerations) is ABA's.
//!
//! Tolerances: the state round trip within 1e-6 (f32 of values of order 1); q̈ at rest
//! within 1e-5 relative to max(1, |q̈|∞): f32 round-off, as the fixed-base robots'
//! 1e-7 to 5e-5 (7e-7 seen here).

use lagrange::{Data, aba, configuration};
use lagrange_rapier::compare::{comparison_model, relative_error};
use lagrange_rapier::{RapierOptions, RapierRobot};
use nalgebra::{DVector, UnitQuaternion, Vector3};

fn solo() -> lagrange::Model {
    let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../assets/example-robot-data/robots/solo_description/robots/solo12.urdf");
    let description =
        lagrange_cad::load(&path, &Default::default()).expect("loads").with_floating_base().expect("floats");
    comparison_model(description.model())
}

/// A tilted, moved base and bent legs.
fn pose(model: &lagrange::Model) -> DVector<f64> {
    let mut q = configuration::neutral(model);
    let r = UnitQuaternion::from_euler_angles(0.3, -0.2, 0.8);
    q.rows_mut(0, 7).copy_from_slice(&[0.1, -0.2, 0.4, r.i, r.j, r.k, r.w]);
    for k in 7..model.nq() {
        q[k] = 0.3 * ((k as f64) * 1.7).sin();
    }
    q
}

#[test]
fn a_free_root_state_reads_back() {
    let model = solo();
    let mut robot = RapierRobot::new(&model, RapierOptions::single_substep(1e-4)).expect("twin");
    let q = pose(&model);
    let qd = DVector::from_fn(model.nv(), |v, _| 0.5 * ((v as f64) * 0.9).cos());
    robot.set_state(&q, &qd).expect("state");
    assert!((robot.q() - &q).amax() < 1e-6, "q {}", (robot.q() - &q).amax());
    assert!((robot.qd() - &qd).amax() < 1e-6, "qd {}", (robot.qd() - &qd).amax());
    // The base body's pose is the model's, through its centre of mass.
    let mut data = Data::new(&model);
    lagrange::forward_kinematics(&model, &mut data, &q);
    let x = robot.link_pose(1);
    assert!((x.translation - data.x_world_body[1].translation).norm() < 1e-6);
    assert!((x.rotation - data.x_world_body[1].rotation).norm() < 1e-6);
}

#[test]
fn at_rest_a_free_root_accelerates_as_aba_says() {
    let model = solo();
    let mut robot = RapierRobot::new(&model, RapierOptions::single_substep(1e-4)).expect("twin");
    let q = pose(&model);
    let zero = DVector::zeros(model.nv());
    let tau = DVector::from_fn(model.nv(), |v, _| if v < 6 { 0.0 } else { 0.2 * ((v as f64) * 1.3).sin() });
    robot.set_state(&q, &zero).expect("state");
    robot.set_torques(&tau).expect("torques");
    robot.step().expect("steps");
    let ours = aba(&model, &mut Data::new(&model), &q, &zero, &tau).clone();
    let error = relative_error(&robot.generalized_acceleration(), &ours);
    println!("q̈ at rest, relative error {error:.2e}");
    assert!(error < 1e-5, "relative error {error}: rapier {} ours {}", robot.generalized_acceleration(), ours);
    // The base falls: v̇ in base axes is gravity turned into them, plus what the legs do.
    let gravity_in_base = pose_rotation(&q).transpose() * Vector3::new(0.0, 0.0, -9.81);
    assert!(ours.fixed_rows::<3>(0).dot(&gravity_in_base) > 0.0);
}

fn pose_rotation(q: &DVector<f64>) -> nalgebra::Matrix3<f64> {
    UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q[6], q[3], q[4], q[5])).to_rotation_matrix().into_inner()
}

#[test]
fn the_model_comparison_holds_a_floating_base_to_the_same_tolerances() {
    // A short study (0.25 s, four levels down to 1/3840 s, 4 random states) keeps the
    // debug build quick; `lagrange compare-rapier solo12.urdf --floating-base` runs the
    // full one (q̈ at rest 3.9e-6, order 0.94, trajectory ratio 1.27 seen).
    let model = solo();
    let options = lagrange_rapier::compare::ValidationOptions {
        duration: 0.25,
        smallest_dt: 1.0 / 3840.0,
        levels: 4,
        random_states: 4,
        ..lagrange_rapier::compare::ValidationOptions::new(&model)
    };
    let validation = lagrange_rapier::compare::validate(&model, &options, &mut |_, _| {}).expect("compared");
    eprintln!(
        "floating Solo-12 against rapier: q̈ at rest {:.1e}, order {:.2}, trajectory ratio {:.2}",
        validation.qdd_max_rel_error_at_rest, validation.convergence_order, validation.trajectory_error_ratio
    );
    assert!(validation.passed, "{validation:#?}");
    assert!(validation.qdd_max_rel_error_at_rest < 1e-5, "at rest {}", validation.qdd_max_rel_error_at_rest);
}
