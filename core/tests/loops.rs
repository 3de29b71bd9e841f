//! Loop closures and couplings: the built-in four-bar against an independent
//! one-degree-of-freedom model of the same linkage, and random trees with random
//! closures against the constraint equations (J q̈ + γ = 0, λ the minimum-norm
//! least-squares multipliers, J and γ as finite differences of e(q) and J q̇).

mod common;
mod sim_common;

use common::*;
use lagrange::robots::four_bar::{G, LENGTHS, bar};
use lagrange::simulate::{Integrator, SimState, Simulator};
use lagrange::*;
use nalgebra::{DMatrix, DVector, Matrix2, Vector2, Vector3};
use rand::Rng;

fn e(phi: f64) -> Vector2<f64> {
    Vector2::new(phi.cos(), phi.sin())
}

fn e_perp(phi: f64) -> Vector2<f64> {
    Vector2::new(-phi.sin(), phi.cos())
}

/// The four-bar as a one-degree-of-freedom system in the crank angle θ, derived here
/// from the closure A(θ) + b e(φ₂) = D + c e(φ₃) (absolute bar angles φ), by the
/// principle of virtual power: Σ mᵢ cᵢ'·(cᵢ' θ̈ + cᵢ'' θ̇²) + Iᵢ φᵢ' (φᵢ' θ̈ + φᵢ'' θ̇²)
/// = Σ mᵢ cᵢ'·g, cᵢ the centres of mass.
struct OneDof {
    g: f64,
}

/// Bar angles and their first and second derivatives in θ.
struct Angles {
    phi: [f64; 3],
    d1: [f64; 3],
    d2: [f64; 3],
}

impl OneDof {
    fn angles(&self, theta: f64) -> Angles {
        let [d, a, b, c] = LENGTHS;
        // Circle intersection, upper branch (not the model's `closed_pose`).
        let p_a = a * e(theta);
        let p_d = Vector2::new(d, 0.0);
        let ad = p_d - p_a;
        let l = ad.norm();
        let x = (b * b - c * c + l * l) / (2.0 * l);
        let h = (b * b - x * x).sqrt();
        let p_b = p_a + ad / l * x + Vector2::new(-ad.y, ad.x) / l * h;
        let (phi2, phi3) = ((p_b - p_a).y.atan2((p_b - p_a).x), (p_b - p_d).y.atan2((p_b - p_d).x));
        let m = Matrix2::from_columns(&[b * e_perp(phi2), -c * e_perp(phi3)]);
        let inv = m.try_inverse().expect("not at a dead point");
        let d1 = inv * (-a * e_perp(theta));
        let rhs = a * e(theta) + b * e(phi2) * d1[0].powi(2) - c * e(phi3) * d1[1].powi(2);
        let d2 = inv * rhs;
        Angles { phi: [theta, phi2, phi3], d1: [1.0, d1[0], d1[1]], d2: [0.0, d2[0], d2[1]] }
    }

    /// θ̈ at (θ, θ̇).
    fn acceleration(&self, theta: f64, omega: f64) -> f64 {
        let [_, a, b, c] = LENGTHS;
        let s = self.angles(theta);
        let [t, f2, f3] = s.phi;
        let [_, f2d, f3d] = s.d1;
        let [_, f2dd, f3dd] = s.d2;
        // Centres of mass' first and second derivatives in θ.
        let c1d = a / 2.0 * e_perp(t);
        let c1dd = -a / 2.0 * e(t);
        let c2d = a * e_perp(t) + b / 2.0 * e_perp(f2) * f2d;
        let c2dd = -a * e(t) + b / 2.0 * (-e(f2) * f2d * f2d + e_perp(f2) * f2dd);
        let c3d = c / 2.0 * e_perp(f3) * f3d;
        let c3dd = c / 2.0 * (-e(f3) * f3d * f3d + e_perp(f3) * f3dd);
        let gravity = Vector2::new(0.0, -self.g);
        let mut mass = 0.0;
        let mut rest = 0.0;
        for (k, (cd, cdd)) in [(c1d, c1dd), (c2d, c2dd), (c3d, c3dd)].iter().enumerate() {
            let inertia = bar(LENGTHS[k + 1]);
            let (m, i_zz) = (inertia.mass, inertia.inertia_com()[(2, 2)]);
            mass += m * cd.dot(cd) + i_zz * s.d1[k].powi(2);
            rest += m * cd.dot(cdd) * omega * omega + i_zz * s.d1[k] * s.d2[k] * omega * omega - m * cd.dot(&gravity);
        }
        -rest / mass
    }

