//! Closed loops and coupled joints on rapier's side: the four-bar's constrained q̈
//! against rapier's impulse-joint solve, a coupled arm against rapier's DoF coupling,
//! and the comparison's verdict on the four-bar.

use lagrange::{
    CouplingSpec, Data, JointKind, JointSpec, JointType, LoopKind, Model, ModelBuilder, SpatialInertia, Transform,
    constrained_aba,
};
use lagrange_rapier::compare::{
    MAX_TRAJECTORY_ERROR_RATIO, ValidationOptions, closed_poses, comparison_model, random_poses, relative_error,
    validate,
};
use lagrange_rapier::{RapierOptions, RapierRobot, locked_axes};
use nalgebra::{DVector, Vector3};

/// \[s\] the step of the comparisons at rest.
const DT: f64 = 1e-4;

/// The largest relative difference of q̈ at rest on the four-bar that passes: measured
/// 2.7e-6 (crank 30°), 3.6e-6 (crank 90°) and at most 5.5e-6 over 19 closed poses,
/// rapier's `f32` round-off (the trees' at rest: 1e-7 to 5e-5), with a margin of 3.6.
/// It is reached only once rapier's Gauss–Seidel iterations have converged (see
/// `too_few_iterations_leave_the_loop_open`).
const LOOP_AT_REST_TOLERANCE: f64 = 2e-5;

/// Rapier's Δq̇/dt over one step from rest at `q` against `constrained_aba`, with
/// `iterations` PGS iterations in each pass when given.
fn at_rest_error(model: &Model, q: &DVector<f64>, iterations: Option<usize>) -> f64 {
    let zero = DVector::zeros(model.nv());
    let ours = constrained_aba(model, &mut Data::new(model), q, &zero, &zero).clone();
    let mut robot = RapierRobot::new(model, RapierOptions::single_substep(DT)).expect("builds");
    if let Some(n) = iterations {
        let parameters = &mut robot.world_mut().integration_parameters;
        parameters.num_internal_pgs_iterations = n;
        parameters.num_internal_stabilization_iterations = n;
    }
    robot.set_state(q, &zero).expect("sizes");
    robot.step().expect("finite");
    relative_error(&robot.velocity_change_rate(), &ours)
}

fn four_bar() -> (Model, Vec<(&'static str, DVector<f64>)>) {
    let robot = lagrange::robots::four_bar::robot();
    (comparison_model(&robot.model), robot.poses)
}

#[test]
fn four_bar_qdd_at_rest_agrees_with_rapiers_impulse_joint() {
    let (model, poses) = four_bar();
    for (name, q) in &poses {
        let error = at_rest_error(&model, q, None);
        assert!(error < LOOP_AT_REST_TOLERANCE, "{name}: {error:e}");
    }
    let random = closed_poses(&model, random_poses(&model, 16, 7));
    assert!(random.len() >= 8, "only {} random poses close", random.len());
    for q in &random {
        let error = at_rest_error(&model, q, None);
        assert!(error < LOOP_AT_REST_TOLERANCE, "{q}: {error:e}");
    }
}

#[test]
fn too_few_iterations_leave_the_loop_open() {
    // Rapier's default single iteration per pass is 97 % off at crank 30°; 10
    // iterations 8e-4: the tolerance above needs the converged solve.
    let (model, poses) = four_bar();
    let q = &poses[0].1;
    assert!(at_rest_error(&model, q, Some(1)) > 0.1);
    assert!(at_rest_error(&model, q, Some(10)) > 10.0 * LOOP_AT_REST_TOLERANCE);
    assert!(at_rest_error(&model, q, None) < LOOP_AT_REST_TOLERANCE);
}

#[test]
fn every_closure_kind_locks_as_many_axes_as_it_has_rows() {
    for kind in LoopKind::ALL {
        assert_eq!(locked_axes(kind).bits().count_ones() as usize, kind.rows(), "{}", kind.name());
    }
}

/// A planar RR arm whose elbow follows its shoulder: q₂ = 0.5 q₁ + 0.1.
fn coupled_arm() -> Model {
    let bar = lagrange::robots::four_bar::bar;
    let at_x = |x: f64| Transform::from_translation(Vector3::new(x, 0.0, 0.0));
    let revolute = |name: &str, parent: &str, child: &str, x: f64| {
        JointSpec::new(name, JointType::Moving(JointKind::Revolute), parent, child, at_x(x), Vector3::z())
    };
    let mut builder = ModelBuilder::new("coupled_arm");
    builder
        .gravity(Vector3::new(0.0, -9.81, 0.0))
        .add_link("base", SpatialInertia::zero())
        .add_link("upper", bar(0.3))
        .add_link("lower", bar(0.25))
        .add_joint(revolute("shoulder", "base", "upper", 0.0))
        .add_joint(revolute("elbow", "upper", "lower", 0.3))
        .add_coupling(CouplingSpec {
            follower: "elbow".into(),
            leader: "shoulder".into(),
            multiplier: 0.5,
            offset: 0.1,
        });
    comparison_model(&builder.build().expect("valid"))
}

#[test]
fn a_coupled_arm_agrees_with_rapiers_dof_coupling() {
    let model = coupled_arm();
    for shoulder in [-1.2, 0.4, 2.0] {
        let q = DVector::from_vec(vec![shoulder, 0.5 * shoulder + 0.1]);
        let error = at_rest_error(&model, &q, None);
        assert!(error < LOOP_AT_REST_TOLERANCE, "shoulder {shoulder}: {error:e}");
    }
}

#[test]
fn the_four_bar_comparison_passes_but_for_rapiers_lagging_closure() {
    let (model, poses) = four_bar();
    let mut options = ValidationOptions::new(&model);
    options.initial_q = poses[0].1.clone();
    options.poses = poses.iter().map(|(_, q)| q.clone()).collect();
    let v = validate(&model, &options, &mut |_, _| {}).expect("runs");
    assert!(v.at_rest.passed, "{:e}", v.qdd_max_rel_error_at_rest);
    assert!(v.qdd_in_motion_passed, "{:?}", v.in_motion);
    assert!(v.convergence_order >= 0.9, "{}", v.convergence_order);
    assert!(v.loops.is_some());
    // Expected failure, measured: rapier's trajectory error at 1/7680 s is 3.59 times
    // our Euler's (8.6e-3 against 2.4e-3 rad), above the trees' bound of 3: with one
    // substep its velocity solve keeps q̇ tangent to the loop at the *start* of each
    // step, a lag of one step that our projection onto the end pose does not have;
    // with its default 4 substeps (a lag of dt/4) it is 0.95 times ours.
    let ratio = v.trajectory_error_ratio;
    assert!(ratio > MAX_TRAJECTORY_ERROR_RATIO && ratio < 4.5, "{ratio}");
    assert!(!v.passed);
}
