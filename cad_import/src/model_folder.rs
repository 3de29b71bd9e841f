//! The model's folder: where a description's relative paths start, and what the
//! importer may read (the folder, its parent and the package paths, unless allowed).

use std::path::{Component, Path, PathBuf};

/// The folder of `file` (canonical if it exists), where its relative paths start.
pub(crate) fn folder_of(file: &Path) -> PathBuf {
    let parent = file.parent().filter(|p| !p.as_os_str().is_empty());
    let dir = parent.unwrap_or(Path::new("."));
    std::fs::canonicalize(dir).unwrap_or_else(|_| dir.to_path_buf())
}

/// Whether `file` (symbolic links followed) lies inside the model's folder — the
/// folder of `model_file` and its parent, where ROS packages keep `meshes/` beside
/// `urdf/` — or inside one of `package_paths`. A model from an untrusted source
/// cannot make the importer read `/etc/passwd` or a user's files this way.
pub(crate) fn inside_model(file: &Path, model_file: &Path, package_paths: &[PathBuf]) -> bool {
    let Ok(file) = std::fs::canonicalize(file) else {
        return false;
    };
    let dir = folder_of(model_file);
    let model_root = dir.parent().filter(|p| p.parent().is_some()).unwrap_or(&dir).to_path_buf();
    let roots = std::iter::once(model_root).chain(package_paths.iter().filter_map(|p| std::fs::canonicalize(p).ok()));
    roots.into_iter().any(|root| file.starts_with(root))
}

/// `path` without `.` components and with each `..` cancelling the folder before
/// it (`a/./b/../c` → `a/c`), so that messages show plain paths.
pub(crate) fn lexically_normal(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for component in path.components() {
        match component {
            Component::CurDir => {}
            Component::ParentDir if matches!(out.components().next_back(), Some(Component::Normal(_))) => {
                out.pop();
            }
            other => out.push(other),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_are_shown_without_dots() {
        assert_eq!(lexically_normal(Path::new("/a/urdf/./../meshes/x.stl")), Path::new("/a/meshes/x.stl"));
        assert_eq!(lexically_normal(Path::new("../../x.stl")), Path::new("../../x.stl"));
    }
}