    /// (θ, θ̇) at the times `0, dt_out, …` over `duration`, RK4 with step `h`.
    fn trajectory(&self, theta: f64, omega: f64, duration: f64, dt_out: f64, h: f64) -> Vec<(f64, f64)> {
        let per_output = (dt_out / h).round() as usize;
        let outputs = (duration / dt_out).round() as usize;
        let (mut x, mut v) = (theta, omega);
        let mut out = vec![(x, v)];
        for _ in 0..outputs {
            for _ in 0..per_output {
                let k1 = (v, self.acceleration(x, v));
                let k2 = (v + 0.5 * h * k1.1, self.acceleration(x + 0.5 * h * k1.0, v + 0.5 * h * k1.1));
                let k3 = (v + 0.5 * h * k2.1, self.acceleration(x + 0.5 * h * k2.0, v + 0.5 * h * k2.1));
                let k4 = (v + h * k3.1, self.acceleration(x + h * k3.0, v + h * k3.1));
                x += h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
                v += h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
            }
            out.push((x, v));
        }
        out
    }
}

/// The built-in four-bar (gravity (0, −g, 0) or none) at crank angle `theta` with
/// crank velocity `omega`, the other velocities from the closure.
fn four_bar_state(gravity: bool, theta: f64, omega: f64) -> (Model, SimState) {
    let model = lagrange::robots::four_bar::robot().model;
    let model = if gravity { model } else { model.with_gravity(Vector3::zeros()) };
    let angles = OneDof { g: 0.0 }.angles(theta);
    let q = DVector::from_vec(vec![theta, angles.phi[1] - theta, angles.phi[2]]);
    let qd = DVector::from_vec(vec![omega, (angles.d1[1] - 1.0) * omega, angles.d1[2] * omega]);
    (model, SimState::new(q, qd))
}

#[test]
fn four_bar_closes_at_its_poses_with_one_degree_of_freedom() {
    let robot = lagrange::robots::four_bar::robot();
    let mut data = Data::new(&robot.model);
    assert_eq!(robot.model.n_constraint_rows(), 5);
    for (name, q) in &robot.poses {
        let residual = constraint_residual(&robot.model, &mut data, q).amax();
        assert!(residual < 1e-15, "{name}: residual {residual:e}");
        assert_eq!(constraint_rank(&robot.model, &mut data, q), Some(2), "{name}");
    }
}

/// Runs the four-bar for 2 s with Dormand–Prince (rtol 1e-12) and compares the crank
/// angle with the one-degree-of-freedom model, every 10 ms.
fn check_four_bar_against_one_dof(gravity: bool, theta: f64, omega: f64) {
    let (model, mut state) = four_bar_state(gravity, theta, omega);
    let integrator = Integrator::DormandPrince { rtol: 1e-12, atol: 1e-12 };
    let mut sim = Simulator::new(model, integrator, 0.01).unwrap();
    let residual = sim.project_state(&mut state).unwrap();
    assert!(residual < 1e-15, "the derived state closes: {residual:e}");
    let reference = OneDof { g: if gravity { G } else { 0.0 } }.trajectory(theta, omega, 2.0, 0.01, 1e-5);
    let energy0 = sim.mechanical_energy(&state);
    let (mut worst_angle, mut worst_residual, mut worst_energy) = (0.0_f64, 0.0_f64, 0.0_f64);
    for (step, (theta_ref, _)) in reference.iter().enumerate().skip(1) {
        sim.step(&mut state).unwrap();
        assert_eq!(((state.time / 0.01).round()) as usize, step);
        worst_angle = worst_angle.max((state.q[0] - theta_ref).abs());
        worst_residual = worst_residual.max(sim.constraint_residual(&state));
        worst_energy = worst_energy.max((sim.mechanical_energy(&state) - energy0).abs() / energy0.abs());
    }
    let moved = (reference.last().unwrap().0 - theta).abs();
    assert!(moved > 0.5, "the linkage moves: {moved} rad");
    eprintln!(
        "four-bar (gravity {gravity}): crank vs 1-DoF {worst_angle:.1e} rad, residual {worst_residual:.1e} m, K + P {worst_energy:.1e} relative"
    );
    assert!(worst_angle < 1e-8, "crank angle off the one-degree-of-freedom model by {worst_angle:e} rad");
    assert!(worst_residual < 1e-9, "closure residual {worst_residual:e} m");
    assert!(worst_energy < 1e-8, "K + P drifts by {worst_energy:e} relative");
}

