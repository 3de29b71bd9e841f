//! Seeded random poses and states: within the joint limits where the model declares
//! them (a finite, non-empty range), otherwise ±π rad for rotation and ±0.5 m for
//! translation. A model with loop closures or couplings has them brought onto its
//! constraint manifold ([`closed_states`]).

use lagrange::{Data, Model, project_configuration, project_velocity};
use nalgebra::DVector;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// [m] half the range of a prismatic joint without limits.
const PRISMATIC_RANGE: f64 = 0.5;

/// `count` random poses [rad or m] of `model`, the same for the same `seed`.
pub fn random_poses(model: &Model, count: usize, seed: u64) -> Vec<DVector<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..count).map(|_| pose(model, &mut rng)).collect()
}

/// `count` random states: poses as [`random_poses`] and velocities uniform in
/// ±`speed` [rad/s or m/s].
/// A `speed` that is not a positive finite number gives velocities of zero.
pub fn random_states(model: &Model, count: usize, speed: f64, seed: u64) -> Vec<(DVector<f64>, DVector<f64>)> {
    let speed = if speed.is_finite() && speed > 0.0 { speed } else { 0.0 };
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..count)
        .map(|_| {
            let q = pose(model, &mut rng);
            let qd = DVector::from_fn(model.nv(), |_, _| rng.random_range(-speed..=speed));
            (q, qd)
        })
        .collect()
}

/// A random pose: each joint with one degree of freedom drawn as the module says; a
/// free-flyer or spherical joint at its neutral placement.
fn pose(model: &Model, rng: &mut ChaCha8Rng) -> DVector<f64> {
    let mut q = lagrange::configuration::neutral(model);
    for (k, j) in model.joints().iter().enumerate().filter(|(_, j)| j.kind.is_scalar()) {
        q[model.idx_q(k)] = match j.limits {
            // A width that overflows (limits near ±f64::MAX) would make the range panic.
            Some(l) if l.lower < l.upper && (l.upper - l.lower).is_finite() => rng.random_range(l.lower..=l.upper),
            _ if j.kind.is_rotational() => rng.random_range(-std::f64::consts::PI..=std::f64::consts::PI),
            _ => rng.random_range(-PRISMATIC_RANGE..=PRISMATIC_RANGE),
        };
    }
    q
}

/// `states` brought onto `model`'s constraint manifold: each pose by
/// [`project_configuration`] (the nearest closed pose in the kinetic-energy metric),
/// each velocity by [`project_velocity`] (J q̇ = 0); states whose pose cannot close
/// (the bars cannot reach from there) are dropped. Without loop closures or couplings
/// the states are returned as they are.
pub fn closed_states(model: &Model, states: Vec<(DVector<f64>, DVector<f64>)>) -> Vec<(DVector<f64>, DVector<f64>)> {
    if !model.has_constraints() {
        return states;
    }
    let mut data = Data::new(model);
    states
        .into_iter()
        .filter_map(|(mut q, mut qd)| {
            project_configuration(model, &mut data, &mut q).ok()?;
            project_velocity(model, &mut data, &q, &mut qd);
            Some((q, qd))
        })
        .collect()
}

/// `poses` brought onto `model`'s constraint manifold as [`closed_states`] does (those
/// that cannot close dropped).
pub fn closed_poses(model: &Model, poses: Vec<DVector<f64>>) -> Vec<DVector<f64>> {
    let zero = DVector::zeros(model.nv());
    closed_states(model, poses.into_iter().map(|q| (q, zero.clone())).collect()).into_iter().map(|(q, _)| q).collect()
}
