//! The equality rows of the loop closures and couplings: the position residual
//! e(q), the Jacobian J(q) of the velocity rows J q̇ and the drift γ = J̇ q̇.
//!
//! A closure's rows are components of the relative motion of frame B's body with
//! respect to frame A's body, taken in frame C = (frame A's axes, frame B's origin):
//! `S ˣC⁻¹ (v_B − v_A)` with spatial velocities in world coordinates and `S` the
//! kind's components ([`crate::LoopKind::linear`], [`crate::LoopKind::angular`]) in
//! the basis (axis, u₁, u₂). Frame C's axes turn with body A and its origin moves
//! with body B's point, so the time derivative is `S ˣC⁻¹ (a_B − a_A − v_C × (v_B − v_A))`
//! (Featherstone, *Rigid Body Dynamics Algorithms*, §2.9 and §8.1). On the manifold
//! the velocity rows are the derivative of the residual rows, which are, in frame A:
//! the translation `R_Aᵀ (p_B − p_A)`, the tilt `n × (R_Aᵀ R_B n)` of the axis n and,
//! for a locked orientation, `log(R_Aᵀ R_B)`. A coupling `q_f = m q_l + o` is the row
//! `q̇_f − m q̇_l` with residual `q_f − m q_l − o` and no drift.

use nalgebra::{DVector, Vector3};

use crate::data::Data;
use crate::kinematics::rotation_log;
use crate::model::{Components, LoopClosure, Model};
use crate::spatial::{Motion, Transform};
use crate::{forward_kinematics, forward_kinematics_motion};

/// World poses of closure `l`'s frames A and B, from the last forward kinematics.
pub fn loop_frames(data: &Data, l: &LoopClosure) -> (Transform, Transform) {
    (data.x_world_body[l.body_a] * l.x_body_a_frame, data.x_world_body[l.body_b] * l.x_body_b_frame)
}

/// Writes the `components` of `v` (frame-A axes) to `out` from row `row`; returns the
/// next row.
fn select(l: &LoopClosure, components: Components, v: &Vector3<f64>, out: &mut [f64], row: usize) -> usize {
    let [u1, u2] = &l.perpendicular;
    match components {
        Components::None => row,
        Components::Axis => {
            out[row] = l.axis.dot(v);
            row + 1
        }
        Components::Perpendicular => {
            out[row] = u1.dot(v);
            out[row + 1] = u2.dot(v);
            row + 2
        }
        Components::All => {
            out[row..row + 3].copy_from_slice(v.as_slice());
            row + 3
        }
    }
}

/// Writes the rows of the relative motion `m` (frame C) of closure `l` from `row`.
fn select_motion(l: &LoopClosure, m: &Motion, out: &mut [f64], row: usize) -> usize {
    let row = select(l, l.kind().linear(), &m.linear, out, row);
    select(l, l.kind().angular(), &m.angular, out, row)
}

/// Frame C of closure `l` (frame A's axes at frame B's origin) and frame B, world.
fn frame_c(data: &Data, l: &LoopClosure) -> (Transform, Transform) {
    let (a, b) = loop_frames(data, l);
    (Transform::new(a.rotation, b.translation), b)
}

/// [m or rad] the residual e(q) of every row (zero on the constraint manifold),
/// written to `data.constraints.residual`. Runs [`forward_kinematics`].
pub fn constraint_residual<'a>(model: &Model, data: &'a mut Data, q: &DVector<f64>) -> &'a DVector<f64> {
    forward_kinematics(model, data, q);
    let mut out = std::mem::take(&mut data.constraints.residual);
    let mut row = 0;
    for l in model.loops() {
        let (a, b) = loop_frames(data, l);
        let r_ab = a.rotation.transpose() * b.rotation;
        let d = a.rotation.transpose() * (b.translation - a.translation);
        row = select(l, l.kind().linear(), &d, out.as_mut_slice(), row);
        let angular = match l.kind().angular() {
            Components::All => rotation_log(&r_ab),
            _ => l.axis.cross(&(r_ab * l.axis.into_inner())),
        };
        row = select(l, l.kind().angular(), &angular, out.as_mut_slice(), row);
    }
    for c in model.couplings() {
        out[row] = q[c.follower_q] - c.spec.multiplier * q[c.leader_q] - c.spec.offset;
        row += 1;
    }
    data.constraints.residual = out;
    &data.constraints.residual
}

