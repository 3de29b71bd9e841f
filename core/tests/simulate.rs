//! The simulator against closed forms and physical laws: (5.13) with a DC motor,
//! energy conservation and dissipation, the energy balance of a motor-driven run,
//! Coulomb friction that sticks, stops that hold, save/restore, zero allocation.

mod common;
mod sim_common;

use common::*;
use lagrange::actuator::{Coulomb, DcMotor};
use lagrange::simulate::*;
use lagrange::*;
use nalgebra::{DVector, Matrix3, Vector3};
use sim_common::*;

#[test]
fn dc_motor_speed_follows_equation_5_13() {
    // Horizontal (no gravity), L = 0: (r²I_m + I) θ̈ + (B_l + r²B_m + k_m k_e r²/R) θ̇ = r k_m v / R,
    // so θ̇(t) = ω∞ (1 − e^{−t/T}) with ω∞ = r k_m v / (R B) and T = J / B.
    let (model, m, l) = geared_arm(0.0);
    let model = model.with_gravity(Vector3::zeros());
    let a = model.joints()[0].actuator;
    let motor = a.motor.unwrap();
    let (r, v) = (a.gear_ratio, 6.0);
    let inertia = a.armature() + m * l * l / 3.0;
    let damping = a.viscous() + motor.torque_constant * motor.back_emf * r * r / motor.resistance;
    let omega_inf = r * motor.torque_constant * v / (motor.resistance * damping);
    let time_constant = inertia / damping;
    let mut sim = Simulator::new(model, Integrator::DormandPrince { rtol: 1e-12, atol: 1e-12 }, 0.01).unwrap();
    sim.set_command(0, Command::Voltage(v)).unwrap();
    let mut state = SimState::at_rest(DVector::zeros(1));
    run(&mut sim, &mut state, 3.0 * time_constant, |_, s| {
        let expected = omega_inf * (1.0 - (-s.time / time_constant).exp());
        assert!((s.qd[0] - expected).abs() < 1e-9 * omega_inf, "t = {}: {} vs {expected}", s.time, s.qd[0]);
        let current = (v - motor.back_emf * r * s.qd[0]) / motor.resistance;
        assert!((s.current[0] - current).abs() < 1e-9 * current.abs().max(1.0));
    });
}

#[test]
fn dc_motor_inductance_gives_the_electrical_time_constant() {
    // Rotor held (a huge link inertia): i(t) = (v/R)(1 − e^{−tR/L}).
    let (model, _, _) = geared_arm(2e-3);
    let model = model.with_gravity(Vector3::zeros());
    let motor = model.joints()[0].actuator.motor.unwrap();
    let heavy = model.map_actuators(|a| Actuator { rotor_inertia: 1e9, ..*a });
    for integrator in [Integrator::DormandPrince { rtol: 1e-12, atol: 1e-12 }, Integrator::SemiImplicitEuler] {
        let mut sim = Simulator::new(heavy.clone(), integrator, 1e-4).unwrap();
        sim.set_command(0, Command::Voltage(3.0)).unwrap();
        let mut state = SimState::at_rest(DVector::zeros(1));
        run(&mut sim, &mut state, 5.0 * motor.time_constant(), |_, s| {
            let expected = 3.0 / motor.resistance * (1.0 - (-s.time / motor.time_constant()).exp());
            assert!(
                (s.current[0] - expected).abs() < 1e-8,
                "{integrator:?} t = {}: {} vs {expected}",
                s.time,
                s.current[0]
            );
        });
    }
}

fn passive_energy_drift(integrator: Integrator) -> (f64, f64) {
    let model = random_tree(5, 4);
    let mut sim = Simulator::new(model, integrator, 1e-3).unwrap();
    let mut r = rng(11);
    let mut state = SimState::at_rest(random_vector(&mut r, 4, 1.0));
    state.qd = random_vector(&mut r, 4, 0.5);
    let e0 = sim.mechanical_energy(&state);
    let (mut drift, mut largest_kinetic) = (0.0_f64, 0.0_f64);
    run(&mut sim, &mut state, 10.0, |sim, s| {
        drift = drift.max((sim.mechanical_energy(s) - e0).abs());
        let mut data = Data::new(sim.model());
        largest_kinetic = largest_kinetic.max(kinetic_energy(sim.model(), &mut data, &s.q, &s.qd));
    });
    (drift, largest_kinetic)
}

