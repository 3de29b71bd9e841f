//! The articulated-body algorithm for forward dynamics q̈ = D⁻¹(τ − C q̇ − φ)
//! (Featherstone, *RBDA* §7.3, table 7.1), in world axes as Pinocchio does it.
//!
//! Every spatial quantity is expressed in world axes about the world origin: the
//! motion-subspace columns, velocities, the bodies' inertias (10 parameters, turned into
//! 6 × 6 articulated inertias once) and the articulated bias forces. In one frame a
//! child's articulated inertia and bias are added to its parent's as they are: no 6 × 6
//! transform walks up the tree, only a rank-one update per joint.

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
    forward(model, data, q, qd, tau, None, None)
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
    forward(model, data, q, qd, tau, Some(f_ext), None)
}

/// ABA with the one-degree-of-freedom joints marked in `locked` (one entry per velocity
/// coordinate) held still: Featherstone's hybrid dynamics (*RBDA* §9.2), q̈ = 0 on the
/// locked joints and the others' accelerations under `tau` (and the wrenches `f_ext`
/// on the bodies, body frames, as in [`aba_with_external`]), written to `data.qdd`. A
/// locked joint's articulated inertia passes to its parent whole, so no mass matrix is
/// formed or factorised. For each locked coordinate `data.tau` receives the torque
/// [N m or N] the joint must transmit to hold it (the row of D q̈ + C q̇ + φ − Jᵀ f_ext);
/// its other entries are left as they were. Equal to solving D(q) q̈ = τ − bias with
/// the locked rows replaced by q̈ₖ = 0.
///
/// # Panics
/// When `locked` does not have `nv` entries or marks a coordinate of a spherical or
/// free-flyer joint (only one-degree-of-freedom joints lock).
pub fn aba_locked<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    tau: &DVector<f64>,
    f_ext: Option<&[Force]>,
    locked: &[bool],
) -> &'a DVector<f64> {
    if let Some(f_ext) = f_ext {
        check::wrench_vector(model, f_ext);
    }
    check::lock_mask(model, locked);
    forward(model, data, q, qd, tau, f_ext, Some(locked))
}

