//! Preallocated working memory for the algorithms.

use nalgebra::{DMatrix, DVector, Matrix6, Matrix6xX, Vector6};
use wide::f64x2;

use crate::model::Model;
use crate::spatial::{Force, Motion, SpatialInertia, Transform};

/// Every buffer the algorithms write, sized once for a [`Model`] by [`Data::new`];
/// after that no algorithm allocates.
///
/// Each field says which algorithm fills it. Per-body vectors have
/// `model.n_bodies()` entries (index 0 is the world); joint vectors have `nv` entries.
#[derive(Clone, Debug)]
pub struct Data {
    /// Pose of body `i` in its parent body: [`crate::forward_kinematics`].
    pub x_parent_body: Vec<Transform>,
    /// Pose of body `i` in the world: [`crate::forward_kinematics`].
    pub x_world_body: Vec<Transform>,
    /// Pose of every frame in the world: [`crate::update_frame_placements`].
    pub x_world_frame: Vec<Transform>,
    /// [rad/s, m/s] spatial velocity of body `i`, body frame:
    /// [`crate::forward_kinematics_motion`], [`crate::rnea`], [`crate::aba`]
    /// (world axes, about the world origin, after [`crate::coriolis_matrix`]).
    pub v: Vec<Motion>,
    /// [rad/s, m/s] spatial velocity of body `i` in world axes, about the world origin:
    /// [`crate::aba`].
    pub v_world: Vec<Motion>,
    /// [rad/s², m/s²] spatial acceleration of body `i`, body frame. Gravity-free after
    /// [`crate::forward_kinematics_motion`]; includes the fictitious base acceleration
    /// −g after [`crate::rnea`].
    pub a: Vec<Motion>,
    /// [rad/s², m/s²] spatial acceleration of body `i` in world axes, about the world
    /// origin, including the fictitious base acceleration −g: [`crate::aba`].
    pub a_world: Vec<Motion>,
    /// [N, N m] the wrench that joint `i` transmits from the parent onto body `i`,
    /// body frame: [`crate::rnea`] (the chapter's f_i, τ_i of 5.5).
    pub f: Vec<Force>,
    /// [N m or N] joint torques: [`crate::rnea`].
    pub tau: DVector<f64>,
    /// [N m or N] gravity torques φ(q): [`crate::gravity_vector`].
    pub gravity: DVector<f64>,
    /// [N m or N] bias C(q, q̇) q̇ + φ(q): [`crate::bias`].
    pub bias: DVector<f64>,
    /// [kg m², kg m, kg] joint-space mass matrix D(q), full and symmetric: [`crate::crba`].
    pub mass_matrix: DMatrix<f64>,
    /// [rad/s² or m/s²] joint accelerations: [`crate::aba`].
    pub qdd: DVector<f64>,
    /// Articulated-body inertias (6 × 6, `[angular; linear]` to `[torque; force]`, world
    /// axes about the world origin): [`crate::aba`].
    pub articulated: Vec<Matrix6<f64>>,
    /// Articulated bias forces, world axes about the world origin: [`crate::aba`].
    pub articulated_bias: Vec<Force>,
    /// ABA's `U = IA S` per body: [`crate::aba`].
    pub(crate) aba_u: Vec<Vector6<f64>>,
    /// ABA's `D = Sᵀ U` and `u = τ − Sᵀ pA` per body: [`crate::aba`].
    pub(crate) aba_d_u: Vec<(f64, f64)>,
    /// ABA's velocity-product acceleration `c = v × S q̇` per body, world axes: [`crate::aba`].
    pub(crate) aba_c: Vec<Motion>,
    /// ABA's `U = IA S`, `D⁻¹` and `u = τ − Sᵀ pA` of spherical and free-flyer joints
    /// (their first `nv` columns and entries): [`crate::aba`].
    pub(crate) aba_multi: Vec<(Matrix6<f64>, Matrix6<f64>, Vector6<f64>)>,
    /// A 6 × nv Jacobian: [`crate::frame_jacobian`], [`crate::point_jacobian`],
    /// [`crate::center_of_mass_jacobian`] write their result here.
    pub jacobian: Matrix6xX<f64>,
    /// The time derivative J̇ of a frame's Jacobian (6 × nv, rows as `jacobian` in world
    /// axes): [`crate::frame_jacobian_time_variation`].
    pub jacobian_dot: Matrix6xX<f64>,
    /// Motion-subspace columns in world axes (about the world origin), one per velocity
    /// coordinate: [`crate::crba`], [`crate::aba`], [`crate::christoffel_symbols`], [`crate::coriolis_matrix`].
    pub s_world: Vec<Motion>,
    /// [N m s, N s] the momentum Iᶜ S of each velocity coordinate's column moving its
    /// body's subtree, world axes, stored `[torque; force]` in three lane pairs (a
    /// motion's `[angular; linear]` order, so that S · Iᶜ S is three two-lane products):
    /// [`crate::crba`].
    pub(crate) composite_force: Vec<[f64x2; 3]>,
    /// Per body, (sin, cos) of its joint angle (revolute joints; others unused), for a
    /// placement pass that takes the sines two at a time.
    pub(crate) sin_cos: Vec<(f64, f64)>,
    /// Composite inertias of the subtrees in world axes (about the world origin):
    /// [`crate::crba`], [`crate::christoffel_symbols`], [`crate::coriolis_matrix`].
    pub composite_world: Vec<SpatialInertia>,
    /// Rates Ṡ = v × S of the world-axis motion-subspace columns: [`crate::coriolis_matrix`].
    pub s_dot_world: Vec<Motion>,
    /// Subtree sums of the body-level Coriolis factors B(I, v), world axes: [`crate::coriolis_matrix`].
    pub(crate) coriolis_composite: Vec<crate::algorithms::CoriolisFactor>,
    /// Christoffel symbols, `nv³` entries; read with [`Data::christoffel`]: [`crate::christoffel_symbols`].
    pub christoffel: Vec<f64>,
    /// [N m s/rad] the Christoffel-consistent Coriolis matrix C(q, q̇) of (5.24):
    /// [`crate::coriolis_matrix`].
    pub coriolis: DMatrix<f64>,
    /// The centroidal momentum matrix A_g (6 × nv; rows: linear momentum \[kg m/s\], then
    /// angular momentum about the centre of mass [kg m²/s], world axes), so that
    /// `h_g = A_g q̇`: [`crate::centroidal_map`].
    pub centroidal_map: Matrix6xX<f64>,
    /// A task's Jacobian, Λ, μ, p and the chapter's D_X, C_X, φ_X:
    /// [`crate::operational_space`].
    pub operational_space: crate::OperationalSpace,
    /// The loop closures' and couplings' rows, multipliers and solver buffers
    /// ([`crate::constraint`]).
    pub constraints: crate::constraint::ConstraintData,
}

