//! Forward kinematics: poses, velocities and accelerations of every body and frame
//! (Featherstone, *RBDA* §3.5; the chapter's forward recursion 5.52–5.70).

use nalgebra::DVector;

use super::check;
use crate::data::Data;
use crate::model::Model;
use crate::spatial::{Motion, Transform};

/// Fills `data.x_parent_body` and `data.x_world_body` for the configuration `q`.
pub fn forward_kinematics(model: &Model, data: &mut Data, q: &DVector<f64>) {
    check::configuration(model, q);
    for i in 1..model.n_bodies() {
        place_body(model, data, q, i);
    }
}

/// [`forward_kinematics`] for body `body` and its ancestors only (the bodies whose
/// joints move it): their `data.x_parent_body` and `data.x_world_body`; the other
/// bodies' poses are left as they were.
pub(crate) fn forward_kinematics_support(model: &Model, data: &mut Data, q: &DVector<f64>, body: usize) {
    check::configuration(model, q);
    // Depth-first numbering: the ancestors of `body` are the bodies before it whose
    // subtree holds it, in root-to-tip order.
    for i in (1..=body).filter(|&i| model.supports(i, body)) {
        place_body(model, data, q, i);
    }
}

/// Writes body `i`'s `data.x_parent_body` and `data.x_world_body` at `q` (its parent's
/// world pose must be current).
#[inline(always)]
pub(crate) fn place_body(model: &Model, data: &mut Data, q: &DVector<f64>, i: usize) {
    let x_parent_body = placement(model, q, i);
    data.x_parent_body[i] = x_parent_body;
    data.x_world_body[i] = data.x_world_body[model.parent(i)] * x_parent_body;
}

/// Pose of body `i` in its parent body at configuration `q`.
#[inline(always)]
pub(crate) fn placement(model: &Model, q: &DVector<f64>, i: usize) -> Transform {
    let joint = model.joint(i);
    let iq = model.idx_q(i - 1);
    joint.x_parent_body(&q.as_slice()[iq..iq + joint.kind.nq()])
}

/// The entries of body `i`'s joint in a joint vector (velocity, acceleration, torque).
#[inline]
pub(crate) fn block(model: &Model, i: usize) -> std::ops::Range<usize> {
    let iv = model.idx_v(i - 1);
    iv..iv + model.joint(i).kind.nv()
}

/// Forward kinematics with motion: poses, then `data.v` and `data.a` (body frames,
/// gravity-free) for `q`, `qd` and `qdd` (`None` means zero accelerations).
pub fn forward_kinematics_motion(
    model: &Model,
    data: &mut Data,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    qdd: Option<&DVector<f64>>,
) {
    check::joint_vector(model, qd, "qd");
    if let Some(qdd) = qdd {
        check::joint_vector(model, qdd, "qdd");
    }
    forward_kinematics(model, data, q);
    // The world at rest (`rnea` and `aba` leave the fictitious base acceleration −g there).
    data.v[0] = Motion::zero();
    data.a[0] = Motion::zero();
    for i in 1..model.n_bodies() {
        let joint = model.joint(i);
        let range = block(model, i);
        let x = &data.x_parent_body[i];
        let p = model.parent(i);
        let v_joint = joint.motion_of(&qd.as_slice()[range.clone()]);
        let v = x.inverse_act_motion(&data.v[p]) + v_joint;
        let a_joint = qdd.map_or(Motion::zero(), |a| joint.motion_of(&a.as_slice()[range]));
        data.a[i] = x.inverse_act_motion(&data.a[p]) + a_joint + v.cross(&v_joint);
        data.v[i] = v;
    }
}

/// Fills `data.x_world_frame` from the body poses of the last [`forward_kinematics`].
pub fn update_frame_placements(model: &Model, data: &mut Data) {
    for (f, frame) in model.frames().iter().enumerate() {
        data.x_world_frame[f] = data.x_world_body[frame.body] * frame.x_body_frame;
    }
}

/// Pose of frame `frame` in the world, from the last [`forward_kinematics`].
pub fn frame_placement(model: &Model, data: &Data, frame: usize) -> Transform {
    let f = &model.frames()[frame];
    data.x_world_body[f.body] * f.x_body_frame
}

/// Where a quantity of a frame is expressed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Expressed {
    /// In world axes, about the frame's origin (linear parts are those of the origin).
    World,
    /// In the frame's own axes, about its origin.
    Local,
}

/// [rad/s, m/s] spatial velocity of frame `frame` (angular velocity and linear
/// velocity of its origin), from the last [`forward_kinematics_motion`].
pub fn frame_velocity(model: &Model, data: &Data, frame: usize, expressed: Expressed) -> Motion {
    let f = &model.frames()[frame];
    let v_local = f.x_body_frame.inverse_act_motion(&data.v[f.body]);
    express(&frame_placement(model, data, frame), v_local, expressed)
}

/// [rad/s², m/s²] classical acceleration of frame `frame`: its angular acceleration
/// and the linear acceleration of its origin (`d/dt` of the origin's velocity, not
/// the spatial acceleration), from the last [`forward_kinematics_motion`].
pub fn frame_classical_acceleration(model: &Model, data: &Data, frame: usize, expressed: Expressed) -> Motion {
    let f = &model.frames()[frame];
    let v = f.x_body_frame.inverse_act_motion(&data.v[f.body]);
    let a = f.x_body_frame.inverse_act_motion(&data.a[f.body]);
    let classical = Motion::new(a.angular, a.linear + v.angular.cross(&v.linear));
    express(&frame_placement(model, data, frame), classical, expressed)
}

/// The drift term J̇ q̇ of frame `frame`'s Jacobian (rows as in
/// [`crate::frame_jacobian`]: `linear` the origin's, `angular`): the frame's classical
/// acceleration when q̈ = 0. Runs [`forward_kinematics_motion`] with `qdd = None`.
pub fn frame_jacobian_derivative_times_velocity(
    model: &Model,
    data: &mut Data,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    frame: usize,
    expressed: Expressed,
) -> Motion {
    forward_kinematics_motion(model, data, q, qd, None);
    frame_classical_acceleration(model, data, frame, expressed)
}

/// A local (frame-axes) motion re-expressed as asked, keeping the frame's origin.
fn express(x_world_frame: &Transform, local: Motion, expressed: Expressed) -> Motion {
    match expressed {
        Expressed::Local => local,
        Expressed::World => Motion::new(x_world_frame.rotation * local.angular, x_world_frame.rotation * local.linear),
    }
}
