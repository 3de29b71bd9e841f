//! The dynamics in Cartesian (operational) space, chapter 5.3.
//!
//! A task is a set of rows of a frame's Jacobian J (world axes: rows 0–2 the linear
//! velocity of the frame's origin, 3–5 the angular velocity — Pinocchio's
//! `LOCAL_WORLD_ALIGNED`), so Ẋ = J q̇ and Ẍ = J q̈ + J̇ q̇. A generalized force F on
//! the task (force [N] at the frame's origin, moment [N m], world axes) enters the
//! joints as τ = Jᵀ F (5.44), and the joint-space dynamics D q̈ + C q̇ + φ = τ become
//! (Khatib, "A unified approach for motion and force control of robot manipulators:
//! the operational space formulation", IEEE J. Robot. Autom. 3(1), 1987)
//!
//! Λ Ẍ + μ + p = F, Λ = (J D⁻¹ Jᵀ)⁻¹, μ = Λ J D⁻¹ C q̇ − Λ J̇ q̇, p = Λ J D⁻¹ φ,
//!
//! for any task with fewer rows than joints (redundant arms), the motion of the
//! joints that does not move the task being free. For a square, invertible J this is
//! the chapter's (5.46)–(5.47), D_X Ẍ + C_X Ẋ + φ_X = F with D_X = J⁻ᵀ D J⁻¹,
//! φ_X = J⁻ᵀ φ and, as erratum 4 corrects the printed C_X (its J̇ term lacks D),
//! C_X = J⁻ᵀ C J⁻¹ − D_X J̇ J⁻¹; then Λ = D_X, p = φ_X and μ = C_X Ẋ.
//!
//! D is [`crate::crba`]'s (armatures included), C [`crate::coriolis_matrix`]'s and φ
//! [`crate::gravity_vector`]'s. Storage is fixed-size (six task rows at most), sized
//! at [`crate::Data::new`]: nothing allocates.

use nalgebra::{Cholesky, DMatrix, DVector, Dyn, Matrix6, Matrix6xX, MatrixView, OMatrix, U1, U6, Vector6};

use super::coriolis::coriolis_matrix;
use super::crba::crba;
use super::jacobian::frame_jacobian;
use super::jacobian_derivative::frame_jacobian_time_variation;
use super::kinematics::Expressed;
use super::rnea::gravity_vector;
use crate::data::Data;
use crate::model::Model;

/// The largest condition number of a task Jacobian [`operational_space`] accepts by
/// default: beyond it Λ⁻¹ = J D⁻¹ Jᵀ (condition ≈ κ(J)² κ(D)) has no correct digit left.
pub const DEFAULT_MAX_CONDITION: f64 = 1e8;

/// An m × m or m × n task-space matrix: a view of the fixed six-row storage.
pub type TaskMatrix<'a> = MatrixView<'a, f64, Dyn, Dyn, U1, U6>;
/// An m-vector of task-space quantities: a view of the fixed six-row storage.
pub type TaskVector<'a> = MatrixView<'a, f64, Dyn, U1, U1, U6>;

/// A task: some rows of frame `frame`'s Jacobian (0–2 the linear velocity of its
/// origin along world x, y, z; 3–5 the angular velocity about them).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Task {
    /// The frame (an index of [`Model::frames`]).
    pub frame: usize,
    /// The largest condition number of the task Jacobian accepted
    /// ([`DEFAULT_MAX_CONDITION`] unless set).
    pub max_condition: f64,
    rows: [usize; 6],
    n_rows: usize,
}

impl Task {
    /// The rows `rows` of frame `frame`'s Jacobian, in that order: each in 0–5, none twice.
    pub fn new(frame: usize, rows: &[usize]) -> Result<Task, OperationalSpaceError> {
        if rows.is_empty() {
            return Err(OperationalSpaceError::NoRows);
        }
        let mut stored = [0; 6];
        for (k, &row) in rows.iter().enumerate() {
            if row > 5 {
                return Err(OperationalSpaceError::RowOutOfRange { row });
            }
            if rows[..k].contains(&row) {
                return Err(OperationalSpaceError::RepeatedRow { row });
            }
            stored[k] = row;
        }
        Ok(Task { frame, max_condition: DEFAULT_MAX_CONDITION, rows: stored, n_rows: rows.len() })
    }

    /// All six rows: the frame's position and orientation.
    pub fn full(frame: usize) -> Task {
        Task { frame, max_condition: DEFAULT_MAX_CONDITION, rows: [0, 1, 2, 3, 4, 5], n_rows: 6 }
    }

    /// Rows 0–2: the position of the frame's origin.
    pub fn position(frame: usize) -> Task {
        Task { n_rows: 3, ..Task::full(frame) }
    }

