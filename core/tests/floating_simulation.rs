//! The simulator with a floating base and spherical joints: momentum and the centre
//! of mass in zero gravity, free fall, the integrators' order on SE(3), the energy
//! ledger, unit quaternions, and the commands such joints refuse.

mod common;

use common::*;
use lagrange::configuration::difference;
use lagrange::simulate::{Command, Integrator, SimError, SimState, Simulator};
use lagrange::*;
use nalgebra::{DVector, Matrix3, Vector3};

/// A random floating tree without rotors (a rotor's armature is not in the links'
/// momentum), in zero gravity.
fn weightless_tree(seed: u64, n: usize) -> Model {
    random_floating_tree(seed, n).map_actuators(|_| Actuator::default()).with_gravity(Vector3::zeros())
}

fn start(model: &Model, seed: u64) -> SimState {
    let mut r = rng(seed);
    SimState::new(random_configuration(&mut r, model, 1.0), random_vector(&mut r, model.nv(), 1.0))
}

/// Constant torques on every joint with one degree of freedom, none on the others.
fn internal_torques(sim: &mut Simulator, seed: u64) {
    let mut r = rng(seed);
    let model = sim.model().clone();
    let torques = random_vector(&mut r, model.nv(), 2.0);
    for k in 0..model.nv() {
        let tau = if model.scalar_q_index(k).is_some() { torques[k] } else { 0.0 };
        sim.set_command(k, Command::Torque(tau)).unwrap();
    }
}

#[test]
fn momentum_is_conserved_and_the_centre_of_mass_moves_on_a_line_in_zero_gravity() {
    let model = weightless_tree(7, 8);
    // atol below every state entry's rtol share, so the relative tolerance governs.
    // Measured (angular momentum, 10 s): rtol 1e-11 drifts 1.4e-8, 1e-12 1.0e-9, 1e-13
    // 6.2e-10: the integration error falls with rtol down to a rounding floor near
    // 5e-10, so this runs at 1e-13, where what remains is rounding, not the method.
    let dopri = Integrator::DormandPrince { rtol: 1e-13, atol: 1e-15 };
    let mut sim = Simulator::new(model.clone(), dopri, 0.01).unwrap();
    internal_torques(&mut sim, 3);
    let mut state = start(&model, 5);
    let mut data = Data::new(&model);
    let h0 = centroidal_momentum(&model, &mut data, &state.q, &state.qd);
    let c0 = center_of_mass(&model, &mut data, &state.q);
    let (linear_scale, angular_scale) = (h0.linear.norm(), h0.angular.norm());
    let (mut worst_linear, mut worst_angular, mut worst_line) = (0.0_f64, 0.0_f64, 0.0_f64);
    let mut joint_travel = 0.0_f64;
    let q_start = state.q.clone();
    for _ in 0..1000 {
        sim.step(&mut state).unwrap();
        let h = centroidal_momentum(&model, &mut data, &state.q, &state.qd);
        worst_linear = worst_linear.max((h.linear - h0.linear).norm() / linear_scale);
        worst_angular = worst_angular.max((h.angular - h0.angular).norm() / angular_scale);
        let expected = c0 + h0.linear * (state.time / model.moving_mass());
        let c = center_of_mass(&model, &mut data, &state.q);
        worst_line = worst_line.max((c - expected).norm() / (expected - c0).norm().max(1.0));
    }
    for k in 1..model.n_joints() {
        joint_travel = joint_travel.max((state.q[model.idx_q(k)] - q_start[model.idx_q(k)]).abs());
    }
    assert!((state.time - 10.0).abs() < 1e-12);
    assert!(joint_travel > 1.0, "the joints moved ({joint_travel} rad or m)");
    eprintln!("10 s: linear {worst_linear:.1e}, angular {worst_angular:.1e}, CoM line {worst_line:.1e} (relative)");
    assert!(worst_linear < 1e-9, "linear momentum drifts by {worst_linear:e}");
    assert!(worst_angular < 1e-9, "angular momentum drifts by {worst_angular:e}");
    assert!(worst_line < 1e-9, "the centre of mass leaves its line by {worst_line:e}");
}

/// A lone asymmetric body tumbling in zero gravity (spin near its unstable middle axis).
fn tumbling_body() -> (Model, SimState) {
    let mut b = ModelBuilder::new("brick");
    let inertia = Matrix3::from_diagonal(&Vector3::new(0.1, 0.2, 0.3));
    b.add_link("brick", SpatialInertia::from_mass_com_inertia(2.0, Vector3::new(0.05, -0.02, 0.01), inertia));
    b.floating_base(true).gravity(Vector3::zeros());
    let model = b.build().unwrap();
    let q = configuration::neutral(&model);
    let qd = DVector::from_vec(vec![0.3, -0.1, 0.2, 0.05, 4.0, 0.4]);
    (model, SimState::new(q, qd))
}

