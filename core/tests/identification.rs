//! Parameter identification (5.40)–(5.43): the regressor against RNEA and against
//! perturbed models, the base parameters of the RR arm of example 5.4 against the
//! chapter's (5.41)–(5.42), and identification from noise-free and noisy torques.

mod common;

use lagrange::actuator::{Coulomb, Stribeck};
use lagrange::identification::{
    BaseParameters, ExcitationOptions, FourierTrajectory, StandardParameters, derivative, excite, inconsistencies,
    nearest_standard, regressor, weighted_least_squares, zero_phase_lowpass,
};
use lagrange::robots::{self, rr_payload};
use lagrange::{Actuator, Data, Model};
use nalgebra::{DMatrix, DVector};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// [N m] the joint-side torque the simulator balances: RNEA (armature included) plus
/// each joint's friction, the actuator's and the source's `<dynamics>`.
fn torque(model: &Model, data: &mut Data, q: &DVector<f64>, qd: &DVector<f64>, qdd: &DVector<f64>) -> DVector<f64> {
    let mut tau = lagrange::rnea(model, data, q, qd, qdd).clone();
    for k in 0..model.nv() {
        let joint = model.dof_joint(k);
        let v = qd[k];
        tau[k] += joint.actuator.friction_torque(v) + joint.dynamics.damping * v + joint.dynamics.friction * v.signum();
    }
    tau
}

/// A random state: q in [−π, π], q̇ and q̈ in [−2, 2] (nonzero q̇, so Coulomb acts).
fn random_state(model: &Model, rng: &mut ChaCha8Rng) -> (DVector<f64>, DVector<f64>, DVector<f64>) {
    let n = model.nv();
    let q = DVector::from_fn(n, |_, _| rng.random_range(-3.0..3.0));
    let qd = DVector::from_fn(n, |_, _| rng.random_range(-2.0..2.0));
    let qdd = DVector::from_fn(n, |_, _| rng.random_range(-2.0..2.0));
    (q, qd, qdd)
}

/// The RR arm of example 5.4 with geared motors: armature, viscous and asymmetric
/// Coulomb friction on both sides of the gearbox, a Stribeck rise on joint 2.
fn geared_rr() -> Model {
    let motor = Actuator {
        gear_ratio: -20.0,
        rotor_inertia: 2e-4,
        motor_viscous: 1e-3,
        joint_viscous: 0.05,
        motor_coulomb: Coulomb { positive: 0.01, negative: -0.015 },
        joint_coulomb: Coulomb { positive: 0.2, negative: -0.1 },
        ..Actuator::default()
    };
    let stribeck =
        Actuator { stribeck: Some(Stribeck { static_levels: Coulomb::symmetric(0.9), velocity: 0.3 }), ..motor };
    robots::builtin("rr_payload").unwrap().model.with_actuators(&[motor, stribeck])
}

/// Models with rigid bodies, armatures, every kind of friction, prismatic joints.
fn models() -> Vec<Model> {
    let mut out: Vec<Model> =
        ["puma560", "rr_payload", "rr_simulink", "scara", "rp_arm", "cartesian_ppp", "one_link_geared_arm"]
            .iter()
            .map(|n| robots::builtin(n).unwrap().model)
            .collect();
    out.push(geared_rr());
    out
}

fn relative(got: &DVector<f64>, want: &DVector<f64>) -> f64 {
    (got - want).amax() / want.amax().max(1.0)
}

#[test]
fn regressor_times_the_models_parameters_is_rnea_plus_friction() {
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    // The built-ins, then seeded random trees of 1–30 revolute and prismatic joints.
    let random_trees = common::SIZES.iter().enumerate().map(|(s, &n)| common::random_tree(s as u64 + 1, n));
    for model in models().into_iter().chain(random_trees) {
        let parameters = StandardParameters::new(&model, true);
        let theta = parameters.values(&model);
        let mut data = Data::new(&model);
        let mut y = DMatrix::zeros(model.nv(), parameters.len());
        for _ in 0..20 {
            let (q, qd, qdd) = random_state(&model, &mut rng);
            regressor(&model, &mut data, &parameters, &q, &qd, &qdd, &mut y);
            let want = torque(&model, &mut data, &q, &qd, &qdd);
            let error = relative(&(&y * &theta), &want);
            assert!(error < 1e-12, "{}: {error:e}", model.name());
        }
    }
}