    /// Rows 3–5: the orientation of the frame.
    pub fn orientation(frame: usize) -> Task {
        Task { rows: [3, 4, 5, 0, 0, 0], n_rows: 3, ..Task::full(frame) }
    }

    /// The same task with another largest accepted condition number.
    pub fn with_max_condition(self, max_condition: f64) -> Task {
        Task { max_condition, ..self }
    }

    /// The Jacobian rows of the task, in its order.
    pub fn rows(&self) -> &[usize] {
        &self.rows[..self.n_rows]
    }
}

/// Why [`operational_space`] (or [`Task::new`]) refused.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum OperationalSpaceError {
    /// A task needs a row.
    #[error("a task needs at least one Jacobian row (0–5)")]
    NoRows,
    /// A row index beyond 5.
    #[error(
        "Jacobian row {row} is out of range: the rows are 0–5 (0–2 the linear velocity x, y, z of the frame's origin, 3–5 the angular velocity, world axes)"
    )]
    RowOutOfRange {
        /// The row asked for.
        row: usize,
    },
    /// A row listed twice.
    #[error("Jacobian row {row} is listed twice")]
    RepeatedRow {
        /// The row.
        row: usize,
    },
    /// The task's frame is not one of the model's.
    #[error("frame index {frame} is out of range: the model has {frames} frames")]
    UnknownFrame {
        /// The index given.
        frame: usize,
        /// How many frames the model has.
        frames: usize,
    },
    /// More task rows than degrees of freedom: J D⁻¹ Jᵀ cannot be inverted.
    #[error("the task has {rows} rows but the robot only {dof} degrees of freedom; choose at most {dof} rows")]
    TooManyRows {
        /// The task's rows.
        rows: usize,
        /// The model's nv.
        dof: usize,
    },
    /// The task Jacobian is (nearly) singular at this configuration: its condition
    /// number exceeds the task's largest, or J D⁻¹ Jᵀ is not positive definite in
    /// floating point.
    #[error(
        "the task Jacobian is singular at this pose: its condition number is {condition:.3e} (the largest accepted is {max_condition:.3e})"
    )]
    Singular {
        /// σ_max / σ_min of the task Jacobian (infinite when a singular value is 0).
        condition: f64,
        /// The largest accepted.
        max_condition: f64,
    },
    /// D(q) is not positive definite (a chain without mass).
    #[error("the mass matrix D(q) is not positive definite (a moving chain without mass or inertia)")]
    MassMatrixNotPositiveDefinite,
}

/// The task-space dynamics of the last [`operational_space`] call; `Data::operational_space`.
/// With m task rows and n = nv, every accessor gives the m-row (and m-column) view.
#[derive(Clone, Debug)]
pub struct OperationalSpace {
    n_rows: usize,
    condition_number: f64,
    /// Task rows of J and J̇; rows beyond `n_rows` are zero.
    jacobian: Matrix6xX<f64>,
    jacobian_dot: Matrix6xX<f64>,
    lambda: Matrix6<f64>,
    mu: Vector6<f64>,
    p: Vector6<f64>,
    d_x: Matrix6<f64>,
    c_x: Matrix6<f64>,
    phi_x: Vector6<f64>,
    /// Cholesky factor of D, then D⁻¹ Jᵀ, D⁻¹ C q̇ and D⁻¹ φ.
    mass_factor: DMatrix<f64>,
    minv_jt: OMatrix<f64, Dyn, U6>,
    minv_coriolis: DVector<f64>,
    minv_gravity: DVector<f64>,
    /// The Jacobian reduced to an m × m lower-triangular block, and a Householder vector.
    reduced: Matrix6xX<f64>,
    householder: DVector<f64>,
}

impl OperationalSpace {
    /// Buffers for a model with `nv` degrees of freedom.
    pub(crate) fn new(nv: usize) -> Self {
        Self {
            n_rows: 0,
            condition_number: f64::NAN,
            jacobian: Matrix6xX::zeros(nv),
            jacobian_dot: Matrix6xX::zeros(nv),
            lambda: Matrix6::zeros(),
            mu: Vector6::zeros(),
            p: Vector6::zeros(),
            d_x: Matrix6::zeros(),
            c_x: Matrix6::zeros(),
            phi_x: Vector6::zeros(),
            mass_factor: DMatrix::zeros(nv, nv),
            minv_jt: OMatrix::<f64, Dyn, U6>::zeros(nv),
            minv_coriolis: DVector::zeros(nv),
            minv_gravity: DVector::zeros(nv),
            reduced: Matrix6xX::zeros(nv),
            householder: DVector::zeros(nv),
        }
    }

    /// m, the task's rows.
    pub fn rows(&self) -> usize {
        self.n_rows
    }

    /// σ_max / σ_min of the task Jacobian (∞ when it loses rank).
    pub fn condition_number(&self) -> f64 {
        self.condition_number
    }

