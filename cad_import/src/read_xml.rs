//! Reading a robot description in one of the XML formats (URDF, xacro, Simscape
//! Multibody XML), told by its root element. Both [`crate::load`] and a robot.toml's
//! `source` read through here.

use std::path::Path;

use crate::format::{self, Format};
use crate::simscape::{self, SimscapeOptions};
use crate::urdf::{self, UrdfOptions};
use crate::xml_document::{DEFAULT_MAX_FILE_SIZE, read_text};
use crate::{Description, ImportError};

/// Reads the XML robot description at `path` (see [`parse_str`]).
pub(crate) fn load(path: &Path, options: &UrdfOptions) -> Result<Description, ImportError> {
    let text = read_text(path, DEFAULT_MAX_FILE_SIZE)?;
    parse_str(&text, path, options)
}

/// Reads `text` as URDF, xacro or Simscape XML, whichever its root element says, at
/// rest at q = 0. Any other format, recognised or not, is an
/// [`ImportError::UnsupportedFormat`] naming what was found.
pub(crate) fn parse_str(text: &str, path: &Path, options: &UrdfOptions) -> Result<Description, ImportError> {
    let unsupported =
        |found: String| ImportError::UnsupportedFormat { path: path.to_path_buf(), found, expected: format::READABLE };
    let format = format::detect(path, text).ok_or_else(|| unsupported(not_recognised(text)))?;
    let robot = match format {
        Format::Urdf | Format::Xacro => urdf::parse_str(text, path, options)?,
        Format::Simscape => simscape::parse_str(text, path, &SimscapeOptions::default())?,
        Format::RobotToml | Format::Builtin(_) => {
            return Err(unsupported(format!("{}, where an XML description was expected", format.name())));
        }
        Format::Unsupported(what) => return Err(unsupported(what.to_string())),
    };
    Ok(Description::at_rest(robot, format))
}

/// What an unrecognised file looks like, for the message.
fn not_recognised(text: &str) -> String {
    match format::root_element(text) {
        Some((name, _)) => format!("XML with root <{name}>, not a robot format Lagrange knows"),
        None => "not XML and not a .robot.toml".to_string(),
    }
}
