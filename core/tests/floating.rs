//! What only floating trees have (seeded random trees with a free-flyer root and
//! spherical joints, so `q` has quaternions and `nq > nv`; `identities.rs` runs the
//! identities of every tree on them too): φ as the gradient of P and the Jacobians
//! against finite differences along `q ⊕ ±h q̇`, the centroidal momentum, and the
//! configuration operations against each other and against finite differences.

mod common;

use common::*;
use lagrange::configuration::{dexp_inverse, difference, neutral};
use lagrange::*;
use nalgebra::{DVector, Vector3};

const TIGHT: f64 = 1e-12;

/// `q1 ⊖ q0`.
fn minus(model: &Model, q1: &DVector<f64>, q0: &DVector<f64>) -> DVector<f64> {
    let mut out = DVector::zeros(model.nv());
    difference(model, q0.as_slice(), q1.as_slice(), out.as_mut_slice());
    out
}

#[test]
fn the_random_trees_have_quaternions() {
    let model = random_floating_tree(104, 12);
    assert!(model.has_floating_base());
    assert_eq!(model.joints()[0].name, ROOT_JOINT);
    let spherical = model.joints().iter().filter(|j| j.kind == JointKind::Spherical).count();
    assert!(spherical >= 1, "some spherical joints");
    assert_eq!(model.nq(), model.nv() + 1 + spherical);
    assert_eq!(model.nv(), 6 + 12 + 2 * spherical);
}

#[test]
fn gravity_is_the_gradient_of_the_potential_on_the_manifold() {
    for_each_floating_case(|model, q, _, _| {
        let mut data = Data::new(model);
        let phi = gravity_vector(model, &mut data, q).clone();
        let h = 1e-6;
        let gradient = DVector::from_fn(model.nv(), |k, _| {
            let mut e = DVector::zeros(model.nv());
            e[k] = h;
            let p = potential_energy(model, &mut data, &plus(model, q, &e));
            let m = potential_energy(model, &mut data, &plus(model, q, &-e));
            (p - m) / (2.0 * h)
        });
        assert_close(gradient.as_slice(), phi.as_slice(), 1e-7, "∂P/∂q along each coordinate");
        center_of_mass_jacobian(model, &mut data, q);
        let j_com = data.jacobian.fixed_rows::<3>(0).into_owned();
        let expected = -(j_com.transpose() * model.gravity()) * model.moving_mass();
        assert_close(phi.as_slice(), expected.as_slice(), TIGHT, "φ = −M J_comᵀ g");
    });
}

#[test]
fn jacobians_match_velocities_and_finite_differences() {
    for_each_floating_case(|model, q, qd, _| {
        let mut data = Data::new(model);
        let h = 1e-6;
        for frame in [model.frames().len() - 1, model.frames().len() / 2] {
            frame_jacobian(model, &mut data, q, frame, Expressed::World);
            let jq = &data.jacobian * qd;
            forward_kinematics_motion(model, &mut data, q, qd, None);
            let v = frame_velocity(model, &data, frame, Expressed::World);
            assert_close(&jq.as_slice()[0..3], v.linear.as_slice(), TIGHT, "J_v q̇");
            assert_close(&jq.as_slice()[3..6], v.angular.as_slice(), TIGHT, "J_ω q̇");
            forward_kinematics(model, &mut data, &plus(model, q, &(qd * h)));
            let xp = frame_placement(model, &data, frame);
            forward_kinematics(model, &mut data, &plus(model, q, &(qd * -h)));
            let xm = frame_placement(model, &data, frame);
            let v_fd = (xp.translation - xm.translation) / (2.0 * h);
            assert_close(&jq.as_slice()[0..3], v_fd.as_slice(), 1e-7, "J_v q̇ vs finite differences");
        }
        center_of_mass_jacobian(model, &mut data, q);
        let j_com = data.jacobian.fixed_rows::<3>(0).into_owned();
        let cp = center_of_mass(model, &mut data, &plus(model, q, &(qd * h)));
        let cm = center_of_mass(model, &mut data, &plus(model, q, &(qd * -h)));
        assert_close((j_com * qd).as_slice(), ((cp - cm) / (2.0 * h)).as_slice(), 1e-7, "J_com q̇");
    });
}