    /// The task Jacobian J, m × n [m/s or rad/s per unit q̇].
    pub fn jacobian(&self) -> TaskMatrix<'_> {
        self.jacobian.rows(0, self.n_rows)
    }

    /// Its time derivative J̇(q, q̇), m × n.
    pub fn jacobian_dot(&self) -> TaskMatrix<'_> {
        self.jacobian_dot.rows(0, self.n_rows)
    }

    /// Λ = (J D⁻¹ Jᵀ)⁻¹, m × m, the task-space inertia [kg; kg m² for angular rows].
    pub fn lambda(&self) -> TaskMatrix<'_> {
        self.lambda.view((0, 0), (self.n_rows, self.n_rows))
    }

    /// μ = Λ J D⁻¹ C q̇ − Λ J̇ q̇ [N; N m], the centrifugal and Coriolis forces on the task.
    pub fn mu(&self) -> TaskVector<'_> {
        self.mu.rows(0, self.n_rows)
    }

    /// p = Λ J D⁻¹ φ [N; N m], the gravity forces on the task.
    pub fn p(&self) -> TaskVector<'_> {
        self.p.rows(0, self.n_rows)
    }

    /// Whether J is square (m = n), so that the chapter's D_X, C_X, φ_X exist.
    pub fn is_square(&self) -> bool {
        self.n_rows == self.jacobian.ncols()
    }

    /// D_X = J⁻ᵀ D J⁻¹ (5.46), m × m, when J is square.
    pub fn d_x(&self) -> Option<TaskMatrix<'_>> {
        self.is_square().then(|| self.d_x.view((0, 0), (self.n_rows, self.n_rows)))
    }

    /// C_X = J⁻ᵀ C J⁻¹ − D_X J̇ J⁻¹ (5.46 with erratum 4), m × m, when J is square.
    pub fn c_x(&self) -> Option<TaskMatrix<'_>> {
        self.is_square().then(|| self.c_x.view((0, 0), (self.n_rows, self.n_rows)))
    }

    /// φ_X = J⁻ᵀ φ (5.46) [N; N m], when J is square.
    pub fn phi_x(&self) -> Option<TaskVector<'_>> {
        self.is_square().then(|| self.phi_x.rows(0, self.n_rows))
    }
}

/// The task-space dynamics of `task` at (q, q̇), written to `data.operational_space`:
/// J, J̇, the condition number, Λ, μ, p and, for a square J, D_X, C_X, φ_X. Refuses a
/// task with more rows than nv, a Jacobian whose condition number exceeds
/// `task.max_condition` (the number is in the error) and a D(q) that is not positive
/// definite. Runs [`frame_jacobian`], [`frame_jacobian_time_variation`], [`crba`],
/// [`coriolis_matrix`] and [`gravity_vector`]; allocates nothing (except to restore
/// its buffer when D is not positive definite).
pub fn operational_space<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    task: &Task,
) -> Result<&'a OperationalSpace, OperationalSpaceError> {
    let (m, n) = (task.n_rows, model.nv());
    if task.frame >= model.frames().len() {
        return Err(OperationalSpaceError::UnknownFrame { frame: task.frame, frames: model.frames().len() });
    }
    if m > n {
        return Err(OperationalSpaceError::TooManyRows { rows: m, dof: n });
    }
    frame_jacobian(model, data, q, task.frame, Expressed::World);
    frame_jacobian_time_variation(model, data, q, qd, task.frame);
    let os = &mut data.operational_space;
    os.n_rows = m;
    os.jacobian.fill(0.0);
    os.jacobian_dot.fill(0.0);
    for (k, &row) in task.rows().iter().enumerate() {
        os.jacobian.row_mut(k).copy_from(&data.jacobian.row(row));
        os.jacobian_dot.row_mut(k).copy_from(&data.jacobian_dot.row(row));
    }
    os.condition_number = condition_number(os);
    // A NaN condition number (a NaN in q) is refused too.
    let accepted = os.condition_number <= task.max_condition;
    if !accepted {
        return Err(OperationalSpaceError::Singular {
            condition: os.condition_number,
            max_condition: task.max_condition,
        });
    }
    crba(model, data, q);
    coriolis_matrix(model, data, q, qd);
    gravity_vector(model, data, q);
    khatib(data, qd, task)?;
    if m == n {
        chapter(data);
    }
    Ok(&data.operational_space)
}

