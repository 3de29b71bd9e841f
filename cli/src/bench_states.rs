//! The random states `lagrange bench` times: seeded, within the joint limits.

use std::f64::consts::PI;

use lagrange::Model;
use nalgebra::DVector;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// [rad/s or m/s, rad/s² or m/s², N m or N] the bound of the uniform q̇, q̈ and τ entries.
pub(crate) const RATE_BOUND: f64 = 1.0;

/// Random states, one entry per state in each vector.
pub(crate) struct States {
    /// [rad or m] configurations.
    pub(crate) q: Vec<DVector<f64>>,
    /// [rad/s or m/s] velocities.
    pub(crate) qd: Vec<DVector<f64>>,
    /// [rad/s² or m/s²] accelerations (`rnea`'s input).
    pub(crate) qdd: Vec<DVector<f64>>,
    /// [N m or N] joint forces (`aba`'s input).
    pub(crate) tau: Vec<DVector<f64>>,
}

impl States {
    /// The number of states.
    pub(crate) fn len(&self) -> usize {
        self.q.len()
    }
}

/// `count` states drawn with ChaCha8 from `seed`: each one-degree-of-freedom joint
/// uniform within its limits ([−π, π] when it has none, or infinite or inverted ones),
/// a spherical or free-flyer joint its neutral pose moved by a uniform tangent vector
/// in [−1, 1]; q̇, q̈ and τ uniform in [−[`RATE_BOUND`], [`RATE_BOUND`]].
pub(crate) fn draw(model: &Model, count: usize, seed: u64) -> States {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let neutral = lagrange::configuration::neutral(model);
    let mut states = States { q: Vec::new(), qd: Vec::new(), qdd: Vec::new(), tau: Vec::new() };
    for _ in 0..count {
        let mut tangent = DVector::zeros(model.nv());
        let mut scalar = Vec::new();
        for (k, joint) in model.joints().iter().enumerate() {
            if joint.kind.is_scalar() {
                let (lo, hi) = match joint.limits {
                    Some(l) if l.lower.is_finite() && l.upper.is_finite() && l.lower < l.upper => (l.lower, l.upper),
                    _ => (-PI, PI),
                };
                scalar.push((model.idx_q(k), rng.random_range(lo..=hi)));
            } else {
                for c in 0..joint.kind.nv() {
                    tangent[model.idx_v(k) + c] = rng.random_range(-1.0..=1.0);
                }
            }
        }
        let mut q = neutral.clone();
        lagrange::configuration::integrate(model, neutral.as_slice(), tangent.as_slice(), q.as_mut_slice());
        for (iq, value) in scalar {
            q[iq] = value;
        }
        states.q.push(q);
        states.qd.push(uniform(model.nv(), &mut rng));
        states.qdd.push(uniform(model.nv(), &mut rng));
        states.tau.push(uniform(model.nv(), &mut rng));
    }
    states
}

/// `n` entries uniform in [−[`RATE_BOUND`], [`RATE_BOUND`]].
fn uniform(n: usize, rng: &mut ChaCha8Rng) -> DVector<f64> {
    DVector::from_fn(n, |_, _| rng.random_range(-RATE_BOUND..=RATE_BOUND))
}
