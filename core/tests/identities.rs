//! Identities between independent algorithms on seeded random trees of 1–30 joints
//! with mixed joint types: CRBA vs RNEA, ABA ∘ RNEA = identity, the textbook
//! Lagrange path vs the recursive algorithms, Ḋ − 2C skew, C q̇ + φ = bias, the
//! power balance, Jacobians vs finite differences, external wrenches. The identities
//! that hold for any joint run on random floating trees with spherical joints too
//! ([`for_every_case`]), derivatives taken along `q ⊕ ±h q̇` on the manifold.

mod common;

use common::*;
use lagrange::*;
use nalgebra::{DMatrix, DVector, Vector3};
use rand::Rng;

const TIGHT: f64 = 1e-12;

fn states(seed: u64, model: &Model) -> Vec<(DVector<f64>, DVector<f64>, DVector<f64>)> {
    let mut r = rng(seed ^ 0x5eed);
    let n = model.nv();
    (0..3)
        .map(|_| (random_vector(&mut r, n, 3.0), random_vector(&mut r, n, 2.0), random_vector(&mut r, n, 2.0)))
        .collect()
}

fn for_each_case(mut check: impl FnMut(&Model, &DVector<f64>, &DVector<f64>, &DVector<f64>)) {
    for (s, &n) in SIZES.iter().enumerate() {
        let model = random_tree(s as u64 + 1, n);
        for (q, qd, qdd) in states(s as u64, &model) {
            check(&model, &q, &qd, &qdd);
        }
    }
}

/// [`for_each_case`], then the same on the floating trees.
fn for_every_case(mut check: impl FnMut(&Model, &DVector<f64>, &DVector<f64>, &DVector<f64>)) {
    for_each_case(&mut check);
    for_each_floating_case(&mut check);
}

#[test]
fn crba_columns_equal_rnea_with_unit_accelerations() {
    for_every_case(|model, q, _, _| {
        let n = model.nv();
        let mut data = Data::new(model);
        let zero = DVector::zeros(n);
        let g = rnea(model, &mut data, q, &zero, &zero).clone();
        let d = crba(model, &mut data, q).clone();
        for i in 0..n {
            let mut e = DVector::zeros(n);
            e[i] = 1.0;
            let column = rnea(model, &mut data, q, &zero, &e) - &g;
            assert_close(column.as_slice(), d.column(i).as_slice(), TIGHT, "CRBA column");
        }
        assert!((&d - d.transpose()).abs().max() == 0.0, "D is symmetric");
    });
}

#[test]
fn aba_inverts_rnea() {
    for_every_case(|model, q, qd, qdd| {
        let mut data = Data::new(model);
        let tau = rnea(model, &mut data, q, qd, qdd).clone();
        let back = aba(model, &mut data, q, qd, &tau).clone();
        // Relative to the accelerations' size; the random trees' D has condition
        // numbers up to ~1e4, which costs digits in f64.
        assert_close(back.as_slice(), qdd.as_slice(), 1e-9, "ABA(RNEA(q̈))");
    });
}

/// Random wrenches on every body (body frames), the world's entry included.
fn random_wrenches(model: &Model, seed: u64) -> Vec<Force> {
    let mut r = rng(seed);
    (0..model.n_bodies())
        .map(|_| {
            let force = random_vector(&mut r, 3, 5.0);
            let torque = random_vector(&mut r, 3, 2.0);
            Force::new(Vector3::new(force[0], force[1], force[2]), Vector3::new(torque[0], torque[1], torque[2]))
        })
        .collect()
}

