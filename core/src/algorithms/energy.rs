//! Kinetic and potential energy (the chapter's (5.9)–(5.11) and (5.21)).

use nalgebra::DVector;

use super::kinematics::{forward_kinematics, forward_kinematics_motion};
use crate::data::Data;
use crate::model::Model;

/// \[J\] kinetic energy K = Σ ½ vᵢ · (Iᵢ vᵢ) + Σ ½ aᵢ q̇ᵢ² = ½ q̇ᵀ D(q) q̇, the rotors'
/// energy (armature aᵢ = r² I_m) included. Runs [`forward_kinematics_motion`].
pub fn kinetic_energy(model: &Model, data: &mut Data, q: &DVector<f64>, qd: &DVector<f64>) -> f64 {
    forward_kinematics_motion(model, data, q, qd, None);
    (1..model.n_bodies())
        .map(|i| {
            let joint = model.joint(i);
            let iv = model.idx_v(i - 1);
            let rotor = if joint.kind.is_scalar() { 0.5 * joint.actuator.armature() * qd[iv] * qd[iv] } else { 0.0 };
            0.5 * data.v[i].dot(&model.inertia(i).mul_motion(&data.v[i])) + rotor
        })
        .sum()
}

/// \[J\] potential energy P = −Σ mᵢ gᵀ p_ci over the moving bodies (zero at the world
/// origin; bodies welded to the world would add a constant and are left out, as
/// Pinocchio does). Runs [`forward_kinematics`].
pub fn potential_energy(model: &Model, data: &mut Data, q: &DVector<f64>) -> f64 {
    forward_kinematics(model, data, q);
    let g = model.gravity();
    (1..model.n_bodies())
        .map(|i| {
            let inertia = model.inertia(i);
            let x = &data.x_world_body[i];
            let first_moment_world = x.rotation * inertia.first_moment + x.translation * inertia.mass;
            -g.dot(&first_moment_world)
        })
        .sum()
}
