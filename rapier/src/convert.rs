//! Every conversion between Lagrange's nalgebra `f64` types and rapier's `f32` glam
//! types, in one place: going to rapier rounds to `f32`, coming back widens exactly.

use lagrange::Transform;
use nalgebra::{DVector, Matrix3, Quaternion, Rotation3, UnitQuaternion, Vector3};
use rapier3d::math::{Matrix, Pose, Real, Rotation, Vector};
use rapier3d::na::DVectorView;

/// A vector [any unit] in rapier's `f32`.
pub(crate) fn to_vector(v: &Vector3<f64>) -> Vector {
    Vector::new(v.x as Real, v.y as Real, v.z as Real)
}

/// A rapier vector back in `f64`.
pub(crate) fn from_vector(v: Vector) -> Vector3<f64> {
    Vector3::new(v.x as f64, v.y as f64, v.z as f64)
}

/// A rapier 3 × 3 matrix (an inertia tensor) back in `f64`.
pub(crate) fn from_matrix(m: &Matrix) -> Matrix3<f64> {
    Matrix3::from_fn(|r, c| m.col(c)[r] as f64)
}

/// A rotation matrix as rapier's unit quaternion (computed in `f64`, then rounded).
pub(crate) fn to_rotation(m: &Matrix3<f64>) -> Rotation {
    let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*m));
    Rotation::from_xyzw(q.i as Real, q.j as Real, q.k as Real, q.w as Real).normalize()
}

/// A rapier quaternion back as a rotation matrix in `f64`.
pub(crate) fn from_rotation(r: Rotation) -> Matrix3<f64> {
    let q = Quaternion::new(r.w as f64, r.x as f64, r.y as f64, r.z as f64);
    UnitQuaternion::from_quaternion(q).to_rotation_matrix().into_inner()
}

/// A Lagrange transform `x_a_b` as rapier's pose of `b` in `a`.
pub(crate) fn to_pose(x: &Transform) -> Pose {
    Pose::from_parts(to_vector(&x.translation), to_rotation(&x.rotation))
}

/// A rapier pose back as a Lagrange transform.
pub(crate) fn from_pose(p: &Pose) -> Transform {
    Transform::new(from_rotation(p.rotation), from_vector(p.translation))
}

/// A vector of generalized quantities from rapier, widened to `f64`.
pub(crate) fn from_generalized(v: DVectorView<'_, Real>) -> DVector<f64> {
    v.map(|x| x as f64)
}

/// A scalar [any unit] in rapier's `f32`.
pub(crate) fn to_real(x: f64) -> Real {
    x as Real
}

/// A rapier scalar back in `f64`.
pub(crate) fn from_real(x: Real) -> f64 {
    x as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips_stay_within_f32_precision() {
        let x = Transform::from_xyz_rpy(Vector3::new(0.3, -1.2, 2.5), Vector3::new(2.9, -1.1, 0.4));
        let back = from_pose(&to_pose(&x));
        assert!((back.rotation - x.rotation).norm() < 1e-6);
        assert!((back.translation - x.translation).norm() < 1e-6);
        // A rotation by π (the quaternion's w = 0) survives too.
        let flip = Transform::from_axis_angle(&Vector3::y_axis(), std::f64::consts::PI);
        assert!((from_pose(&to_pose(&flip)).rotation - flip.rotation).norm() < 1e-6);
    }
}