#[test]
fn aba_locked_solves_the_mass_matrix_system_with_locked_rows() {
    // Independent: D(q) by CRBA and the bias by RNEA at q̈ = 0, the locked rows and
    // columns dropped, the rest solved by Cholesky; each locked joint's torque is then
    // its row of D q̈ + bias.
    let mut case = 0u64;
    for_every_case(|model, q, qd, tau| {
        case += 1;
        let n = model.nv();
        let mut r = rng(case ^ 0x10c4);
        let scalar: Vec<bool> = (0..n).map(|k| model.dof_joint(k).kind.is_scalar()).collect();
        let masks = [
            vec![false; n],
            scalar.clone(),
            (0..n).map(|k| scalar[k] && r.random_range(0.0..1.0) < 0.4).collect::<Vec<bool>>(),
        ];
        let f_ext = random_wrenches(model, case);
        for locked in &masks {
            for external in [None, Some(f_ext.as_slice())] {
                let mut data = Data::new(model);
                let zero = DVector::zeros(n);
                let bias = match external {
                    Some(f) => rnea_with_external(model, &mut data, q, qd, &zero, f).clone(),
                    None => rnea(model, &mut data, q, qd, &zero).clone(),
                };
                let d = crba(model, &mut data, q).clone();
                let free: Vec<usize> = (0..n).filter(|&k| !locked[k]).collect();
                let d_free = DMatrix::from_fn(free.len(), free.len(), |a, b| d[(free[a], free[b])]);
                let rhs = DVector::from_iterator(free.len(), free.iter().map(|&k| tau[k] - bias[k]));
                let mut expected = DVector::zeros(n);
                if !free.is_empty() {
                    let solved = d_free.cholesky().expect("D is positive definite").solve(&rhs);
                    for (a, &k) in free.iter().enumerate() {
                        expected[k] = solved[a];
                    }
                }
                let transmitted = &d * &expected + &bias;
                let sentinel = 7.25;
                data.tau.fill(sentinel);
                let qdd = aba_locked(model, &mut data, q, qd, tau, external, locked).clone();
                let what = format!(
                    "{} joints, {} locked, external {}",
                    n,
                    locked.iter().filter(|l| **l).count(),
                    external.is_some()
                );
                assert_close(qdd.as_slice(), expected.as_slice(), 1e-9, &format!("q̈ ({what})"));
                for k in 0..n {
                    if locked[k] {
                        assert_eq!(qdd[k], 0.0, "locked q̈ {k} ({what})");
                        let scale = scale_of(transmitted.as_slice());
                        let err = (data.tau[k] - transmitted[k]).abs();
                        assert!(
                            err <= 1e-9 * scale,
                            "torque of locked joint {k}: {} vs {} ({what})",
                            data.tau[k],
                            transmitted[k]
                        );
                    } else {
                        assert_eq!(data.tau[k], sentinel, "tau of free coordinate {k} written ({what})");
                    }
                }
                if locked.iter().all(|l| !l) {
                    // No joint locked: ABA itself, bit for bit.
                    let plain = match external {
                        Some(f) => aba_with_external(model, &mut data, q, qd, tau, f).clone(),
                        None => aba(model, &mut data, q, qd, tau).clone(),
                    };
                    assert_eq!(qdd, plain, "aba_locked with nothing locked is aba ({what})");
                }
            }
        }
    });
}

#[test]
#[should_panic(expected = "only one-degree-of-freedom joints lock")]
fn aba_locked_refuses_to_lock_a_free_flyer() {
    let model = random_floating_tree(100, 2);
    let mut data = Data::new(&model);
    let n = model.nv();
    let mut locked = vec![false; n];
    locked[0] = true;
    let q = lagrange::configuration::neutral(&model);
    aba_locked(&model, &mut data, &q, &DVector::zeros(n), &DVector::zeros(n), None, &locked);
}