fn forward<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    tau: &DVector<f64>,
    f_ext: Option<&[Force]>,
    locked: Option<&[bool]>,
) -> &'a DVector<f64> {
    check::configuration(model, q);
    check::joint_vector(model, qd, "qd");
    check::joint_vector(model, tau, "tau");
    let n = model.n_bodies();
    data.v[0] = Motion::zero();
    data.v_world[0] = Motion::zero();
    // Pass 1, root to tip: poses, velocities (body frame and world), the world
    // motion-subspace columns, velocity-product accelerations c = v × S q̇ and the
    // rigid-body inertias and bias forces, all in world axes.
    for i in 1..n {
        let joint = model.joint(i);
        let parent = model.parent(i);
        let x = placement(model, q, i);
        let x_world = data.x_world_body[parent] * x;
        data.x_parent_body[i] = x;
        data.x_world_body[i] = x_world;
        let range = block(model, i);
        let rates = &qd.as_slice()[range.clone()];
        let v_joint = joint.motion_of(rates);
        data.v[i] = x.inverse_act_motion(&data.v[parent]) + v_joint;
        let v_joint_world = if joint.kind.is_scalar() {
            let s = joint.subspace_column_in(&x_world, 0);
            data.s_world[range.start] = s;
            s.scale(rates[0])
        } else {
            for (c, column) in range.clone().enumerate() {
                data.s_world[column] = joint.subspace_column_in(&x_world, c);
            }
            x_world.act_motion(&v_joint)
        };
        let v = data.v_world[parent] + v_joint_world;
        data.v_world[i] = v;
        data.aba_c[i] = v.cross(&v_joint_world);
        let inertia = model.inertia_in(i, &x_world);
        data.articulated[i] = inertia.to_matrix();
        let mut pa = v.cross_force(&inertia.mul_motion(&v));
        if let Some(f_ext) = f_ext {
            pa -= x_world.act_force(&f_ext[i]);
        }
        data.articulated_bias[i] = pa;
    }
    let is_locked = |k: usize| locked.is_some_and(|l| l[k]);
    // Pass 2, tip to root: articulated inertias and bias forces. In world axes the
    // parent receives IA − U D⁻¹ Uᵀ and pA + (IA − U D⁻¹ Uᵀ) c + U D⁻¹ u as they are
    // (IA and pA + IA c through a locked joint).
    for i in (1..n).rev() {
        let joint = model.joint(i);
        let range = block(model, i);
        let ia = data.articulated[i];
        let pa = data.articulated_bias[i].to_vector();
        let c = data.aba_c[i].to_vector();
        let p = model.parent(i);
        if joint.kind.is_scalar() {
            let s = data.s_world[range.start].to_vector();
            let u_vec = ia * s;
            let d = s.dot(&u_vec) + joint.actuator.armature();
            let u = tau[range.start] - s.dot(&pa);
            data.aba_u[i] = u_vec;
            data.aba_d_u[i] = (d, u);
            if is_locked(range.start) {
                if p != 0 {
                    data.articulated[p] += ia;
                    data.articulated_bias[p] += Force::from_vector(&(pa + ia * c));
                }
            } else if p != 0 {
                let transmitted = pa + ia * c + u_vec * ((u - u_vec.dot(&c)) / d);
                data.articulated[p] += ia;
                data.articulated[p].ger(-1.0 / d, &u_vec, &u_vec, 1.0);
                data.articulated_bias[p] += Force::from_vector(&transmitted);
            }
        } else {
            let (u_mat, d_inv, u) = multi_dof_terms(&data.s_world[range.clone()], &ia, &pa, &tau.as_slice()[range]);
            data.aba_multi[i] = (u_mat, d_inv, u);
            if p != 0 {
                let ia_reduced = ia - u_mat * d_inv * u_mat.transpose();
                let transmitted = pa + ia_reduced * c + u_mat * (d_inv * u);
                data.articulated[p] += ia_reduced;
                data.articulated_bias[p] += Force::from_vector(&transmitted);
            }
        }
    }
    // Pass 3, root to tip: accelerations in world axes; gravity as a base acceleration.
    data.a_world[0] = Motion::new(nalgebra::Vector3::zeros(), -model.gravity());
    for i in 1..n {
        let joint = model.joint(i);
        let a_prime = data.a_world[model.parent(i)] + data.aba_c[i];
        let range = block(model, i);
        if joint.kind.is_scalar() {
            let (d, u) = data.aba_d_u[i];
            // The torque imbalance τ − Sᵀ(IA a′ + pA) that q̈ must take up.
            let imbalance = u - data.aba_u[i].dot(&a_prime.to_vector());
            let k = range.start;
            if is_locked(k) {
                data.qdd[k] = 0.0;
                data.tau[k] = tau[k] - imbalance;
                data.a_world[i] = a_prime;
            } else {
                let qdd = imbalance / d;
                data.qdd[k] = qdd;
                data.a_world[i] = a_prime + data.s_world[k].scale(qdd);
            }
        } else {
            let (u_mat, d_inv, u) = &data.aba_multi[i];
            let qdd = d_inv * (u - u_mat.transpose() * a_prime.to_vector());
            let mut a = a_prime;
            for (c, column) in range.clone().enumerate() {
                a = a + data.s_world[column].scale(qdd[c]);
            }
            data.a_world[i] = a;
            data.qdd.as_mut_slice()[range.clone()].copy_from_slice(&qdd.as_slice()[..range.len()]);
        }
    }
    &data.qdd
}

/// `U = IA S`, `D⁻¹ = (Sᵀ IA S)⁻¹` and `u = τ − Sᵀ pA` of a spherical or free-flyer
/// joint with world motion-subspace columns `columns`, padded to 6 × 6 and 6 entries
/// (the first `columns.len()` are the joint's).
fn multi_dof_terms(
    columns: &[Motion],
    ia: &Matrix6<f64>,
    pa: &Vector6<f64>,
    tau: &[f64],
) -> (Matrix6<f64>, Matrix6<f64>, Vector6<f64>) {
    let nv = columns.len();
    let mut s = Matrix6::zeros();
    for (c, column) in columns.iter().enumerate() {
        s.set_column(c, &column.to_vector());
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