#[test]
fn passive_robot_conserves_energy_with_rk4() {
    let (drift, k) = passive_energy_drift(Integrator::Rk4);
    assert!(drift < 1e-8 * k, "drift {drift:e} J, largest K {k} J");
}

#[test]
fn passive_robot_conserves_energy_with_dormand_prince() {
    let (drift, k) = passive_energy_drift(Integrator::DormandPrince { rtol: 1e-10, atol: 1e-12 });
    assert!(drift < 1e-8 * k, "drift {drift:e} J, largest K {k} J");
}

#[test]
fn viscous_friction_never_adds_energy() {
    for integrator in [Integrator::Rk4, Integrator::DormandPrince { rtol: 1e-10, atol: 1e-12 }] {
        let model = random_tree(6, 3).map_actuators(|a| Actuator { joint_viscous: 0.05, ..*a });
        let mut sim = Simulator::new(model, integrator, 1e-3).unwrap();
        let mut state = SimState::at_rest(DVector::from_vec(vec![0.5, -0.3, 0.8]));
        state.qd = DVector::from_vec(vec![1.0, -1.0, 0.5]);
        let mut previous = sim.mechanical_energy(&state);
        let mut largest_kinetic = 0.0_f64;
        let mut largest_rise = 0.0_f64;
        run(&mut sim, &mut state, 10.0, |sim, s| {
            let e = sim.mechanical_energy(s);
            largest_rise = largest_rise.max(e - previous);
            previous = e;
            let mut data = Data::new(sim.model());
            largest_kinetic = largest_kinetic.max(kinetic_energy(sim.model(), &mut data, &s.q, &s.qd));
        });
        assert!(largest_rise <= 1e-9 * largest_kinetic, "{integrator:?}: energy rose by {largest_rise:e} J");
    }
}

#[test]
fn motor_driven_run_balances_its_energy() {
    // Supplied electrical energy = resistive loss + friction + ΔK + ΔP + Δ(½ L i²).
    let (model, _, _) = geared_arm(1e-3);
    let mut sim = Simulator::new(model, Integrator::DormandPrince { rtol: 1e-11, atol: 1e-12 }, 1e-3).unwrap();
    let mut state = SimState::at_rest(DVector::from_element(1, 0.3));
    let e0 = sim.mechanical_energy(&state) + sim.magnetic_energy(&state);
    for (k, volts) in [8.0, -5.0, 12.0, 0.0].iter().enumerate() {
        sim.set_command(0, Command::Voltage(*volts)).unwrap();
        run(&mut sim, &mut state, 0.5 + 0.25 * k as f64, |_, _| {});
    }
    let e = state.energy;
    let stored = sim.mechanical_energy(&state) + sim.magnetic_energy(&state) - e0;
    let balance = e.electrical - e.resistive - e.friction - stored;
    assert!(e.electrical > 1.0);
    assert!(balance.abs() < 1e-6 * e.electrical, "imbalance {balance:e} J of {} J", e.electrical);
}

#[test]
fn coulomb_friction_holds_below_the_static_level_and_slips_above() {
    // Gravity torque at q: m g (l/2) sin q; static level 1.0 N m.
    let friction = Actuator { joint_coulomb: Coulomb::symmetric(1.0), ..Actuator::default() };
    let model = pendulum(1.0, 0.4, friction, None);
    let holding_angle = (0.9_f64 / (9.81 * 0.2)).asin(); // needs 0.9 N m < 1.0
    for integrator in
        [Integrator::SemiImplicitEuler, Integrator::Rk4, Integrator::DormandPrince { rtol: 1e-9, atol: 1e-12 }]
    {
        let mut sim = Simulator::new(model.clone(), integrator, 1e-3).unwrap();
        let mut state = SimState::at_rest(DVector::from_element(1, holding_angle));
        run(&mut sim, &mut state, 10.0, |_, s| {
            assert_eq!(s.q[0], holding_angle, "{integrator:?}: a stuck joint does not creep");
            assert_eq!(s.qd[0], 0.0);
        });
        // Above the static level it slips, then comes to rest for good (no chatter).
        let mut state = SimState::at_rest(DVector::from_element(1, 1.2));
        let mut stopped_at = None;
        let e0 = sim.mechanical_energy(&state);
        run(&mut sim, &mut state, 10.0, |sim, s| {
            assert!(sim.mechanical_energy(s) <= e0 + 1e-12, "friction adds no energy");
            match stopped_at {
                None if s.qd[0] == 0.0 && s.time > 0.01 => stopped_at = Some(s.q[0]),
                Some(q) => assert_eq!((s.q[0], s.qd[0]), (q, 0.0), "{integrator:?}: no chatter after sticking"),
                None => {}
            }
        });
        let q_stop = stopped_at.expect("the joint comes to rest");
        assert!((9.81 * 0.2 * q_stop.sin()).abs() <= 1.0 + 1e-12, "it rests where friction can hold it");
    }
}

