//! The Robotics Toolbox's `ctraj`: a straight line between two poses, the orientation
//! interpolated along the SO(3) geodesic (the shortest-path quaternion slerp of
//! the Toolbox's `SE3.interp`), the distance along it given by the trapezoidal time
//! scaling ([`Trapezoidal`]).

use nalgebra::{Rotation3, Vector3};

use super::rotation_log::rotation_log;
use super::time_scaling::{Trapezoidal, linspace};
use crate::spatial::{Motion, Transform};

/// The rotation from `x0` to `x1` as a rotation vector [rad] in `x0`'s axes:
/// `R₁ = R₀ exp(ω₀)`, |ω₀| ≤ π.
fn relative_rotation_vector(x0: &Transform, x1: &Transform) -> Vector3<f64> {
    rotation_log(&(x0.rotation.transpose() * x1.rotation))
}

/// The pose a fraction `s` (0 → `x0`, 1 → `x1`) along the line from `x0` to `x1`
/// (poses in one frame, e.g. the world): the origin on the straight segment, the
/// rotation `R₀ exp(s ω₀)` on the geodesic.
pub fn interpolate_pose(x0: &Transform, x1: &Transform, s: f64) -> Transform {
    let omega = relative_rotation_vector(x0, x1);
    let rotation = x0.rotation * Rotation3::from_scaled_axis(omega * s).into_inner();
    Transform::new(rotation, x0.translation * (1.0 - s) + x1.translation * s)
}

/// The velocity of a frame moving along [`interpolate_pose`] at rate `sd` [1/s]:
/// the linear velocity of its origin \[m/s\] and its angular velocity \[rad/s\], both in
/// the poses' frame (the same at every point of the line).
pub fn pose_velocity(x0: &Transform, x1: &Transform, sd: f64) -> Motion {
    let omega = x0.rotation * relative_rotation_vector(x0, x1);
    Motion::new(omega * sd, (x1.translation - x0.translation) * sd)
}

/// `ctraj(x0, x1, n)`: `n` poses from `x0` to `x1`, the k-th at the fraction
/// s(k) of the Toolbox's `trapezoidal(0, 1, n)` (k = 0 … n − 1; blends of a third of the path's samples).
pub fn ctraj(x0: &Transform, x1: &Transform, n: usize) -> Vec<Transform> {
    let steps = n.saturating_sub(1).max(1) as f64;
    let scaling = Trapezoidal::new(0.0, 1.0, steps);
    linspace(steps, n).into_iter().map(|t| interpolate_pose(x0, x1, scaling.at(t).s)).collect()
}
