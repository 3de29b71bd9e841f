//! Deterministic pseudo-random states for stacking a regressor: a Kronecker
//! (additive recurrence) low-discrepancy sequence, so base parameters and tests are
//! reproducible without a random-number crate.

use nalgebra::DVector;

use crate::model::{JointKind, Model};

/// [rad or m] the position range a state or an excitation uses for velocity coordinate
/// `dof`: the joint's limits when it has a proper interval, otherwise ±π for a
/// revolute joint and ±0.5 m for a prismatic one.
pub fn position_range(model: &Model, dof: usize) -> (f64, f64) {
    let joint = model.dof_joint(dof);
    match joint.limits {
        Some(l) if l.lower < l.upper && l.lower.is_finite() && l.upper.is_finite() => (l.lower, l.upper),
        _ if joint.kind == JointKind::Prismatic => (-0.5, 0.5),
        _ => (-std::f64::consts::PI, std::f64::consts::PI),
    }
}

/// An endless sequence of points of [0, 1)^dim, evenly spread.
#[derive(Clone, Debug)]
pub struct Kronecker {
    steps: Vec<f64>,
    point: Vec<f64>,
}

impl Kronecker {
    /// The sequence of dimension `dim`, started at `seed` (different seeds give
    /// different, equally well spread sequences).
    pub fn new(dim: usize, seed: u64) -> Self {
        // Fractional parts of square roots of the primes: rationally independent steps.
        let mut primes = Vec::with_capacity(dim);
        let mut candidate = 2u64;
        while primes.len() < dim {
            if (2..candidate).take_while(|d| d * d <= candidate).all(|d| !candidate.is_multiple_of(d)) {
                primes.push(candidate);
            }
            candidate += 1;
        }
        let steps: Vec<f64> = primes.iter().map(|&p| (p as f64).sqrt().fract()).collect();
        let point = steps.iter().map(|s| (s * (seed as f64 + 0.5)).fract()).collect();
        Self { steps, point }
    }

    /// The next point, each coordinate in [0, 1).
    pub fn next_point(&mut self) -> &[f64] {
        for (x, s) in self.point.iter_mut().zip(&self.steps) {
            *x = (*x + s).fract();
        }
        &self.point
    }
}

/// `count` states (q, q̇, q̈) of `model` spread over its position ranges
/// ([`position_range`]), q̇ and q̈ in [−1, 1] per coordinate (SI), deterministic.
/// Coordinates of spherical and free-flyer joints move away from the neutral
/// configuration by a tangent step in [−1, 1].
pub fn sample_states(model: &Model, count: usize) -> Vec<(DVector<f64>, DVector<f64>, DVector<f64>)> {
    let nv = model.nv();
    let mut sequence = Kronecker::new(3 * nv, 1);
    let neutral = crate::configuration::neutral(model);
    (0..count)
        .map(|_| {
            let u = sequence.next_point();
            let step = DVector::from_iterator(
                nv,
                (0..nv).map(|k| match model.scalar_q_index(k) {
                    Some(_) => {
                        let (lo, hi) = position_range(model, k);
                        lo + (hi - lo) * u[k]
                    }
                    None => 2.0 * u[k] - 1.0,
                }),
            );
            let qd = DVector::from_iterator(nv, (0..nv).map(|k| 2.0 * u[nv + k] - 1.0));
            let qdd = DVector::from_iterator(nv, (0..nv).map(|k| 2.0 * u[2 * nv + k] - 1.0));
            let mut q = neutral.clone();
            crate::configuration::integrate(model, neutral.as_slice(), step.as_slice(), q.as_mut_slice());
            (q, qd, qdd)
        })
        .collect()
}