#[test]
fn stops_hold_without_letting_the_joint_through_or_adding_energy() {
    let limits = PositionLimits { lower: -0.5, upper: 0.5, enforced: true };
    let model = pendulum(1.0, 0.4, Actuator::default(), Some(limits));
    for integrator in
        [Integrator::SemiImplicitEuler, Integrator::Rk4, Integrator::DormandPrince { rtol: 1e-9, atol: 1e-12 }]
    {
        let mut sim = Simulator::new(model.clone(), integrator, 1e-3).unwrap();
        // Pushed into the upper stop by a constant torque, starting from rest at 0.
        sim.set_command(0, Command::Torque(2.0)).unwrap();
        let mut state = SimState::at_rest(DVector::zeros(1));
        run(&mut sim, &mut state, 10.0, |_, s| {
            assert!(s.q[0] <= 0.5 && s.q[0] >= -0.5, "{integrator:?}: q = {}", s.q[0]);
            assert!(s.qd[0].is_finite());
        });
        assert_eq!((state.q[0], state.qd[0]), (0.5, 0.0), "{integrator:?}: held against the stop");
        // Swinging freely between the stops: the energy never rises (semi-implicit
        // Euler's own energy oscillation, O(dt), is not the stops' doing: left out).
        if integrator == Integrator::SemiImplicitEuler {
            continue;
        }
        sim.set_command(0, Command::Torque(0.0)).unwrap();
        let mut state = SimState::at_rest(DVector::from_element(1, 0.45));
        state.qd[0] = -3.0;
        let mut e_max = sim.mechanical_energy(&state);
        run(&mut sim, &mut state, 10.0, |sim, s| {
            let e = sim.mechanical_energy(s);
            assert!(e <= e_max + 1e-9, "{integrator:?}: energy rose from {e_max} to {e}");
            e_max = e_max.max(e);
        });
    }
}

/// The smallest and largest singular values of frame `frame`'s Jacobian at `q`.
fn jacobian_singular_values(model: &Model, q: &DVector<f64>, frame: usize) -> (f64, f64) {
    let mut data = Data::new(model);
    frame_jacobian(model, &mut data, q, frame, Expressed::World);
    let sv = data.jacobian.clone().svd(false, false).singular_values;
    (sv.min(), sv.max())
}