/// The Jacobian J(q) of the velocity rows (rows × nv), written to
/// `data.constraints.jacobian`; needs the poses of the last [`forward_kinematics`].
pub(crate) fn fill_jacobian(model: &Model, data: &mut Data) {
    let mut jacobian = std::mem::take(&mut data.constraints.jacobian);
    jacobian.fill(0.0);
    let mut column = [0.0; 6];
    for v in 0..model.nv() {
        let body = model.dof_body(v);
        let joint = model.joint(body);
        let c = v - model.idx_v(body - 1);
        let s_world = joint.subspace_column_in(&data.x_world_body[body], c);
        let mut row = 0;
        for l in model.loops() {
            let rows = l.kind().rows();
            let sign = model.supports(body, l.body_b) as i32 - model.supports(body, l.body_a) as i32;
            if sign != 0 {
                let (x_world_c, _) = frame_c(data, l);
                let m = x_world_c.inverse_act_motion(&s_world).scale(sign as f64);
                select_motion(l, &m, &mut column, 0);
                for (r, value) in column[..rows].iter().enumerate() {
                    jacobian[(row + r, v)] = *value;
                }
            }
            row += rows;
        }
    }
    let first = model.n_constraint_rows() - model.couplings().len();
    for (r, c) in model.couplings().iter().enumerate() {
        jacobian[(first + r, c.follower)] = 1.0;
        jacobian[(first + r, c.leader)] -= c.spec.multiplier;
    }
    data.constraints.jacobian = jacobian;
}

/// The Jacobian J(q) of the equality rows (rows × nv; a closure's rows are its
/// translation components, then its rotation components, in frame A's axes at frame
/// B's origin), written to `data.constraints.jacobian`. Runs [`forward_kinematics`].
pub fn constraint_jacobian<'a>(model: &Model, data: &'a mut Data, q: &DVector<f64>) -> &'a nalgebra::DMatrix<f64> {
    forward_kinematics(model, data, q);
    fill_jacobian(model, data);
    &data.constraints.jacobian
}

/// The drift γ = J̇ q̇ of the equality rows (`J q̈ + γ` is the rows' acceleration),
/// written to `data.constraints.drift`; needs the last [`forward_kinematics_motion`]
/// with q̈ = 0.
pub(crate) fn fill_drift(model: &Model, data: &mut Data) {
    let mut drift = std::mem::take(&mut data.constraints.drift);
    let mut column = [0.0; 6];
    let mut row = 0;
    let world = |data: &Data, i: usize, m: &Motion| data.x_world_body[i].act_motion(m);
    for l in model.loops() {
        let (x_world_c, b) = frame_c(data, l);
        let (v_a, v_b) = (world(data, l.body_a, &data.v[l.body_a]), world(data, l.body_b, &data.v[l.body_b]));
        let (a_a, a_b) = (world(data, l.body_a, &data.a[l.body_a]), world(data, l.body_b, &data.a[l.body_b]));
        let p_b = b.translation;
        // Frame C turns with body A; its origin moves with body B's point p_B.
        let p_b_dot = v_b.linear + v_b.angular.cross(&p_b);
        let v_c = Motion::new(v_a.angular, p_b_dot - v_a.angular.cross(&p_b));
        let v_rel = v_b - v_a;
        let m = x_world_c.inverse_act_motion(&(a_b - a_a - v_c.cross(&v_rel)));
        let rows = l.kind().rows();
        select_motion(l, &m, &mut column, 0);
        drift.as_mut_slice()[row..row + rows].copy_from_slice(&column[..rows]);
        row += rows;
    }
    drift.as_mut_slice()[row..].fill(0.0);
    data.constraints.drift = drift;
}

/// The drift γ = J̇ q̇ of the equality rows at (q, q̇), written to
/// `data.constraints.drift`. Runs [`forward_kinematics_motion`] with q̈ = 0.
pub fn constraint_drift<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &DVector<f64>,
    qd: &DVector<f64>,
) -> &'a DVector<f64> {
    forward_kinematics_motion(model, data, q, qd, None);
    fill_drift(model, data);
    &data.constraints.drift
}
