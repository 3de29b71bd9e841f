//! Joint torques for the comparisons: a scale-free choice, and the effort limits both
//! simulators apply.

use lagrange::{Data, Model, crba};
use nalgebra::DVector;

use super::CompareError;

/// [N m or N] τ_k = D_kk(q) × 1 rad/s² (or m/s²): the torque that would give joint `k`
/// alone a unit acceleration at `q` (armature included), whatever the robot's size.
pub fn unit_acceleration_torques(model: &Model, q: &DVector<f64>) -> Result<DVector<f64>, CompareError> {
    if q.len() != model.nv() {
        return Err(CompareError::Size { what: "q", got: q.len(), expected: model.nv() });
    }
    let mut data = Data::new(model);
    Ok(crba(model, &mut data, q).diagonal())
}

/// `tau` [N m or N] clamped to the joints' effort limits, as Lagrange's simulator
/// applies them (rapier is given the clamped values). A limit that is not a positive
/// number (negative, zero, NaN) is an error naming the joint, never a panic.
pub fn saturated(model: &Model, tau: &DVector<f64>) -> Result<DVector<f64>, CompareError> {
    if tau.len() != model.nv() {
        return Err(CompareError::Size { what: "the torques", got: tau.len(), expected: model.nv() });
    }
    let clamped: Result<Vec<f64>, CompareError> = tau
        .iter()
        .zip(model.joints())
        .map(|(&t, j)| {
            clamp_to_effort(t, j.effort_limit).ok_or_else(|| CompareError::EffortLimit {
                joint: j.name.clone(),
                limit: j.effort_limit.unwrap_or(f64::NAN),
            })
        })
        .collect();
    Ok(DVector::from_vec(clamped?))
}

/// `tau` clamped to ±`limit` [N m or N] (unchanged without a limit); `None` when the
/// limit is not a positive number (`f64::clamp` would panic on it).
fn clamp_to_effort(tau: f64, limit: Option<f64>) -> Option<f64> {
    match limit {
        None => Some(tau),
        Some(l) if l > 0.0 => Some(tau.clamp(-l, l)),
        Some(_) => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn effort_limits_clamp_and_bad_ones_are_refused_not_panics() {
        assert_eq!(clamp_to_effort(5.0, None), Some(5.0));
        assert_eq!(clamp_to_effort(5.0, Some(2.0)), Some(2.0));
        assert_eq!(clamp_to_effort(-5.0, Some(2.0)), Some(-2.0));
        assert_eq!(clamp_to_effort(1.0, Some(f64::INFINITY)), Some(1.0));
        for bad in [-1.0, 0.0, -0.0, f64::NAN, f64::NEG_INFINITY] {
            assert_eq!(clamp_to_effort(1.0, Some(bad)), None, "{bad}");
        }
    }
}