#[test]
fn singular_pose_runs_without_nan() {
    // The Puma 560 at qz: q5 = 0 lines the wrist's axes 4 and 6 up, so the tool
    // Jacobian loses rank (its smallest singular value is round-off, against 1e-2 of
    // the largest at qn). From there: a fall of 10 s under gravity, then holding qz by
    // computed torque against a wrench on the tool (which enters through Jᵀ).
    let robot = robots::builtin("puma560").unwrap();
    let model = robot.model;
    let pose = |name: &str| robot.poses.iter().find(|(n, _)| *n == name).unwrap().1.clone();
    let tool = model.frame_id("link6").unwrap();
    let (smallest, largest) = jacobian_singular_values(&model, &pose("qz"), tool);
    assert!(smallest < 1e-12 * largest, "qz: σ_min {smallest:e}, σ_max {largest}");
    let (smallest, largest) = jacobian_singular_values(&model, &pose("qn"), tool);
    assert!(smallest > 1e-2 * largest, "qn is not singular: σ_min {smallest:e}, σ_max {largest}");

    let mut sim = Simulator::new(model.clone(), Integrator::Rk4, 1e-3).unwrap();
    let mut state = SimState::at_rest(pose("qz"));
    run(&mut sim, &mut state, 10.0, |_, _| {});
    assert!(state.q.iter().chain(state.qd.iter()).all(|x| x.is_finite()));
    assert!((state.q.clone() - pose("qz")).amax() > 0.1, "it fell");

    let mut sim = Simulator::new(model, Integrator::Rk4, 1e-3).unwrap();
    sim.set_commands(&pose("qz").iter().map(|&q| Command::Position { q, qd: 0.0 }).collect::<Vec<_>>()).unwrap();
    sim.add_external_wrench(tool, Force::new(Vector3::new(0.0, 5.0, -10.0), Vector3::new(0.5, 0.0, 0.2)));
    let mut state = SimState::at_rest(pose("qz"));
    run(&mut sim, &mut state, 2.0, |_, s| assert!(s.q.iter().all(|x| x.is_finite())));
    assert!((state.q.clone() - pose("qz")).amax() < 0.1, "held near qz: {}", state.q);
}

#[test]
fn an_external_wrench_enters_as_the_frame_jacobian_transpose() {
    // What the environment applies on the robot, on a frame off its body's origin,
    // in the frame's axes: q̈ = ABA(q, q̇, τ + J_frameᵀ w) with the frame's local
    // Jacobian (1e-10), free and with a joint stuck by friction.
    let model = random_tree(21, 5);
    let frame = (0..model.frames().len())
        .rev()
        .find(|&f| model.frames()[f].body == model.nv() && model.frames()[f].x_body_frame.translation.norm() > 0.1)
        .unwrap_or(model.frames().len() - 1);
    let w = Force::new(Vector3::new(3.0, -1.0, 2.0), Vector3::new(-0.5, 0.8, 0.3));
    let wrench = nalgebra::Vector6::new(w.force.x, w.force.y, w.force.z, w.torque.x, w.torque.y, w.torque.z);
    let mut r = rng(5);
    let mut sim = Simulator::new(model.clone(), Integrator::Rk4, 1e-3).unwrap();
    sim.add_external_wrench(frame, w);
    let tau = DVector::from_vec(vec![0.3, -0.2, 0.1, 0.0, 0.4]);
    sim.set_commands(&tau.iter().map(|&t| Command::Torque(t)).collect::<Vec<_>>()).unwrap();
    let mut data = Data::new(&model);
    for _ in 0..5 {
        let mut state = SimState::at_rest(random_vector(&mut r, 5, 1.0));
        state.qd = random_vector(&mut r, 5, 1.0);
        sim.evaluate(&state);
        frame_jacobian(&model, &mut data, &state.q, frame, Expressed::Local);
        let generalised = data.jacobian.transpose() * wrench;
        let expected = aba(&model, &mut data, &state.q, &state.qd, &(&tau + generalised)).clone();
        let error = (sim.acceleration() - &expected).amax();
        assert!(error < 1e-10 * scale_of(expected.as_slice()), "q̈ {} vs {expected}", sim.acceleration());
    }
}

#[test]
fn a_robot_without_moving_joints_steps_in_time_only() {
    let mut b = ModelBuilder::new("statue");
    b.add_link("base", SpatialInertia::zero()).add_link("plinth", rod(3.0, 0.5));
    b.add_joint(JointSpec::new("weld", JointType::Fixed, "base", "plinth", Transform::identity(), Vector3::z()));
    let model = b.build().unwrap();
    assert_eq!(model.nv(), 0);
    for integrator in
        [Integrator::SemiImplicitEuler, Integrator::Rk4, Integrator::DormandPrince { rtol: 1e-8, atol: 1e-10 }]
    {
        let mut sim = Simulator::new(model.clone(), integrator, 1e-3).unwrap();
        sim.add_external_wrench(model.frame_id("plinth").unwrap(), Force::new(Vector3::x(), Vector3::zeros()));
        let mut state = SimState::at_rest(DVector::zeros(0));
        run(&mut sim, &mut state, 0.01, |_, _| {});
        assert!((state.time - 0.01).abs() < 1e-15, "{integrator:?}: t = {}", state.time);
        assert_eq!(state.energy, EnergyLedger::default());
        assert_eq!(sim.mechanical_energy(&state), 0.0);
    }
}

