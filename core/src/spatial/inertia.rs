//! Spatial inertia of a rigid body.

use nalgebra::{Matrix3, Matrix6, Vector3};

use super::transform::skew;
use super::{Force, Motion, Transform};

/// The spatial inertia of a rigid body (or of several rigidly joined bodies)
/// about the origin of the frame it is expressed in.
///
/// Stored as (mass, first moment, rotational inertia about the origin), which is
/// additive: the inertia of two bodies welded together is the sum of their inertias.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SpatialInertia {
    /// \[kg\] mass.
    pub mass: f64,
    /// [kg m] first moment of mass, `mass · centre of mass`.
    pub first_moment: Vector3<f64>,
    /// [kg m²] rotational inertia about the frame's origin (not about the centre of mass).
    pub inertia_origin: Matrix3<f64>,
}

impl SpatialInertia {
    /// The inertia of nothing.
    #[inline]
    pub fn zero() -> Self {
        Self::default()
    }

    /// A body of `mass` \[kg\] with its centre of mass at `com` \[m\] and the rotational
    /// inertia `inertia_com` [kg m²] about the centre of mass, all in this frame's axes.
    #[inline]
    pub fn from_mass_com_inertia(mass: f64, com: Vector3<f64>, inertia_com: Matrix3<f64>) -> Self {
        let first_moment = com * mass;
        Self { mass, first_moment, inertia_origin: inertia_com + steiner(mass, &com) }
    }

    /// \[m\] centre of mass in this frame (the origin for a massless body).
    #[inline]
    pub fn com(&self) -> Vector3<f64> {
        if self.mass > 0.0 { self.first_moment / self.mass } else { Vector3::zeros() }
    }

    /// [kg m²] rotational inertia about the centre of mass, in this frame's axes.
    #[inline]
    pub fn inertia_com(&self) -> Matrix3<f64> {
        if self.mass > 0.0 { self.inertia_origin - steiner(self.mass, &self.com()) } else { self.inertia_origin }
    }

    /// The momentum `I · v` of a body moving with velocity `v` (same frame).
    #[inline]
    pub fn mul_motion(&self, v: &Motion) -> Force {
        Force {
            force: v.linear * self.mass - self.first_moment.cross(&v.angular),
            torque: self.inertia_origin * v.angular + self.first_moment.cross(&v.linear),
        }
    }

    /// This inertia, given in `b`, re-expressed in `a` through `x_a_b`.
    ///
    /// With `R`, `t` the rotation and translation of `x_a_b` and `h' = R h`, the first
    /// moment becomes `c = h' + m t` and the rotational inertia
    /// `R Ī Rᵀ + (2 t·h' + m t·t) 𝟙 − h' tᵀ − t h'ᵀ − m t tᵀ` (*RBDA* eq. 2.66 with
    /// `[a]× [b]×ᵀ = (a·b) 𝟙 − b aᵀ`). The rank-one terms are `−c tᵀ − t h'ᵀ`, symmetric,
    /// so with `g = h' + c` the diagonal gains `t·g − tᵢ gᵢ` and entry (i, j) loses
    /// `cᵢ tⱼ + tᵢ h'ⱼ`: one rotation of a symmetric matrix and twelve products, no
    /// 6 × 6 products.
    #[inline(always)]
    pub fn transformed(&self, x_a_b: &Transform) -> SpatialInertia {
        let rotated = rotate_symmetric(&x_a_b.rotation, &self.inertia_origin);
        self.translated_after_rotation(x_a_b, rotated)
    }

