//! Where each quantity sits in the integrated state and in its rate, and how a state
//! moves by a rate: the configuration on its manifold, the rest in a vector space.
//!
//! The state is `x = [q (nq), q̇ (nv), i (nv), ledger]`; a rate or a displacement is a
//! tangent vector `[v (nv), q̈ (nv), di/dt (nv), ledger rates]`. The two differ only in
//! the configuration block, which [`crate::configuration`] moves.

use nalgebra::DVector;

use super::rhs::LEDGER;
use crate::model::Model;

/// Offsets of the blocks in the state and in the tangent vectors.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Layout {
    /// Configuration coordinates.
    pub nq: usize,
    /// Velocity coordinates.
    pub nv: usize,
}

impl Layout {
    pub fn new(model: &Model) -> Self {
        Self { nq: model.nq(), nv: model.nv() }
    }

    /// Length of the state.
    pub fn state_len(&self) -> usize {
        self.nq + 2 * self.nv + LEDGER
    }

    /// Length of a tangent vector (rate or displacement).
    pub fn tangent_len(&self) -> usize {
        3 * self.nv + LEDGER
    }

    /// Index in the state of velocity `k`.
    pub fn qd(&self, k: usize) -> usize {
        self.nq + k
    }

    /// Index in the state of motor current `k`.
    pub fn current(&self, k: usize) -> usize {
        self.nq + self.nv + k
    }

    /// Index in the state of ledger entry `j`.
    pub fn ledger(&self, j: usize) -> usize {
        self.nq + 2 * self.nv + j
    }

    /// `out = x ⊕ d`: the configuration moved along the exponential map by `d`'s first
    /// `nv` entries, everything else added.
    pub fn advance(&self, model: &Model, x: &DVector<f64>, d: &DVector<f64>, out: &mut DVector<f64>) {
        let (nq, nv) = (self.nq, self.nv);
        crate::configuration::integrate(model, &x.as_slice()[..nq], &d.as_slice()[..nv], &mut out.as_mut_slice()[..nq]);
        for m in 0..2 * nv + LEDGER {
            out[nq + m] = x[nq + m] + d[nv + m];
        }
    }
}