/// Λ, μ and p from D, C and φ in `data` and the task rows of `data.operational_space`.
fn khatib(data: &mut Data, qd: &DVector<f64>, task: &Task) -> Result<(), OperationalSpaceError> {
    let os = &mut data.operational_space;
    os.mass_factor.copy_from(&data.mass_matrix);
    os.jacobian.transpose_to(&mut os.minv_jt);
    os.minv_coriolis.gemv(1.0, &data.coriolis, qd, 0.0);
    os.minv_gravity.copy_from(&data.gravity);
    let n = qd.len();
    let Some(cholesky) = Cholesky::new(std::mem::take(&mut os.mass_factor)) else {
        os.mass_factor = DMatrix::zeros(n, n);
        return Err(OperationalSpaceError::MassMatrixNotPositiveDefinite);
    };
    cholesky.solve_mut(&mut os.minv_jt);
    cholesky.solve_mut(&mut os.minv_coriolis);
    cholesky.solve_mut(&mut os.minv_gravity);
    os.mass_factor = cholesky.unpack();
    // Λ⁻¹ = J D⁻¹ Jᵀ (entry by entry: a 6 × n by n × 6 product would allocate a
    // packing buffer); the identity on the unused rows keeps the 6 × 6 block invertible.
    let mut lambda_inv = Matrix6::from_fn(|r, c| os.jacobian.row(r).tr_dot(&os.minv_jt.column(c)));
    for k in os.n_rows..6 {
        lambda_inv[(k, k)] = 1.0;
    }
    let singular =
        OperationalSpaceError::Singular { condition: os.condition_number, max_condition: task.max_condition };
    let mut lambda = lambda_inv.cholesky().ok_or(singular)?.inverse();
    for k in os.n_rows..6 {
        lambda[(k, k)] = 0.0;
    }
    let drift: Vector6<f64> = &os.jacobian_dot * qd;
    let coriolis: Vector6<f64> = &os.jacobian * &os.minv_coriolis;
    let gravity: Vector6<f64> = &os.jacobian * &os.minv_gravity;
    os.lambda = lambda;
    os.mu = lambda * (coriolis - drift);
    os.p = lambda * gravity;
    Ok(())
}

/// The chapter's D_X, C_X (erratum 4) and φ_X for a square task Jacobian, from D, C
/// and φ in `data`. Each n × n matrix sits in the top-left block of a 6 × 6 one, J
/// padded with the identity so that its inverse is J⁻¹ padded the same way.
fn chapter(data: &mut Data) {
    let os = &mut data.operational_space;
    let n = os.n_rows;
    let padded = |top_left: &DMatrix<f64>| {
        let mut m = Matrix6::zeros();
        m.view_mut((0, 0), (n, n)).copy_from(top_left);
        m
    };
    let (mut j, mut j_dot) = (Matrix6::identity(), Matrix6::zeros());
    j.view_mut((0, 0), (n, n)).copy_from(&os.jacobian.rows(0, n));
    j_dot.view_mut((0, 0), (n, n)).copy_from(&os.jacobian_dot.rows(0, n));
    // The condition number was checked: J is invertible.
    let j_inv = j.try_inverse().unwrap_or(Matrix6::from_element(f64::NAN));
    let mut phi = Vector6::zeros();
    phi.rows_mut(0, n).copy_from(&data.gravity);
    os.d_x = j_inv.transpose() * padded(&data.mass_matrix) * j_inv;
    os.c_x = j_inv.transpose() * padded(&data.coriolis) * j_inv - os.d_x * j_dot * j_inv;
    os.phi_x = j_inv.transpose() * phi;
}

/// σ_max / σ_min of the m × n task Jacobian (m ≤ n). Householder reflections applied
/// from the right (orthogonal, so the singular values stay) reduce it to a lower-
/// triangular m × m block, whose fixed-size SVD gives them accurately even when
/// J Jᵀ would have lost the small ones.
fn condition_number(os: &mut OperationalSpace) -> f64 {
    let (m, n) = (os.n_rows, os.jacobian.ncols());
    let (w, v) = (&mut os.reduced, &mut os.householder);
    w.copy_from(&os.jacobian);
    for k in 0..m {
        let norm = w.row(k).columns_range(k..).norm();
        if norm == 0.0 {
            continue;
        }
        // v = (row k from column k on) − α e_k, reflecting that row onto α e_k.
        let alpha = if w[(k, k)] > 0.0 { -norm } else { norm };
        v.fill(0.0);
        for c in k..n {
            v[c] = w[(k, c)];
        }
        v[k] -= alpha;
        let scale = 2.0 / v.norm_squared();
        for r in k..m {
            let s = scale * (k..n).map(|c| w[(r, c)] * v[c]).sum::<f64>();
            for c in k..n {
                w[(r, c)] -= s * v[c];
            }
        }
    }
    let mut lower = Matrix6::zeros();
    lower.view_mut((0, 0), (m, m)).copy_from(&w.view((0, 0), (m, m)));
    let mut sigma: [f64; 6] = lower.singular_values().into();
    sigma.sort_by(|a, b| b.total_cmp(a));
    if sigma[m - 1] == 0.0 { f64::INFINITY } else { sigma[0] / sigma[m - 1] }
}
