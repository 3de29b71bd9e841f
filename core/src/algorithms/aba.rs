//! The articulated-body algorithm for forward dynamics q̈ = D⁻¹(τ − C q̇ − φ)
//! (Featherstone, *RBDA* §7.3, table 7.1).

use nalgebra::DVector;

use nalgebra::{Matrix3, Matrix6, Vector6};

use super::check;
use super::kinematics::{block, placement};
use crate::data::Data;
use crate::model::Model;
use crate::spatial::{Force, Motion};

/// Joint accelerations produced by torques `tau` at (`q`, `qd`), armatures included
/// (q̈ = D⁻¹(τ − C q̇ − φ) with D of [`crate::crba`]), written to `data.qdd`.
pub fn aba<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    tau: &DVector<f64>,
) -> &'a DVector<f64> {
    forward(model, data, q, qd, tau, None)
}

/// ABA with external wrenches `f_ext[i]` applied *on* body `i` (body frame, entry 0
/// ignored), as in [`crate::rnea_with_external`]. Written to `data.qdd`.
pub fn aba_with_external<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    tau: &DVector<f64>,
    f_ext: &[Force],
) -> &'a DVector<f64> {
    check::wrench_vector(model, f_ext);
    forward(model, data, q, qd, tau, Some(f_ext))
}

fn forward<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    tau: &DVector<f64>,
    f_ext: Option<&[Force]>,
) -> &'a DVector<f64> {
    check::configuration(model, q);
    check::joint_vector(model, qd, "qd");
    check::joint_vector(model, tau, "tau");
    let n = model.n_bodies();
    data.v[0] = Motion::zero();
    // Pass 1: kinematics, velocity-product accelerations, rigid-body bias forces.
    for i in 1..n {
        let joint = model.joint(i);
        let x = placement(model, q, i);
        data.x_parent_body[i] = x;
        data.x_world_body[i] = data.x_world_body[model.parent(i)] * x;
        let v_joint = joint.motion_of(&qd.as_slice()[block(model, i)]);
        let v = x.inverse_act_motion(&data.v[model.parent(i)]) + v_joint;
        let inertia = model.inertia(i);
        data.v[i] = v;
        data.aba_c[i] = v.cross(&v_joint);
        data.articulated[i] = inertia.to_matrix();
        let mut pa = v.cross_force(&inertia.mul_motion(&v));
        if let Some(f_ext) = f_ext {
            pa -= f_ext[i];
        }
        data.articulated_bias[i] = pa;
    }
    // Pass 2: articulated inertias and bias forces, tip to root.
    for i in (1..n).rev() {
        let joint = model.joint(i);
        let ia = data.articulated[i];
        let pa = data.articulated_bias[i].to_vector();
        // The inertia and bias handed to the parent: IA − U D⁻¹ Uᵀ, pA + IAᵃ c + U D⁻¹ u.
        let (ia_reduced, transmitted) = if joint.kind.is_scalar() {
            let s = joint.motion_subspace().to_vector();
            let u_vec = ia * s;
            let d = s.dot(&u_vec) + joint.actuator.armature();
            let u = tau[model.idx_v(i - 1)] - s.dot(&pa);
            data.aba_u[i] = u_vec;
            data.aba_d_u[i] = (d, u);
            (ia - u_vec * u_vec.transpose() / d, u_vec * (u / d))
        } else {
            let (u_mat, d_inv, u) = multi_dof_terms(joint, &ia, &pa, &tau.as_slice()[block(model, i)]);
            data.aba_multi[i] = (u_mat, d_inv, u);
            (ia - u_mat * d_inv * u_mat.transpose(), u_mat * (d_inv * u))
        };
        let p = model.parent(i);
        if p != 0 {
            let pa = pa + ia_reduced * data.aba_c[i].to_vector() + transmitted;
            let x = &data.x_parent_body[i];
            data.articulated[p] += x.act_articulated_inertia(&ia_reduced);
            data.articulated_bias[p] += x.act_force(&Force::from_vector(&pa));
        }
    }
    // Pass 3: accelerations, root to tip; gravity as a base acceleration.
    data.a[0] = Motion::new(nalgebra::Vector3::zeros(), -model.gravity());
    for i in 1..n {
        let joint = model.joint(i);
        let a_prime = data.x_parent_body[i].inverse_act_motion(&data.a[model.parent(i)]) + data.aba_c[i];
        let range = block(model, i);
        if joint.kind.is_scalar() {
            let (d, u) = data.aba_d_u[i];
            let qdd = (u - data.aba_u[i].dot(&a_prime.to_vector())) / d;
            data.qdd[range.start] = qdd;
            data.a[i] = a_prime + joint.motion_subspace().scale(qdd);
        } else {
            let (u_mat, d_inv, u) = &data.aba_multi[i];
            let qdd = d_inv * (u - u_mat.transpose() * a_prime.to_vector());
            let nv = joint.kind.nv();
            data.qdd.as_mut_slice()[range].copy_from_slice(&qdd.as_slice()[..nv]);
            data.a[i] = a_prime + joint.motion_of(qdd.as_slice());
        }
    }
    &data.qdd
}

/// `U = IA S`, `D⁻¹ = (Sᵀ IA S)⁻¹` and `u = τ − Sᵀ pA` of a spherical or free-flyer
/// joint, padded to 6 × 6 and 6 entries (the first `nv` are the joint's).
fn multi_dof_terms(
    joint: &crate::model::Joint,
    ia: &Matrix6<f64>,
    pa: &Vector6<f64>,
    tau: &[f64],
) -> (Matrix6<f64>, Matrix6<f64>, Vector6<f64>) {
    let nv = joint.kind.nv();
    let mut s = Matrix6::zeros();
    for c in 0..nv {
        s.set_column(c, &joint.subspace_column(c).to_vector());
    }
    let u_mat = ia * s;
    let d = s.transpose() * u_mat;
    let mut u = Vector6::zeros();
    for c in 0..nv {
        u[c] = tau[c] - s.column(c).dot(pa);
    }
    let mut d_inv = Matrix6::zeros();
    match nv {
        3 => {
            let block = d.fixed_view::<3, 3>(0, 0).into_owned();
            let inverse = block.cholesky().map_or(Matrix3::from_element(f64::NAN), |c| c.inverse());
            d_inv.fixed_view_mut::<3, 3>(0, 0).copy_from(&inverse);
        }
        _ => d_inv = d.cholesky().map_or(Matrix6::from_element(f64::NAN), |c| c.inverse()),
    }
    (u_mat, d_inv, u)
}
