//! Every line of the simulator's energy ledger (`state.energy`): the whole ledger
//! balances the change of stored energy in a run that exercises every line at once,
//! (1e-8 of the energy throughput), and each line equals an independent computation of what it books (closed forms, or
//! the trapezoid rule on the outputs of a fine step).

mod sim_common;

use lagrange::actuator::{Coulomb, DcMotor};
use lagrange::simulate::*;
use lagrange::*;
use nalgebra::{DVector, Vector3};
use sim_common::*;

/// [N, N m] the wrench on the `tool` frame, in its axes.
fn tool_wrench() -> Force {
    Force::new(Vector3::new(1.0, 0.0, -2.0), Vector3::new(0.0, 0.3, 0.0))
}

/// [J] K + P + ½ L i².
fn stored(sim: &mut Simulator, state: &SimState) -> f64 {
    sim.mechanical_energy(state) + sim.magnetic_energy(state)
}

#[test]
fn the_whole_ledger_balances_the_stored_energy() {
    // A shoulder driven by a voltage through a geared DC motor with inductance, an
    // elbow with Coulomb and viscous friction bouncing between stops, a wrist under
    // a constant torque, a wrench on the tool: every line moves, and
    // Δ(K + P + ½ L i²) = electrical − resistive − friction + actuator + external − impacts.
    let motor = DcMotor::new(1.2, 2e-2, 0.05, 0.05).unwrap();
    let shoulder = Actuator {
        gear_ratio: 20.0,
        rotor_inertia: 3e-5,
        motor_viscous: 2e-5,
        motor: Some(motor),
        ..Actuator::default()
    };
    let elbow = Actuator { joint_coulomb: Coulomb::symmetric(0.3), joint_viscous: 0.02, ..Actuator::default() };
    let stops = PositionLimits { lower: -0.4, upper: 0.4, enforced: true };
    let model = planar_chain("ledger", &[(shoulder, None), (elbow, Some(stops)), (Actuator::default(), None)]);
    let tool = model.frame_id("tool").unwrap();
    for integrator in [Integrator::Rk4, Integrator::DormandPrince { rtol: 1e-10, atol: 1e-12 }] {
        let mut sim = Simulator::new(model.clone(), integrator, 1e-3).unwrap();
        sim.set_commands(&[Command::Voltage(6.0), Command::Torque(0.0), Command::Torque(0.5)]).unwrap();
        sim.add_external_wrench(tool, tool_wrench());
        let mut state = SimState::at_rest(DVector::from_vec(vec![0.3, 0.0, 0.5]));
        state.qd[1] = 3.0;
        let e0 = stored(&mut sim, &state);
        run(&mut sim, &mut state, 3.0, |_, _| {});
        let e = state.energy;
        let lines = [e.electrical, e.resistive, e.friction, e.actuator_work, e.external_work, e.impacts];
        assert!(lines.iter().all(|l| l.abs() > 1e-3), "{integrator:?}: a line stays idle: {e:?}");
        let throughput: f64 = lines.iter().map(|l| l.abs()).sum();
        let supplied = e.electrical - e.resistive - e.friction + e.actuator_work + e.external_work - e.impacts;
        let imbalance = stored(&mut sim, &state) - e0 - supplied;
        assert!(imbalance.abs() < 1e-8 * throughput, "{integrator:?}: imbalance {imbalance:e} J of {throughput} J");
    }
}

