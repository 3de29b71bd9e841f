//! The equality constraints of closed loops and coupled joints, solved at
//! acceleration level inside the dynamics and kept on their manifold by projection.
//!
//! A model's [`crate::Model::loops`] and [`crate::Model::couplings`] give rows
//! (`rows`): a residual e(q), the Jacobian J of the velocity rows and the drift
//! γ = J̇ q̇. [`constrained_aba`] solves the tree's dynamics with them,
//!
//! ```text
//! D q̈ = τ − C q̇ − φ + Jᵀ λ,      J q̈ + γ = 0,
//! ```
//!
//! as the tree's q̈ (ABA) plus a correction through the Delassus matrix
//! A = J D⁻¹ Jᵀ: λ = A⁺ (−γ − J q̈_tree), the minimum-norm least-squares multipliers,
//! so dependent rows (a planar loop's out-of-plane rows) are handled
//! ([`RANK_TOLERANCE`]). [`project_configuration`] and [`project_velocity`] bring a
//! state back onto e = 0 and J q̇ = 0 (the simulator does after every step), each
//! move the smallest in the kinetic-energy metric.

mod dynamics;
mod min_norm;
mod project;
mod rows;

use nalgebra::{DMatrix, DVector};

pub(crate) use dynamics::enforce;
pub use dynamics::{constrained_aba, constraint_rank};
pub use min_norm::RANK_TOLERANCE;
pub use project::{CLOSURE_TOLERANCE, ProjectionError, project_configuration, project_velocity};
pub(crate) use project::{project_configuration_holding, project_velocity_holding};
pub use rows::{constraint_drift, constraint_jacobian, constraint_residual, loop_frames};

use crate::model::Model;

/// The constraints' buffers, part of [`crate::Data`] (`data.constraints`); sizes are
/// the model's [`Model::n_constraint_rows`] `m` and `nv`.
#[derive(Clone, Debug)]
pub struct ConstraintData {
    /// [m or rad] e(q), per row ([`constraint_residual`]).
    pub residual: DVector<f64>,
    /// J(q), m × nv ([`constraint_jacobian`]).
    pub jacobian: DMatrix<f64>,
    /// [m/s² or rad/s²] γ = J̇ q̇ ([`constraint_drift`]).
    pub drift: DVector<f64>,
    /// [N or N m] λ of the last solve: per closure row the force (translation rows)
    /// or moment (rotation rows) that body A's side applies on body B's, in frame A's
    /// axes at frame B's origin; per coupling the follower's joint torque or force.
    pub multipliers: DVector<f64>,
    /// [N m or N] Jᵀ λ: the joint-space forces the constraints apply (they do no
    /// work: q̇ · Jᵀ λ = 0 on the manifold).
    pub forces: DVector<f64>,
    /// [rad/s² or m/s²] q̈ of the last [`constrained_aba`].
    pub accelerations: DVector<f64>,
    /// D with locked rows replaced by identity rows, then its Cholesky factor.
    pub(crate) mass: DMatrix<f64>,
    /// D⁻¹ Jᵀ, nv × m.
    pub(crate) minv_jt: DMatrix<f64>,
    /// A = J D⁻¹ Jᵀ, m × m.
    pub(crate) delassus: DMatrix<f64>,
    /// The right-hand side of the multipliers' equation.
    pub(crate) rhs: DVector<f64>,
    /// D⁻¹ Jᵀ λ, nv.
    pub(crate) step: DVector<f64>,
    /// A configuration being projected, nq.
    pub(crate) q: DVector<f64>,
    pub(crate) decomposition: min_norm::Decomposition,
    /// Whether the last factorisation found D positive definite.
    pub(crate) positive_definite: bool,
}

impl ConstraintData {
    /// Buffers for `model`.
    pub fn new(model: &Model) -> Self {
        let (m, nv) = (model.n_constraint_rows(), model.nv());
        Self {
            residual: DVector::zeros(m),
            jacobian: DMatrix::zeros(m, nv),
            drift: DVector::zeros(m),
            multipliers: DVector::zeros(m),
            forces: DVector::zeros(nv),
            accelerations: DVector::zeros(nv),
            mass: DMatrix::zeros(nv, nv),
            minv_jt: DMatrix::zeros(nv, m),
            delassus: DMatrix::zeros(m, m),
            rhs: DVector::zeros(m),
            step: DVector::zeros(nv),
            q: DVector::zeros(model.nq()),
            decomposition: min_norm::Decomposition::new(m),
            positive_definite: false,
        }
    }
}