#[test]
fn each_column_is_the_torque_of_a_model_with_that_parameter_raised() {
    // τ is linear in Θ, so τ(Θ + e_k) − τ(Θ) is column k up to round-off.
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    for model in models() {
        let parameters = StandardParameters::new(&model, true);
        let theta = parameters.values(&model);
        let mut data = Data::new(&model);
        let mut y = DMatrix::zeros(model.nv(), parameters.len());
        let (q, qd, qdd) = random_state(&model, &mut rng);
        regressor(&model, &mut data, &parameters, &q, &qd, &qdd, &mut y);
        let nominal = torque(&parameters.apply(&model, &theta), &mut data, &q, &qd, &qdd);
        for k in 0..parameters.len() {
            let mut raised = theta.clone();
            raised[k] += 1.0;
            let column = torque(&parameters.apply(&model, &raised), &mut data, &q, &qd, &qdd) - &nominal;
            let error = (&column - y.column(k)).amax() / nominal.amax().max(1.0);
            assert!(error < 1e-12, "{} {}: {error:e}", model.name(), parameters.names()[k]);
        }
    }
}

#[test]
fn applying_the_parameters_gives_them_back() {
    for model in models() {
        let parameters = StandardParameters::new(&model, true);
        let theta = parameters.values(&model).map(|v| v * 1.5 + 0.25);
        let back = parameters.values(&parameters.apply(&model, &theta));
        assert!(relative(&back, &theta) < 1e-14, "{}", model.name());
    }
}

#[test]
fn the_built_in_robots_are_physically_consistent_but_the_puma() {
    for name in robots::names() {
        let model = robots::builtin(name).unwrap().model;
        let parameters = StandardParameters::new(&model, true);
        let nominal = parameters.values(&model);
        let found: Vec<String> =
            inconsistencies(&parameters, &nominal, &nominal).iter().map(ToString::to_string).collect();
        if *name == "puma560" {
            // The Toolbox's Puma: link 1 is massless yet has I_zz = 0.35 kg m², and link
            // 3's principal moments 0.0125 + 0.066 < 0.086 kg m² break the triangle inequality.
            assert_eq!(found.len(), 2, "{found:?}");
            assert!(found[0].starts_with("link1_proximal: principal moments [0.0"), "{found:?}");
            assert!(found[1].starts_with("link3_proximal: principal moments [0.0125"), "{found:?}");
        } else {
            assert!(found.is_empty(), "{name}: {found:?}");
        }
    }
}

#[test]
fn base_regressor_times_base_parameters_is_the_torque() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for model in models() {
        let parameters = StandardParameters::new(&model, true);
        let base = BaseParameters::new(&model, &parameters);
        let beta = base.project(&parameters.values(&model));
        let mut data = Data::new(&model);
        let mut y = DMatrix::zeros(model.nv(), parameters.len());
        for _ in 0..20 {
            let (q, qd, qdd) = random_state(&model, &mut rng);
            regressor(&model, &mut data, &parameters, &q, &qd, &qdd, &mut y);
            let want = torque(&model, &mut data, &q, &qd, &qdd);
            let error = relative(&(base.reduce(&y) * &beta), &want);
            assert!(error < 1e-10, "{}: {error:e}", model.name());
        }
    }
}

