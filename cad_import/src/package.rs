//! ROS package lookup: which folder `package://NAME/…` and `$(find NAME)` name.
//!
//! A package is a folder called NAME, or a folder whose `package.xml` declares
//! `<name>NAME</name>`, or the sub-folder NAME of a folder searched.

use std::path::{Path, PathBuf};

use crate::xml_document::{DEFAULT_MAX_FILE_SIZE, read_text};

/// The folder of package `name`, searched in each of `package_paths`, then in
/// `dir` and each of its ancestors (see [`crate::urdf::load`]).
pub(crate) fn find_package(name: &str, dir: &Path, package_paths: &[PathBuf]) -> Option<PathBuf> {
    (package_paths.iter().map(PathBuf::as_path)).chain(dir.ancestors()).find_map(|folder| package_folder(folder, name))
}

/// The first of `dir` and its ancestors under which `rest` is a file: where a
/// package that was not found probably is.
pub(crate) fn guess_package(dir: &Path, rest: &str) -> Option<PathBuf> {
    dir.ancestors().find(|a| a.join(rest).is_file()).map(Path::to_path_buf)
}

/// The folder of package `name` at `folder`: the folder itself if it is the
/// package, else its sub-folder `name`.
fn package_folder(folder: &Path, name: &str) -> Option<PathBuf> {
    let is_package = folder.file_name().is_some_and(|f| f == name) || declares_package(folder, name);
    if is_package {
        return Some(folder.to_path_buf());
    }
    let sub = folder.join(name);
    sub.is_dir().then_some(sub)
}

/// Whether `folder/package.xml` says `<name>name</name>`.
fn declares_package(folder: &Path, name: &str) -> bool {
    let Ok(text) = read_text(&folder.join("package.xml"), DEFAULT_MAX_FILE_SIZE) else {
        return false;
    };
    let Ok(doc) = roxmltree::Document::parse(&text) else {
        return false;
    };
    doc.root_element().children().find(|n| n.has_tag_name("name")).and_then(|n| n.text()).map(str::trim) == Some(name)
}
