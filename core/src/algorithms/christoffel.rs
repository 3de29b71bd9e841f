//! Christoffel symbols c_ijk of (5.22) and the Christoffel-consistent Coriolis
//! matrix C(q, q̇) of (5.24), from the exact partial derivatives ∂D/∂q.
//!
//! With world-axis motion subspaces Sᵢ and composite inertias Iᶜᵢ, and j ⪯ k
//! (j = k or an ancestor of k), D_kj = Sₖ · (Iᶜₖ Sⱼ). A joint i moves rigidly what
//! it carries, so ∂Sₖ/∂qᵢ = Sᵢ × Sₖ when i ⪯ k and ∂Iᶜₖ/∂qᵢ = Sᵢ ×* Iᶜᵢ − Iᶜᵢ Sᵢ×
//! when k ≺ i. Hence ∂D_kj/∂qᵢ is:
//! - 0 when i ⪯ j (the whole term moves rigidly, inner products are invariant);
//! - (Sᵢ ×* Iᶜₖ Sₖ) · Sⱼ when j ≺ i ⪯ k;
//! - Sₖ · (Sᵢ ×* Iᶜᵢ Sⱼ − Iᶜᵢ (Sᵢ × Sⱼ)) when k ≺ i;
//! - 0 otherwise.
//!
//! O(n³) for the whole tensor. The textbook path ([`crate::textbook`]) computes the
//! same derivatives from the centre-of-mass Jacobians; tests hold the two together.
//! [`crate::coriolis_matrix`] computes C(q, q̇) in O(n²) without the tensor.

use nalgebra::DVector;

use super::check;
use super::kinematics::placement;
use crate::data::Data;
use crate::model::Model;
use crate::spatial::{SpatialInertia, sin_cos, sin_cos_pair};

/// Prepares `data.s_world` (per velocity coordinate) and `data.composite_world`
/// (per body, the subtree's composite inertia) for configuration `q`.
pub(crate) fn prepare(model: &Model, data: &mut Data, q: &DVector<f64>) {
    world_bodies(model, data, q);
    accumulate_composites(model, data);
}

/// Forward kinematics for `q` and, in the same pass, each body's motion-subspace
/// columns `data.s_world` and its own spatial inertia `data.composite_world[i]` in world
/// axes, about the world origin (not yet summed over subtrees: see
/// [`accumulate_composites`]).
#[inline(always)]
pub(crate) fn world_bodies(model: &Model, data: &mut Data, q: &DVector<f64>) {
    check::configuration(model, q);
    joint_sines(model, data, q);
    for i in 1..model.n_bodies() {
        let joint = model.joint(i);
        let x_parent_body = if joint.kind.is_rotational() {
            let (s, c) = data.sin_cos[i];
            joint.x_parent_body_rotated(s, c)
        } else {
            placement(model, q, i)
        };
        data.x_parent_body[i] = x_parent_body;
        let x = data.x_world_body[model.parent(i)] * x_parent_body;
        data.x_world_body[i] = x;
        let iv = model.idx_v(i - 1);
        for c in 0..joint.kind.nv() {
            data.s_world[iv + c] = joint.subspace_column_in(&x, c);
        }
        data.composite_world[i] = model.inertia_in(i, &x);
    }
}

/// `data.sin_cos[i]` for every revolute body `i` at `q`, two joints per call of
/// [`sin_cos_pair`]: independent of the placements, so the two lanes' polynomials and
/// the next pair's overlap the rest of the pass.
#[inline(always)]
fn joint_sines(model: &Model, data: &mut Data, q: &DVector<f64>) {
    let angle = |i: usize| q[model.idx_q(i - 1)];
    let mut pending = None;
    for i in (1..model.n_bodies()).filter(|&i| model.joint(i).kind.is_rotational()) {
        match pending.take() {
            None => pending = Some(i),
            Some(j) => {
                let (s, c) = sin_cos_pair([angle(j), angle(i)]);
                data.sin_cos[j] = (s[0], c[0]);
                data.sin_cos[i] = (s[1], c[1]);
            }
        }
    }
    if let Some(j) = pending {
        data.sin_cos[j] = sin_cos(angle(j));
    }
}

/// Sums `data.composite_world` over subtrees, tip to root: in world axes a composite
/// inertia is a plain sum, no transform needed.
pub(crate) fn accumulate_composites(model: &Model, data: &mut Data) {
    for i in (1..model.n_bodies()).rev() {
        join_parent_composite(model, &mut data.composite_world, i);
    }
}

/// Adds body `i`'s composite inertia (its subtree complete) to its parent's in
/// `composites` (`data.composite_world`, world axes); the world (body 0) keeps none.
#[inline(always)]
pub(crate) fn join_parent_composite(model: &Model, composites: &mut [SpatialInertia], i: usize) {
    let p = model.parent(i);
    if p != 0 {
        let sub = composites[i];
        composites[p] += sub;
    }
}

/// ∂D_jk/∂q_i for bodies `i`, `j`, `k` (1-based), from the prepared world quantities.
fn mass_matrix_derivative(model: &Model, data: &Data, i: usize, j: usize, k: usize) -> f64 {
    let (lo, hi) = if model.supports(j, k) {
        (j, k)
    } else if model.supports(k, j) {
        (k, j)
    } else {
        return 0.0;
    };
    let (s_i, s_lo, s_hi) = (&data.s_world[i - 1], &data.s_world[lo - 1], &data.s_world[hi - 1]);
    if model.supports(i, lo) {
        0.0
    } else if model.supports(i, hi) {
        let f_hi = data.composite_world[hi].mul_motion(s_hi);
        s_lo.dot(&s_i.cross_force(&f_hi))
    } else if model.supports(hi, i) {
        let ic = &data.composite_world[i];
        let moved = s_i.cross_force(&ic.mul_motion(s_lo)) - ic.mul_motion(&s_i.cross(s_lo));
        s_hi.dot(&moved)
    } else {
        0.0
    }
}

/// The chapter's c_ijk = ½(∂d_kj/∂q_i + ∂d_ki/∂q_j − ∂d_ij/∂q_k), 0-based joint indices.
fn symbol(model: &Model, data: &Data, i: usize, j: usize, k: usize) -> f64 {
    let (bi, bj, bk) = (i + 1, j + 1, k + 1);
    0.5 * (mass_matrix_derivative(model, data, bi, bk, bj) + mass_matrix_derivative(model, data, bj, bk, bi)
        - mass_matrix_derivative(model, data, bk, bi, bj))
}

/// Every Christoffel symbol at `q`, written to `data.christoffel`; read them with
/// [`Data::christoffel`].
///
/// # Panics
/// For a model with a spherical or free-flyer joint: quaternion coordinates are not
/// the velocity coordinates, so the symbols of (5.22) are not defined there (use
/// [`crate::coriolis_matrix`]).
pub fn christoffel_symbols(model: &Model, data: &mut Data, q: &DVector<f64>) {
    super::check::scalar(model, "christoffel_symbols");
    prepare(model, data, q);
    let n = model.nv();
    for k in 0..n {
        for i in 0..n {
            for j in 0..n {
                data.christoffel[(k * n + i) * n + j] = symbol(model, data, i, j, k);
            }
        }
    }
}