#[test]
fn textbook_lagrange_path_equals_recursive_algorithms() {
    for_each_case(|model, q, qd, qdd| {
        let n = model.nv();
        let terms = textbook::lagrange_terms(model, q, qd);
        let mut data = Data::new(model);
        let d = crba(model, &mut data, q).clone();
        assert_close(d.as_slice(), terms.mass_matrix.as_slice(), TIGHT, "D");
        let phi = gravity_vector(model, &mut data, q).clone();
        assert_close(phi.as_slice(), terms.gravity.as_slice(), TIGHT, "φ");
        let c = coriolis_matrix(model, &mut data, q, qd).clone();
        assert_close(c.as_slice(), terms.coriolis.as_slice(), TIGHT, "C");
        christoffel_symbols(model, &mut data, q);
        for i in 0..n {
            for j in 0..n {
                for k in 0..n {
                    let (a, b) = (data.christoffel(i, j, k), terms.christoffel(i, j, k));
                    assert!((a - b).abs() < TIGHT * scale_of(d.as_slice()), "c_{i}{j}{k}: {a} vs {b}");
                }
            }
        }
        let tau = rnea(model, &mut data, q, qd, qdd).clone();
        assert_close(tau.as_slice(), terms.torque(qd, qdd).as_slice(), TIGHT, "τ: RNEA vs Lagrange");
    });
}

#[test]
fn coriolis_times_velocity_plus_gravity_is_the_bias() {
    for_every_case(|model, q, qd, _| {
        let mut data = Data::new(model);
        let c = coriolis_matrix(model, &mut data, q, qd).clone();
        let phi = gravity_vector(model, &mut data, q).clone();
        let b = bias(model, &mut data, q, qd).clone();
        assert_close((c * qd + phi).as_slice(), b.as_slice(), TIGHT, "C q̇ + φ");
    });
}

#[test]
fn d_dot_minus_two_c_is_skew_symmetric() {
    for_every_case(|model, q, qd, _| {
        let mut data = Data::new(model);
        let c = coriolis_matrix(model, &mut data, q, qd).clone();
        // Ḋ by central differences along q̇ (step 1e-5: error ~1e-10 relative).
        let h = 1e-5;
        let dp = crba(model, &mut data, &plus(model, q, &(qd * h))).clone();
        let dm = crba(model, &mut data, &plus(model, q, &(qd * -h))).clone();
        let d_dot = (dp - dm) / (2.0 * h);
        let n_mat: DMatrix<f64> = &d_dot - &c * 2.0;
        let skew_error = (&n_mat + n_mat.transpose()).abs().max();
        assert!(skew_error < 1e-7 * scale_of(d_dot.as_slice()), "N + Nᵀ = {skew_error:e}");
        let x = qd.clone();
        assert!((x.transpose() * &n_mat * &x)[(0, 0)].abs() < 1e-7 * scale_of(d_dot.as_slice()) * x.norm_squared());
    });
}

#[test]
fn kinetic_energy_is_half_qd_d_qd() {
    for_every_case(|model, q, qd, _| {
        let mut data = Data::new(model);
        let d = crba(model, &mut data, q).clone();
        let k = kinetic_energy(model, &mut data, q, qd);
        let expected = 0.5 * (qd.transpose() * d * qd)[(0, 0)];
        assert!((k - expected).abs() < TIGHT * expected.abs().max(1.0), "K {k} vs {expected}");
    });
}

#[test]
fn power_balance_along_aba_motion() {
    // d(K + P)/dt = q̇ᵀ τ: E differentiated along the state derivative (q̇, ABA(q, q̇, τ)).
    for_every_case(|model, q, qd, tau| {
        let mut data = Data::new(model);
        let qdd = aba(model, &mut data, q, qd, tau).clone();
        let mut energy = |q: &DVector<f64>, qd: &DVector<f64>| {
            kinetic_energy(model, &mut data, q, qd) + potential_energy(model, &mut data, q)
        };
        let h = 1e-6;
        let ep = energy(&plus(model, q, &(qd * h)), &(qd + &qdd * h));
        let em = energy(&plus(model, q, &(qd * -h)), &(qd - &qdd * h));
        let de = (ep - em) / (2.0 * h);
        let power = qd.dot(tau);
        let scale = power.abs().max(qd.norm() * qdd.norm()).max(1.0);
        assert!((de - power).abs() < 1e-6 * scale, "dE/dt {de} vs q̇ᵀτ {power}");
    });
}