#[test]
fn the_simulator_refuses_what_it_cannot_simulate() {
    // A model whose actuators were changed after the build, tolerances that accept no
    // step, a state without a time: errors naming the value, never a panic.
    let model = pendulum(1.0, 0.4, Actuator::default(), None);
    let broken = model.with_actuators(&[Actuator { rotor_inertia: -1.0, ..Actuator::default() }]);
    assert_eq!(
        Simulator::new(broken, Integrator::Rk4, 1e-3).err().unwrap().to_string(),
        "robot `pendulum` cannot be simulated: joint `hinge`: the rotor inertia is -1 kg m², expected a finite number ≥ 0"
    );
    let limited = DcMotor { current_limit: Some(-2.0), ..DcMotor::new(1.0, 0.0, 0.1, 0.1).unwrap() };
    let broken = model.with_actuators(&[Actuator { motor: Some(limited), ..Actuator::default() }]);
    assert!(matches!(Simulator::new(broken, Integrator::Rk4, 1e-3), Err(SimError::Model { .. })));
    let nan_gravity = model.with_gravity(Vector3::new(0.0, 0.0, f64::NAN));
    assert!(matches!(Simulator::new(nan_gravity, Integrator::Rk4, 1e-3), Err(SimError::Model { .. })));
    let two = planar_chain("two", &[(Actuator::default(), None); 2]);
    let negative = two.with_carried_motor(1, -50.0, Vector3::zeros());
    assert_eq!(
        Simulator::new(negative, Integrator::Rk4, 1e-3).err().unwrap().to_string(),
        "robot `two` cannot be simulated: link `link1` has mass -48 kg, expected a mass ≥ 0"
    );
    for (rtol, atol) in [(1e-6, 0.0), (-1e-6, 1e-9), (f64::NAN, 1e-9), (1e-6, f64::INFINITY)] {
        let err = Simulator::new(model.clone(), Integrator::DormandPrince { rtol, atol }, 1e-3).err().unwrap();
        assert_eq!(
            err.to_string(),
            format!(
                "the Dormand–Prince tolerances are rtol {rtol}, atol {atol}; expected finite numbers, rtol ≥ 0 and atol > 0"
            )
        );
    }
    assert!(Simulator::new(model.clone(), Integrator::DormandPrince { rtol: 0.0, atol: 1e-9 }, 1e-3).is_ok());
    let mut sim = Simulator::new(model, Integrator::DormandPrince { rtol: 1e-6, atol: 1e-9 }, 1e-3).unwrap();
    let mut state = SimState::at_rest(DVector::zeros(1));
    state.time = f64::NAN;
    assert_eq!(sim.step(&mut state).unwrap_err().to_string(), "the state's time is NaN; expected a finite number");
    state.time = 0.0;
    state.step_size = -1.0;
    assert_eq!(
        sim.step(&mut state).unwrap_err().to_string(),
        "the state's step size is -1; expected a finite number ≥ 0"
    );
}

/// The resume test's robot: a shoulder with asymmetric Coulomb friction (it sticks
/// and slips), an elbow between stops driven by the PD controller, a wrist driven by
/// a DC motor with inductance (its current a state).
fn sticky_stopped_motorised_arm() -> Model {
    let shoulder = Actuator {
        joint_coulomb: Coulomb { positive: 1.2, negative: -1.6 },
        joint_viscous: 0.05,
        ..Actuator::default()
    };
    let motor = DcMotor::new(1.5, 1e-3, 0.04, 0.04).unwrap();
    let wrist = Actuator { gear_ratio: 30.0, rotor_inertia: 2e-5, motor: Some(motor), ..Actuator::default() };
    let stops = PositionLimits { lower: -0.3, upper: 0.3, enforced: true };
    planar_chain("resumed", &[(shoulder, None), (Actuator::default(), Some(stops)), (wrist, None)])
}

