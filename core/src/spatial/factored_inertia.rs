//! A constant spatial inertia prepared to be re-expressed in other frames cheaply.

use nalgebra::{Matrix3, SymmetricEigen, Vector3};

use super::{SpatialInertia, Transform};

/// A body's spatial inertia in its own frame together with a factorisation of its
/// rotational inertia about the origin, `Ī = μ 𝟙 + a aᵀ + b bᵀ`, fixed when the
/// inertia is set.
///
/// With `μ` the smallest eigenvalue of `Ī` and `λ₂ ≤ λ₃` the others (eigenvectors
/// `e₂`, `e₃`), `a = √(λ₃ − μ) e₃` and `b = √(λ₂ − μ) e₂`; this holds for every
/// symmetric `Ī`, physical or not (identified parameters need not be). A rotation
/// keeps `μ 𝟙`, so `R Ī Rᵀ = μ 𝟙 + (R a)(R a)ᵀ + (R b)(R b)ᵀ`: two matrix–vector
/// products and two symmetric outer products (30 multiplications) instead of
/// `R Ī Rᵀ` (45). The algorithms that move every body's inertia to world axes in
/// every call (CRBA, ABA, the Christoffel symbols) use it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct FactoredInertia {
    inertia: SpatialInertia,
    /// [kg m²] smallest eigenvalue of the rotational inertia about the origin.
    mu: f64,
    /// [√(kg) m] `√(λ₃ − μ) e₃`.
    a: Vector3<f64>,
    /// [√(kg) m] `√(λ₂ − μ) e₂`.
    b: Vector3<f64>,
}

impl FactoredInertia {
    /// `inertia` and the factors of its rotational inertia about the origin.
    pub(crate) fn new(inertia: SpatialInertia) -> Self {
        // The symmetric part: the constructors keep the matrix symmetric, and
        // identification writes both halves.
        let s = (inertia.inertia_origin + inertia.inertia_origin.transpose()) * 0.5;
        let eigen = SymmetricEigen::new(s);
        let mut order = [0, 1, 2];
        order.sort_by(|&i, &j| eigen.eigenvalues[i].total_cmp(&eigen.eigenvalues[j]));
        let [low, mid, high] = order;
        let mu = eigen.eigenvalues[low];
        let scaled = |k: usize| eigen.eigenvectors.column(k) * (eigen.eigenvalues[k] - mu).max(0.0).sqrt();
        Self { inertia, mu, a: scaled(high), b: scaled(mid) }
    }

    /// The spatial inertia (this body's frame).
    #[inline]
    pub(crate) fn inertia(&self) -> &SpatialInertia {
        &self.inertia
    }

    /// Adds `other` (same frame), as welding a body on does; the factors follow.
    pub(crate) fn add(&mut self, other: SpatialInertia) {
        *self = Self::new(self.inertia + other);
    }

    /// This inertia, given in `b`, re-expressed in `a` through `x_a_b`: equal to
    /// [`SpatialInertia::transformed`] up to rounding.
    #[inline(always)]
    pub(crate) fn transformed(&self, x_a_b: &Transform) -> SpatialInertia {
        let r = &x_a_b.rotation;
        let (a, b) = (r * self.a, r * self.b);
        let entry = |i: usize, j: usize| a[i] * a[j] + b[i] * b[j];
        let (xx, yy, zz) = (entry(0, 0) + self.mu, entry(1, 1) + self.mu, entry(2, 2) + self.mu);
        let (xy, xz, yz) = (entry(0, 1), entry(0, 2), entry(1, 2));
        self.inertia.translated_after_rotation(x_a_b, Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn factored_transform_equals_the_direct_one() {
        let x = Transform::from_xyz_rpy(Vector3::new(0.5, 1.0, -0.3), Vector3::new(0.2, 0.7, -1.4));
        let bodies = [
            Matrix3::new(0.3, 0.01, -0.02, 0.01, 0.4, 0.03, -0.02, 0.03, 0.5),
            // Two equal principal moments (a cylinder), and one not positive definite.
            Matrix3::from_diagonal(&Vector3::new(0.2, 0.2, 0.05)),
            Matrix3::new(0.1, 0.3, 0.0, 0.3, -0.2, 0.01, 0.0, 0.01, 0.4),
        ];
        for i_c in bodies {
            let inertia = SpatialInertia::from_mass_com_inertia(2.5, Vector3::new(0.1, -0.2, 0.3), i_c);
            let direct = inertia.transformed(&x);
            let factored = FactoredInertia::new(inertia).transformed(&x);
            let scale = direct.inertia_origin.norm();
            assert!((factored.inertia_origin - direct.inertia_origin).norm() <= 1e-15 * scale * 8.0);
            // The first moment against the centre of mass moved as a point.
            assert!((factored.com() - x.transform_point(&inertia.com())).norm() <= 1e-15);
            assert_eq!(factored.mass, inertia.mass);
        }
    }
}