impl Data {
    /// Working memory for `model`.
    pub fn new(model: &Model) -> Self {
        let nb = model.n_bodies();
        let nv = model.nv();
        Self {
            x_parent_body: vec![Transform::identity(); nb],
            x_world_body: vec![Transform::identity(); nb],
            x_world_frame: vec![Transform::identity(); model.frames().len()],
            v: vec![Motion::zero(); nb],
            v_world: vec![Motion::zero(); nb],
            a: vec![Motion::zero(); nb],
            a_world: vec![Motion::zero(); nb],
            f: vec![Force::zero(); nb],
            tau: DVector::zeros(nv),
            gravity: DVector::zeros(nv),
            bias: DVector::zeros(nv),
            mass_matrix: DMatrix::zeros(nv, nv),
            qdd: DVector::zeros(nv),
            articulated: vec![Matrix6::zeros(); nb],
            articulated_bias: vec![Force::zero(); nb],
            aba_u: vec![Vector6::zeros(); nb],
            aba_d_u: vec![(0.0, 0.0); nb],
            aba_c: vec![Motion::zero(); nb],
            aba_multi: vec![(Matrix6::zeros(), Matrix6::zeros(), Vector6::zeros()); nb],
            jacobian: Matrix6xX::zeros(nv),
            jacobian_dot: Matrix6xX::zeros(nv),
            s_world: vec![Motion::zero(); nv],
            composite_force: vec![[f64x2::ZERO; 3]; nv],
            sin_cos: vec![(0.0, 1.0); model.n_bodies()],
            composite_world: vec![SpatialInertia::zero(); nb],
            s_dot_world: vec![Motion::zero(); nv],
            coriolis_composite: vec![Default::default(); nb],
            christoffel: vec![0.0; nv * nv * nv],
            coriolis: DMatrix::zeros(nv, nv),
            centroidal_map: Matrix6xX::zeros(nv),
            operational_space: crate::OperationalSpace::new(nv),
            constraints: crate::constraint::ConstraintData::new(model),
        }
    }

    /// The chapter's Christoffel symbol c_ijk of (5.22) (0-based indices):
    /// the coefficient of q̇_i q̇_j in equation k.
    pub fn christoffel(&self, i: usize, j: usize, k: usize) -> f64 {
        let n = self.tau.len();
        self.christoffel[(k * n + i) * n + j]
    }
}
