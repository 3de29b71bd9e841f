//! The `*.robot.toml` reader: the project's own robot description, a model source
//! plus what URDF cannot say (actuators, named poses, the initial state).
//!
//! ```toml
//! name = "rr_arm"
//! # source = "rr.urdf"        # a URDF (relative to this file) instead of [[dh]] rows
//! gravity = [0.0, -9.81, 0.0] # m/s², world frame; (0, 0, −9.81) by default
//! # floating_base = true      # the root link floats (a free-flyer `root_joint`); false by default
//! dh_convention = "standard"  # or "modified" (Craig); standard by default
//!
//! [[dh]]                      # one row per joint, base to tip
//! joint = "joint1"
//! kind = "revolute"           # or "prismatic"
//! a = 1.0                     # m
//! alpha = 0.0                 # rad
//! d = 0.0                     # m, revolute rows only (the variable of a prismatic joint)
//! # theta = 0.0               # rad, prismatic rows only (the variable of a revolute joint)
//! offset = 0.0                # rad or m, added to q to give the joint variable
//! qlim = [-2.8, 2.8]          # rad or m, optional
//! mass = 10.0                 # kg
//! com = [-0.5, 0.0, 0.0]      # m, link frame; zero by default
//! inertia = { ixx = 0.01, iyy = 0.8, izz = 0.8 }  # kg m² about the com, link axes; ixy, ixz, iyz 0 by default
//!
//! [actuators.joint1]          # every key optional
//! gear_ratio = 100.0          # motor speed / joint speed, sign allowed, ≠ 0
//! rotor_inertia = 2.0e-4      # kg m², motor side (reflected r² I_m)
//! viscous = 1.5e-3            # N m s/rad, motor side (reflected r² B)
//! joint_viscous = 30.0        # N m s/rad (N s/m), joint side
//! coulomb = [0.395, -0.435]   # N m, motor side, levels for q̇ > 0 (≥ 0) and q̇ < 0 (≤ 0)
//! joint_coulomb = [1.0, -1.0] # N m (N), joint side
//! stribeck = { static = [1.5, -1.5], velocity = 0.1 }  # joint side, rad/s
//! [actuators.joint1.dc_motor]
//! resistance = 1.6            # Ω, > 0
//! inductance = 0.0            # H; 0 (the default) = the algebraic model of (5.13)
//! torque_constant = 0.26      # N m/A
//! back_emf = 0.26             # V s/rad (a warning when ≠ torque_constant)
//! voltage_limit = 40.0        # V, optional
//! current_limit = 10.0        # A, optional
//!
//! [poses]                     # one value per joint, model joint order (a floating base's block is added)
//! folded = [0.0, 3.0]
//! [initial]                   # zero by default
//! pose = "folded"             # or q = [..]
//! qd = [0.0, 0.0]
//!
//! [collision]                 # every key optional
//! disable = [["link1", "link2"]]  # link pairs never tested for collision
//! friction = 0.8              # Coulomb coefficient of every link, ≥ 0; 0.8 by default
//! restitution = 0.0           # in [0, 1]; 0 by default
//! [collision.link.link2]      # one link's surface; a key it omits is the table's
//! friction = 0.3
//!
//! [[loop]]                    # a loop closure between two links (see `loops`); repeatable
//! name = "closure"
//! link_a = "link1"            # frame A's link
//! link_b = "link2"            # frame B's link
//! kind = "revolute"           # revolute, prismatic, cylindrical, spherical, planar or weld
//! axis = [0.0, 0.0, 1.0]      # frame A's axes; [0, 0, 1] by default
//! xyz_a = [1.0, 0.0, 0.0]     # m, frame A in link_a (rpy_a in rad); zero by default
//! xyz_b = [0.0, 0.0, 0.0]     # m, frame B in link_b (rpy_b in rad); zero by default
//! ```
//!
//! `gravity`, when given, replaces the source's (a Simscape source's tool default
//! too); the loops of a Simscape source are kept, and `[[loop]]` adds to them.
//!
//! Exactly one of `source` and `[[dh]]` gives the model. Every table rejects keys it
//! does not define; every error names the file, line and column, the key or table,
//! and what was expected. A DC motor with k_t ≠ k_e is kept with a
//! [`crate::WarningKind::MotorConstants`] warning.

mod actuators;
mod checks;
mod collision;
mod dh;
mod document;
mod initial;
mod loops;
mod raw;
mod source;

use std::path::Path;

use nalgebra::Vector3;

use self::document::{Document, Step};
use self::raw::RawDescription;
use crate::format::Format;
use crate::srdf::{self as srdf_reader, Companion};
use crate::urdf::UrdfOptions;
use crate::{Description, GravitySource, ImportError, ImportReport, Robot};