fn run(model: &Model, start: &SimState, integrator: Integrator, dt: f64, duration: f64) -> SimState {
    let mut sim = Simulator::new(model.clone(), integrator, dt).unwrap();
    let mut state = start.clone();
    for _ in 0..(duration / dt).round() as usize {
        sim.step(&mut state).unwrap();
    }
    state
}

#[test]
fn rk4_keeps_its_fourth_order_on_se3() {
    let (model, start) = tumbling_body();
    let reference = run(&model, &start, Integrator::DormandPrince { rtol: 1e-13, atol: 1e-13 }, 0.01, 1.0);
    let error = |dt: f64| {
        let end = run(&model, &start, Integrator::Rk4, dt, 1.0);
        let mut d = DVector::zeros(model.nv());
        difference(&model, reference.q.as_slice(), end.q.as_slice(), d.as_mut_slice());
        d.norm() + (end.qd - &reference.qd).norm()
    };
    let (coarse, fine) = (error(0.02), error(0.01));
    let order = (coarse / fine).log2();
    eprintln!("RK4 on SE(3): error {coarse:.2e} at 20 ms, {fine:.2e} at 10 ms: order {order:.2}");
    assert!((3.7..4.4).contains(&order), "order {order}");
}

#[test]
fn a_free_body_falls_with_g_and_keeps_its_spin_energy() {
    let (model, start) = tumbling_body();
    let model = model.with_gravity(Vector3::new(0.0, 0.0, -9.81));
    let mut data = Data::new(&model);
    let c0 = center_of_mass(&model, &mut data, &start.q);
    let h0 = centroidal_momentum(&model, &mut data, &start.q, &start.qd);
    let end = run(&model, &start, Integrator::Rk4, 1e-3, 2.0);
    let c = center_of_mass(&model, &mut data, &end.q);
    // c(t) = c0 + ċ0 t + ½ g t², which RK4 integrates exactly.
    let expected = c0 + h0.linear / model.moving_mass() * 2.0 + Vector3::new(0.0, 0.0, -0.5 * 9.81 * 4.0);
    assert!((c - expected).norm() < 1e-9, "centre of mass {c:?} vs {expected:?}");
    let quaternion = end.q.rows(3, 4).norm();
    assert!((quaternion - 1.0).abs() < 1e-15, "|quaternion| = {quaternion}");
    let mut sim = Simulator::new(model.clone(), Integrator::Rk4, 1e-3).unwrap();
    let energy = sim.mechanical_energy(&end) - sim.mechanical_energy(&start);
    assert!(energy.abs() < 1e-9 * sim.mechanical_energy(&start).abs(), "energy changed by {energy} J");
}

#[test]
fn the_ledger_balances_with_a_floating_base_under_torques_and_gravity() {
    let model = random_floating_tree(11, 5).map_actuators(|_| Actuator::default());
    let mut sim = Simulator::new(model.clone(), Integrator::Rk4, 1e-3).unwrap();
    internal_torques(&mut sim, 9);
    let start = start(&model, 13);
    let mut state = start.clone();
    let e0 = sim.mechanical_energy(&start);
    let mut largest = 0.0_f64;
    for _ in 0..1000 {
        sim.step(&mut state).unwrap();
        largest = largest.max(kinetic_energy(&model, &mut Data::new(&model), &state.q, &state.qd));
    }
    let change = sim.mechanical_energy(&state) - e0;
    let work = state.energy.actuator_work;
    assert!(work.abs() > 1e-3, "the torques did work ({work} J)");
    assert!((change - work).abs() < 1e-8 * largest, "ΔE {change} J vs work {work} J");
}

#[test]
fn free_flyer_and_spherical_coordinates_take_torques_only() {
    let model = random_floating_tree(104, 12);
    let mut sim = Simulator::new(model.clone(), Integrator::Rk4, 1e-3).unwrap();
    let error = sim.set_command(2, Command::Position { q: 0.0, qd: 0.0 }).unwrap_err();
    assert_eq!(error, SimError::NotScalar { joint: ROOT_JOINT.into(), kind: "floating" });
    assert!(error.to_string().starts_with("joint `root_joint` is a floating joint: its coordinates take torque"));
    sim.set_command(2, Command::Torque(1.0)).unwrap();
    let state = SimState::at_rest(configuration::neutral(&model));
    let mut state = state;
    let error = sim.step(&mut state).unwrap_err();
    assert_eq!(error, SimError::Size { what: "qd", got: model.nq(), expected: model.nv() });
}
