//! Joint torques for the comparisons: a scale-free choice, and the effort limits both
//! simulators apply.

use lagrange::{Data, Model, crba};
use nalgebra::DVector;

use super::CompareError;

/// [N m or N] τ_k = D_kk(q) × 1 rad/s² (or m/s²): the torque that would give joint `k`
/// alone a unit acceleration at `q` (armature included), whatever the robot's size.
pub fn unit_acceleration_torques(model: &Model, q: &DVector<f64>) -> Result<DVector<f64>, CompareError> {
    if q.len() != model.nq() {
        return Err(CompareError::Size { what: "q", got: q.len(), expected: model.nq() });
    }
    let mut data = Data::new(model);
    Ok(crba(model, &mut data, q).diagonal())
}

/// `tau` [N m or N, `nv` entries] clamped to the effort limit of each entry's joint, as Lagrange's simulator
/// applies them (rapier is given the clamped values).
pub fn saturated(model: &Model, tau: &DVector<f64>) -> Result<DVector<f64>, CompareError> {
    if tau.len() != model.nv() {
        return Err(CompareError::Size { what: "the torques", got: tau.len(), expected: model.nv() });
    }
    // The model builder accepts only finite effort limits > 0, so the clamp cannot panic.
    let clamped = tau.iter().enumerate().map(|(v, t)| model.dof_joint(v).effort_limit.map_or(*t, |l| t.clamp(-l, l)));
    Ok(DVector::from_iterator(model.nv(), clamped))
}