/// Reads the robot.toml file at `path`. A URDF `source` is read with `options`
/// (its `package_paths`; the file's `gravity`, if given, replaces the options').
///
/// Errors: [`ImportError::Io`] if the file cannot be read, otherwise as
/// [`parse_str`].
pub fn load(path: &Path, options: &UrdfOptions) -> Result<Description, ImportError> {
    let text = crate::xml_document::read_text(path, crate::xml_document::DEFAULT_MAX_FILE_SIZE)?;
    parse_str(&text, path, options)
}

/// Reads robot.toml `text`. `file` names the text in messages, and a `source` is
/// found relative to its folder.
///
/// Errors: TOML syntax ([`ImportError::Toml`]), keys the format does not define
/// ([`ImportError::UnknownKey`]), missing keys ([`ImportError::MissingKey`]),
/// values of the wrong type, length, sign or range ([`ImportError::BadValue`]),
/// `[actuators.X]` for no moving joint ([`ImportError::UnknownJoint`]), an unknown
/// `[initial] pose` ([`ImportError::UnknownPose`]), both or neither of `source` and
/// `[[dh]]` ([`ImportError::ModelSource`]), a robot.toml as `source`
/// ([`ImportError::BadValue`]), an unknown link or a friction < 0 or restitution
/// outside [0, 1] in `[collision]` ([`ImportError::BadValue`]), a tree the builder
/// refuses ([`ImportError::Build`]), and the `source` file's own errors. A URDF
/// `source`'s SRDF ([`crate::srdf::beside`] it) is read too, after `[poses]` (an
/// `[initial] pose` names one of `[poses]`).
pub fn parse_str(text: &str, file: &Path, options: &UrdfOptions) -> Result<Description, ImportError> {
    parse_with(text, file, options, Companion::Beside)
}

/// [`parse_str`] with the SRDF `companion` says (beside the `source` URDF, or a file).
pub(crate) fn parse_with(
    text: &str,
    file: &Path,
    options: &UrdfOptions,
    companion: Companion,
) -> Result<Description, ImportError> {
    let doc = Document::parse(text, file)?;
    let raw: RawDescription = doc.deserialize()?;
    let stated = match &raw.gravity {
        Some(values) => {
            let g = checks::numbers(&doc, &[Step::Key("gravity")], values, 3, "[x, y, z] in m/s², world frame")?;
            Some(Vector3::new(g[0], g[1], g[2]))
        }
        None => None,
    };
    let gravity = stated.unwrap_or(options.gravity);
    let (mut robot, urdf) = match (&raw.source, raw.dh.is_empty()) {
        (Some(source), true) => {
            if raw.dh_convention.is_some() {
                let problem = "the model comes from `source`, which has no DH rows".to_string();
                let expected = "`dh_convention` only with [[dh]] rows".to_string();
                return Err(checks::bad_value(&doc, &[Step::Key("dh_convention")], problem, expected));
            }
            source::load(&doc, file, source, &UrdfOptions { gravity, ..options.clone() })?
        }
        (None, false) => {
            let mut report = ImportReport::default();
            let model = dh::model(&doc, &raw.name, raw.dh_convention, &raw.dh, gravity, &mut report)?;
            (Robot { report, gravity_source: GravitySource::Unstated, ..Robot::bare(model) }, None)
        }
        (Some(_), false) => {
            return Err(ImportError::ModelSource {
                location: doc.key_location(&[Step::Key("source")]),
                problem: "both `source` and [[dh]] rows are given",
            });
        }
        (None, true) => {
            return Err(ImportError::ModelSource {
                location: doc.value_location(&[]),
                problem: "neither `source` nor [[dh]] rows are given",
            });
        }
    };
    if let Some(g) = stated {
        // A Simscape source takes its tool's gravity; the file's replaces it.
        robot.model = robot.model.with_gravity(g);
        robot.gravity_source = GravitySource::File;
    }
    let model = actuators::apply(&doc, &raw.actuators, &robot.model, &robot.transmissions, &mut robot.report)?;
    let model = loops::apply(&doc, &raw.loops, &model)?;
    robot.model = model.with_name(&raw.name);
    let states = initial::states(&doc, &raw.poses, raw.initial.as_ref(), robot.model.nv())?;
    let collision = collision::collision(&doc, raw.collision.as_ref(), &robot.model)?;
    let mut description = Description {
        name: raw.name,
        format: Format::RobotToml,
        robot,
        poses: states.poses,
        initial_q: states.q,
        initial_qd: states.qd,
        collision,
    };
    if let Some(srdf) = companion.path(urdf.as_deref()) {
        srdf_reader::attach(&mut description, &srdf)?;
    }
    if !raw.floating_base {
        return Ok(description);
    }
    description.with_floating_base().map_err(|source| ImportError::Build {
        location: doc.key_location(&[Step::Key("floating_base")]),
        element: "floating_base".to_string(),
        source: Box::new(source),
    })
}
