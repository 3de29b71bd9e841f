//! The composite-rigid-body algorithm for the joint-space mass matrix D(q)
//! (Featherstone, *RBDA* §6.2, table 6.2).

use nalgebra::DVector;

use super::kinematics::forward_kinematics;
use crate::data::Data;
use crate::model::Model;

/// The mass matrix D(q) (full, symmetric, the joints' armatures r² I_m on its
/// diagonal), written to `data.mass_matrix`; composite
/// inertias in `data.composite`. Runs [`forward_kinematics`] for `q`.
pub fn crba<'a>(model: &Model, data: &'a mut Data, q: &DVector<f64>) -> &'a nalgebra::DMatrix<f64> {
    forward_kinematics(model, data, q);
    // Joints on different branches do not couple: those entries stay zero.
    data.mass_matrix.fill(0.0);
    for i in 1..model.n_bodies() {
        data.composite[i] = *model.inertia(i);
    }
    for i in (1..model.n_bodies()).rev() {
        let joint_i = model.joint(i);
        let vi = model.idx_v(i - 1);
        for c in 0..joint_i.kind.nv() {
            // F = Iᶜᵢ Sᵢ,c, carried up the path to the root: D[j, i] = Sⱼ · F in body j.
            let mut f = data.composite[i].mul_motion(&joint_i.subspace_column(c));
            let mut j = i;
            loop {
                let joint_j = model.joint(j);
                let vj = model.idx_v(j - 1);
                for r in 0..joint_j.kind.nv() {
                    let mut value = joint_j.subspace_column(r).dot(&f);
                    if j == i && r == c && joint_i.kind.is_scalar() {
                        value += joint_i.actuator.armature();
                    }
                    data.mass_matrix[(vi + c, vj + r)] = value;
                    data.mass_matrix[(vj + r, vi + c)] = value;
                }
                let p = model.parent(j);
                if p == 0 {
                    break;
                }
                f = data.x_parent_body[j].act_force(&f);
                j = p;
            }
        }
        let p = model.parent(i);
        if p != 0 {
            let carried = data.composite[i].transformed(&data.x_parent_body[i]);
            data.composite[p] += carried;
        }
    }
    &data.mass_matrix
}
