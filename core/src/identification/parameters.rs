//! The standard parameters Θ of (5.40): ten inertial parameters per moving body and,
//! optionally, the actuator's armature and friction coefficients per joint.

use nalgebra::{DVector, Matrix3, Vector3};

use crate::actuator::Coulomb;
use crate::model::{FrameKind, Model};
use crate::spatial::{FactoredInertia, SpatialInertia};

/// One of the ten inertial parameters of a body, in the body's frame (the frame of the
/// joint that moves it), about the body's origin: Pinocchio's dynamic-parameter order
/// `m, m cx, m cy, m cz, Ixx, Ixy, Iyy, Ixz, Iyz, Izz`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Inertial {
    /// \[kg\] mass.
    Mass,
    /// [kg m] first moment `m c` along axis 0, 1 or 2.
    FirstMoment(usize),
    /// [kg m²] entry (row, column) of the rotational inertia about the body origin.
    Inertia(usize, usize),
}

/// The ten inertial parameters in their order.
pub const INERTIAL: [Inertial; 10] = [
    Inertial::Mass,
    Inertial::FirstMoment(0),
    Inertial::FirstMoment(1),
    Inertial::FirstMoment(2),
    Inertial::Inertia(0, 0),
    Inertial::Inertia(0, 1),
    Inertial::Inertia(1, 1),
    Inertial::Inertia(0, 2),
    Inertial::Inertia(1, 2),
    Inertial::Inertia(2, 2),
];

/// An actuator parameter of one joint, joint side, as [`crate::Actuator`] reflects it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Friction {
    /// [kg m² or kg] armature r² I_m.
    Armature,
    /// [N m s/rad or N s/m] viscous coefficient r² B_m + B_l.
    Viscous,
    /// [N m or N] Coulomb level when moving in the positive (`true`) or negative direction.
    Coulomb(bool),
    /// [N m or N] Stribeck static level, positive or negative direction (joints with a
    /// Stribeck term, whose velocity v_s is taken from the model).
    Static(bool),
}

/// One standard parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Parameter {
    /// An inertial parameter of body `body` (1 ..= n_joints).
    Body {
        /// The body.
        body: usize,
        /// Which of its ten.
        which: Inertial,
    },
    /// An actuator parameter of velocity coordinate `dof` (a joint with one degree of freedom).
    Joint {
        /// The velocity index.
        dof: usize,
        /// Which one.
        which: Friction,
    },
}

/// The list of standard parameters of a model: every moving body's ten, then (when
/// asked) per joint with one degree of freedom the armature, viscous and Coulomb ±
/// coefficients, and the Stribeck static levels ± where the actuator has a Stribeck term.
#[derive(Clone, Debug, PartialEq)]
pub struct StandardParameters {
    parameters: Vec<Parameter>,
    names: Vec<String>,
}

impl StandardParameters {
    /// The parameters of `model`, with the actuator parameters when `actuators`.
    pub fn new(model: &Model, actuators: bool) -> Self {
        let mut parameters = Vec::new();
        for body in 1..model.n_bodies() {
            parameters.extend(INERTIAL.iter().map(|&which| Parameter::Body { body, which }));
        }
        if actuators {
            for dof in (0..model.nv()).filter(|&k| model.scalar_q_index(k).is_some()) {
                let mut list =
                    vec![Friction::Armature, Friction::Viscous, Friction::Coulomb(true), Friction::Coulomb(false)];
                if model.dof_joint(dof).actuator.stribeck.is_some() {
                    list.extend([Friction::Static(true), Friction::Static(false)]);
                }
                parameters.extend(list.into_iter().map(|which| Parameter::Joint { dof, which }));
            }
        }
        let names = parameters.iter().map(|p| name(model, p)).collect();
        Self { parameters, names }
    }

    /// The parameters, in the order of Θ and of the regressor's columns.
    pub fn parameters(&self) -> &[Parameter] {
        &self.parameters
    }

    /// Their names: `LINK.m`, `LINK.mx` … `LINK.Izz` (body frame, about its origin),
    /// `JOINT.armature`, `JOINT.viscous`, `JOINT.coulomb+`, `JOINT.coulomb-`,
    /// `JOINT.static+`, `JOINT.static-`.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// Number of parameters p.
    pub fn len(&self) -> usize {
        self.parameters.len()
    }

    /// Whether there are none (a model without moving bodies).
    pub fn is_empty(&self) -> bool {
        self.parameters.is_empty()
    }

    /// Whether any actuator parameter is in the list.
    pub fn has_actuators(&self) -> bool {
        self.parameters.iter().any(|p| matches!(p, Parameter::Joint { .. }))
    }

    /// Θ of `model` (SI units of each parameter). The joint friction is the
    /// simulator's: the actuator's reflected coefficients plus the source's joint
    /// damping and friction (URDF `<dynamics>`).
    pub fn values(&self, model: &Model) -> DVector<f64> {
        DVector::from_iterator(
            self.len(),
            self.parameters.iter().map(|p| match *p {
                Parameter::Body { body, which } => inertial_value(model.inertia(body), which),
                Parameter::Joint { dof, which } => {
                    let joint = model.dof_joint(dof);
                    let a = &joint.actuator;
                    let coulomb = a.coulomb() + Coulomb::symmetric(joint.dynamics.friction);
                    let level =
                        |levels: Coulomb, positive: bool| if positive { levels.positive } else { levels.negative };
                    match which {
                        Friction::Armature => a.armature(),
                        Friction::Viscous => a.viscous() + joint.dynamics.damping,
                        Friction::Coulomb(positive) => level(coulomb, positive),
                        Friction::Static(positive) => a.stribeck.map_or(0.0, |s| level(s.static_levels, positive)),
                    }
                }
            }),
        )
    }

