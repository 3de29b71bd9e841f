//! Recursive Newton–Euler inverse dynamics (Featherstone, *RBDA* §5.3, table 5.1;
//! the chapter's section 5.5), with external wrenches, the gravity vector φ(q) and
//! the bias C(q, q̇) q̇ + φ(q).

use nalgebra::DVector;

use super::check;
use super::kinematics::{block, placement};
use crate::data::Data;
use crate::model::Model;
use crate::spatial::{Force, Motion};

/// Joint torques τ = D(q) q̈ + C(q, q̇) q̇ + φ(q) that produce `qdd` at (`q`, `qd`)
/// (D with the armatures r² I_m; friction is the simulator's, not RNEA's).
/// Written to `data.tau`; `data.f` holds every joint's transmitted wrench.
pub fn rnea<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    qdd: &DVector<f64>,
) -> &'a DVector<f64> {
    check::joint_vector(model, qd, "qd");
    check::joint_vector(model, qdd, "qdd");
    inverse_dynamics(model, data, q, Some(qd), Some(qdd), None);
    &data.tau
}

/// RNEA with external wrenches: `f_ext[i]` is the wrench the environment applies
/// *on* body `i` (force \[N\] and moment about the body origin [N m], body frame; entry
/// 0 is ignored). τ = D q̈ + C q̇ + φ − Σ Jᵢᵀ f_ext,i. Written to `data.tau`.
///
/// The chapter's h_e of (5.26) is the wrench the end effector exerts on the
/// environment: pass `f_ext = −h_e`.
pub fn rnea_with_external<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    qdd: &DVector<f64>,
    f_ext: &[Force],
) -> &'a DVector<f64> {
    check::joint_vector(model, qd, "qd");
    check::joint_vector(model, qdd, "qdd");
    check::wrench_vector(model, f_ext);
    inverse_dynamics(model, data, q, Some(qd), Some(qdd), Some(f_ext));
    &data.tau
}

/// The gravity torques φ(q) = ∂P/∂q (RNEA at rest). Written to `data.gravity`.
pub fn gravity_vector<'a>(model: &Model, data: &'a mut Data, q: &DVector<f64>) -> &'a DVector<f64> {
    inverse_dynamics(model, data, q, None, None, None);
    data.gravity.copy_from(&data.tau);
    &data.gravity
}

/// The bias C(q, q̇) q̇ + φ(q) (RNEA with q̈ = 0; Pinocchio's `nonLinearEffects`).
/// Written to `data.bias`.
pub fn bias<'a>(model: &Model, data: &'a mut Data, q: &DVector<f64>, qd: &DVector<f64>) -> &'a DVector<f64> {
    check::joint_vector(model, qd, "qd");
    inverse_dynamics(model, data, q, Some(qd), None, None);
    data.bias.copy_from(&data.tau);
    &data.bias
}

/// The recursion itself; `None` stands for zero velocities, accelerations, wrenches.
fn inverse_dynamics(
    model: &Model,
    data: &mut Data,
    q: &DVector<f64>,
    qd: Option<&DVector<f64>>,
    qdd: Option<&DVector<f64>>,
    f_ext: Option<&[Force]>,
) {
    check::configuration(model, q);
    // Gravity enters as a fictitious acceleration of the base (erratum 9 of the digest).
    data.v[0] = Motion::zero();
    data.a[0] = Motion::new(nalgebra::Vector3::zeros(), -model.gravity());
    for i in 1..model.n_bodies() {
        let joint = model.joint(i);
        let range = block(model, i);
        let x = placement(model, q, i);
        data.x_parent_body[i] = x;
        data.x_world_body[i] = data.x_world_body[model.parent(i)] * x;
        let p = model.parent(i);
        let v_joint = qd.map_or(Motion::zero(), |v| joint.motion_of(&v.as_slice()[range.clone()]));
        let a_joint = qdd.map_or(Motion::zero(), |a| joint.motion_of(&a.as_slice()[range]));
        let v = x.inverse_act_motion(&data.v[p]) + v_joint;
        let a = x.inverse_act_motion(&data.a[p]) + a_joint + v.cross(&v_joint);
        let inertia = model.inertia(i);
        let mut f = inertia.mul_motion(&a) + v.cross_force(&inertia.mul_motion(&v));
        if let Some(f_ext) = f_ext {
            f -= f_ext[i];
        }
        data.v[i] = v;
        data.a[i] = a;
        data.f[i] = f;
    }
    for i in (1..model.n_bodies()).rev() {
        let joint = model.joint(i);
        let range = block(model, i);
        let start = range.start;
        joint.project_force(&data.f[i], &mut data.tau.as_mut_slice()[range]);
        if joint.kind.is_scalar() {
            data.tau[start] += joint.actuator.armature() * qdd.map_or(0.0, |a| a[start]);
        }
        let p = model.parent(i);
        if p != 0 {
            let f_parent = data.x_parent_body[i].act_force(&data.f[i]);
            data.f[p] += f_parent;
        }
    }
}
