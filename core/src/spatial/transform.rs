//! Rigid transforms between frames, stored as (rotation, translation).

use nalgebra::{Matrix3, Rotation3, Unit, Vector3};

use super::{Force, Motion};

/// The pose of frame `b` in frame `a`, read as `x_a_b`: it maps coordinates
/// in `b` to coordinates in `a`, `p_a = rotation · p_b + translation`.
///
/// Stored as Featherstone recommends (*Rigid Body Dynamics Algorithms*, §2.8):
/// a rotation and a translation, never as a 6 × 6 matrix.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform {
    /// Axes of `b` expressed in `a` (columns), dimensionless.
    pub rotation: Matrix3<f64>,
    /// \[m\] origin of `b` expressed in `a`.
    pub translation: Vector3<f64>,
}

impl Default for Transform {
    #[inline]
    fn default() -> Self {
        Self::identity()
    }
}

impl Transform {
    /// The identity: `b` coincides with `a`.
    #[inline]
    pub fn identity() -> Self {
        Self { rotation: Matrix3::identity(), translation: Vector3::zeros() }
    }

    /// A transform from a rotation matrix and a translation \[m\].
    #[inline]
    pub fn new(rotation: Matrix3<f64>, translation: Vector3<f64>) -> Self {
        Self { rotation, translation }
    }

    /// A pure translation \[m\].
    #[inline]
    pub fn from_translation(translation: Vector3<f64>) -> Self {
        Self::new(Matrix3::identity(), translation)
    }

    /// A pure rotation of `angle` \[rad\] about the unit `axis`.
    #[inline]
    pub fn from_axis_angle(axis: &Unit<Vector3<f64>>, angle: f64) -> Self {
        Self::new(axis_angle_matrix(axis, angle), Vector3::zeros())
    }

    /// URDF's `origin`: translation `xyz` \[m\] and fixed-axis roll, pitch, yaw \[rad\]
    /// (`R = Rz(yaw) · Ry(pitch) · Rx(roll)`).
    #[inline]
    pub fn from_xyz_rpy(xyz: Vector3<f64>, rpy: Vector3<f64>) -> Self {
        let rotation = Rotation3::from_euler_angles(rpy.x, rpy.y, rpy.z).into_inner();
        Self::new(rotation, xyz)
    }

    /// Composition `x_a_c = x_a_b * x_b_c`.
    #[inline]
    pub fn compose(&self, x_b_c: &Transform) -> Transform {
        Transform {
            rotation: self.rotation * x_b_c.rotation,
            translation: self.rotation * x_b_c.translation + self.translation,
        }
    }

    /// `self * rotation(axis, angle)` from the angle's sine and cosine, for a unit `axis`
    /// in `b`: the pose of a frame turned about `axis` from `b`. An axis along ±x, ±y or
    /// ±z (most URDF joints) mixes two columns of the rotation (12 products instead of 27
    /// for the general Rodrigues matrix and the 3 × 3 product).
    #[inline(always)]
    pub fn rotated_about(&self, axis: &Unit<Vector3<f64>>, sin: f64, cos: f64) -> Transform {
        let r = &self.rotation;
        let k = axis.as_ref();
        // Columns a and b turned by the angle in their plane: (a cos + b s, b cos − a s).
        let turn = |a: usize, b: usize, s: f64| {
            let mut m = *r;
            for row in 0..3 {
                m[(row, a)] = r[(row, a)] * cos + r[(row, b)] * s;
                m[(row, b)] = r[(row, b)] * cos - r[(row, a)] * s;
            }
            m
        };
        let rotation = if k.x == 0.0 && k.y == 0.0 {
            turn(0, 1, sin * k.z)
        } else if k.y == 0.0 && k.z == 0.0 {
            turn(1, 2, sin * k.x)
        } else if k.x == 0.0 && k.z == 0.0 {
            turn(2, 0, sin * k.y)
        } else {
            r * rodrigues(k, sin, cos)
        };
        Transform { rotation, translation: self.translation }
    }

    /// The inverse `x_b_a` of `x_a_b`.
    #[inline]
    pub fn inverse(&self) -> Transform {
        let rt = self.rotation.transpose();
        Transform { rotation: rt, translation: -(rt * self.translation) }
    }

    /// A point given in `b` \[m\], expressed in `a` \[m\].
    #[inline]
    pub fn transform_point(&self, p_b: &Vector3<f64>) -> Vector3<f64> {
        self.rotation * p_b + self.translation
    }

    /// A point given in `a` \[m\], expressed in `b` \[m\].
    #[inline]
    pub fn inverse_transform_point(&self, p_a: &Vector3<f64>) -> Vector3<f64> {
        self.rotation.tr_mul(&(p_a - self.translation))
    }

    /// A motion expressed in `b` (about `b`'s origin), re-expressed in `a`.
    #[inline]
    pub fn act_motion(&self, m_b: &Motion) -> Motion {
        let angular = self.rotation * m_b.angular;
        Motion { angular, linear: self.rotation * m_b.linear + self.translation.cross(&angular) }
    }

