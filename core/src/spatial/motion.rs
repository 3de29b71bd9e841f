//! Spatial motion vectors: velocities, accelerations and joint motion subspaces.

use nalgebra::{Vector3, Vector6};

use super::Force;

/// A spatial motion vector (a twist, or its derivative) in some frame: the angular
/// velocity of a body and the linear velocity of the body-fixed point that passes
/// through the frame's origin, both in the frame's axes.
///
/// Units: `angular` in [rad/s], `linear` in [m/s] for a velocity; per second more
/// for an acceleration.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Motion {
    /// [rad/s] angular part.
    pub angular: Vector3<f64>,
    /// [m/s] linear part, of the point at the frame's origin.
    pub linear: Vector3<f64>,
}

impl Motion {
    /// A motion from its angular and linear parts.
    #[inline]
    pub fn new(angular: Vector3<f64>, linear: Vector3<f64>) -> Self {
        Self { angular, linear }
    }

    /// The zero motion.
    #[inline]
    pub fn zero() -> Self {
        Self::default()
    }

    /// Featherstone's motion cross product `self ×m other` (*RBDA* eq. 2.31).
    #[inline]
    pub fn cross(&self, other: &Motion) -> Motion {
        Motion {
            angular: self.angular.cross(&other.angular),
            linear: self.angular.cross(&other.linear) + self.linear.cross(&other.angular),
        }
    }

    /// Featherstone's force cross product `self ×f force` (*RBDA* eq. 2.32).
    #[inline]
    pub fn cross_force(&self, force: &Force) -> Force {
        Force {
            force: self.angular.cross(&force.force),
            torque: self.angular.cross(&force.torque) + self.linear.cross(&force.force),
        }
    }

    /// The power pairing `self · force` \[W\] (or \[J\] for an impulse).
    #[inline]
    pub fn dot(&self, force: &Force) -> f64 {
        self.angular.dot(&force.torque) + self.linear.dot(&force.force)
    }

    /// `[angular; linear]` as a 6-vector (Featherstone's ordering).
    #[inline]
    pub fn to_vector(&self) -> Vector6<f64> {
        Vector6::new(self.angular.x, self.angular.y, self.angular.z, self.linear.x, self.linear.y, self.linear.z)
    }

    /// The inverse of [`Self::to_vector`].
    #[inline]
    pub fn from_vector(v: &Vector6<f64>) -> Self {
        Self::new(v.fixed_rows::<3>(0).into(), v.fixed_rows::<3>(3).into())
    }

    /// The motion scaled by `s`.
    #[inline]
    pub fn scale(&self, s: f64) -> Motion {
        Motion::new(self.angular * s, self.linear * s)
    }
}

impl std::ops::Add for Motion {
    type Output = Motion;
    #[inline]
    fn add(self, rhs: Motion) -> Motion {
        Motion::new(self.angular + rhs.angular, self.linear + rhs.linear)
    }
}

impl std::ops::Sub for Motion {
    type Output = Motion;
    #[inline]
    fn sub(self, rhs: Motion) -> Motion {
        Motion::new(self.angular - rhs.angular, self.linear - rhs.linear)
    }
}

impl std::ops::Neg for Motion {
    type Output = Motion;
    #[inline]
    fn neg(self) -> Motion {
        Motion::new(-self.angular, -self.linear)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cross_duality() {
        // (v ×f f) · m = −f · (v ×m m): the identity the Christoffel symbols rely on.
        let v = Motion::new(Vector3::new(0.3, -0.1, 0.7), Vector3::new(1.0, 0.2, -0.4));
        let m = Motion::new(Vector3::new(-0.5, 0.9, 0.1), Vector3::new(0.3, -0.8, 0.6));
        let f = Force::new(Vector3::new(2.0, 1.0, -3.0), Vector3::new(0.4, 0.5, -0.6));
        let lhs = m.dot(&v.cross_force(&f));
        let rhs = -v.cross(&m).dot(&f);
        assert!((lhs - rhs).abs() < 1e-14);
        assert!(v.cross(&v).to_vector().norm() < 1e-15);
    }
}
