//! A body's mass properties as rapier takes them: mass and principal moments about
//! the centre of mass, with the principal axes as a rotation of the rigid body's frame.

use lagrange::SpatialInertia;
use nalgebra::{Matrix3, SymmetricEigen, Vector3};
use rapier3d::dynamics::MassProperties;
use rapier3d::math::Vector;

use crate::convert;

/// The smallest principal moment rapier is given, as a fraction of the body's largest.
///
/// Rapier stores the *inverse* principal moments in `f32` and re-inverts the world
/// tensor every step; a zero moment (a thin rod, a planar link given only I_zz) makes
/// that tensor singular and rapier then drops the body's rotational inertia
/// altogether, and a tiny one amplifies the `f32` round-off by the condition number.
/// Moments below this fraction are raised to it (see [`InertiaFloor`]).
pub const PRINCIPAL_MOMENT_FLOOR: f64 = 1e-3;

/// A principal moment raised to [`PRINCIPAL_MOMENT_FLOOR`] times the body's largest.
#[derive(Clone, Debug, PartialEq)]
pub struct InertiaFloor {
    /// Index of the body (1 ≤ body ≤ nv).
    pub body: usize,
    /// [kg m²] the inertia added about each principal axis (zero where nothing was added).
    pub added: Vector3<f64>,
    /// The principal axes (columns) in the body frame.
    pub axes: Matrix3<f64>,
}

/// Rapier's mass properties of `inertia` (given in the body frame), for a rigid body
/// whose frame sits at the centre of mass with the body frame's axes, and the floor
/// applied to its principal moments, if any.
///
/// Mass and moments are passed as the model has them, zero included: rapier treats a
/// zero mass (and an all-zero tensor) as contributing nothing, exactly as the recursive
/// algorithms do. Negative moments (a defective tensor) are kept too, so that both
/// sides integrate the same equations. `None` when the tensor about the centre of mass
/// is not finite (huge imported values overflow) or has no eigen-decomposition.
pub(crate) fn mass_properties(body: usize, inertia: &SpatialInertia) -> Option<(MassProperties, Option<InertiaFloor>)> {
    let i_c = inertia.inertia_com();
    let symmetric = (i_c + i_c.transpose()) * 0.5;
    if !(symmetric.iter().all(|x| x.is_finite()) && inertia.mass.is_finite()) {
        return None;
    }
    // Bounded: nalgebra's `SymmetricEigen::new` iterates until it converges.
    let eigen = SymmetricEigen::try_new(symmetric, f64::EPSILON, EIGEN_ITERATIONS)?;
    let mut axes = eigen.eigenvectors;
    if axes.determinant() < 0.0 {
        axes.set_column(2, &-axes.column(2));
    }
    let moments = eigen.eigenvalues;
    let largest = moments.amax();
    let floor = PRINCIPAL_MOMENT_FLOOR * largest;
    let raised = moments.map(|m| if m.abs() < floor { floor } else { m });
    let added = raised - moments;
    let mass_properties = MassProperties::with_principal_inertia_frame(
        Vector::ZERO,
        convert::to_real(inertia.mass),
        convert::to_vector(&raised),
        convert::to_rotation(&axes),
    );
    let applied = (added != Vector3::zeros()).then_some(InertiaFloor { body, added, axes });
    Some((mass_properties, applied))
}

/// The most Jacobi sweeps the eigen-decomposition of a 3 × 3 tensor may take (a few
/// dozen suffice).
const EIGEN_ITERATIONS: usize = 1000;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn principal_frame_rebuilds_the_tensor() {
        let i_c = Matrix3::new(0.3, 0.01, -0.02, 0.01, 0.4, 0.03, -0.02, 0.03, 0.5);
        let inertia = SpatialInertia::from_mass_com_inertia(2.5, Vector3::new(0.1, -0.2, 0.3), i_c);
        let (mp, floor) = mass_properties(1, &inertia).expect("finite");
        assert!(floor.is_none());
        let rebuilt = mp.reconstruct_inertia_matrix();
        for r in 0..3 {
            for c in 0..3 {
                let v = rebuilt.col(c)[r] as f64;
                assert!((v - i_c[(r, c)]).abs() < 1e-6, "({r}, {c}): {v} vs {}", i_c[(r, c)]);
            }
        }
        assert!((mp.mass() as f64 - 2.5).abs() < 1e-6);
    }

    #[test]
    fn a_rod_gets_a_floor_and_a_point_mass_none() {
        let rod = SpatialInertia::from_mass_com_inertia(
            1.0,
            Vector3::zeros(),
            Matrix3::from_diagonal(&Vector3::new(0.0, 0.1, 0.1)),
        );
        let (_, floor) = mass_properties(2, &rod).expect("finite");
        let floor = floor.expect("raised");
        assert_eq!(floor.body, 2);
        assert!((floor.added.sum() - 1e-4).abs() < 1e-12);
        let point = SpatialInertia::from_mass_com_inertia(1.0, Vector3::x(), Matrix3::zeros());
        assert!(mass_properties(1, &point).expect("finite").1.is_none());
    }

    #[test]
    fn an_overflowing_tensor_is_refused_not_a_hang() {
        let huge = SpatialInertia::from_mass_com_inertia(1e300, Vector3::new(1e200, 0.0, 0.0), Matrix3::identity());
        assert!(mass_properties(1, &huge).is_none());
    }
}