    /// A copy of `model` whose standard parameters are `theta`. Body inertias go to the
    /// body's own link frame (links merged into the body through fixed joints become
    /// massless, so a URDF writer writes the body's inertia once). With actuator
    /// parameters, each joint keeps its gear ratio and motor; its rotor inertia is
    /// `armature / r²`, its friction becomes joint-side (`joint_viscous`,
    /// `joint_coulomb`, the Stribeck static levels) and the source's `<dynamics>` zero.
    ///
    /// # Panics
    /// When `theta` does not have one entry per parameter.
    pub fn apply(&self, model: &Model, theta: &DVector<f64>) -> Model {
        assert_eq!(theta.len(), self.len(), "one value per standard parameter");
        let mut out = model.clone();
        for (p, &value) in self.parameters.iter().zip(theta.iter()) {
            match *p {
                Parameter::Body { body, which } => {
                    let mut inertia = *out.inertias[body].inertia();
                    set_inertial(&mut inertia, which, value);
                    out.inertias[body] = FactoredInertia::new(inertia);
                }
                Parameter::Joint { dof, which } => {
                    let joint = &mut out.joints[model.dof_body(dof) - 1];
                    let a = &mut joint.actuator;
                    joint.dynamics.damping = 0.0;
                    joint.dynamics.friction = 0.0;
                    a.motor_viscous = 0.0;
                    a.motor_coulomb = Coulomb::default();
                    match which {
                        Friction::Armature => {
                            let r2 = a.gear_ratio * a.gear_ratio;
                            a.rotor_inertia = if r2 > 0.0 { value / r2 } else { 0.0 };
                        }
                        Friction::Viscous => a.joint_viscous = value,
                        Friction::Coulomb(true) => a.joint_coulomb.positive = value,
                        Friction::Coulomb(false) => a.joint_coulomb.negative = value,
                        // Static levels are parameters only of joints with a Stribeck term.
                        Friction::Static(positive) => {
                            if let Some(s) = a.stribeck.as_mut() {
                                if positive {
                                    s.static_levels.positive = value;
                                } else {
                                    s.static_levels.negative = value;
                                }
                            }
                        }
                    }
                }
            }
        }
        for body in 1..out.n_bodies() {
            let inertia = *out.inertias[body].inertia();
            let own = out.body_names[body].clone();
            for frame in out.frames.iter_mut().filter(|f| f.body == body && f.kind == FrameKind::Link) {
                frame.inertia = if frame.name == own {
                    inertia.transformed(&frame.x_body_frame.inverse())
                } else {
                    SpatialInertia::zero()
                };
            }
        }
        out
    }
}

/// The name of parameter `p` of `model`.
fn name(model: &Model, p: &Parameter) -> String {
    match *p {
        Parameter::Body { body, which } => {
            let axis = ["x", "y", "z"];
            let part = match which {
                Inertial::Mass => "m".to_string(),
                Inertial::FirstMoment(a) => format!("m{}", axis[a]),
                Inertial::Inertia(r, c) => format!("I{}{}", axis[r], axis[c]),
            };
            format!("{}.{part}", model.body_name(body))
        }
        Parameter::Joint { dof, which } => {
            let part = match which {
                Friction::Armature => "armature",
                Friction::Viscous => "viscous",
                Friction::Coulomb(true) => "coulomb+",
                Friction::Coulomb(false) => "coulomb-",
                Friction::Static(true) => "static+",
                Friction::Static(false) => "static-",
            };
            format!("{}.{part}", model.dof_joint(dof).name)
        }
    }
}

/// One inertial parameter of `inertia`.
pub(crate) fn inertial_value(inertia: &SpatialInertia, which: Inertial) -> f64 {
    match which {
        Inertial::Mass => inertia.mass,
        Inertial::FirstMoment(a) => inertia.first_moment[a],
        Inertial::Inertia(r, c) => inertia.inertia_origin[(r, c)],
    }
}

fn set_inertial(inertia: &mut SpatialInertia, which: Inertial, value: f64) {
    match which {
        Inertial::Mass => inertia.mass = value,
        Inertial::FirstMoment(a) => inertia.first_moment[a] = value,
        Inertial::Inertia(r, c) => {
            inertia.inertia_origin[(r, c)] = value;
            inertia.inertia_origin[(c, r)] = value;
        }
    }
}

/// The body of the ten parameters `values` (in [`INERTIAL`] order).
pub(crate) fn inertia_of(values: &[f64]) -> SpatialInertia {
    let i = Matrix3::new(
        values[4], values[5], values[7], //
        values[5], values[6], values[8], //
        values[7], values[8], values[9],
    );
    SpatialInertia { mass: values[0], first_moment: Vector3::new(values[1], values[2], values[3]), inertia_origin: i }
}