#[test]
fn impact_losses_are_the_kinetic_energy_the_stops_remove() {
    // No gravity, no friction: K is conserved between impacts, so each step's booked
    // impact loss is K just before the step minus K just after it (1e-9 of K).
    let stops = PositionLimits { lower: -0.3, upper: 0.3, enforced: true };
    let model = planar_chain("bouncing", &[(Actuator::default(), None), (Actuator::default(), Some(stops))])
        .with_gravity(Vector3::zeros());
    let mut sim = Simulator::new(model, Integrator::Rk4, 1e-4).unwrap();
    let mut impacts = 0;
    for qd in [[3.0, 4.0], [-2.0, -5.0], [0.5, 6.0], [1.0, -3.0]] {
        let mut state = SimState::at_rest(DVector::zeros(2));
        state.qd = DVector::from_row_slice(&qd);
        let k0 = sim.mechanical_energy(&state);
        for _ in 0..5000 {
            let (k_before, booked_before) = (sim.mechanical_energy(&state), state.energy.impacts);
            sim.step(&mut state).unwrap();
            let loss = state.energy.impacts - booked_before;
            let expected = k_before - sim.mechanical_energy(&state);
            assert!(
                (loss - expected).abs() < 1e-9 * k0,
                "t = {}: booked {loss:e} J, K fell {expected:e} J",
                state.time
            );
            impacts += (loss > 1e-6 * k0) as usize;
        }
        // The shoulder keeps moving: the impulse stops the elbow only.
        assert!(state.qd[0] != 0.0, "q̇ = {}", state.qd);
    }
    assert!(impacts >= 4, "{impacts} impacts");

    // One joint at constant speed into a stop: the loss is ½ I ω² exactly.
    let model = pendulum(1.0, 0.4, Actuator::default(), Some(stops)).with_gravity(Vector3::zeros());
    let inertia = 1.0 * 0.4 * 0.4 / 3.0;
    let mut sim = Simulator::new(model, Integrator::Rk4, 1e-3).unwrap();
    let mut state = SimState::at_rest(DVector::zeros(1));
    state.qd[0] = 2.0;
    run(&mut sim, &mut state, 0.5, |_, _| {});
    assert_eq!((state.q[0], state.qd[0]), (0.3, 0.0));
    let expected = 0.5 * inertia * 2.0 * 2.0;
    assert!((state.energy.impacts - expected).abs() < 1e-12 * expected, "{} vs {expected}", state.energy.impacts);
}

#[test]
fn friction_loss_is_the_integral_of_friction_power() {
    // A pendulum with viscous and asymmetric Coulomb friction swinging to rest (it
    // sticks at the end): the booked loss against ∫ τ_f q̇ dt by the trapezoid rule on a
    // 0.1 ms step (1e-6 of the loss).
    let friction = Actuator {
        joint_viscous: 0.02,
        joint_coulomb: Coulomb { positive: 0.15, negative: -0.25 },
        ..Actuator::default()
    };
    let model = pendulum(1.0, 0.4, friction, None);
    let mut sim = Simulator::new(model, Integrator::Rk4, 1e-4).unwrap();
    let mut state = SimState::at_rest(DVector::from_element(1, 1.2));
    let power = |sim: &Simulator, s: &SimState| sim.actuators()[0].friction_torque(s.qd[0]) * s.qd[0];
    let mut samples = vec![power(&sim, &state)];
    run(&mut sim, &mut state, 4.0, |sim, s| samples.push(power(sim, s)));
    assert_eq!(state.qd[0], 0.0, "the pendulum comes to rest");
    let expected = trapezoid(&samples, 1e-4);
    let booked = state.energy.friction;
    assert!(booked > 0.5, "{booked} J");
    assert!((booked - expected).abs() < 1e-6 * booked, "booked {booked} J, ∫ τ_f q̇ dt = {expected} J");
}

#[test]
fn external_work_is_the_integral_of_the_wrench_power() {
    // A wrench on the tool of a passive arm without gravity, its moment about the
    // joints' axes spinning it up: the booked work against ∫ wᵀ J_tool q̇ dt (the tool's
    // local Jacobian) by the trapezoid rule on a 0.1 ms step (1e-6), and it is the whole
    // change of K (1e-9).
    let model = planar_chain("pushed", &[(Actuator::default(), None); 3]).with_gravity(Vector3::zeros());
    let tool = model.frame_id("tool").unwrap();
    let mut sim = Simulator::new(model.clone(), Integrator::Rk4, 1e-4).unwrap();
    sim.add_external_wrench(tool, tool_wrench());
    let w = tool_wrench();
    let wrench = nalgebra::Vector6::new(w.force.x, w.force.y, w.force.z, w.torque.x, w.torque.y, w.torque.z);
    let mut data = Data::new(&model);
    let mut power = |s: &SimState| {
        frame_jacobian(&model, &mut data, &s.q, tool, Expressed::Local);
        (wrench.transpose() * &data.jacobian * &s.qd)[0]
    };
    let mut state = SimState::at_rest(DVector::from_vec(vec![0.2, -0.4, 0.6]));
    let e0 = sim.mechanical_energy(&state);
    let mut samples = vec![power(&state)];
    run(&mut sim, &mut state, 2.0, |_, s| samples.push(power(s)));
    let expected = trapezoid(&samples, 1e-4);
    let booked = state.energy.external_work;
    assert!(booked.abs() > 0.01, "{booked} J");
    assert!((booked - expected).abs() < 1e-6 * booked.abs(), "booked {booked} J, ∫ wᵀ J q̇ dt = {expected} J");
    let change = sim.mechanical_energy(&state) - e0;
    assert!((change - booked).abs() < 1e-9 * booked.abs().max(e0.abs()), "Δ(K + P) = {change} J, work {booked} J");
}