#[test]
fn the_rank_tolerance_sits_in_a_wide_gap() {
    // Stack the regressor over fresh random states; the smallest singular value of the
    // unit-scaled base regressor must stay far above the tolerance, and the deferred
    // columns must be combinations of the kept ones to round-off.
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    for model in models() {
        let parameters = StandardParameters::new(&model, true);
        let base = BaseParameters::new(&model, &parameters);
        let (n, p) = (model.nv(), parameters.len());
        let mut data = Data::new(&model);
        let mut w = DMatrix::zeros(60 * n, p);
        let mut y = DMatrix::zeros(n, p);
        for s in 0..60 {
            let (q, qd, qdd) = random_state(&model, &mut rng);
            regressor(&model, &mut data, &parameters, &q, &qd, &qdd, &mut y);
            w.rows_mut(s * n, n).copy_from(&y);
        }
        let mut unit = base.reduce(&w);
        for mut c in unit.column_iter_mut() {
            let norm = c.norm();
            c /= norm;
        }
        let smallest = unit.svd(false, false).singular_values.min();
        assert!(smallest > 1e-4, "{}: {smallest:e}", model.name());
        // No kept column is round-off (a unit-scaled noise column would pass the test above).
        let raw = base.reduce(&w).svd(false, false).singular_values;
        let condition = raw.max() / raw.min();
        assert!(condition < 1e4, "{}: {condition:e}", model.name());
        let a = base.map();
        let dependence = (&w * a.transpose() * (&a * a.transpose()).try_inverse().unwrap() * &a - &w).amax() / w.amax();
        assert!(dependence < 1e-10, "{}: {dependence:e}", model.name());
        println!(
            "{}: p = {p}, rank {}, smallest unit singular value {smallest:.3e}, cond {condition:.1}",
            model.name(),
            base.rank()
        );
    }
}

/// Y of (5.41) as it should read: the chapter prints row 1, column 2's velocity term
/// as (q̇₂² − 2q̇₁q̇₂) sin q₂ for −(q̇₂² + 2q̇₁q̇₂) sin q₂, and drops q̇₁² sin q₂ from row 2,
/// column 2 and q̈₁ from row 2, column 3 (all three follow from its own matrix form above).
fn chapter_regressor(q: &DVector<f64>, qd: &DVector<f64>, qdd: &DVector<f64>) -> DMatrix<f64> {
    let (c1, c2, s2, c12) = (q[0].cos(), q[1].cos(), q[1].sin(), (q[0] + q[1]).cos());
    DMatrix::from_row_slice(
        2,
        5,
        &[
            qdd[0],
            (2.0 * qdd[0] + qdd[1]) * c2 - (qd[1] * qd[1] + 2.0 * qd[0] * qd[1]) * s2,
            qdd[1],
            c1,
            c12,
            0.0,
            qdd[0] * c2 + qd[0] * qd[0] * s2,
            qdd[0] + qdd[1],
            0.0,
            c12,
        ],
    )
}

/// Θ of (5.42) for masses m₁, m₂, payload m, lengths, centres and inertias.
fn chapter_theta(p: &[f64; 8], l1: f64, l2: f64, g: f64) -> DVector<f64> {
    let [m1, m2, m, lc1, lc2, i1, i2, _] = *p;
    DVector::from_vec(vec![
        i1 + i2 + m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2) + m * (l1 * l1 + l2 * l2),
        (m2 * lc2 + m * l2) * l1,
        m2 * lc2 * lc2 + m * l2 * l2 + i2,
        // Erratum 2 of the digest: the payload adds m l₁ g to Θ₄.
        (m1 * lc1 + m2 * l1 + m * l1) * g,
        (m2 * lc2 + m * l2) * g,
    ])
}

