//! The momentum of a robot on each side: linear, and angular about its centre of mass.

use lagrange::{CentroidalMomentum, Data, Model, centroidal_momentum};
use nalgebra::{DVector, Vector3};

use crate::RapierRobot;
use crate::convert::{from_matrix, from_real, from_vector};

/// Lagrange's momentum of `model` at (`q`, `qd`) ([`centroidal_momentum`]): \[kg m/s\]
/// and [kg m²/s] about the centre of mass, world axes.
pub(crate) fn ours(model: &Model, q: &DVector<f64>, qd: &DVector<f64>) -> CentroidalMomentum {
    centroidal_momentum(model, &mut Data::new(model), q, qd)
}

/// Rapier's momentum of the twin's moving bodies, from its own state
/// ([`RapierRobot::body_velocity`]) and mass properties: Σ m v_com and Σ (I_world ω + m (c − c_g) × v_com) about the centre of
/// mass c_g, world axes, in \[kg m/s\] and [kg m²/s].
pub(crate) fn rapier(robot: &RapierRobot) -> CentroidalMomentum {
    let bodies = &robot.world().bodies;
    let parts: Vec<_> = (1..=robot.model().n_joints())
        .map(|i| {
            let body = &bodies[robot.rigid_body(i)];
            let mass = from_real(body.mass());
            let rotation = crate::convert::from_pose(body.position()).rotation;
            let inertia = rotation
                * from_matrix(&body.mass_properties().local_mprops.reconstruct_inertia_matrix())
                * rotation.transpose();
            let com = from_vector(body.center_of_mass());
            let (v, w) = robot.body_velocity(i);
            (mass, com, v, inertia * w)
        })
        .collect();
    let total: f64 = parts.iter().map(|p| p.0).sum();
    let c_g = parts.iter().map(|p| p.1 * p.0).sum::<Vector3<f64>>() / total;
    let linear = parts.iter().map(|p| p.2 * p.0).sum();
    let angular = parts.iter().map(|p| p.3 + (p.1 - c_g).cross(&(p.2 * p.0))).sum();
    CentroidalMomentum { linear, angular }
}
