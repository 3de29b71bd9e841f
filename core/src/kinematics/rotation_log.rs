//! The logarithm of a rotation, accurate at every angle (nalgebra's `scaled_axis`
//! goes through `acos`, which resolves angles near 0 only to about 1e-8 rad).

use nalgebra::{Matrix3, Vector3};

/// The rotation vector ω \[rad\] of the rotation matrix `r` (`r = exp([ω]×)`,
/// |ω| ≤ π): the angle from `atan2(sin θ, cos θ)`, accurate to rounding near 0, and
/// the axis from the symmetric part of `r` near π.
pub fn rotation_log(r: &Matrix3<f64>) -> Vector3<f64> {
    // sin θ · axis and cos θ.
    let w = Vector3::new(r[(2, 1)] - r[(1, 2)], r[(0, 2)] - r[(2, 0)], r[(1, 0)] - r[(0, 1)]) * 0.5;
    let (sin, cos) = (w.norm(), (r.trace() - 1.0) * 0.5);
    let angle = sin.atan2(cos);
    if cos > -0.9 {
        // sin θ is well conditioned here; θ / sin θ → 1 as θ → 0.
        return if sin > 0.0 { w * (angle / sin) } else { w };
    }
    // Near π: the symmetric part is (1 − cos θ) a aᵀ + cos θ I.
    let b = (r + r.transpose()) * 0.5 - Matrix3::identity() * cos;
    let k = b.diagonal().imax();
    let mut axis: Vector3<f64> = b.column(k).into_owned() / (b[(k, k)] * (1.0 - cos)).sqrt();
    axis.normalize_mut();
    if axis.dot(&w) < 0.0 {
        axis = -axis;
    }
    axis * angle
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Rotation3;

    #[test]
    fn the_log_inverts_the_exponential_at_small_middle_and_large_angles() {
        let axis = Vector3::new(0.3, -0.8, 0.5).normalize();
        for angle in [0.0, 1e-13, 1e-7, 0.4, 2.0, 3.0, std::f64::consts::PI - 1e-9] {
            let omega = axis * angle;
            let r = Rotation3::from_scaled_axis(omega).into_inner();
            let error = (rotation_log(&r) - omega).norm();
            assert!(error < 1e-15 + 1e-7 * (angle - 3.0).max(0.0), "angle {angle}: {error:e}");
        }
    }
}