#[test]
fn four_bar_released_under_gravity_moves_as_the_one_dof_model() {
    check_four_bar_against_one_dof(true, 30f64.to_radians(), 0.0);
}

#[test]
fn four_bar_coasting_moves_as_the_one_dof_model() {
    check_four_bar_against_one_dof(false, 30f64.to_radians(), 3.0);
}

/// A random tree with random closures (all kinds) between random link pairs, whose
/// frames coincide at the returned configuration; and a velocity on the manifold.
fn random_closed(seed: u64, n_moving: usize, n_loops: usize) -> (Model, DVector<f64>, DVector<f64>) {
    let tree = random_tree(seed, n_moving);
    let mut r = rng(seed ^ 0x100b);
    let q = random_configuration(&mut r, &tree, 1.5);
    let mut data = Data::new(&tree);
    forward_kinematics(&tree, &mut data, &q);
    let links: Vec<&Frame> = tree.frames().iter().filter(|f| f.kind == FrameKind::Link).collect();
    let mut builder = rebuild(&tree, &[]);
    let mut added = 0;
    while added < n_loops {
        let (la, lb) = (links[r.random_range(0..links.len())], links[r.random_range(0..links.len())]);
        if la.body == lb.body {
            continue;
        }
        let x_world_a = data.x_world_body[la.body] * la.x_body_frame;
        let x_world_b = data.x_world_body[lb.body] * lb.x_body_frame;
        let x_link_a_frame = Transform::new(
            lagrange::spatial::axis_angle_matrix(&Vector3::x_axis(), r.random_range(-3.0..3.0)),
            Vector3::new(r.random_range(-0.3..0.3), r.random_range(-0.3..0.3), r.random_range(-0.3..0.3)),
        );
        let x_world_frame = x_world_a * x_link_a_frame;
        let kind = LoopKind::ALL[r.random_range(0..LoopKind::ALL.len())];
        builder.add_loop(LoopSpec {
            name: format!("loop{added}"),
            link_a: la.name.clone(),
            x_link_a_frame,
            link_b: lb.name.clone(),
            x_link_b_frame: x_world_b.inverse() * x_world_frame,
            kind,
            axis: Vector3::new(r.random_range(-1.0..1.0), r.random_range(-1.0..1.0), 0.3),
        });
        added += 1;
    }
    let model = builder.build().unwrap();
    let mut data = Data::new(&model);
    let mut qd = random_vector(&mut r, model.nv(), 1.0);
    project_velocity(&model, &mut data, &q, &mut qd);
    (model, q, qd)
}

/// A builder that rebuilds `model`'s tree and its loops, with `limits` replacing some
/// joints' limits (the test's models have no
/// fixed joints' frames to keep apart, so links and joints are enough).
fn rebuild(model: &Model, limits: &[(&str, PositionLimits)]) -> ModelBuilder {
    let mut b = ModelBuilder::new(model.name());
    b.gravity(model.gravity());
    let frames = model.frames();
    for f in frames.iter().filter(|f| f.kind == FrameKind::Link) {
        b.add_link(&f.name, f.inertia);
    }
    for (index, f) in frames.iter().enumerate() {
        if f.kind == FrameKind::Link {
            continue;
        }
        let parent = &frames[f.parent.unwrap()];
        let child = frames.iter().find(|c| c.kind == FrameKind::Link && c.parent == Some(index)).unwrap();
        let x_body_parent = parent.x_body_frame;
        let spec = if f.kind == FrameKind::FixedJoint {
            JointSpec::new(
                &f.name,
                JointType::Fixed,
                &parent.name,
                &child.name,
                x_body_parent.inverse() * f.x_body_frame,
                Vector3::z(),
            )
        } else {
            let joint = model.joint(f.body);
            let mut spec = JointSpec::new(
                &joint.name,
                JointType::Moving(joint.kind),
                &parent.name,
                &child.name,
                x_body_parent.inverse() * joint.x_parent_joint,
                joint.axis.into_inner(),
            );
            spec.actuator = joint.actuator;
            spec.limits = limits.iter().find(|(name, _)| *name == joint.name).map(|(_, l)| *l).or(joint.limits);
            spec
        };
        b.add_joint(spec);
    }
    for l in model.loops() {
        b.add_loop(l.spec.clone());
    }
    b
}

const RANDOM_CASES: [(u64, usize, usize); 6] = [(1, 3, 1), (2, 6, 2), (3, 8, 3), (4, 12, 2), (5, 20, 4), (6, 5, 4)];

