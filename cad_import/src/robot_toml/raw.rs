//! The raw layer: a robot.toml exactly as written, before any check of its values.
//! Every table denies keys it does not define. Arrays are read as `Vec` and their
//! lengths checked later, with the place of the array in the message.

use std::collections::BTreeMap;

use serde::Deserialize;

/// The whole file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, expecting = "a table")]
pub(crate) struct RawDescription {
    pub(crate) name: String,
    pub(crate) source: Option<String>,
    pub(crate) gravity: Option<Vec<f64>>,
    #[serde(default)]
    pub(crate) floating_base: bool,
    pub(crate) dh_convention: Option<RawConvention>,
    #[serde(default)]
    pub(crate) dh: Vec<RawDhRow>,
    #[serde(default)]
    pub(crate) actuators: BTreeMap<String, RawActuator>,
    #[serde(default)]
    pub(crate) poses: BTreeMap<String, Vec<f64>>,
    pub(crate) initial: Option<RawInitial>,
    pub(crate) collision: Option<RawCollision>,
    #[serde(default, rename = "loop")]
    pub(crate) loops: Vec<RawLoop>,
}

/// One `[[loop]]`: a loop closure between two links.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, expecting = "a table")]
pub(crate) struct RawLoop {
    pub(crate) name: String,
    pub(crate) link_a: String,
    pub(crate) link_b: String,
    pub(crate) kind: String,
    pub(crate) axis: Option<Vec<f64>>,
    pub(crate) xyz_a: Option<Vec<f64>>,
    pub(crate) rpy_a: Option<Vec<f64>>,
    pub(crate) xyz_b: Option<Vec<f64>>,
    pub(crate) rpy_b: Option<Vec<f64>>,
}

/// `dh_convention`.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub(crate) enum RawConvention {
    Standard,
    Modified,
}

/// `kind` of a `[[dh]]` row.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub(crate) enum RawKind {
    Revolute,
    Prismatic,
}

impl RawKind {
    /// The spelling in the file.
    pub(crate) fn name(self) -> &'static str {
        match self {
            RawKind::Revolute => "revolute",
            RawKind::Prismatic => "prismatic",
        }
    }
}

/// One `[[dh]]` row.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, expecting = "a table")]
pub(crate) struct RawDhRow {
    pub(crate) joint: String,
    pub(crate) kind: RawKind,
    pub(crate) a: f64,
    pub(crate) alpha: f64,
    pub(crate) d: Option<f64>,
    pub(crate) theta: Option<f64>,
    #[serde(default)]
    pub(crate) offset: f64,
    pub(crate) qlim: Option<Vec<f64>>,
    pub(crate) mass: f64,
    pub(crate) com: Option<Vec<f64>>,
    pub(crate) inertia: Option<RawInertia>,
}

/// `inertia = { ixx, iyy, izz, ixy, ixz, iyz }` about the centre of mass.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, expecting = "a table")]
pub(crate) struct RawInertia {
    pub(crate) ixx: f64,
    pub(crate) iyy: f64,
    pub(crate) izz: f64,
    #[serde(default)]
    pub(crate) ixy: f64,
    #[serde(default)]
    pub(crate) ixz: f64,
    #[serde(default)]
    pub(crate) iyz: f64,
}

/// `[actuators.JOINT]`; every key is optional (absent: the source's value, or the
/// ideal actuator's).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, expecting = "a table")]
pub(crate) struct RawActuator {
    pub(crate) gear_ratio: Option<f64>,
    pub(crate) rotor_inertia: Option<f64>,
    pub(crate) viscous: Option<f64>,
    pub(crate) joint_viscous: Option<f64>,
    pub(crate) coulomb: Option<Vec<f64>>,
    pub(crate) joint_coulomb: Option<Vec<f64>>,
    pub(crate) stribeck: Option<RawStribeck>,
    pub(crate) dc_motor: Option<RawDcMotor>,
    pub(crate) motor_mass: Option<f64>,
    pub(crate) motor_position: Option<Vec<f64>>,
}

/// `stribeck = { static = [pos, neg], velocity }`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, expecting = "a table")]
pub(crate) struct RawStribeck {
    #[serde(rename = "static")]
    pub(crate) static_levels: Vec<f64>,
    pub(crate) velocity: f64,
}

/// `[actuators.JOINT.dc_motor]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, expecting = "a table")]
pub(crate) struct RawDcMotor {
    pub(crate) resistance: f64,
    #[serde(default)]
    pub(crate) inductance: f64,
    pub(crate) torque_constant: f64,
    pub(crate) back_emf: f64,
    pub(crate) voltage_limit: Option<f64>,
    pub(crate) current_limit: Option<f64>,
}

/// `[initial]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, expecting = "a table")]
pub(crate) struct RawInitial {
    pub(crate) q: Option<Vec<f64>>,
    pub(crate) qd: Option<Vec<f64>>,
    pub(crate) pose: Option<String>,
}

/// `[collision]`: disabled link pairs and surfaces (the table's own `friction`,
/// `restitution` are the default of every link).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, expecting = "a table")]
pub(crate) struct RawCollision {
    #[serde(default)]
    pub(crate) disable: Vec<Vec<String>>,
    pub(crate) friction: Option<f64>,
    pub(crate) restitution: Option<f64>,
    #[serde(default)]
    pub(crate) link: BTreeMap<String, RawSurface>,
}

/// `[collision.link.NAME]`; a key it omits is the table's default.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, expecting = "a table")]
pub(crate) struct RawSurface {
    pub(crate) friction: Option<f64>,
    pub(crate) restitution: Option<f64>,
}
