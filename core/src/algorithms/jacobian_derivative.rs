//! The time derivative J̇ of a frame's Jacobian (as Pinocchio's
//! `getFrameJacobianTimeVariation` in `LOCAL_WORLD_ALIGNED`), so that the frame's
//! classical acceleration is J q̈ + J̇ q̇.
//!
//! In world axes about the world origin a joint column Sₖ turns with its body:
//! Ṡₖ = vₖ × Sₖ (Featherstone, *RBDA* §2.9 and eq. 2.44, vₖ the body's spatial velocity).
//! The frame's column moves Sₖ = (ωₖ, v_Oₖ) to the frame's origin p,
//! Jₖ = [v_Oₖ + ωₖ × p; ωₖ], so J̇ₖ = [v̇_Oₖ + ω̇ₖ × p + ωₖ × ṗ; ω̇ₖ].

use nalgebra::{DVector, Matrix6xX};

use super::kinematics::forward_kinematics_motion;
use crate::data::Data;
use crate::model::Model;

/// J̇(q, q̇) of frame `frame`, rows as in [`crate::frame_jacobian`] with
/// [`crate::Expressed::World`] (linear velocity of the frame's origin over angular
/// velocity, world axes; J̇ q̇ is in [m/s², rad/s²]), written to `data.jacobian_dot`.
/// Runs [`forward_kinematics_motion`] for `q`, `qd`.
pub fn frame_jacobian_time_variation<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    frame: usize,
) -> &'a Matrix6xX<f64> {
    forward_kinematics_motion(model, data, q, qd, None);
    let f = &model.frames()[frame];
    let p = (data.x_world_body[f.body] * f.x_body_frame).translation;
    let v_frame = data.x_world_body[f.body].act_motion(&data.v[f.body]);
    let p_dot = v_frame.linear + v_frame.angular.cross(&p);
    data.jacobian_dot.fill(0.0);
    let mut i = f.body;
    while i != 0 {
        let x = &data.x_world_body[i];
        let v = x.act_motion(&data.v[i]);
        let joint = model.joint(i);
        let iv = model.idx_v(i - 1);
        for c in 0..joint.kind.nv() {
            let s = joint.subspace_column_in(x, c);
            let s_dot = v.cross(&s);
            let linear = s_dot.linear + s_dot.angular.cross(&p) + s.angular.cross(&p_dot);
            let mut col = data.jacobian_dot.column_mut(iv + c);
            col.fixed_rows_mut::<3>(0).copy_from(&linear);
            col.fixed_rows_mut::<3>(3).copy_from(&s_dot.angular);
        }
        i = model.parent(i);
    }
    &data.jacobian_dot
}
