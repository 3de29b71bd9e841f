//! Reading a robot description in any format Lagrange reads, told by its contents.

use std::path::Path;

use crate::format::{self, Format};
use crate::urdf::UrdfOptions;
use crate::xml_document::{DEFAULT_MAX_FILE_SIZE, read_text};
use crate::{Description, ImportError, read_xml, robot_toml};

/// Reads the robot description at `path`: URDF, xacro, Simscape Multibody /
/// SimMechanics XML (either generation) or a `*.robot.toml` (its actuators applied,
/// its poses and initial state). `options` gives the package folders, gravity and
/// xacro args of every format.
///
/// Errors: [`ImportError::TooLarge`] for a file over 64 MiB
/// ([`DEFAULT_MAX_FILE_SIZE`]), [`ImportError::UnsupportedFormat`] for a format
/// Lagrange does not read (MJCF, SDFormat) or does not recognise, otherwise the
/// reader's errors.
pub fn load(path: &Path, options: &UrdfOptions) -> Result<Description, ImportError> {
    let text = read_text(path, DEFAULT_MAX_FILE_SIZE)?;
    parse_str(&text, path, options)
}

/// Reads description `text` in whichever format it is, as [`load`] does; `path`
/// names it in messages and relative paths (meshes, includes, a robot.toml's
/// `source`) are found from its folder.
pub fn parse_str(text: &str, path: &Path, options: &UrdfOptions) -> Result<Description, ImportError> {
    match format::detect(path, text) {
        Some(Format::RobotToml) => robot_toml::parse_str(text, path, options),
        _ => read_xml::parse_str(text, path, options),
    }
}