#[test]
fn actuator_work_of_a_constant_torque_is_torque_times_displacement() {
    // ∫ τ q̇ dt = τ Δq for a constant torque: on the wrist of a swinging arm (1e-9).
    let model = planar_chain("driven", &[(Actuator::default(), None); 3]);
    let mut sim = Simulator::new(model, Integrator::Rk4, 1e-3).unwrap();
    let torque = 0.7;
    sim.set_commands(&[Command::Torque(0.0), Command::Torque(0.0), Command::Torque(torque)]).unwrap();
    let mut state = SimState::at_rest(DVector::from_vec(vec![0.5, 0.2, 0.0]));
    run(&mut sim, &mut state, 2.0, |_, _| {});
    let expected = torque * state.q[2];
    let booked = state.energy.actuator_work;
    assert!(expected.abs() > 0.1, "the wrist turned {} rad", state.q[2]);
    assert!((booked - expected).abs() < 1e-9 * expected.abs(), "booked {booked} J, τ Δq = {expected} J");
}

#[test]
fn electrical_input_and_resistive_loss_are_the_integrals_of_v_i_and_r_i_squared() {
    // The geared arm under voltage steps: the booked input against Σ v ∫ i dt and the
    // booked loss against ∫ R i² dt, by the trapezoid rule on a 0.1 ms step (1e-6: its
    // error, dt²/12 ∫|i''| dt, is about 1e-8 of the input with L/R = 17 ms); the motor's
    // own balance closes with ½ L i² and its mechanical power k_t r i q̇ (1e-6).
    let (model, _, _) = geared_arm(2e-2);
    let motor = model.joints()[0].actuator.motor.unwrap();
    let r = model.joints()[0].actuator.gear_ratio;
    let mut sim = Simulator::new(model, Integrator::Rk4, 1e-4).unwrap();
    let mut state = SimState::at_rest(DVector::from_element(1, 0.3));
    let (mut electrical, mut ri2, mut mechanical) = (0.0, vec![0.0], vec![0.0]);
    for volts in [8.0, -5.0, 12.0] {
        sim.set_command(0, Command::Voltage(volts)).unwrap();
        let mut current = vec![state.current[0]];
        run(&mut sim, &mut state, 0.5, |_, s| {
            current.push(s.current[0]);
            ri2.push(motor.resistance * s.current[0] * s.current[0]);
            mechanical.push(motor.torque_constant * r * s.current[0] * s.qd[0]);
        });
        electrical += volts * trapezoid(&current, 1e-4);
    }
    let e = state.energy;
    assert!(e.electrical > 1.0, "{} J", e.electrical);
    assert!(
        (e.electrical - electrical).abs() < 1e-6 * e.electrical,
        "booked {} J, Σ v ∫ i dt = {electrical} J",
        e.electrical
    );
    let resistive = trapezoid(&ri2, 1e-4);
    assert!(
        (e.resistive - resistive).abs() < 1e-6 * e.resistive,
        "booked {} J, ∫ R i² dt = {resistive} J",
        e.resistive
    );
    let balance = e.electrical - e.resistive - trapezoid(&mechanical, 1e-4) - sim.magnetic_energy(&state);
    assert!(balance.abs() < 1e-6 * e.electrical, "electrical {} J: imbalance {balance:e} J", e.electrical);
}
