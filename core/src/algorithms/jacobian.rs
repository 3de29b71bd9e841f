//! Geometric Jacobians of frames, of points on bodies and of centres of mass
//! (the chapter's (5.17)–(5.19): `J = [J_v; J_ω]`, linear rows first).

use nalgebra::{DVector, Vector3};

use super::kinematics::{Expressed, forward_kinematics_support};
use crate::data::Data;
use crate::model::Model;

/// The 6 × nv Jacobian of a point fixed to body `body` at `p_world` [m, world]:
/// rows 0–2 map q̇ to the point's linear velocity, rows 3–5 to the body's angular
/// velocity, both in world axes. Written to `data.jacobian`; needs the poses of
/// `body` and its ancestors from the last [`crate::forward_kinematics`].
pub fn point_jacobian(model: &Model, data: &mut Data, body: usize, p_world: &Vector3<f64>) {
    data.jacobian.fill(0.0);
    let mut i = body;
    while i != 0 {
        let x = &data.x_world_body[i];
        let joint = model.joint(i);
        let iv = model.idx_v(i - 1);
        for c in 0..joint.kind.nv() {
            // The column as a world-axis motion about the world origin, moved to the point.
            let m = joint.subspace_column_in(x, c);
            let linear = m.linear + m.angular.cross(p_world);
            let mut col = data.jacobian.column_mut(iv + c);
            col.fixed_rows_mut::<3>(0).copy_from(&linear);
            col.fixed_rows_mut::<3>(3).copy_from(&m.angular);
        }
        i = model.parent(i);
    }
}

/// The Jacobian of frame `frame` (linear velocity of its origin over angular
/// velocity) in world or local axes, written to `data.jacobian`. Runs
/// [`crate::forward_kinematics`] for `q` on the frame's body and its ancestors only
/// (the other bodies' poses in `data` are not updated), as Pinocchio's
/// `computeFrameJacobian` does.
pub fn frame_jacobian(model: &Model, data: &mut Data, q: &DVector<f64>, frame: usize, expressed: Expressed) {
    forward_kinematics_support(model, data, q, model.frames()[frame].body);
    let f = &model.frames()[frame];
    let x_world_frame = data.x_world_body[f.body] * f.x_body_frame;
    point_jacobian(model, data, f.body, &x_world_frame.translation);
    if expressed == Expressed::Local {
        rotate_rows(data, &x_world_frame.rotation.transpose());
    }
}

/// The Jacobian of body `body`'s centre of mass (J_v of (5.18) over J_ω of (5.19)),
/// world axes, written to `data.jacobian`. Runs [`crate::forward_kinematics`] for `q`
/// on `body` and its ancestors only.
pub fn body_com_jacobian(model: &Model, data: &mut Data, q: &DVector<f64>, body: usize) {
    forward_kinematics_support(model, data, q, body);
    let com = data.x_world_body[body].transform_point(&model.inertia(body).com());
    point_jacobian(model, data, body, &com);
}

fn rotate_rows(data: &mut Data, r: &nalgebra::Matrix3<f64>) {
    for mut col in data.jacobian.column_iter_mut() {
        let lin: Vector3<f64> = r * col.fixed_rows::<3>(0);
        let ang: Vector3<f64> = r * col.fixed_rows::<3>(3);
        col.fixed_rows_mut::<3>(0).copy_from(&lin);
        col.fixed_rows_mut::<3>(3).copy_from(&ang);
    }
}