#[test]
fn random_closures_close_and_their_jacobian_is_the_residual_derivative() {
    for (seed, n, loops) in RANDOM_CASES {
        let (model, q, qd) = random_closed(seed, n, loops);
        let mut data = Data::new(&model);
        let residual = constraint_residual(&model, &mut data, &q).amax();
        assert!(residual < 1e-12, "seed {seed}: residual at the closing pose {residual:e}");
        let jacobian = constraint_jacobian(&model, &mut data, &q).clone();
        // On the manifold, e(q ⊕ εv) = ε J v + O(ε²): central differences.
        let v = random_vector(&mut rng(seed), model.nv(), 1.0);
        let eps = 1e-6;
        let plus_e = constraint_residual(&model, &mut data, &plus(&model, &q, &(&v * eps))).clone();
        let minus_e = constraint_residual(&model, &mut data, &plus(&model, &q, &(&v * -eps))).clone();
        let fd = (plus_e - minus_e) / (2.0 * eps);
        assert_close(fd.as_slice(), (&jacobian * &v).as_slice(), 1e-8, &format!("seed {seed}: J v"));
        assert!((&jacobian * &qd).amax() < 1e-12, "seed {seed}: projected q̇ satisfies J q̇ = 0");
    }
}

#[test]
fn random_closures_constrained_accelerations_meet_the_rows_with_minimum_norm_multipliers() {
    for (seed, n, loops) in RANDOM_CASES {
        let (model, q, qd) = random_closed(seed, n, loops);
        let tau = random_vector(&mut rng(seed + 50), model.nv(), 3.0);
        let mut data = Data::new(&model);
        let qdd = constrained_aba(&model, &mut data, &q, &qd, &tau).clone();
        let lambda = data.constraints.multipliers.clone();
        let forces = data.constraints.forces.clone();
        let jacobian = constraint_jacobian(&model, &mut data, &q).clone();
        let drift = constraint_drift(&model, &mut data, &q, &qd).clone();
        // J q̈ + γ = 0.
        let rows = &jacobian * &qdd + &drift;
        let scale = scale_of(drift.as_slice()).max(scale_of((&jacobian * &qdd).as_slice()));
        assert!(rows.amax() < 1e-10 * scale, "seed {seed}: J q̈ + γ = {:e}", rows.amax());
        // γ is d/dt (J q̇) along the motion (central differences in time).
        let h = 1e-6;
        let jqd = |sign: f64, data: &mut Data| {
            let qt = plus(&model, &q, &(&qd * (sign * h)));
            let qdt = &qd + &qdd * (sign * h);
            constraint_jacobian(&model, data, &qt) * qdt
        };
        let derivative = (jqd(1.0, &mut data) - jqd(-1.0, &mut data)) / (2.0 * h);
        assert!(derivative.amax() < 1e-6 * scale, "seed {seed}: d/dt (J q̇) = {:e}", derivative.amax());
        // λ is the minimum-norm least-squares solution of A λ = −(γ + J q̈_tree).
        let mass = crba(&model, &mut data, &q).clone();
        let minv = mass.clone().try_inverse().unwrap();
        let qdd_tree = aba(&model, &mut data, &q, &qd, &tau).clone();
        let delassus = &jacobian * &minv * jacobian.transpose();
        let rhs = -(&drift + &jacobian * &qdd_tree);
        let expected: DVector<f64> = delassus.clone().pseudo_inverse(1e-8 * delassus.amax()).unwrap() * &rhs;
        assert_close(lambda.as_slice(), expected.as_slice(), 1e-8, &format!("seed {seed}: λ"));
        assert_close(forces.as_slice(), (jacobian.transpose() * &lambda).as_slice(), 1e-12, "forces = Jᵀ λ");
        // D q̈ = τ − b + Jᵀ λ, and the constraint forces do no work on the manifold.
        let bias = lagrange::bias(&model, &mut data, &q, &qd).clone();
        assert_close((&mass * &qdd).as_slice(), (&tau - &bias + &forces).as_slice(), 1e-9, "dynamics");
        assert!(qd.dot(&forces).abs() < 1e-10 * scale_of(forces.as_slice()), "seed {seed}: q̇ · Jᵀλ");
    }
}

