//! The whole robot's centre of mass and its Jacobian.

use nalgebra::{DVector, Vector3};

use super::christoffel::join_parent_composite;
use super::kinematics::forward_kinematics;
use crate::data::Data;
use crate::model::Model;

/// \[m\] centre of mass of the robot's moving bodies, world frame (links welded to the
/// world are left out, as Pinocchio and [`crate::potential_energy`] do; they cannot
/// move it). Runs [`forward_kinematics`] for `q`. The origin when nothing moving has mass.
pub fn center_of_mass(model: &Model, data: &mut Data, q: &DVector<f64>) -> Vector3<f64> {
    forward_kinematics(model, data, q);
    let mut first_moment = Vector3::zeros();
    for i in 1..model.n_bodies() {
        let inertia = model.inertia(i);
        first_moment +=
            data.x_world_body[i].rotation * inertia.first_moment + data.x_world_body[i].translation * inertia.mass;
    }
    let mass = model.moving_mass();
    if mass > 0.0 { first_moment / mass } else { Vector3::zeros() }
}

/// The 3 × nv Jacobian of [`center_of_mass`], world frame, written to
/// rows 0–2 of `data.jacobian` (rows 3–5 are zero). Runs [`forward_kinematics`] for `q`;
/// uses `data.composite_world` for the subtrees' masses and first moments.
pub fn center_of_mass_jacobian(model: &Model, data: &mut Data, q: &DVector<f64>) {
    forward_kinematics(model, data, q);
    data.jacobian.fill(0.0);
    let mass = model.moving_mass();
    if mass <= 0.0 {
        return;
    }
    for i in 1..model.n_bodies() {
        data.composite_world[i] = model.inertia_in(i, &data.x_world_body[i]);
    }
    for i in (1..model.n_bodies()).rev() {
        // The columns of joint i: its motion carries the whole subtree of body i, whose
        // centre of mass moves with v_O + ω × c (world axes, about the world origin).
        let sub = data.composite_world[i];
        let x = &data.x_world_body[i];
        let joint = model.joint(i);
        let iv = model.idx_v(i - 1);
        for c in 0..joint.kind.nv() {
            let m = joint.subspace_column_in(x, c);
            let linear = m.linear * sub.mass + m.angular.cross(&sub.first_moment);
            data.jacobian.fixed_view_mut::<3, 1>(0, iv + c).copy_from(&(linear / mass));
        }
        join_parent_composite(model, &mut data.composite_world, i);
    }
}
