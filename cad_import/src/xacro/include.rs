//! `<xacro:include filename="…"/>`: where the file is, and reading it as a tree.
//! Include depth and cycles are checked by the expander, which knows the files
//! being expanded.

use std::path::{Path, PathBuf};

use super::MAX_OUTPUT_BYTES;
use super::site::Place;
use super::tree::{self, Element};
use crate::ImportError;
use crate::model_folder::{folder_of, lexically_normal};

/// The file `filename` names, relative to the folder of `including` unless
/// absolute; canonical if it exists.
///
/// Errors: [`ImportError::Unresolved`] if there is no such file.
pub(crate) fn locate(filename: &str, including: &Path, place: &Place) -> Result<PathBuf, ImportError> {
    let path = lexically_normal(&folder_of(including).join(filename));
    if !path.is_file() {
        return Err(ImportError::Unresolved {
            location: place.location(0),
            element: place.element.to_string(),
            kind: "xacro include file",
            name: path.display().to_string(),
            expected: "an existing file (a relative path starts at the including file's folder)".to_string(),
        });
    }
    Ok(std::fs::canonicalize(&path).unwrap_or(path))
}

/// The root element of the xacro file at `path`.
///
/// Errors: [`ImportError::Io`], [`ImportError::Xacro`] for a file over
/// [`MAX_OUTPUT_BYTES`], [`ImportError::Xml`] (located in the included file).
pub(crate) fn load(path: &Path, place: &Place) -> Result<Element, ImportError> {
    let size = std::fs::metadata(path).map_err(|source| ImportError::Io { path: path.to_path_buf(), source })?.len();
    if size > MAX_OUTPUT_BYTES as u64 {
        return Err(place.problem(
            0,
            format!("{} is {size} bytes", path.display()),
            format!("an included file of at most {MAX_OUTPUT_BYTES} bytes (xacro::MAX_OUTPUT_BYTES)"),
        ));
    }
    let text = std::fs::read_to_string(path).map_err(|source| ImportError::Io { path: path.to_path_buf(), source })?;
    let doc = crate::xml_document::parse(&text, path)?;
    tree::read(&doc, path)
}
