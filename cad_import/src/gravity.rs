//! Where a model's gravity came from: the file, the exporting tool's default, the
//! reader's option, or an override after reading.
//!
//! A Simscape Multibody XML file states no gravity; the tool it was exported for
//! applies its own default, which the reader takes:
//!
//! | generation | block | default \[m/s², world frame\] |
//! |---|---|---|
//! | first (SimMechanics 1G) | Machine Environment | (0, −9.81, 0) ([`SIMMECHANICS_GRAVITY`]) |
//! | second (Simscape Multibody) | Mechanism Configuration | (0, 0, −9.80665) ([`SIMSCAPE_MULTIBODY_GRAVITY`]) |

use std::fmt;

use nalgebra::Vector3;

/// \[m/s², world frame\] first-generation SimMechanics' default gravity, the Machine
/// Environment block's "Gravity vector" default `[0 -9.81 0]`: "A uniform gravity
/// field is applied to the motion of every machine. The default is a constant vector
/// of [0 -9.81 0] with units of meters/seconds²" (MathWorks, SimMechanics User's
/// Guide, "Configuring Methods of Solution",
/// <http://www.mathworks.com/help/physmod/sm/mech/ug/configuring-methods-of-solution.html>;
/// block reference <http://www.mathworks.com/access/helpdesk/help/toolbox/physmod/mech/ref/machineenvironment.html>).
pub const SIMMECHANICS_GRAVITY: [f64; 3] = [0.0, -9.81, 0.0];

/// Where [`SIMMECHANICS_GRAVITY`] is documented.
pub const SIMMECHANICS_GRAVITY_REFERENCE: &str =
    "http://www.mathworks.com/help/physmod/sm/mech/ug/configuring-methods-of-solution.html";

/// \[m/s², world frame\] Simscape Multibody's default gravity, the Mechanism
/// Configuration block's "Gravity" default: "The default vector is [0 0 –9.80665]
/// m/s^2" (MathWorks, Simscape Multibody reference, Mechanism Configuration,
/// <https://www.mathworks.com/help/sm/ref/mechanismconfiguration.html>, R2020b text).
/// `smimport` builds its model with that block; a model without the block would have
/// no gravity at all.
pub const SIMSCAPE_MULTIBODY_GRAVITY: [f64; 3] = [0.0, 0.0, -9.80665];

/// Where [`SIMSCAPE_MULTIBODY_GRAVITY`] is documented.
pub const SIMSCAPE_MULTIBODY_GRAVITY_REFERENCE: &str =
    "https://www.mathworks.com/help/sm/ref/mechanismconfiguration.html";

/// Where a model's gravity came from.
#[derive(Clone, Debug, PartialEq)]
pub enum GravitySource {
    /// The file states it (a robot.toml's `gravity`).
    File,
    /// The file states none; the tool it was exported for applies this default.
    ToolDefault {
        /// The tool and its block (`SimMechanics first generation, Machine Environment block`).
        tool: &'static str,
        /// Where the default is documented.
        reference: &'static str,
    },
    /// The format cannot state gravity (URDF): the reader's option, (0, 0, −9.81) m/s²
    /// unless the caller set another.
    Unstated,
    /// A built-in robot's, set in code.
    Builtin,
    /// Replaced after reading.
    Override {
        /// By what (`--gravity`).
        by: String,
    },
}

impl GravitySource {
    /// First-generation SimMechanics' default ([`SIMMECHANICS_GRAVITY`]).
    pub fn simmechanics() -> Self {
        Self::ToolDefault {
            tool: "SimMechanics (first generation) Machine Environment block",
            reference: SIMMECHANICS_GRAVITY_REFERENCE,
        }
    }

    /// Simscape Multibody's default ([`SIMSCAPE_MULTIBODY_GRAVITY`]).
    pub fn simscape_multibody() -> Self {
        Self::ToolDefault {
            tool: "Simscape Multibody Mechanism Configuration block",
            reference: SIMSCAPE_MULTIBODY_GRAVITY_REFERENCE,
        }
    }
}

impl fmt::Display for GravitySource {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::File => write!(f, "stated by the file"),
            Self::ToolDefault { tool, reference } => {
                write!(f, "the file states none: the default of the {tool} ({reference})")
            }
            Self::Unstated => write!(f, "the format cannot state gravity: the reader's default"),
            Self::Builtin => write!(f, "the built-in robot's"),
            Self::Override { by } => write!(f, "overridden by {by}"),
        }
    }
}

/// `g` as a vector.
pub(crate) fn vector(g: [f64; 3]) -> Vector3<f64> {
    Vector3::new(g[0], g[1], g[2])
}