    /// A motion expressed in `a`, re-expressed in `b` (the inverse of [`Self::act_motion`]).
    #[inline]
    pub fn inverse_act_motion(&self, m_a: &Motion) -> Motion {
        Motion {
            angular: self.rotation.tr_mul(&m_a.angular),
            linear: self.rotation.tr_mul(&(m_a.linear - self.translation.cross(&m_a.angular))),
        }
    }

    /// A force expressed in `b` (moment about `b`'s origin), re-expressed in `a`.
    #[inline]
    pub fn act_force(&self, f_b: &Force) -> Force {
        let force = self.rotation * f_b.force;
        Force { force, torque: self.rotation * f_b.torque + self.translation.cross(&force) }
    }

    /// A force expressed in `a`, re-expressed in `b` (the inverse of [`Self::act_force`]).
    #[inline]
    pub fn inverse_act_force(&self, f_a: &Force) -> Force {
        Force {
            force: self.rotation.tr_mul(&f_a.force),
            torque: self.rotation.tr_mul(&(f_a.torque - self.translation.cross(&f_a.force))),
        }
    }
}

impl std::ops::Mul for Transform {
    type Output = Transform;
    #[inline]
    fn mul(self, rhs: Transform) -> Transform {
        self.compose(&rhs)
    }
}

/// The skew-symmetric matrix `S(v)` with `S(v) w = v × w` (the chapter's (5.1)).
#[inline]
pub fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// `cos 𝟙 + sin [k]× + (1 − cos) k kᵀ`, entry by entry, for a unit `k`.
#[inline]
fn rodrigues(k: &Vector3<f64>, s: f64, c: f64) -> Matrix3<f64> {
    let t = 1.0 - c;
    let (x, y, z) = (k.x, k.y, k.z);
    Matrix3::new(
        c + t * x * x,
        t * x * y - s * z,
        t * x * z + s * y,
        t * x * y + s * z,
        c + t * y * y,
        t * y * z - s * x,
        t * x * z - s * y,
        t * y * z + s * x,
        c + t * z * z,
    )
}

/// Rodrigues' formula: the rotation by `angle` \[rad\] about the unit `axis`.
#[inline]
pub fn axis_angle_matrix(axis: &Unit<Vector3<f64>>, angle: f64) -> Matrix3<f64> {
    let (s, c) = angle.sin_cos();
    let k = skew(axis);
    Matrix3::identity() + k * s + k * k * (1.0 - c)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Transform {
        Transform::from_xyz_rpy(Vector3::new(0.3, -0.2, 1.1), Vector3::new(0.4, -1.2, 2.5))
    }

    #[test]
    fn inverse_composes_to_identity() {
        let x = sample();
        let id = x * x.inverse();
        assert!((id.rotation - Matrix3::identity()).norm() < 1e-14);
        assert!(id.translation.norm() < 1e-14);
    }

    #[test]
    fn rpy_matches_urdf_convention() {
        // URDF: R = Rz(yaw) Ry(pitch) Rx(roll).
        let (r, p, y) = (0.4, -1.2, 2.5);
        let rx = axis_angle_matrix(&Vector3::x_axis(), r);
        let ry = axis_angle_matrix(&Vector3::y_axis(), p);
        let rz = axis_angle_matrix(&Vector3::z_axis(), y);
        let x = Transform::from_xyz_rpy(Vector3::zeros(), Vector3::new(r, p, y));
        assert!((x.rotation - rz * ry * rx).norm() < 1e-14);
    }

    #[test]
    fn force_and_motion_pairing_is_frame_invariant() {
        let x = sample();
        let m = Motion::new(Vector3::new(0.1, 0.2, -0.3), Vector3::new(1.0, -2.0, 0.5));
        let f = Force::new(Vector3::new(3.0, -1.0, 2.0), Vector3::new(-0.7, 0.4, 0.9));
        let p_b = m.dot(&f);
        let p_a = x.act_motion(&m).dot(&x.act_force(&f));
        assert!((p_a - p_b).abs() < 1e-13);
        let back = x.inverse_act_motion(&x.act_motion(&m));
        assert!((back.to_vector() - m.to_vector()).norm() < 1e-14);
        let back = x.inverse_act_force(&x.act_force(&f));
        assert!((back.to_vector() - f.to_vector()).norm() < 1e-14);
    }

    #[test]
    fn rotated_about_matches_the_product() {
        let x = sample();
        let general = Unit::new_normalize(Vector3::new(0.3, -0.5, 0.8));
        let axes =
            [Vector3::x_axis(), Vector3::y_axis(), Vector3::z_axis(), -Vector3::x_axis(), -Vector3::z_axis(), general];
        for axis in axes {
            let angle: f64 = 0.83;
            let fast = x.rotated_about(&axis, angle.sin(), angle.cos());
            let product = x * Transform::from_axis_angle(&axis, angle);
            assert!((fast.rotation - product.rotation).norm() < 1e-14, "{axis:?}");
            assert_eq!(fast.translation, product.translation);
        }
    }
}
