//! The constrained forward dynamics: the tree's accelerations corrected through the
//! Delassus matrix so that the equality rows' accelerations vanish.

use nalgebra::DVector;

use super::rows::{fill_drift, fill_jacobian};
use crate::data::Data;
use crate::model::Model;
use crate::{aba, crba, forward_kinematics, forward_kinematics_motion};

/// [rad/s² or m/s²] q̈ of the tree under joint forces `tau` with its loop closures and
/// couplings enforced: D q̈ = τ − C q̇ − φ + Jᵀ λ with J q̈ + γ = 0, λ the minimum-norm
/// least-squares multipliers (dependent rows dropped, [`super::RANK_TOLERANCE`]).
/// Written to `data.constraints.accelerations`, with `multipliers` (λ) and `forces`
/// (Jᵀ λ). Without constraints it is [`aba`]. Allocates nothing.
pub fn constrained_aba<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    tau: &DVector<f64>,
) -> &'a DVector<f64> {
    let mut qdd = std::mem::take(&mut data.constraints.accelerations);
    qdd.copy_from(aba(model, data, q, qd, tau));
    enforce(model, data, q, qd, &mut qdd, None);
    data.constraints.accelerations = qdd;
    &data.constraints.accelerations
}

/// Corrects the unconstrained accelerations `qdd` at (q, q̇) so that the equality rows
/// hold (`locked` coordinates stay at q̈ = 0); leaves λ and Jᵀ λ in
/// `data.constraints`, D(q) in `data.mass_matrix`.
pub(crate) fn enforce(
    model: &Model,
    data: &mut Data,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    qdd: &mut DVector<f64>,
    locked: Option<&[bool]>,
) {
    if !model.has_constraints() {
        data.constraints.multipliers.fill(0.0);
        data.constraints.forces.fill(0.0);
        return;
    }
    forward_kinematics_motion(model, data, q, qd, None);
    fill_jacobian(model, data);
    fill_drift(model, data);
    crba(model, data, q);
    factor(data, locked);
    let c = &mut data.constraints;
    // A λ = −(γ + J q̈_tree).
    c.rhs.copy_from(&c.drift);
    c.rhs.gemv(-1.0, &c.jacobian, qdd, -1.0);
    correct(data);
    qdd.axpy(1.0, &data.constraints.step, 1.0);
}

/// D⁻¹ Jᵀ and A = J D⁻¹ Jᵀ (decomposed) from `data.mass_matrix` and
/// `data.constraints.jacobian`; `locked` coordinates take no part (q̈ = 0 there).
pub(crate) fn factor(data: &mut Data, locked: Option<&[bool]>) {
    let c = &mut data.constraints;
    c.mass.copy_from(&data.mass_matrix);
    c.jacobian.transpose_to(&mut c.minv_jt);
    let n = c.mass.nrows();
    for k in (0..n).filter(|&k| locked.is_some_and(|l| l[k])) {
        c.mass.row_mut(k).fill(0.0);
        c.mass.column_mut(k).fill(0.0);
        c.mass[(k, k)] = 1.0;
        c.minv_jt.row_mut(k).fill(0.0);
    }
    let matrix = std::mem::take(&mut c.mass);
    match nalgebra::Cholesky::new(matrix) {
        Some(cholesky) => {
            cholesky.solve_mut(&mut c.minv_jt);
            c.mass = cholesky.unpack();
            c.positive_definite = true;
        }
        None => {
            c.positive_definite = false;
            // Not positive definite (a massless chain): no acceleration is defined;
            // the simulator's NaN guard reports it.
            c.minv_jt.fill(f64::NAN);
            c.mass = nalgebra::DMatrix::zeros(n, n);
        }
    }
    c.delassus.gemm(1.0, &c.jacobian, &c.minv_jt, 0.0);
    c.decomposition.decompose(&c.delassus);
}

/// λ = A⁺ r (r in `rhs`), `forces` = Jᵀ λ and `step` = D⁻¹ Jᵀ λ, after [`factor`].
pub(crate) fn correct(data: &mut Data) {
    let c = &mut data.constraints;
    c.decomposition.solve(&c.rhs, &mut c.multipliers);
    c.step.gemv(1.0, &c.minv_jt, &c.multipliers, 0.0);
    c.forces.gemv_tr(1.0, &c.jacobian, &c.multipliers, 0.0);
}

/// The number of independent equality rows at `q` (in the kinetic-energy metric,
/// [`super::RANK_TOLERANCE`]): the mechanism keeps `nv − rank` degrees of freedom.
/// `None` when D(q) is not positive definite there (impossible inertias: there is no
/// kinetic-energy metric to measure independence in).
pub fn constraint_rank(model: &Model, data: &mut Data, q: &DVector<f64>) -> Option<usize> {
    if !model.has_constraints() {
        return Some(0);
    }
    forward_kinematics(model, data, q);
    fill_jacobian(model, data);
    crba(model, data, q);
    factor(data, None);
    data.constraints.positive_definite.then(|| data.constraints.decomposition.rank())
}
