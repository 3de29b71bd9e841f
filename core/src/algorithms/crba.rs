//! The composite-rigid-body algorithm for the joint-space mass matrix D(q)
//! (Featherstone, *RBDA* §6.2, table 6.2), in world axes as Pinocchio does it.
//!
//! Every quantity is expressed in world axes about the world origin: the joints'
//! motion-subspace columns Sⱼ (rad/s or m/s per unit rate) and the composite inertias
//! Iᶜᵢ of the subtrees (10 parameters each: mass, first moment, symmetric 3 × 3). In one
//! frame a composite is a plain sum of its bodies, and D[j, i] = Sⱼ · (Iᶜᵢ Sᵢ) for every
//! ancestor j ⪯ i: one force F = Iᶜᵢ Sᵢ per column and one 6-vector dot product per
//! entry, no 6 × 6 matrices and no transform walked up the tree.

use nalgebra::{DMatrix, DVector};

use super::christoffel::prepare;
use super::kinematics::block;
use crate::data::Data;
use crate::model::Model;

/// The mass matrix D(q) [kg m², kg m, kg] (full, symmetric, the joints' armatures
/// r² I_m on its diagonal), written to `data.mass_matrix`. Runs
/// [`crate::forward_kinematics`] for `q`; also fills `data.s_world` and
/// `data.composite_world` (the subtrees' composite inertias, world axes).
pub fn crba<'a>(model: &Model, data: &'a mut Data, q: &DVector<f64>) -> &'a DMatrix<f64> {
    prepare(model, data, q);
    // Joints on different branches do not couple: those entries stay zero.
    data.mass_matrix.as_mut_slice().fill(0.0);
    for i in (1..model.n_bodies()).rev() {
        let joint_i = model.joint(i);
        let composite = &data.composite_world[i];
        for ci in block(model, i) {
            let f = composite.mul_motion(&data.s_world[ci]);
            let mut j = i;
            while j != 0 {
                for cj in block(model, j) {
                    let value = data.s_world[cj].dot(&f);
                    data.mass_matrix[(ci, cj)] = value;
                    data.mass_matrix[(cj, ci)] = value;
                }
                j = model.parent(j);
            }
        }
        if joint_i.kind.is_scalar() {
            let v = model.idx_v(i - 1);
            data.mass_matrix[(v, v)] += joint_i.actuator.armature();
        }
    }
    &data.mass_matrix
}
