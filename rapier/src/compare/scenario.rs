//! What a trajectory comparison runs: where it starts, what drives it, how long.

use nalgebra::DVector;

/// Where a run starts and what drives it.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// [rad or m] initial positions.
    pub q0: DVector<f64>,
    /// [rad/s or m/s] initial velocities.
    pub qd0: DVector<f64>,
    /// [N m or N] constant joint torques (gravity acts as well).
    pub tau: DVector<f64>,
    /// \[s\] simulated time.
    pub duration: f64,
}