#[test]
fn centroidal_map_times_velocity_is_the_momentum() {
    for_each_floating_case(|model, q, qd, _| {
        let mut data = Data::new(model);
        let h = centroidal_momentum(model, &mut data, q, qd);
        centroidal_map(model, &mut data, q);
        let ag_qd = &data.centroidal_map * qd;
        let momentum = [h.linear.as_slice(), h.angular.as_slice()].concat();
        assert_close(ag_qd.as_slice(), &momentum, TIGHT, "A_g q̇ = h_g");
        center_of_mass_jacobian(model, &mut data, q);
        let com_velocity = data.jacobian.fixed_rows::<3>(0) * qd;
        assert_close(h.linear.as_slice(), (com_velocity * model.moving_mass()).as_slice(), TIGHT, "p = M ċ");
        // The free-flyer's block of the mass matrix is the robot's locked inertia, so
        // the momentum of a pure base motion is the total mass times its velocity.
        let mut base = DVector::zeros(model.nv());
        base[0] = 1.0;
        forward_kinematics(model, &mut data, q);
        let expected = data.x_world_body[1].rotation * Vector3::x() * model.moving_mass();
        let h = centroidal_momentum(model, &mut data, q, &base);
        assert_close(h.linear.as_slice(), expected.as_slice(), TIGHT, "base translation momentum");
    });
}

#[test]
fn integrate_and_difference_are_inverse() {
    for_each_floating_case(|model, q, qd, _| {
        let v = qd * 0.7;
        let q1 = plus(model, q, &v);
        assert_close(minus(model, &q1, q).as_slice(), v.as_slice(), TIGHT, "(q ⊕ v) ⊖ q = v");
        let mut r = rng(model.nv() as u64);
        let q2 = random_configuration(&mut r, model, 2.0);
        let there = plus(model, q, &minus(model, &q2, q));
        // Quaternions q and −q are the same rotation: compare the poses they give.
        let mut data = Data::new(model);
        forward_kinematics(model, &mut data, &there);
        let poses: Vec<_> = data.x_world_body.clone();
        forward_kinematics(model, &mut data, &q2);
        for (a, b) in poses.iter().zip(&data.x_world_body) {
            assert_close(a.rotation.as_slice(), b.rotation.as_slice(), 1e-12, "q ⊕ (q2 ⊖ q) = q2: rotation");
            assert_close(a.translation.as_slice(), b.translation.as_slice(), 1e-12, "translation");
        }
        let zero = minus(model, q, q);
        assert!(zero.amax() < 1e-15, "q ⊖ q = 0");
        assert_eq!(neutral(model).len(), model.nq());
    });
}

#[test]
fn dexp_inverse_is_the_rate_of_the_displacement() {
    // q(t) = q0 ⊕ u(t) with body velocity v: u(t + h) ⊖ … = u + h dexp⁻¹(u) v + O(h²).
    for_each_floating_case(|model, q, u, v| {
        let u = u * 0.8;
        let mut rate = DVector::zeros(model.nv());
        dexp_inverse(model, u.as_slice(), v.as_slice(), rate.as_mut_slice());
        let h = 1e-6;
        let at = |s: f64| minus(model, &plus(model, &plus(model, q, &u), &(v * s)), q);
        let fd = (at(h) - at(-h)) / (2.0 * h);
        assert_close(rate.as_slice(), fd.as_slice(), 1e-8, "dexp⁻¹(u) v");
    });
}

#[test]
fn small_rotations_integrate_and_difference_without_cancellation() {
    // A lone free body: q ⊕ (ρ, ω) with ω = θ z and ρ = x moves the origin to
    // V(ω) ρ = (sin θ / θ, (1 − cos θ) / θ, 0) (1 − cos θ written 2 sin²(θ/2), exact
    // to rounding). The closed forms of V and V⁻¹ cancel as θ → 0 (to 1e-8 at θ = 1e-4);
    // both directions must stay at rounding level across the switch to their series.
    let mut b = ModelBuilder::new("brick");
    b.add_link("brick", SpatialInertia::from_mass_com_inertia(1.0, Vector3::zeros(), nalgebra::Matrix3::identity()));
    b.floating_base(true);
    let model = b.build().unwrap();
    let q0 = neutral(&model);
    for theta in [1e-7, 1e-5, 2e-4, 1e-3, 0.02, 0.099, 0.101, 0.5, 2.0] {
        let v = DVector::from_row_slice(&[1.0, 0.0, 0.0, 0.0, 0.0, theta]);
        let q1 = plus(&model, &q0, &v);
        let half: f64 = (0.5 * theta).sin();
        let expected = [theta.sin() / theta, 2.0 * half * half / theta, 0.0];
        assert_close(&q1.as_slice()[..3], &expected, 1e-15, &format!("origin of q ⊕ v at θ = {theta}"));
        assert_close(minus(&model, &q1, &q0).as_slice(), v.as_slice(), 1e-15, &format!("(q ⊕ v) ⊖ q at θ = {theta}"));
    }
}