#[test]
fn random_closures_conserve_energy_and_stay_closed_in_simulation() {
    for (seed, n, loops) in [(2u64, 6usize, 2usize), (6, 5, 4)] {
        let (model, q, qd) = random_closed(seed, n, loops);
        let integrator = Integrator::DormandPrince { rtol: 1e-11, atol: 1e-11 };
        let mut sim = Simulator::new(model.clone(), integrator, 0.01).unwrap().without_source_friction();
        let mut state = SimState::new(q, qd);
        sim.project_state(&mut state).unwrap();
        let energy0 = sim.mechanical_energy(&state);
        let (mut worst_energy, mut worst_residual) = (0.0_f64, 0.0_f64);
        for _ in 0..50 {
            sim.step(&mut state).unwrap();
            worst_energy = worst_energy.max((sim.mechanical_energy(&state) - energy0).abs());
            worst_residual = worst_residual.max(sim.constraint_residual(&state));
        }
        let scale = energy0.abs().max(1.0);
        assert!(worst_energy < 1e-7 * scale, "seed {seed}: K + P drifts by {worst_energy:e} J");
        assert!(worst_residual < 1e-10, "seed {seed}: residual {worst_residual:e}");
    }
}

/// Two prismatic fingers on a hand, the second following the first (q₂ = −q₁ + 0.01,
/// as a gripper's mimic), against the reduced one-coordinate model: D_r = Gᵀ D G,
/// q̈ = G D_r⁻¹ Gᵀ (τ − b), G = [1, −1]ᵀ.
#[test]
fn coupling_equals_the_reduced_model() {
    let mut r = rng(41);
    let finger = |name: &str, axis: Vector3<f64>| {
        let mut j = JointSpec::new(
            name,
            JointType::Moving(JointKind::Prismatic),
            "hand",
            format!("{name}_link"),
            Transform::from_translation(Vector3::new(0.0, 0.0, 0.1)),
            axis,
        );
        j.actuator = Actuator { gear_ratio: 10.0, rotor_inertia: 1e-4, ..Actuator::default() };
        j
    };
    let mut b = ModelBuilder::new("gripper");
    b.gravity(Vector3::new(0.0, -9.81, -3.0));
    b.add_link("base", SpatialInertia::zero())
        .add_link("hand", random_inertia(&mut r))
        .add_link("finger1_link", random_inertia(&mut r))
        .add_link("finger2_link", random_inertia(&mut r))
        .add_joint(JointSpec::new(
            "wrist",
            JointType::Moving(JointKind::Revolute),
            "base",
            "hand",
            Transform::identity(),
            Vector3::x(),
        ));
    b.add_joint(finger("finger1", Vector3::y())).add_joint(finger("finger2", Vector3::y()));
    b.add_coupling(CouplingSpec {
        follower: "finger2".into(),
        leader: "finger1".into(),
        multiplier: -1.0,
        offset: 0.01,
    });
    let model = b.build().unwrap();
    let mut data = Data::new(&model);
    let q = DVector::from_vec(vec![0.4, 0.02, -0.01]);
    let qd = DVector::from_vec(vec![-0.7, 0.3, -0.3]);
    let tau = DVector::from_vec(vec![0.5, 2.0, -1.0]);
    assert!(constraint_residual(&model, &mut data, &q).amax() < 1e-16);
    let qdd = constrained_aba(&model, &mut data, &q, &qd, &tau).clone();
    let follower_force = data.constraints.multipliers[0];
    let g = DMatrix::from_row_slice(3, 2, &[1.0, 0.0, 0.0, 1.0, 0.0, -1.0]);
    let mass = crba(&model, &mut data, &q).clone();
    let bias = lagrange::bias(&model, &mut data, &q, &qd).clone();
    let reduced_mass = g.transpose() * &mass * &g;
    let qdd_reduced = reduced_mass.try_inverse().unwrap() * g.transpose() * (&tau - &bias);
    assert_close(qdd.as_slice(), (&g * qdd_reduced).as_slice(), 1e-12, "q̈ coupled vs reduced");
    // The follower's force is what its row needs: (D q̈ + b − τ) of finger 2.
    let needed = (&mass * &qdd + &bias - &tau)[2];
    assert!((follower_force - needed).abs() < 1e-12 * needed.abs().max(1.0), "{follower_force} vs {needed}");
}