#[test]
fn rr_arm_base_parameters_are_the_chapters_theta_and_two_first_moments() {
    let model = robots::builtin("rr_payload").unwrap().model;
    let (l1, l2, g) = (rr_payload::L1, rr_payload::L2, rr_payload::G);
    let parameters = StandardParameters::new(&model, false);
    let base = BaseParameters::new(&model, &parameters);
    // 20 standard parameters, 6 base ones: the chapter's Θ has 5 entries of which 4
    // are independent (Θ₅ = g Θ₂ / l₁), and two first moments across the links (m c_y
    // of each link, zero in the chapter's arm) join them.
    assert_eq!((parameters.len(), base.rank()), (20, 6));
    println!("{:#?}", base.names());
    // (5.40) with the corrected (5.41) and (5.42) is RNEA.
    let nominal = [
        rr_payload::M1,
        rr_payload::M2,
        rr_payload::PAYLOAD,
        rr_payload::LC1,
        rr_payload::LC2,
        rr_payload::I1,
        rr_payload::I2,
        0.0,
    ];
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let mut data = Data::new(&model);
    for _ in 0..20 {
        let (q, qd, qdd) = random_state(&model, &mut rng);
        let tau = lagrange::rnea(&model, &mut data, &q, &qd, &qdd).clone();
        let chapter = chapter_regressor(&q, &qd, &qdd) * chapter_theta(&nominal, l1, l2, g);
        assert!(relative(&chapter, &tau) < 1e-12);
    }
    // Over the chapter's arms (centres of mass on the link lines, any masses, centres
    // and inertias), β = M (Θ₁, Θ₃, Θ₄, Θ₅) with M of full rank 4, and β's other two
    // entries vanish: an invertible map between the chapter's independent parameters
    // and the base parameters of such arms.
    let arms: Vec<[f64; 8]> = (0..12)
        .map(|_| {
            let mut p = [0.0; 8];
            for v in p.iter_mut().take(7) {
                *v = rng.random_range(0.1..3.0);
            }
            p
        })
        .collect();
    let mut betas = DMatrix::zeros(6, arms.len());
    let mut thetas = DMatrix::zeros(4, arms.len());
    for (k, p) in arms.iter().enumerate() {
        let [m1, m2, m, lc1, lc2, i1, i2, _] = *p;
        let mut theta = DVector::zeros(20);
        // Link 1: m₁, m₁ l_c1 along x, rods' inertia about the origin on y and z.
        theta[0] = m1;
        theta[1] = m1 * lc1;
        theta[6] = i1 + m1 * lc1 * lc1;
        theta[9] = i1 + m1 * lc1 * lc1;
        // Link 2 with the payload at l₂.
        theta[10] = m2 + m;
        theta[11] = m2 * lc2 + m * l2;
        theta[16] = i2 + m2 * lc2 * lc2 + m * l2 * l2;
        theta[19] = i2 + m2 * lc2 * lc2 + m * l2 * l2;
        betas.set_column(k, &base.project(&theta));
        let t = chapter_theta(p, l1, l2, g);
        thetas.set_column(k, &DVector::from_vec(vec![t[0], t[2], t[3], t[4]]));
        assert!((t[4] - g * t[1] / l1).abs() < 1e-12 * t[4]);
    }
    // M = B Tᵀ (T Tᵀ)⁻¹ reproduces every β.
    let m = &betas * thetas.transpose() * (&thetas * thetas.transpose()).try_inverse().unwrap();
    assert!((&m * &thetas - &betas).amax() < 1e-10 * betas.amax());
    let sv = m.clone().svd(false, false).singular_values;
    assert!(sv.min() > 1e-3 * sv.max(), "M has rank 4: {sv}");
    // The two base parameters the chapter leaves out are first moments across the links.
    let across: Vec<&String> =
        base.names().iter().filter(|n| n.starts_with("link1.my") || n.starts_with("link2.my")).collect();
    assert_eq!(across.len(), 2, "{:?}", base.names());
}

#[test]
fn rr_arm_with_motors_has_armature_and_friction_base_parameters() {
    // Joint 1's armature acts as link 1's Izz (both multiply q̈₁ alone); everything else
    // of the actuators is identifiable: 6 + 1 + 2 viscous + 4 Coulomb + 2 static.
    let model = geared_rr();
    let parameters = StandardParameters::new(&model, true);
    let base = BaseParameters::new(&model, &parameters);
    assert_eq!((parameters.len(), base.rank()), (30, 15));
    assert!(base.names().iter().any(|n| n.starts_with("link1.Izz") && n.contains("q1.armature")), "{:?}", base.names());
}

