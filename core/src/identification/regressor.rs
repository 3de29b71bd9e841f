//! The joint-torque regressor Y(q, q̇, q̈) of (5.40): τ = Y Θ, linear in the standard
//! parameters (Atkeson, An and Hollerbach 1986; Khalil and Dombre, *Modeling,
//! Identification and Control of Robots*, §12.3).
//!
//! Each body's wrench f = I a + v ×* I v is linear in its ten parameters (body frame,
//! gravity as a base acceleration); a column of body i's block is that wrench carried
//! to every joint between body i and the root and projected on the joint's motion
//! subspace. The actuator columns are the armature's q̈, the viscous q̇ and the Coulomb
//! levels' indicators of the sign of q̇ (times 1 − e and e, e = exp(−(q̇/v_s)²), for a
//! Stribeck term), as [`crate::Actuator::friction_torque`] defines them.

use nalgebra::{DMatrix, DVector, Vector3};

use super::parameters::{Friction, INERTIAL, Inertial, Parameter, StandardParameters};
use crate::data::Data;
use crate::model::Model;
use crate::spatial::{Force, Motion};

/// Writes Y(q, q̇, q̈) [nv × p, SI] of `parameters` into `y`, so that
/// `y * parameters.values(model)` is the joint-side torque
/// rnea(q, q̇, q̈) + friction(q̇) [N m or N]: RNEA with the armature r² I_m, plus the
/// actuators' viscous and Coulomb (and Stribeck) friction and the source's joint
/// damping and friction, as the simulator applies them. Uses `data`'s kinematic
/// buffers (`x_parent_body`, `x_world_body`, `v`, `a`).
///
/// # Panics
/// When `y` is not nv × p or the vectors do not fit the model.
pub fn regressor(
    model: &Model,
    data: &mut Data,
    parameters: &StandardParameters,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    qdd: &DVector<f64>,
    y: &mut DMatrix<f64>,
) {
    assert_eq!(y.shape(), (model.nv(), parameters.len()), "the regressor is nv × p");
    crate::forward_kinematics_motion(model, data, q, qd, Some(qdd));
    y.fill(0.0);
    let mut projected = [0.0; 6];
    let mut column = 0;
    while column < parameters.len() {
        match parameters.parameters()[column] {
            Parameter::Body { body, .. } => {
                let gravity_body = data.x_world_body[body].rotation.transpose() * -model.gravity();
                let a = data.a[body] + Motion::new(Vector3::zeros(), gravity_body);
                let mut wrenches = body_wrenches(&data.v[body], &a);
                let mut j = body;
                loop {
                    let joint = model.joint(j);
                    let start = model.idx_v(j - 1);
                    let nv = joint.kind.nv();
                    for (c, f) in wrenches.iter().enumerate() {
                        joint.project_force(f, &mut projected[..nv]);
                        for (r, value) in projected[..nv].iter().enumerate() {
                            y[(start + r, column + c)] = *value;
                        }
                    }
                    let parent = model.parent(j);
                    if parent == 0 {
                        break;
                    }
                    for f in &mut wrenches {
                        *f = data.x_parent_body[j].act_force(f);
                    }
                    j = parent;
                }
                column += INERTIAL.len();
            }
            Parameter::Joint { dof, which } => {
                let v = qd[dof];
                let stribeck =
                    model.dof_joint(dof).actuator.stribeck.map_or(0.0, |s| (-(v / s.velocity).powi(2)).exp());
                let moving = |positive: bool| f64::from(u8::from(if positive { v > 0.0 } else { v < 0.0 }));
                y[(dof, column)] = match which {
                    Friction::Armature => qdd[dof],
                    Friction::Viscous => v,
                    Friction::Coulomb(positive) => moving(positive) * (1.0 - stribeck),
                    Friction::Static(positive) => moving(positive) * stribeck,
                };
                column += 1;
            }
        }
    }
}

/// The wrenches [N, N m] (body frame) that each of the ten inertial parameters
/// contributes per unit to f = I a + v ×* (I v), for body velocity `v` and
/// acceleration `a` (gravity included), in [`INERTIAL`] order.
fn body_wrenches(v: &Motion, a: &Motion) -> [Force; 10] {
    let (w, lin) = (v.angular, v.linear);
    // The classical acceleration of the body origin, a + ω × v.
    let origin = a.linear + w.cross(&lin);
    INERTIAL.map(|which| match which {
        Inertial::Mass => Force::new(origin, Vector3::zeros()),
        Inertial::FirstMoment(k) => {
            let h = Vector3::ith(k, 1.0);
            // force: α × h + ω × (ω × h); torque: h × (a + ω × v).
            Force::new(a.angular.cross(&h) + w.cross(&w.cross(&h)), h.cross(&origin))
        }
        Inertial::Inertia(r, c) => {
            // I α + ω × (I ω) for the symmetric unit tensor E_rc + E_cr (E_rr on the diagonal).
            let unit = |x: &Vector3<f64>| {
                let mut out = Vector3::zeros();
                out[r] += x[c];
                if r != c {
                    out[c] += x[r];
                }
                out
            };
            Force::new(Vector3::zeros(), unit(&a.angular) + w.cross(&unit(&w)))
        }
    })
}
