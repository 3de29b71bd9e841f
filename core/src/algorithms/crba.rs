//! The composite-rigid-body algorithm for the joint-space mass matrix D(q)
//! (Featherstone, *RBDA* §6.2, table 6.2), in world axes as Pinocchio does it.
//!
//! Every quantity is expressed in world axes about the world origin: the joints'
//! motion-subspace columns Sⱼ (rad/s or m/s per unit rate) and the composite inertias
//! Iᶜᵢ of the subtrees (10 parameters each: mass, first moment, symmetric 3 × 3). In one
//! frame a composite is a plain sum of its bodies, and D[k, j] = Sⱼ · (Iᶜₖ Sₖ) for every
//! coordinate k of joint j's subtree: one force Fₖ = Iᶜₖ Sₖ per column and one 6-vector
//! dot product per entry, no 6 × 6 matrices and no transform walked up the tree. Bodies
//! are numbered depth first, so a subtree's coordinates are contiguous and column j's
//! entries below the diagonal are one contiguous run, each mirrored above it as it is written.

use nalgebra::{DMatrix, DVector};

use super::christoffel::{join_parent_composite, world_bodies};
use super::kinematics::block;
use crate::data::Data;
use crate::model::Model;
use crate::spatial::{Force, Motion};
use wide::f64x2;

/// The mass matrix D(q) [kg m², kg m, kg] (full, symmetric, the joints' armatures
/// r² I_m on its diagonal), written to `data.mass_matrix`. Runs
/// [`crate::forward_kinematics`] for `q`; also fills `data.s_world` and
/// `data.composite_world` (the subtrees' composite inertias, world axes).
pub fn crba<'a>(model: &Model, data: &'a mut Data, q: &DVector<f64>) -> &'a DMatrix<f64> {
    world_bodies(model, data, q);
    let nv = model.nv();
    let mass = data.mass_matrix.as_mut_slice();
    for i in (1..model.n_bodies()).rev() {
        let joint_i = model.joint(i);
        let columns = block(model, i);
        let subtree_end = model.subtree_end_v(i);
        let composite = &data.composite_world[i];
        for c in columns.clone() {
            data.composite_force[c] = force_lanes(&composite.mul_motion(&data.s_world[c]));
        }
        for c in columns {
            let s = motion_lanes(&data.s_world[c]);
            // Entry (c + j, c) of column c (column-major, contiguous from the diagonal)
            // and its mirror (c, c + j), for the subtree's coordinates; zeros after them
            // (joints on other branches do not couple).
            let diagonal = c * nv + c;
            for (j, f) in data.composite_force[c..subtree_end].iter().enumerate() {
                let entry = dot_lanes(&s, f);
                mass[diagonal + j] = entry;
                mass[diagonal + j * nv] = entry;
            }
            for j in subtree_end - c..nv - c {
                mass[diagonal + j] = 0.0;
                mass[diagonal + j * nv] = 0.0;
            }
        }
        if joint_i.kind.is_scalar() {
            let v = model.idx_v(i - 1);
            mass[v * nv + v] += joint_i.actuator.armature();
        }
        join_parent_composite(model, &mut data.composite_world, i);
    }
    &data.mass_matrix
}

/// `[angular; linear]` in lane pairs.
#[inline(always)]
fn motion_lanes(m: &Motion) -> [f64x2; 3] {
    let (w, v) = (&m.angular, &m.linear);
    [f64x2::from_array([w.x, w.y]), f64x2::from_array([w.z, v.x]), f64x2::from_array([v.y, v.z])]
}

/// `[torque; force]` in lane pairs: each entry meets its [`motion_lanes`] partner.
#[inline(always)]
fn force_lanes(f: &Force) -> [f64x2; 3] {
    let (t, n) = (&f.torque, &f.force);
    [f64x2::from_array([t.x, t.y]), f64x2::from_array([t.z, n.x]), f64x2::from_array([n.y, n.z])]
}

/// `s · f`, the power of a momentum along a motion: three two-lane products, summed.
#[inline(always)]
fn dot_lanes(s: &[f64x2; 3], f: &[f64x2; 3]) -> f64 {
    (s[0] * f[0] + s[1] * f[1] + s[2] * f[2]).reduce_add()
}
