//! Centroidal momentum and the centroidal momentum matrix (Orin, Goswami and Lee,
//! "Centroidal dynamics of a humanoid robot", Auton. Robots 35, 2013; Pinocchio's
//! `computeCentroidalMomentum` and `ccrba`).

use nalgebra::{DVector, Vector3};

use super::center_of_mass::center_of_mass;
use super::christoffel::prepare;
use super::kinematics::{block, forward_kinematics_motion};
use crate::data::Data;
use crate::model::Model;
use crate::spatial::Force;

/// The momentum of the whole robot, world axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CentroidalMomentum {
    /// \[kg m/s\] linear momentum (total mass × velocity of the centre of mass).
    pub linear: Vector3<f64>,
    /// [kg m²/s] angular momentum about the centre of mass.
    pub angular: Vector3<f64>,
}

/// The robot's momentum h_g at (`q`, `qd`): linear, and angular about its centre of
/// mass, world axes (moving bodies only). Runs [`forward_kinematics_motion`].
pub fn centroidal_momentum(model: &Model, data: &mut Data, q: &DVector<f64>, qd: &DVector<f64>) -> CentroidalMomentum {
    let com = center_of_mass(model, data, q);
    forward_kinematics_motion(model, data, q, qd, None);
    let mut h_origin = Force::zero();
    for i in 1..model.n_bodies() {
        h_origin += data.x_world_body[i].act_force(&model.inertia(i).mul_motion(&data.v[i]));
    }
    about(&h_origin, &com)
}

/// The centroidal momentum matrix A_g (h_g = A_g q̇), written to
/// `data.centroidal_map`: 6 × nv, rows linear momentum then angular momentum about the
/// centre of mass, world axes. Uses `data.s_world` and `data.composite_world`.
pub fn centroidal_map(model: &Model, data: &mut Data, q: &DVector<f64>) {
    let com = center_of_mass(model, data, q);
    prepare(model, data, q);
    for i in 1..model.n_bodies() {
        for c in block(model, i) {
            let h = about(&data.composite_world[i].mul_motion(&data.s_world[c]), &com);
            let mut column = data.centroidal_map.column_mut(c);
            column.fixed_rows_mut::<3>(0).copy_from(&h.linear);
            column.fixed_rows_mut::<3>(3).copy_from(&h.angular);
        }
    }
}

/// A momentum about the world origin (world axes), taken about the point `com` \[m\].
fn about(h_origin: &Force, com: &Vector3<f64>) -> CentroidalMomentum {
    CentroidalMomentum { linear: h_origin.force, angular: h_origin.torque - com.cross(&h_origin.force) }
}