/// The commands at step `i` of the resume test: the elbow's target flips beyond its
/// stops every 0.3 s, the wrist's voltage every 0.5 s.
fn scripted_commands(i: usize) -> [Command; 3] {
    let target = if (i / 300).is_multiple_of(2) { 0.6 } else { -0.6 };
    let volts = if (i / 500).is_multiple_of(2) { 4.0 } else { -4.0 };
    [Command::Torque(0.0), Command::Position { q: target, qd: 0.0 }, Command::Voltage(volts)]
}

/// A fresh simulator for the resume test, its controller set.
fn resume_simulator(model: &Model, integrator: Integrator) -> Simulator {
    let mut sim = Simulator::new(model.clone(), integrator, 1e-3).unwrap();
    sim.set_controller(Controller::Pd, &[Gains { kp: 60.0, kd: 3.0 }; 3]).unwrap();
    sim
}

#[test]
fn a_saved_state_resumes_bit_for_bit_in_a_fresh_simulator() {
    // Sticking and slipping, stops hit and held, a controller and a motor current: an
    // unbroken run against runs resumed from its states saved as JSON, each in a new
    // simulator, at several points (the first step, mid-slip, against a stop, …).
    let model = sticky_stopped_motorised_arm();
    let steps = 2000;
    for integrator in
        [Integrator::SemiImplicitEuler, Integrator::Rk4, Integrator::DormandPrince { rtol: 1e-8, atol: 1e-10 }]
    {
        let mut sim = resume_simulator(&model, integrator);
        let mut state = SimState::at_rest(DVector::from_vec(vec![0.4, 0.0, 0.0]));
        let mut unbroken = vec![state.clone()];
        for i in 0..steps {
            sim.set_commands(&scripted_commands(i)).unwrap();
            sim.step(&mut state).unwrap();
            unbroken.push(state.clone());
        }
        // The run does what the claim is about.
        let stuck = unbroken.windows(2).filter(|w| w[1].qd[0] == 0.0 && w[1].q[0] == w[0].q[0]).count();
        let slipping = unbroken.iter().filter(|s| s.qd[0] != 0.0).count();
        let on_stop = unbroken.iter().filter(|s| s.q[1].abs() == 0.3 && s.qd[1] == 0.0).count();
        assert!(stuck > 50 && slipping > 50, "{integrator:?}: shoulder stuck {stuck}, slipping {slipping} steps");
        assert!(on_stop > 50, "{integrator:?}: the elbow rests on a stop {on_stop} steps");
        assert!(state.energy.impacts > 0.0 && state.energy.friction > 0.0 && state.energy.electrical != 0.0);

        for saved_at in [1, 417, 1000, 1533] {
            let json = serde_json::to_string(&unbroken[saved_at]).unwrap();
            let mut resumed: SimState = serde_json::from_str(&json).unwrap();
            let mut fresh = resume_simulator(&model, integrator);
            for i in saved_at..steps {
                fresh.set_commands(&scripted_commands(i)).unwrap();
                fresh.step(&mut resumed).unwrap();
                assert_eq!(
                    bits(&resumed),
                    bits(&unbroken[i + 1]),
                    "{integrator:?}: saved at step {saved_at}, step {} differs",
                    i + 1
                );
            }
        }
    }
}

#[test]
fn computed_torque_tracks_a_target() {
    let model = random_tree(9, 3);
    let mut sim = Simulator::new(model, Integrator::Rk4, 1e-3).unwrap();
    let target = [0.3, -0.2, 0.5];
    sim.set_commands(&target.map(|q| Command::Position { q, qd: 0.0 })).unwrap();
    let mut state = SimState::at_rest(DVector::zeros(3));
    run(&mut sim, &mut state, 3.0, |_, _| {});
    for (k, want) in target.iter().enumerate() {
        assert!((state.q[k] - want).abs() < 1e-6, "joint {k}: {}", state.q[k]);
    }
}

