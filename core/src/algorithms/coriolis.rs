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
//!
//! B is cheaper than its definition: see [`CoriolisFactor`]. Per column k the force
//! Fₖ = Iᶜₖ Sₖ, the 3-vector gₖ with Sₖ · (Bᶜₖ m) = gₖ · m_angular, and the force
//! Hₖ = Iᶜₖ Ṡₖ + Bᶜₖ Sₖ are formed once; each entry is then one or two dot products:
//! C_kj = Fₖ · Ṡⱼ + gₖ · Sⱼ,angular and C_jk = Sⱼ · Hₖ.

use nalgebra::{DMatrix, DVector, Matrix3, Vector3};

use super::check;
use super::christoffel::{accumulate_composites, world_bodies};
use super::kinematics::block;
use crate::data::Data;
use crate::model::Model;
use crate::spatial::{Force, Motion, SpatialInertia, skew};

/// The body-level Coriolis factor B(I, v) of one body (or its sum over a subtree), in
/// the axes and about the origin of I and v (world axes, world origin here).
///
/// With I = (m, h, Ī) and v = (ω, u), write the momentum I v = (n, p) (n = Īω + h × u
/// [kg m²/s] about the origin, p = m u + ω × h [kg m/s]). Expanding the three terms
/// block by block, B's columns for the linear part of a motion vanish (the Jacobi
/// identity), and B maps a motion (a, b) to the force
/// `torque = T a`, `force = a × p`, with
/// T = ½([ω]× Ī − Ī [ω]× − [u]× [h]× − [h]× [u]× − [n]×) [kg m²/s].
/// Twelve numbers instead of a 6 × 6 matrix; linear in I, so subtree sums add up.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct CoriolisFactor {
    /// [kg m²/s] `T`: torque per unit angular part of the motion.
    pub(crate) torque: Matrix3<f64>,
    /// [kg m/s] `p`: the linear momentum, force = (angular part) × p.
    pub(crate) momentum: Vector3<f64>,
}

impl CoriolisFactor {
    /// B(I, v) of a body of inertia `inertia` moving with `v` (same frame).
    fn of(inertia: &SpatialInertia, v: &Motion) -> Self {
        let (w, u, h) = (&v.angular, &v.linear, &inertia.first_moment);
        let momentum = inertia.mul_motion(v);
        // [ω]× Ī − Ī [ω]× = M + Mᵀ with M = [ω]× Ī (Ī symmetric);
        // [u]× [h]× + [h]× [u]× = h uᵀ + u hᵀ − 2 (u · h) 𝟙.
        let m = skew(w) * inertia.inertia_origin;
        let mut t = (m + m.transpose() - h * u.transpose() - u * h.transpose() - skew(&momentum.torque)) * 0.5;
        let uh = u.dot(h);
        for c in 0..3 {
            t[(c, c)] += uh;
        }
        CoriolisFactor { torque: t, momentum: momentum.force }
    }

    /// B m.
    fn mul_motion(&self, m: &Motion) -> Force {
        Force::new(m.angular.cross(&self.momentum), self.torque * m.angular)
    }

    /// The 3-vector g with `s · (B m) = g · m.angular` for every motion m.
    fn transpose_mul_motion(&self, s: &Motion) -> Vector3<f64> {
        self.torque.tr_mul(&s.angular) + self.momentum.cross(&s.linear)
    }
}

impl std::ops::AddAssign for CoriolisFactor {
    fn add_assign(&mut self, rhs: CoriolisFactor) {
        self.torque += rhs.torque;
        self.momentum += rhs.momentum;
    }
}

