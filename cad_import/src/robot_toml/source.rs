//! `source = "…"`: the robot.toml's model read from another file.

use std::path::{Path, PathBuf};

use super::checks::bad_value;
use super::document::{Document, Step};
use crate::format::Format;
use crate::urdf::UrdfOptions;
use crate::{ImportError, Robot, read_xml};

/// Reads the file `source` names, relative to the folder of `file` (the robot.toml),
/// in whichever XML format it is (URDF, xacro or Simscape XML), with
/// `options`, and the source file when it is a URDF (where its SRDF is looked for). A
/// robot.toml as source is refused (no chains of descriptions).
pub(crate) fn load(
    doc: &Document,
    file: &Path,
    source: &str,
    options: &UrdfOptions,
) -> Result<(Robot, Option<PathBuf>), ImportError> {
    let path = file.parent().unwrap_or(Path::new("")).join(source);
    let at = [Step::Key("source")];
    if source.to_ascii_lowercase().ends_with(".toml") {
        let problem = format!("\"{source}\" is a robot.toml itself");
        let expected = "a URDF, xacro or Simscape XML file, relative to this file".to_string();
        return Err(bad_value(doc, &at, problem, expected));
    }
    let description = read_xml::load(&path, options)?;
    let urdf = matches!(description.format, Format::Urdf | Format::Xacro).then_some(path);
    Ok((description.robot, urdf))
}