#[test]
fn commands_that_need_a_motor_are_refused() {
    let mut sim = Simulator::new(pendulum(1.0, 0.4, Actuator::default(), None), Integrator::Rk4, 1e-3).unwrap();
    let err = sim.set_command(0, Command::Voltage(1.0)).unwrap_err();
    assert_eq!(
        err.to_string(),
        "joint `hinge` has no DC motor, so it cannot take a voltage command; give it a motor or command a torque"
    );
    assert!(Simulator::new(pendulum(1.0, 0.4, Actuator::default(), None), Integrator::Rk4, 0.0).is_err());
}

#[test]
fn nan_is_reported_with_robot_and_joint() {
    let mut sim = Simulator::new(pendulum(1.0, 0.4, Actuator::default(), None), Integrator::Rk4, 1e-3).unwrap();
    sim.set_command(0, Command::Torque(f64::NAN)).unwrap();
    let mut state = SimState::at_rest(DVector::zeros(1));
    let err = sim.step(&mut state).unwrap_err();
    assert!(err.to_string().starts_with("robot `pendulum`: position of joint `hinge` is NaN"), "{err}");
}

#[test]
fn a_stop_hit_while_another_joint_sticks_removes_energy_and_keeps_it_stuck() {
    // Two links in a vertical plane: the shoulder held by strong Coulomb friction, the
    // elbow swinging into its stops again and again. Each impact stops both joints in
    // one impulse (the shoulder stays at rest), so the energy can only go down.
    let rod = |m: f64| {
        SpatialInertia::from_mass_com_inertia(
            m,
            Vector3::new(0.0, 0.0, -0.2),
            Matrix3::from_diagonal(&Vector3::new(0.01, 0.01, 1e-4)),
        )
    };
    let revolute = JointType::Moving(JointKind::Revolute);
    let mut shoulder = JointSpec::new("shoulder", revolute, "base", "upper", Transform::identity(), Vector3::y());
    shoulder.actuator = Actuator { joint_coulomb: Coulomb::symmetric(50.0), ..Actuator::default() };
    let mut elbow = JointSpec::new(
        "elbow",
        revolute,
        "upper",
        "lower",
        Transform::from_translation(Vector3::new(0.0, 0.0, -0.4)),
        Vector3::y(),
    );
    elbow.limits = Some(PositionLimits { lower: -0.3, upper: 0.3, enforced: true });
    let mut b = ModelBuilder::new("sticky_shoulder");
    b.add_link("base", SpatialInertia::zero()).add_link("upper", rod(2.0)).add_link("lower", rod(1.0));
    b.add_joint(shoulder).add_joint(elbow);
    let model = b.build().unwrap();
    for integrator in [Integrator::Rk4, Integrator::DormandPrince { rtol: 1e-9, atol: 1e-12 }] {
        let mut sim = Simulator::new(model.clone(), integrator, 1e-3).unwrap();
        let mut state = SimState::at_rest(DVector::from_vec(vec![0.2, 0.0]));
        state.qd[1] = 4.0;
        let mut e_max = sim.mechanical_energy(&state);
        run(&mut sim, &mut state, 5.0, |sim, s| {
            assert_eq!((s.q[0], s.qd[0]), (0.2, 0.0), "{integrator:?}: the shoulder stays stuck");
            let e = sim.mechanical_energy(s);
            assert!(e <= e_max + 1e-9, "{integrator:?}: energy rose from {e_max} to {e} at t = {}", s.time);
            e_max = e_max.max(e);
        });
        assert!(state.energy.impacts > 0.0, "the elbow hit its stops");
    }
}

#[test]
fn a_very_stiff_motor_current_does_not_stall_dormand_prince() {
    // L / R = 1e-12 s against a 1 ms step: integrated with the state, the current would
    // take Dormand–Prince ~1e9 internal steps per step; it follows its exact update
    // over each step, the algebraic current at the step's mean motor speed (1e-12).
    let motor = DcMotor::new(1.2, 1.2e-12, 0.05, 0.05).unwrap();
    let a = Actuator { gear_ratio: 20.0, rotor_inertia: 3e-5, motor: Some(motor), ..Actuator::default() };
    let model = pendulum(0.8, 0.4, a, None);
    let mut sim = Simulator::new(model, Integrator::DormandPrince { rtol: 1e-10, atol: 1e-12 }, 1e-3).unwrap();
    sim.set_command(0, Command::Voltage(6.0)).unwrap();
    let mut state = SimState::at_rest(DVector::zeros(1));
    let mut previous = 0.0;
    run(&mut sim, &mut state, 0.1, |_, s| {
        let algebraic = (6.0 - 0.05 * 20.0 * 0.5 * (previous + s.qd[0])) / 1.2;
        assert!((s.current[0] - algebraic).abs() < 1e-12 * algebraic.abs(), "t = {}", s.time);
        // A stalled step control would shrink its internal step towards L / R.
        assert!(s.step_size > 1e-6, "t = {}: internal step {} s", s.time, s.step_size);
        previous = s.qd[0];
    });
    assert!(state.qd[0] > 1.0, "the motor turns the arm: {}", state.qd[0]);
}