/// The stacked base regressor and torques of `model` over `samples` times of a period of `trajectory`.
fn stack(
    model: &Model,
    parameters: &StandardParameters,
    base: &BaseParameters,
    trajectory: &FourierTrajectory,
    samples: usize,
) -> (DMatrix<f64>, DVector<f64>) {
    let n = model.nv();
    let mut data = Data::new(model);
    let mut w = DMatrix::zeros(samples * n, base.rank());
    let mut tau = DVector::zeros(samples * n);
    let mut y = DMatrix::zeros(n, parameters.len());
    for s in 0..samples {
        let (q, qd, qdd) = trajectory.sample(trajectory.period() * s as f64 / samples as f64);
        regressor(model, &mut data, parameters, &q, &qd, &qdd, &mut y);
        w.rows_mut(s * n, n).copy_from(&base.reduce(&y));
        tau.rows_mut(s * n, n).copy_from(&torque(model, &mut data, &q, &qd, &qdd));
    }
    (w, tau)
}

fn quick() -> ExcitationOptions {
    ExcitationOptions { evaluations: 60, samples: 100, ..ExcitationOptions::default() }
}

#[test]
fn noise_free_torques_identify_the_base_parameters() {
    for model in [geared_rr(), robots::builtin("puma560").unwrap().model] {
        let parameters = StandardParameters::new(&model, true);
        let base = BaseParameters::new(&model, &parameters);
        let beta = base.project(&parameters.values(&model));
        let excitation = excite(&model, &parameters, &base, &quick());
        let (w, tau) = stack(&model, &parameters, &base, &excitation.trajectory, 400);
        let estimate = weighted_least_squares(&w, &tau, model.nv()).unwrap();
        let error = (&estimate.values - &beta).amax() / beta.amax();
        assert!(error < 1e-8, "{}: {error:e}", model.name());
        assert!(estimate.relative_residual < 1e-12);
        // Validation on another trajectory: the excitation's coefficients reversed in time.
        let mut other = excitation.trajectory.clone();
        other.b *= -1.0;
        let (wv, tv) = stack(&model, &parameters, &base, &other, 300);
        let validation = (&wv * &estimate.values - &tv).norm() / tv.norm();
        assert!(validation < 1e-10, "{}: {validation:e}", model.name());
        println!(
            "{}: p = {}, rank {}, cond {:.1}, error {error:.2e}, validation {validation:.2e}",
            model.name(),
            parameters.len(),
            base.rank(),
            excitation.condition_number
        );
    }
}