#[test]
fn gravity_vector_is_minus_mass_times_com_jacobian_transpose_g() {
    for_each_case(|model, q, _, _| {
        let mut data = Data::new(model);
        let phi = gravity_vector(model, &mut data, q).clone();
        center_of_mass_jacobian(model, &mut data, q);
        let j_com = data.jacobian.fixed_rows::<3>(0).into_owned();
        let expected = -(j_com.transpose() * model.gravity()) * model.moving_mass();
        assert_close(phi.as_slice(), expected.as_slice(), TIGHT, "φ = −M J_comᵀ g");
    });
}

#[test]
fn jacobians_match_finite_differences_of_kinematics() {
    for_each_case(|model, q, qd, _| {
        let n = model.nv();
        let mut data = Data::new(model);
        let h = 1e-6;
        for frame in [model.frames().len() - 1, model.frames().len() / 2] {
            frame_jacobian(model, &mut data, q, frame, Expressed::World);
            let j = data.jacobian.clone();
            forward_kinematics(model, &mut data, &(q + qd * h));
            let xp = frame_placement(model, &data, frame);
            forward_kinematics(model, &mut data, &(q - qd * h));
            let xm = frame_placement(model, &data, frame);
            let v_fd = (xp.translation - xm.translation) / (2.0 * h);
            let r_dot = (xp.rotation - xm.rotation) / (2.0 * h);
            forward_kinematics(model, &mut data, q);
            let r = frame_placement(model, &data, frame).rotation;
            let w_skew = r_dot * r.transpose();
            let w_fd = Vector3::new(w_skew[(2, 1)], w_skew[(0, 2)], w_skew[(1, 0)]);
            let jq = &j * qd;
            assert_close(&jq.as_slice()[0..3], v_fd.as_slice(), 1e-7, "J_v q̇");
            assert_close(&jq.as_slice()[3..6], w_fd.as_slice(), 1e-7, "J_ω q̇");
            // The velocity of forward kinematics is the Jacobian times q̇, in both expressions.
            forward_kinematics_motion(model, &mut data, q, qd, None);
            let v_world = frame_velocity(model, &data, frame, Expressed::World);
            assert_close(&jq.as_slice()[0..3], v_world.linear.as_slice(), TIGHT, "frame velocity");
            let v_local = frame_velocity(model, &data, frame, Expressed::Local);
            frame_jacobian(model, &mut data, q, frame, Expressed::Local);
            let jq_local = &data.jacobian * qd;
            assert_close(&jq_local.as_slice()[0..3], v_local.linear.as_slice(), TIGHT, "local J_v q̇");
            assert_close(&jq_local.as_slice()[3..6], v_local.angular.as_slice(), TIGHT, "local J_ω q̇");
            // J̇ q̇: derivative of J q̇ along the motion with q̈ = 0.
            let drift = frame_jacobian_derivative_times_velocity(model, &mut data, q, qd, frame, Expressed::World);
            frame_jacobian(model, &mut data, &(q + qd * h), frame, Expressed::World);
            let jp = &data.jacobian * qd;
            frame_jacobian(model, &mut data, &(q - qd * h), frame, Expressed::World);
            let jm = &data.jacobian * qd;
            let drift_fd = (jp - jm) / (2.0 * h);
            assert_close(&drift_fd.as_slice()[0..3], drift.linear.as_slice(), 1e-6, "J̇q̇ linear");
            assert_close(&drift_fd.as_slice()[3..6], drift.angular.as_slice(), 1e-6, "J̇q̇ angular");
        }
        // Whole-robot centre of mass.
        center_of_mass_jacobian(model, &mut data, q);
        let j_com = data.jacobian.fixed_rows::<3>(0).into_owned();
        let cp = center_of_mass(model, &mut data, &(q + qd * h));
        let cm = center_of_mass(model, &mut data, &(q - qd * h));
        assert_close((j_com * qd).as_slice(), ((cp - cm) / (2.0 * h)).as_slice(), 1e-7, "J_com q̇");
        let _ = n;
    });
}

