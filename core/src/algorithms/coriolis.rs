//! The Christoffel-consistent Coriolis matrix C(q, q̇) of (5.24) in O(n²).
//!
//! Each body contributes Jᵀ(I J̇ + B(I, v) J) with the body-level factorisation
//! B(I, v) = ½[(v ×*) I + (I v) ×̄* − I (v ×)], where `(f ×̄*) m = m ×* f`
//! (Echeandia and Wensing, "Numerical methods to compute the Coriolis matrix and
//! Christoffel symbols for rigid-body systems", J. Comput. Nonlinear Dyn. 16, 2021:
//! this B makes C Christoffel-consistent, so Ḋ − 2C is skew-symmetric). In world axes,
//! with Sⱼ the joint axes, Ṡⱼ = vⱼ × Sⱼ, and subtree sums Iᶜₖ and Bᶜₖ:
//! C_kj = Sₖ · (Iᶜₖ Ṡⱼ + Bᶜₖ Sⱼ) when j ⪯ k, and Sₖ · (Iᶜⱼ Ṡⱼ + Bᶜⱼ Sⱼ) when k ≺ j.
//! Tests hold it to the Christoffel symbols of [`crate::christoffel_symbols`] and to
//! the textbook path.

use nalgebra::{DMatrix, DVector, Matrix6};

use super::check;
use super::christoffel::prepare;
use super::kinematics::block;
use crate::data::Data;
use crate::model::Model;
use crate::spatial::{Force, Motion, skew};

/// The Coriolis matrix with c_kj = Σᵢ c_ijk q̇ᵢ (5.24), for which Ḋ − 2C is
/// skew-symmetric and C q̇ + φ is the bias. Written to `data.coriolis`.
pub fn coriolis_matrix<'a>(model: &Model, data: &'a mut Data, q: &DVector<f64>, qd: &DVector<f64>) -> &'a DMatrix<f64> {
    check::joint_vector(model, qd, "qd");
    prepare(model, data, q);
    let n = model.n_bodies();
    // World-axis velocities, joint-axis rates and body-level B matrices.
    data.v[0] = Motion::zero();
    for i in 1..n {
        let p = model.parent(i);
        let columns = block(model, i);
        let mut v = data.v[p];
        for c in columns.clone() {
            v = v + data.s_world[c].scale(qd[c]);
        }
        data.v[i] = v;
        for c in columns {
            data.s_dot_world[c] = v.cross(&data.s_world[c]);
        }
        let inertia = model.inertia(i).transformed(&data.x_world_body[i]);
        let i_mat = inertia.to_matrix();
        let momentum = inertia.mul_motion(&v);
        data.coriolis_composite[i] = (force_cross_matrix(&v) * i_mat + swapped_force_cross_matrix(&momentum)
            - i_mat * motion_cross_matrix(&v))
            * 0.5;
    }
    for i in (1..n).rev() {
        let p = model.parent(i);
        if p != 0 {
            let b = data.coriolis_composite[i];
            data.coriolis_composite[p] += b;
        }
    }
    data.coriolis.fill(0.0);
    for k in 1..n {
        let ic = &data.composite_world[k];
        let bc = &data.coriolis_composite[k];
        let mut j = k;
        // j ⪯ k: C_kj = Sₖ · (Iᶜₖ Ṡⱼ + Bᶜₖ Sⱼ); and the mirror entry C_jk = Sⱼ · (Iᶜₖ Ṡₖ + Bᶜₖ Sₖ).
        while j != 0 {
            for ck in block(model, k) {
                for cj in block(model, j) {
                    let (s_k, s_j) = (&data.s_world[ck], &data.s_world[cj]);
                    let f_kj = ic.mul_motion(&data.s_dot_world[cj]) + Force::from_vector(&(bc * s_j.to_vector()));
                    data.coriolis[(ck, cj)] = s_k.dot(&f_kj);
                    if j != k {
                        let f_jk = ic.mul_motion(&data.s_dot_world[ck]) + Force::from_vector(&(bc * s_k.to_vector()));
                        data.coriolis[(cj, ck)] = s_j.dot(&f_jk);
                    }
                }
            }
            j = model.parent(j);
        }
    }
    &data.coriolis
}

/// The 6 × 6 matrix of `m ↦ v ×m m` (`[angular; linear]` ordering).
fn motion_cross_matrix(v: &Motion) -> Matrix6<f64> {
    let mut m = Matrix6::zeros();
    let w = skew(&v.angular);
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(&w);
    m.fixed_view_mut::<3, 3>(3, 0).copy_from(&skew(&v.linear));
    m.fixed_view_mut::<3, 3>(3, 3).copy_from(&w);
    m
}

/// The 6 × 6 matrix of `f ↦ v ×f f` (`[torque; force]` ordering): −(v ×m)ᵀ.
fn force_cross_matrix(v: &Motion) -> Matrix6<f64> {
    -motion_cross_matrix(v).transpose()
}

/// The 6 × 6 matrix of `m ↦ m ×f f` for a fixed force `f`.
fn swapped_force_cross_matrix(f: &Force) -> Matrix6<f64> {
    let mut m = Matrix6::zeros();
    let n = -skew(&f.torque);
    let fl = -skew(&f.force);
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(&n);
    m.fixed_view_mut::<3, 3>(0, 3).copy_from(&fl);
    m.fixed_view_mut::<3, 3>(3, 0).copy_from(&fl);
    m
}