#[test]
fn noisy_torques_give_estimates_within_their_standard_deviations() {
    let model = geared_rr();
    let parameters = StandardParameters::new(&model, true);
    let base = BaseParameters::new(&model, &parameters);
    let beta = base.project(&parameters.values(&model));
    let excitation = excite(&model, &parameters, &base, &quick());
    let (w, tau) = stack(&model, &parameters, &base, &excitation.trajectory, 1000);
    let sigma = 0.05;
    let mut rng = ChaCha8Rng::seed_from_u64(6);
    let (trials, mut z2, mut worst, mut sigma_error) = (30, 0.0, 0.0_f64, 0.0_f64);
    for _ in 0..trials {
        // Box–Muller normal noise of standard deviation σ [N m].
        let noisy = tau.map(|t| {
            let (u1, u2): (f64, f64) = (rng.random_range(f64::EPSILON..1.0), rng.random_range(0.0..1.0));
            t + sigma * (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
        });
        let estimate = weighted_least_squares(&w, &noisy, model.nv()).unwrap();
        for i in 0..base.rank() {
            let z = (estimate.values[i] - beta[i]) / estimate.std_dev[i];
            z2 += z * z;
            worst = worst.max(z.abs());
        }
        sigma_error = sigma_error.max((estimate.joint_sigma - DVector::from_element(2, sigma)).amax() / sigma);
    }
    let mean_z2 = z2 / (trials * base.rank()) as f64;
    println!("mean z² {mean_z2:.3}, largest |z| {worst:.2}, largest σ error {sigma_error:.3}");
    // χ² with 450 degrees of freedom: mean 1 ± 0.067 (one standard deviation).
    assert!((0.75..1.25).contains(&mean_z2), "mean z² {mean_z2}");
    assert!(worst < 4.5, "largest |z| {worst}");
    assert!(sigma_error < 0.1, "σ estimated within 10 %: {sigma_error}");
}

#[test]
fn the_excitation_keeps_within_the_limits_and_beats_its_start() {
    let model = robots::builtin("puma560").unwrap().model;
    let parameters = StandardParameters::new(&model, false);
    let base = BaseParameters::new(&model, &parameters);
    let few = excite(&model, &parameters, &base, &ExcitationOptions { evaluations: 1, ..quick() });
    let more = excite(&model, &parameters, &base, &quick());
    assert!(more.condition_number < few.condition_number, "{} vs {}", more.condition_number, few.condition_number);
    let t = &more.trajectory;
    for s in 0..5000 {
        let (q, _, _) = t.sample(t.period() * s as f64 / 5000.0);
        for (k, joint) in model.joints().iter().enumerate() {
            let l = joint.limits.unwrap();
            assert!(q[k] >= l.lower && q[k] <= l.upper, "{} at {}", joint.name, q[k]);
        }
    }
}

#[test]
fn zero_phase_differentiation_follows_the_fourier_derivatives() {
    let t = FourierTrajectory {
        base_frequency: std::f64::consts::TAU / 10.0,
        offset: DVector::from_element(1, 0.2),
        a: DMatrix::from_row_slice(1, 3, &[0.5, -0.3, 0.2]),
        b: DMatrix::from_row_slice(1, 3, &[0.1, 0.4, -0.2]),
    };
    let dt = 1e-3;
    let samples: Vec<_> = (0..20_000).map(|i| t.sample(i as f64 * dt)).collect();
    let q: Vec<f64> = samples.iter().map(|s| s.0[0]).collect();
    let smooth = zero_phase_lowpass(&q, dt, 5.0);
    let qd = derivative(&smooth, dt);
    let qdd = derivative(&qd, dt);
    // Away from the ends (1 s), the 5 Hz filter leaves the 0.3 Hz content within 1e-3.
    let inner = 1000..19_000;
    let err_v = inner.clone().map(|i| (qd[i] - samples[i].1[0]).abs()).fold(0.0, f64::max);
    let err_a = inner.map(|i| (qdd[i] - samples[i].2[0]).abs()).fold(0.0, f64::max);
    assert!(err_v < 1e-3 && err_a < 1e-3, "{err_v:e} {err_a:e}");
    // A constant passes unchanged.
    assert!(zero_phase_lowpass(&[2.0; 50], dt, 5.0).iter().all(|v| (v - 2.0).abs() < 1e-12));
}

#[test]
fn nearest_standard_parameters_reproduce_the_base_ones_and_flag_impossible_ones() {
    let model = geared_rr();
    let parameters = StandardParameters::new(&model, true);
    let base = BaseParameters::new(&model, &parameters);
    let nominal = parameters.values(&model);
    let mut beta = base.project(&nominal);
    assert!(relative(&nearest_standard(&base, &nominal, &beta), &nominal) < 1e-14);
    let viscous = base.names().iter().position(|n| n == "q2.viscous").unwrap();
    beta[viscous] *= 1.01;
    let nearest = nearest_standard(&base, &nominal, &beta);
    assert!(relative(&base.project(&nearest), &beta) < 1e-12);
    assert!(inconsistencies(&parameters, &nominal, &nearest).is_empty());
    // A negative viscous coefficient.
    let viscous = parameters.names().iter().position(|n| n == "q2.viscous").unwrap();
    let mut bad = nominal.clone();
    bad[viscous] = -1.0;
    let found = inconsistencies(&parameters, &nominal, &bad);
    assert_eq!(found.len(), 1);
    assert!(found[0].to_string().contains("q2.viscous"), "{}", found[0]);
    // A negative mass and an inertia breaking the triangle inequality.
    let mut bad = nominal.clone();
    bad[10] = -0.5;
    bad[19] += 10.0;
    let found: Vec<String> = inconsistencies(&parameters, &nominal, &bad).iter().map(ToString::to_string).collect();
    assert!(
        found.iter().any(|f| f.contains("link2: mass")) && found.iter().any(|f| f.contains("triangle")),
        "{found:?}"
    );
}