/// Built-in robots (with friction, motors, a loop) stepped by two simulators each that
/// take turns in one shared workspace, against the same pair stepping in their own
/// buffers: the same bits in the states and in what the accessors read.
#[test]
fn step_with_a_shared_workspace_equals_step_bit_for_bit() {
    let integrators =
        [Integrator::SemiImplicitEuler, Integrator::Rk4, Integrator::DormandPrince { rtol: 1e-8, atol: 1e-10 }];
    for name in ["puma560", "four_bar", "one_link_geared_arm", "rr_simulink"] {
        let robot = robots::builtin(name).unwrap();
        let model = std::sync::Arc::new(robot.model.clone());
        for integrator in integrators {
            let make = || {
                let mut sim = Simulator::new(model.clone(), integrator, 2e-3).unwrap();
                if let Some(m) = sim.actuators()[0].motor {
                    sim.set_command(0, Command::Voltage(0.5 * m.voltage_limit.unwrap_or(12.0))).unwrap();
                }
                let mut state = SimState::at_rest(robot.default_pose().clone());
                sim.project_state(&mut state).unwrap();
                (sim, state)
            };
            let (mut shared, mut alone) = ([make(), make()], [make(), make()]);
            // The second robot starts moving, so that the two differ.
            for pair in [&mut shared[1], &mut alone[1]] {
                pair.1.qd.fill(0.7);
                pair.0.project_state(&mut pair.1).unwrap();
            }
            let mut workspace = Workspace::new(&model);
            for step in 0..60 {
                for ((sim, state), (sim_alone, state_alone)) in shared.iter_mut().zip(alone.iter_mut()) {
                    sim.step_with(state, &mut workspace).unwrap();
                    sim_alone.step(state_alone).unwrap();
                    let what = format!("{name}, {}, step {step}", integrator.name());
                    assert_eq!(state, state_alone, "{what}: states differ");
                    for (got, want, accessor) in [
                        (sim.applied_torque(), sim_alone.applied_torque(), "applied torque"),
                        (sim.friction_torque(), sim_alone.friction_torque(), "friction torque"),
                        (sim.acceleration(), sim_alone.acceleration(), "acceleration"),
                        (sim.motor_current(), sim_alone.motor_current(), "motor current"),
                        (sim.constraint_forces(), sim_alone.constraint_forces(), "constraint forces"),
                        (sim.constraint_multipliers(), sim_alone.constraint_multipliers(), "multipliers"),
                    ] {
                        let bits = |v: &DVector<f64>| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                        assert_eq!(bits(got), bits(want), "{what}: {accessor}");
                    }
                }
            }
        }
    }
}

#[test]
fn step_with_refuses_a_workspace_of_another_shape() {
    let puma = robots::builtin("puma560").unwrap();
    let mut sim = Simulator::new(puma.model.clone(), Integrator::SemiImplicitEuler, 1e-3).unwrap();
    let mut state = SimState::at_rest(puma.default_pose().clone());
    let mut workspace = Workspace::new(&robots::builtin("scara").unwrap().model);
    assert!(!workspace.fits(sim.model()));
    let err = sim.step_with(&mut state, &mut workspace).unwrap_err();
    assert!(matches!(err, SimError::WorkspaceMismatch { .. }), "{err:?}");
    assert!(
        err.to_string().starts_with("robot `puma560`: the workspace was made for a model of another shape"),
        "{err}"
    );
    assert_eq!(state.time, 0.0, "the state is untouched");
}