    /// [`Self::transformed`] given `R Ī Rᵀ` (`rotated`, the rotational inertia about
    /// the origin turned into `a`'s axes): the first moment and the translation terms.
    #[inline(always)]
    pub(crate) fn translated_after_rotation(&self, x_a_b: &Transform, rotated: Matrix3<f64>) -> SpatialInertia {
        let t = x_a_b.translation;
        let m = self.mass;
        let h = x_a_b.rotation * self.first_moment;
        let c = h + t * m;
        let g = h + c;
        let tg = t.dot(&g);
        let xx = rotated[(0, 0)] + tg - t.x * g.x;
        let yy = rotated[(1, 1)] + tg - t.y * g.y;
        let zz = rotated[(2, 2)] + tg - t.z * g.z;
        let xy = rotated[(0, 1)] - (c.x * t.y + t.x * h.y);
        let xz = rotated[(0, 2)] - (c.x * t.z + t.x * h.z);
        let yz = rotated[(1, 2)] - (c.y * t.z + t.y * h.z);
        SpatialInertia { mass: m, first_moment: c, inertia_origin: Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz) }
    }

    /// The 6 × 6 matrix mapping `[angular; linear]` motion to `[torque; force]` momentum.
    #[inline]
    pub fn to_matrix(&self) -> Matrix6<f64> {
        let h = skew(&self.first_moment);
        let mut m = Matrix6::zeros();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.inertia_origin);
        m.fixed_view_mut::<3, 3>(0, 3).copy_from(&h);
        m.fixed_view_mut::<3, 3>(3, 0).copy_from(&h.transpose());
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&(Matrix3::identity() * self.mass));
        m
    }
}

impl std::ops::Add for SpatialInertia {
    type Output = SpatialInertia;
    #[inline]
    fn add(self, rhs: SpatialInertia) -> SpatialInertia {
        SpatialInertia {
            mass: self.mass + rhs.mass,
            first_moment: self.first_moment + rhs.first_moment,
            inertia_origin: self.inertia_origin + rhs.inertia_origin,
        }
    }
}

impl std::ops::AddAssign for SpatialInertia {
    #[inline]
    fn add_assign(&mut self, rhs: SpatialInertia) {
        self.mass += rhs.mass;
        self.first_moment += rhs.first_moment;
        self.inertia_origin += rhs.inertia_origin;
    }
}

/// `R A Rᵀ` for a symmetric `A`: the six distinct entries, mirrored.
#[inline]
fn rotate_symmetric(r: &Matrix3<f64>, a: &Matrix3<f64>) -> Matrix3<f64> {
    let ra = r * a;
    let entry = |i: usize, j: usize| ra[(i, 0)] * r[(j, 0)] + ra[(i, 1)] * r[(j, 1)] + ra[(i, 2)] * r[(j, 2)];
    let (xx, yy, zz) = (entry(0, 0), entry(1, 1), entry(2, 2));
    let (xy, xz, yz) = (entry(0, 1), entry(0, 2), entry(1, 2));
    Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz)
}

/// The parallel-axis term `m (pᵀp 𝟙 − p pᵀ)` of the chapter's (5.8) [kg m²].
#[inline]
pub fn steiner(mass: f64, p: &Vector3<f64>) -> Matrix3<f64> {
    (Matrix3::identity() * p.norm_squared() - p * p.transpose()) * mass
}

#[cfg(test)]
mod tests {
    use super::*;

    fn body() -> SpatialInertia {
        let i_c = Matrix3::new(0.3, 0.01, -0.02, 0.01, 0.4, 0.03, -0.02, 0.03, 0.5);
        SpatialInertia::from_mass_com_inertia(2.5, Vector3::new(0.1, -0.2, 0.3), i_c)
    }

    #[test]
    fn transform_preserves_kinetic_energy_and_com() {
        let x = Transform::from_xyz_rpy(Vector3::new(0.5, 1.0, -0.3), Vector3::new(0.2, 0.7, -1.4));
        let i_b = body();
        let i_a = i_b.transformed(&x);
        let v_b = Motion::new(Vector3::new(0.3, -0.4, 0.2), Vector3::new(1.0, 0.5, -0.6));
        let v_a = x.act_motion(&v_b);
        let e_b = v_b.dot(&i_b.mul_motion(&v_b));
        let e_a = v_a.dot(&i_a.mul_motion(&v_a));
        assert!((e_a - e_b).abs() < 1e-13);
        assert!((i_a.com() - x.transform_point(&i_b.com())).norm() < 1e-14);
        let rotated_c = x.rotation * i_b.inertia_com() * x.rotation.transpose();
        assert!((i_a.inertia_com() - rotated_c).norm() < 1e-13);
        let mv = i_a.to_matrix() * v_a.to_vector();
        assert!((mv - i_a.mul_motion(&v_a).to_vector()).norm() < 1e-13);
    }
}