#[test]
fn an_open_state_closes_and_a_loop_that_cannot_close_is_refused_by_name() {
    let robot = lagrange::robots::four_bar::robot();
    let mut sim = Simulator::new(robot.model.clone(), Integrator::Rk4, 0.01).unwrap();
    let mut state = SimState::new(robot.default_pose() + DVector::from_vec(vec![0.0, 0.01, -0.01]), DVector::zeros(3));
    let residual = sim.project_state(&mut state).unwrap();
    assert!(residual < 1e-13, "{residual:e}");
    // Two 0.2 m arms pivoted 1 m apart: their tips never meet.
    let mut sim = Simulator::new(sim_common::arms_apart(), Integrator::Rk4, 0.01).unwrap();
    let mut state = SimState::new(DVector::from_vec(vec![0.3, 2.0]), DVector::zeros(2));
    let error = sim.project_state(&mut state).unwrap_err().to_string();
    assert!(error.contains("`tips` cannot close") && error.contains(" m (more than 1e-5)"), "{error}");
}

/// The four-bar with a voltage-driven geared DC motor on the crank, Coulomb and
/// viscous friction on the coupler joint and enforced stops on the rocker: with every
/// integrator the loop stays closed and the energy ledger balances
/// (Δ(K + P + ½ L i²) = electrical − resistive − friction + actuator − impacts).
#[test]
fn four_bar_with_motor_friction_and_stops_stays_closed_with_every_integrator() {
    use lagrange::actuator::{Coulomb, DcMotor};
    use lagrange::simulate::Command;
    let robot = lagrange::robots::four_bar::robot();
    // Stops on the rocker ±0.25 rad about its default angle.
    let rocker_rest = robot.default_pose()[2];
    let stops = PositionLimits { lower: rocker_rest - 0.25, upper: rocker_rest + 0.25, enforced: true };
    let model = rebuild(&robot.model, &[("rocker", stops)]).build().unwrap();
    let motor = DcMotor::new(1.2, 2e-2, 0.05, 0.05).unwrap();
    let crank = Actuator { gear_ratio: 20.0, rotor_inertia: 3e-5, motor: Some(motor), ..Actuator::default() };
    let coupler = Actuator { joint_coulomb: Coulomb::symmetric(0.05), joint_viscous: 0.01, ..Actuator::default() };
    let model = model.with_actuators(&[crank, coupler, Actuator::default()]);
    for integrator in
        [Integrator::SemiImplicitEuler, Integrator::Rk4, Integrator::DormandPrince { rtol: 1e-10, atol: 1e-12 }]
    {
        let mut sim = Simulator::new(model.clone(), integrator, 1e-3).unwrap();
        sim.set_commands(&[Command::Voltage(3.0), Command::Torque(0.0), Command::Torque(0.0)]).unwrap();
        let mut state = SimState::at_rest(robot.default_pose().clone());
        sim.project_state(&mut state).unwrap();
        let stored = |sim: &mut Simulator, s: &SimState| sim.mechanical_energy(s) + sim.magnetic_energy(s);
        let e0 = stored(&mut sim, &state);
        let mut worst_residual = 0.0_f64;
        let (mut lowest, mut highest) = (f64::INFINITY, f64::NEG_INFINITY);
        for _ in 0..2000 {
            sim.step(&mut state).unwrap();
            worst_residual = worst_residual.max(sim.constraint_residual(&state));
            lowest = lowest.min(state.q[2]);
            highest = highest.max(state.q[2]);
        }
        let e = state.energy;
        let throughput = e.electrical.abs() + e.resistive + e.friction + e.impacts.abs();
        let supplied = e.electrical - e.resistive - e.friction + e.actuator_work - e.impacts;
        let imbalance = stored(&mut sim, &state) - e0 - supplied;
        eprintln!(
            "{integrator:?}: residual {worst_residual:.1e} m, rocker in [{lowest:.4}, {highest:.4}] (stops {:.4}, {:.4}), imbalance {imbalance:.1e} J of {throughput:.3} J, {e:?}",
            stops.lower, stops.upper
        );
        assert!(
            e.impacts > 1e-4 && e.friction > 1e-4 && e.electrical > 1e-3,
            "{integrator:?}: a line stays idle: {e:?}"
        );
        assert!(worst_residual < 1e-9, "{integrator:?}: residual {worst_residual:e} m");
        assert!(
            lowest >= stops.lower - 1e-6 && highest <= stops.upper + 1e-6,
            "{integrator:?}: the rocker leaves its stops: [{lowest}, {highest}]"
        );
        // Semi-implicit Euler's first-order error shows in the ledger; the others balance.
        if integrator != Integrator::SemiImplicitEuler {
            assert!(imbalance.abs() < 1e-6 * throughput, "{integrator:?}: imbalance {imbalance:e} J of {throughput} J");
        }
    }
}
