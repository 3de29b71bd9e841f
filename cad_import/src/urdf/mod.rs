//! The URDF reader.
//!
//! Reads links, joints (revolute, continuous, prismatic, fixed, floating: a
//! [`lagrange::JointKind::FreeFlyer`]), inertials,
//! `<limit>`, `<dynamics>` (kept in [`lagrange::JointDynamics`]), visuals and
//! collisions with their materials, robot-level materials and transmissions (a
//! `<mechanicalReduction>` becomes the joint's [`lagrange::Actuator::gear_ratio`];
//! URDF has no rotor inertia, so the armature stays 0). `<mimic joint multiplier offset>` couples its joint
//! to the leader, `q = multiplier · q_leader + offset` (defaults 1 and 0, as the URDF
//! specification gives them), a [`lagrange::CouplingSpec`] noted in the report
//! (Pinocchio's `buildModel` leaves it independent; `lagrange --mimic independent`
//! does too). `planar` joints are rejected.
//! Meshes are located (see [`UrdfOptions::package_paths`]) but not loaded.
//!
//! Xacro: a file whose name ends in `.xacro` (`robot.urdf.xacro`) or whose root
//! element declares the xacro namespace is expanded first (see [`crate::xacro`],
//! args in [`UrdfOptions::xacro_args`]). Errors and warnings then point into the
//! xacro files, at the element each expanded element came from (for an element of
//! a macro body, into the body); `first_line` of [`ImportError::DuplicateName`] is
//! the line in the first element's own file. Warnings of the expansion come first.
//!
//! Ignored on purpose, without a warning: `<gazebo>` and `<sensor>` under `<robot>`,
//! `<calibration>` and `<safety_controller>` under `<joint>`, and `<material>` under
//! `<collision>`. Any other element or attribute the reader does not know gives a
//! warning.
//!
//! What urdfdom (the C++ reader of ROS, Pinocchio and Gazebo) reads, this reader
//! reads, except `planar` joints (a located [`ImportError::UnsupportedJoint`]) and values that would
//! break the simulation, which are located errors: a negative `<dynamics>`
//! `damping` or `friction`, a zero `<axis>` on a moving joint, a mesh `scale` with a
//! zero factor, a NaN or infinite number anywhere. Where urdfdom refuses a file whose
//! meaning is clear, it is read with a warning: a `<robot>` without `name`, a
//! `<limit>` without `effort` or `velocity`, a revolute or prismatic joint without
//! `<limit>`. A `<limit>` `effort` or `velocity` ≤ 0 is read as no limit (warned); a
//! non-unit axis is normalised (a note); a `<texture>` without `filename` is ignored
//! (a note).
//!
//! Physical warnings in the report: links without `<inertial>` (imported
//! massless), impossible inertia tensors, massless bodies moved by a joint,
//! `lower = upper` and `lower > upper` limits (kept, not enforced), revolute and
//! prismatic joints without limits, missing meshes.

mod convert;
mod options;
pub(crate) mod paths;
mod raw;
mod transmissions;
mod validate;
mod visuals;
pub(crate) mod xml;

use std::path::Path;

pub use options::UrdfOptions;

use crate::{ImportError, ImportReport, Robot, xacro};

/// Reads the URDF file at `path`.
///
/// Errors: [`ImportError::Io`] if the file cannot be read, otherwise as
/// [`parse_str`].
pub fn load(path: &Path, options: &UrdfOptions) -> Result<Robot, ImportError> {
    let text = crate::xml_document::read_text(path, crate::xml_document::DEFAULT_MAX_FILE_SIZE)?;
    parse_str(&text, path, options)
}

/// Reads URDF `text`. `file` names the text in messages, and relative mesh paths
/// are resolved against its folder (the file itself need not exist).
///
/// Joints of the model are ordered depth-first from the root, siblings in
/// document order.
///
/// Xacro text (see the [module docs](self)) is expanded first; its errors are as
/// [`crate::xacro::expand_str`]'s.
pub fn parse_str(text: &str, file: &Path, options: &UrdfOptions) -> Result<Robot, ImportError> {
    let doc = crate::xml_document::parse(text, file)?;
    if !xacro::is_xacro(&doc, file) {
        return read(&doc, file, options, None);
    }
    let xacro_options = xacro::XacroOptions {
        package_paths: options.package_paths.clone(),
        args: options.xacro_args.clone(),
        allow_outside_paths: options.allow_outside_paths,
    };
    let expansion = xacro::expand_document(&doc, file, &xacro_options)?;
    let expanded_name = format!("{} (expanded from xacro)", file.display());
    let expanded = crate::xml_document::parse(&expansion.text, Path::new(&expanded_name))?;
    let mut robot = read(&expanded, file, options, Some(expansion.origins()))?;
    robot.report.warnings.splice(0..0, expansion.warnings);
    Ok(robot)
}

/// Reads a parsed URDF document; `origins` locates the elements of a xacro expansion.
fn read(
    doc: &roxmltree::Document,
    file: &Path,
    options: &UrdfOptions,
    origins: Option<&xacro::Origins>,
) -> Result<Robot, ImportError> {
    let (raw, warnings) = raw::read(doc, file, origins)?;
    validate::check_tree(&raw)?;
    let mut report = ImportReport { warnings };
    let model = convert::model(&raw, options.gravity, &mut report)?;
    let (visuals, collisions, materials) = visuals::shapes(&raw, file, options, &mut report);
    let transmissions = transmissions::transmissions(&raw, &model, &mut report);
    let model = transmissions::geared(&model, &transmissions);
    // In file order, as a compiler lists its warnings (for an expansion, in the
    // order of the expanded text).
    report.warnings.sort_by_key(|w| match (w.location.as_ref(), origins) {
        (None, _) => (usize::MAX, u32::MAX, u32::MAX),
        (Some(l), Some(origins)) => (origins.rank(l).unwrap_or(usize::MAX), l.line, l.column),
        (Some(l), None) => (0, l.line, l.column),
    });
    Ok(Robot {
        model,
        visuals,
        collisions,
        materials,
        transmissions,
        report,
        gravity_source: crate::GravitySource::Unstated,
    })
}
