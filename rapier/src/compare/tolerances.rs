//! The fixed tolerances a comparison is judged by (not options: a run cannot choose
//! them), with the measurements behind each.

use serde::Serialize;

/// The largest `qdd_max_rel_error_at_rest` that passes: rapier's `f32` round-off, 1e-7
/// to 5e-5 on well-conditioned models and 3e-4 on the worst-conditioned sample (a
/// negative I_xx), with a margin of 3.
pub const QDD_AT_REST_TOLERANCE: f64 = 1e-3;

/// The smallest fitted convergence order of rapier's trajectories that passes: the
/// scheme is first order; light, fast arms whose coarse steps are outside the
/// asymptotic range fit 0.82–0.84.
pub const MIN_CONVERGENCE_ORDER: f64 = 0.8;

/// \[1/s\] the part of [`qdd_in_motion_tolerance`] proportional to the step: rapier's
/// semi-implicit Coriolis and gyroscopic terms change its q̈ in motion by up to 2.5 × dt
/// relative (|q̇| ≤ 1 rad/s or m/s, dt = 1e-2 … 1e-4 s: 0.12 × dt on the SCARA, 1.1 on
/// the Puma 560, 1.9 on the UR5, 2.5 on the SolidWorks arm; nothing beyond round-off
/// where the velocity terms vanish) and by 4.6 × dt on the ill-conditioned sample (a
/// negative I_xx); 10 is 4 times the first and 2.2 times the second.
pub const QDD_IN_MOTION_PER_SECOND: f64 = 10.0;

/// The part of [`qdd_in_motion_tolerance`] that does not shrink with the step: rapier's
/// `f32` round-off, as at rest ([`QDD_AT_REST_TOLERANCE`]); measured at dt = 1e-5 s:
/// 2.5e-7 to 3.8e-5, 2.3e-4 on the ill-conditioned sample.
pub const QDD_IN_MOTION_FLOOR: f64 = QDD_AT_REST_TOLERANCE;

/// The largest ratio of rapier's trajectory error (one substep per step) to Lagrange's
/// semi-implicit Euler error, both at the smallest step against the same reference.
/// The two are the same first-order scheme (rapier's semi-implicit velocity terms
/// change only the error constant), so their errors are of the same size: measured
/// 0.20 to 1.69 at 1/7680 s (0.72 to 1.53 at 1/960 s), hence 3, a margin of 1.8. A
/// wrong velocity term on our side leaves rapier's error at the size of that term
/// rather than of the step (10 % extra Coriolis on the Puma 560: a ratio of 392).
pub const MAX_TRAJECTORY_ERROR_RATIO: f64 = 3.0;

/// The largest relative q̈ difference in motion that passes at rapier's step `dt` \[s\]:
/// [`QDD_IN_MOTION_PER_SECOND`] × dt + [`QDD_IN_MOTION_FLOOR`].
pub fn qdd_in_motion_tolerance(dt: f64) -> f64 {
    QDD_IN_MOTION_PER_SECOND * dt + QDD_IN_MOTION_FLOOR
}

/// The fixed tolerances, as reported with a validation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Tolerances {
    /// [`QDD_AT_REST_TOLERANCE`].
    pub qdd_at_rest: f64,
    /// \[1/s\] [`QDD_IN_MOTION_PER_SECOND`].
    pub qdd_in_motion_per_second: f64,
    /// [`QDD_IN_MOTION_FLOOR`].
    pub qdd_in_motion_floor: f64,
    /// [`MIN_CONVERGENCE_ORDER`].
    pub min_convergence_order: f64,
    /// [`MAX_TRAJECTORY_ERROR_RATIO`].
    pub max_trajectory_error_ratio: f64,
}

impl Tolerances {
    /// The tolerances every comparison is judged by.
    pub const FIXED: Tolerances = Tolerances {
        qdd_at_rest: QDD_AT_REST_TOLERANCE,
        qdd_in_motion_per_second: QDD_IN_MOTION_PER_SECOND,
        qdd_in_motion_floor: QDD_IN_MOTION_FLOOR,
        min_convergence_order: MIN_CONVERGENCE_ORDER,
        max_trajectory_error_ratio: MAX_TRAJECTORY_ERROR_RATIO,
    };
}