/// The Coriolis matrix with c_kj = Σᵢ c_ijk q̇ᵢ (5.24), for which Ḋ − 2C is
/// skew-symmetric and C q̇ + φ is the bias. Written to `data.coriolis` [N m s/rad];
/// also fills `data.s_world`, `data.s_dot_world`, `data.composite_world` and
/// `data.v` (world axes, about the world origin).
pub fn coriolis_matrix<'a>(model: &Model, data: &'a mut Data, q: &DVector<f64>, qd: &DVector<f64>) -> &'a DMatrix<f64> {
    check::joint_vector(model, qd, "qd");
    world_bodies(model, data, q);
    let n = model.n_bodies();
    // World-axis velocities, joint-axis rates and body-level factors B.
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
        // `composite_world[i]` still holds body i alone here.
        data.coriolis_composite[i] = CoriolisFactor::of(&data.composite_world[i], &v);
    }
    accumulate_composites(model, data);
    for i in (1..n).rev() {
        let p = model.parent(i);
        if p != 0 {
            let b = data.coriolis_composite[i];
            data.coriolis_composite[p] += b;
        }
    }
    data.coriolis.as_mut_slice().fill(0.0);
    for k in 1..n {
        let ic = &data.composite_world[k];
        let bc = &data.coriolis_composite[k];
        for ck in block(model, k) {
            let s_k = &data.s_world[ck];
            let f_k = ic.mul_motion(s_k);
            let g_k = bc.transpose_mul_motion(s_k);
            let h_k = ic.mul_motion(&data.s_dot_world[ck]) + bc.mul_motion(s_k);
            // j ⪯ k: C_kj = Fₖ · Ṡⱼ + gₖ · Sⱼ; and the mirror entry C_jk = Sⱼ · Hₖ.
            for cj in block(model, k) {
                data.coriolis[(ck, cj)] = data.s_dot_world[cj].dot(&f_k) + g_k.dot(&data.s_world[cj].angular);
            }
            let mut j = model.parent(k);
            while j != 0 {
                for cj in block(model, j) {
                    let s_j = &data.s_world[cj];
                    data.coriolis[(ck, cj)] = data.s_dot_world[cj].dot(&f_k) + g_k.dot(&s_j.angular);
                    data.coriolis[(cj, ck)] = s_j.dot(&h_k);
                }
                j = model.parent(j);
            }
        }
    }
    &data.coriolis
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix6, Vector6};

    /// The 6 × 6 matrix of `m ↦ v ×m m` (`[angular; linear]` ordering).
    fn motion_cross_matrix(v: &Motion) -> Matrix6<f64> {
        let mut m = Matrix6::zeros();
        let w = skew(&v.angular);
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&w);
        m.fixed_view_mut::<3, 3>(3, 0).copy_from(&skew(&v.linear));
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&w);
        m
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

    #[test]
    fn factor_matches_the_dense_definition() {
        let i_c = Matrix3::new(0.3, 0.01, -0.02, 0.01, 0.4, 0.03, -0.02, 0.03, 0.5);
        let inertia = SpatialInertia::from_mass_com_inertia(2.5, Vector3::new(0.1, -0.2, 0.3), i_c);
        let v = Motion::new(Vector3::new(0.3, -1.4, 0.2), Vector3::new(1.0, 0.5, -0.6));
        let i_mat = inertia.to_matrix();
        let dense = (-motion_cross_matrix(&v).transpose() * i_mat
            + swapped_force_cross_matrix(&inertia.mul_motion(&v))
            - i_mat * motion_cross_matrix(&v))
            * 0.5;
        let b = CoriolisFactor::of(&inertia, &v);
        let m = Motion::new(Vector3::new(-0.5, 0.9, 0.1), Vector3::new(0.3, -0.8, 0.6));
        let s = Motion::new(Vector3::new(0.2, 0.4, -0.7), Vector3::new(-0.1, 0.6, 0.5));
        let expected: Vector6<f64> = dense * m.to_vector();
        assert!((b.mul_motion(&m).to_vector() - expected).norm() < 1e-14);
        let pairing = s.to_vector().dot(&expected);
        assert!((b.transpose_mul_motion(&s).dot(&m.angular) - pairing).abs() < 1e-14);
    }
}
