//! Reading a robot description in any format Lagrange reads, told by its contents.

use std::path::Path;

use crate::format::{self, Format};
use crate::srdf::{self, Companion};
use crate::urdf::UrdfOptions;
use crate::xml_document::{DEFAULT_MAX_FILE_SIZE, read_text};
use crate::{Description, ImportError, read_xml, robot_toml};

/// Reads the robot description at `path`: URDF, xacro, Simscape Multibody /
/// SimMechanics XML (either generation) or a `*.robot.toml` (its actuators applied,
/// its poses, initial state and `[collision]` table). `options` gives the package
/// folders, gravity and xacro args of every format. A URDF's SRDF is read with it when
/// one lies where robot-description packages keep it ([`srdf::beside`]; for a
/// robot.toml, beside its `source` URDF): see [`srdf`] for what it adds.
///
/// Errors: [`ImportError::TooLarge`] for a file over 64 MiB
/// ([`DEFAULT_MAX_FILE_SIZE`]), [`ImportError::UnsupportedFormat`] for a format
/// Lagrange does not read (MJCF, SDFormat) or does not recognise, otherwise the
/// reader's errors and the SRDF's.
pub fn load(path: &Path, options: &UrdfOptions) -> Result<Description, ImportError> {
    let text = read_text(path, DEFAULT_MAX_FILE_SIZE)?;
    parse_with(&text, path, options, Companion::Beside)
}

/// [`load`] with the SRDF at `srdf` instead of the one beside the URDF (for any
/// format: an SRDF names links and joints, which every format has).
pub fn load_with_srdf(path: &Path, options: &UrdfOptions, srdf: &Path) -> Result<Description, ImportError> {
    let text = read_text(path, DEFAULT_MAX_FILE_SIZE)?;
    parse_with(&text, path, options, Companion::File(srdf))
}

/// Reads description `text` in whichever format it is, as [`load`] does; `path`
/// names it in messages and relative paths (meshes, includes, a robot.toml's
/// `source`, the SRDF) are found from its folder.
pub fn parse_str(text: &str, path: &Path, options: &UrdfOptions) -> Result<Description, ImportError> {
    parse_with(text, path, options, Companion::Beside)
}

/// Reads `text` with the SRDF `companion` says.
fn parse_with(
    text: &str,
    path: &Path,
    options: &UrdfOptions,
    companion: Companion,
) -> Result<Description, ImportError> {
    if format::detect(path, text) == Some(Format::RobotToml) {
        return robot_toml::parse_with(text, path, options, companion);
    }
    let mut description = read_xml::parse_str(text, path, options)?;
    let urdf = matches!(description.format, Format::Urdf | Format::Xacro).then_some(path);
    if let Some(file) = companion.path(urdf) {
        srdf::attach(&mut description, &file)?;
    }
    Ok(description)
}
