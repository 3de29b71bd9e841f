//! q̈ side by side: Lagrange's ABA against rapier's `generalized_acceleration`, at rest
//! and in motion.
//!
//! Rapier's acceleration is read after one step with a single substep, so it belongs
//! to the state the step started from. At rest (q̇ = 0) its semi-implicit velocity
//! terms vanish and it is D(q)⁻¹ (τ − φ(q)) up to `f32` round-off; in motion its mass
//! matrix carries `dt` times the derivative of the gyroscopic and Coriolis forces, so
//! the difference shrinks with the step.
//!
//! With loop closures or couplings our side is [`lagrange::constrained_aba`] and
//! rapier's is Δq̇/dt over the step ([`rapier_acceleration`]): rapier closes the loops
//! with impulse joints solved after the multibody's `generalized_acceleration`, by
//! [`crate::LOOP_PGS_ITERATIONS`] + [`crate::LOOP_RELAX_ITERATIONS`] Gauss–Seidel
//! iterations per substep. In motion, that Δq̇/dt is of rapier's *second* step from
//! the state (compared with ours at the state rapier reached after its first): its
//! velocity solve keeps J(q) q̇ = 0 with the Jacobian of the step's start, so a step
//! from a state where J q̇ = 0 already holds leaves out the drift γ = J̇ q̇ (8 % of q̈ on
//! the four-bar at |q̇| ≤ 1 rad/s, whatever the step), while each later step sees γ
//! through the change of J since the last.

use nalgebra::DVector;
use serde::Serialize;

use super::{CompareError, Dynamics, QDD_AT_REST_TOLERANCE, qdd_in_motion_tolerance};
use crate::{RapierOptions, RapierRobot};

/// The relative difference used throughout: `|q̈_rapier − q̈_ours|∞ / max(1, |q̈_ours|∞)`.
pub fn relative_error(rapier: &DVector<f64>, ours: &DVector<f64>) -> f64 {
    (rapier - ours).amax() / ours.amax().max(1.0)
}

/// The largest difference over a set of states at one step.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct AccelerationCheck {
    /// \[s\] rapier's step (one substep).
    pub dt: f64,
    /// How many states (pose and torque pairs) were compared.
    pub states: usize,
    /// The largest [`relative_error`] over them.
    pub max_rel_error: f64,
    /// The largest `max_rel_error` that passes at this step ([`QDD_AT_REST_TOLERANCE`]
    /// at rest, [`qdd_in_motion_tolerance`] in motion).
    pub tolerance: f64,
    /// Whether `max_rel_error` is within `tolerance` (a NaN is not).
    pub passed: bool,
    /// [rad or m] the pose where it occurred.
    pub worst_q: Vec<f64>,
    /// [rad/s or m/s] the velocity there.
    pub worst_qd: Vec<f64>,
    /// [N m or N] the torques there.
    pub worst_tau: Vec<f64>,
}

/// q̈ at rest at every pose of `poses` under each torque vector of `torques`
/// [N m or N], rapier's twin of `dynamics.model()` stepping `dt` \[s\]; judged by
/// [`QDD_AT_REST_TOLERANCE`].
pub fn qdd_at_rest(
    dynamics: &mut dyn Dynamics,
    poses: &[DVector<f64>],
    torques: &[DVector<f64>],
    dt: f64,
) -> Result<AccelerationCheck, CompareError> {
    let rest = DVector::zeros(dynamics.model().nv());
    let states: Vec<_> = poses.iter().map(|q| (q.clone(), rest.clone())).collect();
    check(dynamics, &states, torques, dt, QDD_AT_REST_TOLERANCE)
}

/// q̈ in motion at every state of `states` (zero torque) for each step of `dts` \[s\];
/// judged by [`qdd_in_motion_tolerance`] of each step.
pub fn qdd_in_motion(
    dynamics: &mut dyn Dynamics,
    states: &[(DVector<f64>, DVector<f64>)],
    dts: &[f64],
) -> Result<Vec<AccelerationCheck>, CompareError> {
    let zero = [DVector::zeros(dynamics.model().nv())];
    dts.iter().map(|&dt| check(dynamics, states, &zero, dt, qdd_in_motion_tolerance(dt))).collect()
}

/// [rad/s² or m/s²] rapier's q̈ over its last step: its `generalized_acceleration`
/// (the tree's, exact for the state the step began at with one substep) or, with loop
/// closures or couplings, which rapier solves after it as impulse joints and DoF
/// couplings, Δq̇/dt over the step ([`RapierRobot::velocity_change_rate`]).
pub fn rapier_acceleration(robot: &RapierRobot) -> DVector<f64> {
    if robot.has_constraints() { robot.velocity_change_rate() } else { robot.generalized_acceleration() }
}

fn check(
    dynamics: &mut dyn Dynamics,
    states: &[(DVector<f64>, DVector<f64>)],
    torques: &[DVector<f64>],
    dt: f64,
    tolerance: f64,
) -> Result<AccelerationCheck, CompareError> {
    let n = dynamics.model().nv();
    let mut robot = RapierRobot::new(dynamics.model(), RapierOptions::single_substep(dt))?;
    let mut result = AccelerationCheck {
        dt,
        states: 0,
        max_rel_error: 0.0,
        tolerance,
        passed: false,
        worst_q: vec![0.0; n],
        worst_qd: vec![0.0; n],
        worst_tau: vec![0.0; n],
    };
    for tau in torques {
        for (q, qd) in states {
            let nq = dynamics.model().nq();
            for (what, v, n) in [("q", q, nq), ("qd", qd, n), ("tau", tau, n)] {
                if v.len() != n {
                    return Err(CompareError::Size { what, got: v.len(), expected: n });
                }
            }
            robot.set_state(q, qd)?;
            robot.set_torques(tau)?;
            let ours = if robot.has_constraints() && qd.iter().any(|v| *v != 0.0) {
                // Rapier's first step from a state with J q̇ = 0 keeps J(q) q̇ = 0 and so
                // misses the drift γ = J̇ q̇; from its second step on the change of J
                // between steps carries it. Compare that step, at rapier's state.
                robot.step()?;
                let (q1, qd1) = (robot.q(), robot.qd());
                dynamics.acceleration(&q1, &qd1, tau)
            } else {
                dynamics.acceleration(q, qd, tau)
            };
            robot.step()?;
            let error = relative_error(&rapier_acceleration(&robot), &ours);
            result.states += 1;
            // A NaN is the worst of all.
            if !result.max_rel_error.is_nan() && (error.is_nan() || error > result.max_rel_error) {
                result.max_rel_error = error;
                result.worst_q = q.iter().copied().collect();
                result.worst_qd = qd.iter().copied().collect();
                result.worst_tau = tau.iter().copied().collect();
            }
        }
    }
    result.passed = result.max_rel_error <= tolerance;
    Ok(result)
}