#[test]
fn external_wrenches_enter_through_body_jacobians() {
    for_each_case(|model, q, qd, qdd| {
        let n = model.nv();
        let f_ext = random_wrenches(model, n as u64);
        let mut data = Data::new(model);
        let tau_free = rnea(model, &mut data, q, qd, qdd).clone();
        let tau = rnea_with_external(model, &mut data, q, qd, qdd, &f_ext).clone();
        // τ = τ_free − Σ Jᵢᵀ fᵢ with fᵢ moved to the world, at the body origin.
        let mut expected = tau_free.clone();
        forward_kinematics(model, &mut data, q);
        for (b, f) in f_ext.iter().enumerate().skip(1) {
            let x = data.x_world_body[b];
            let origin = x.translation;
            point_jacobian(model, &mut data, b, &origin);
            let force = x.rotation * f.force;
            let torque = x.rotation * f.torque;
            let wrench = DVector::from_iterator(6, force.iter().chain(torque.iter()).copied());
            expected -= data.jacobian.transpose() * wrench;
        }
        assert_close(tau.as_slice(), expected.as_slice(), TIGHT, "RNEA with f_ext");
        let back = aba_with_external(model, &mut data, q, qd, &tau, &f_ext).clone();
        assert_close(back.as_slice(), qdd.as_slice(), 1e-9, "ABA with f_ext");
    });
}

#[test]
fn joint_wrenches_project_to_joint_torques() {
    for_each_case(|model, q, qd, qdd| {
        let mut data = Data::new(model);
        let tau = rnea(model, &mut data, q, qd, qdd).clone();
        for i in 1..model.n_bodies() {
            let s = model.joint(i).motion_subspace();
            // The rotor's own inertia torque r² I_m q̈ comes on top of the link's wrench.
            let rotor = model.joint(i).actuator.armature() * qdd[i - 1];
            assert!((s.dot(&data.f[i]) + rotor - tau[i - 1]).abs() < TIGHT * scale_of(tau.as_slice()));
        }
        // A leaf body's joint wrench is its own rate of change of momentum (minus gravity).
        let leaf = (1..model.n_bodies()).find(|&i| model.subtree_end(i) == i + 1).unwrap();
        let inertia = model.inertia(leaf);
        let expected = inertia.mul_motion(&data.a[leaf]) + data.v[leaf].cross_force(&inertia.mul_motion(&data.v[leaf]));
        assert_close(data.f[leaf].to_vector().as_slice(), expected.to_vector().as_slice(), TIGHT, "leaf wrench");
    });
}

#[test]
fn body_order_is_parents_first_depth_first() {
    for &n in &SIZES {
        let model = random_tree(99, n);
        for i in 1..model.n_bodies() {
            assert!(model.parent(i) < i);
            for j in i + 1..model.subtree_end(i) {
                assert!(model.supports(i, j));
            }
        }
    }
}

#[test]
fn coriolis_matrix_is_the_christoffel_sum() {
    for_each_case(|model, q, qd, _| {
        let n = model.nv();
        let mut data = Data::new(model);
        christoffel_symbols(model, &mut data, q);
        let from_symbols = DMatrix::from_fn(n, n, |k, j| (0..n).map(|i| data.christoffel(i, j, k) * qd[i]).sum());
        let c = coriolis_matrix(model, &mut data, q, qd).clone();
        assert_close(c.as_slice(), from_symbols.as_slice(), TIGHT, "C vs Σ c_ijk q̇_i");
    });
}

#[test]
fn forward_kinematics_motion_is_gravity_free_whatever_ran_before() {
    for_every_case(|model, q, qd, qdd| {
        let mut fresh = Data::new(model);
        forward_kinematics_motion(model, &mut fresh, q, qd, Some(qdd));
        let mut data = Data::new(model);
        // rnea and aba leave the fictitious base acceleration −g in the world's entry.
        rnea(model, &mut data, q, qd, qdd);
        aba(model, &mut data, q, qd, qdd);
        forward_kinematics_motion(model, &mut data, q, qd, Some(qdd));
        for (after, alone) in data.a.iter().zip(&fresh.a) {
            assert_close(after.to_vector().as_slice(), alone.to_vector().as_slice(), 0.0, "a after rnea and aba");
        }
    });
}
