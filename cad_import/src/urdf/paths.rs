//! Where a mesh URI points: `package://NAME/rest`, `file://` and relative paths.

use std::path::{Path, PathBuf};

use crate::model_folder::{folder_of, inside_model, lexically_normal};
use crate::package::{find_package, guess_package};

/// The outcome of looking a mesh URI up.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum MeshPath {
    /// The file exists.
    Found(PathBuf),
    /// The package was not found, but the path after its name exists relative to
    /// the URDF's folder or one of its ancestors.
    Guessed {
        /// The file found.
        path: PathBuf,
        /// The package name that was not found.
        package: String,
    },
    /// The URI names this file, which does not exist.
    Missing(PathBuf),
    /// No folder was found for the package.
    UnknownPackage(String),
    /// A scheme other than `package://` and `file://`.
    UnsupportedScheme(String),
    /// The file exists but lies outside the model's folder and the package paths
    /// (see [`crate::model_folder::inside_model`]); it is not read.
    Outside(PathBuf),
}

/// Looks `uri` up for a URDF read from `urdf_file`.
///
/// `package://NAME/rest` is searched, in order, in each of `package_paths` (the
/// folder itself if it is called NAME or its `package.xml` declares NAME, else its
/// sub-folder NAME), then in the URDF's folder and each ancestor (likewise).
/// `file://` paths are absolute; other paths are relative to the URDF's folder.
///
/// Unless `allow_outside`, a file found outside the model's folder and the package
/// paths ([`crate::model_folder::inside_model`]) is [`MeshPath::Outside`].
pub(crate) fn resolve(uri: &str, urdf_file: &Path, package_paths: &[PathBuf], allow_outside: bool) -> MeshPath {
    match locate(uri, urdf_file, package_paths) {
        MeshPath::Found(path) if !allow_outside && !inside_model(&path, urdf_file, package_paths) => {
            MeshPath::Outside(path)
        }
        MeshPath::Guessed { path, .. } if !allow_outside && !inside_model(&path, urdf_file, package_paths) => {
            MeshPath::Outside(path)
        }
        other => other,
    }
}

/// Where `uri` points, wherever that is.
fn locate(uri: &str, urdf_file: &Path, package_paths: &[PathBuf]) -> MeshPath {
    let dir = folder_of(urdf_file);
    if let Some(rest) = uri.strip_prefix("package://") {
        let (package, rest) = rest.split_once('/').unwrap_or((rest, ""));
        return match find_package(package, &dir, package_paths) {
            Some(root) => existing(root.join(rest)),
            None => match guess_package(&dir, rest) {
                Some(root) => MeshPath::Guessed { path: root.join(rest), package: package.to_string() },
                None => MeshPath::UnknownPackage(package.to_string()),
            },
        };
    }
    if let Some(path) = uri.strip_prefix("file://") {
        return existing(dir.join(path));
    }
    match uri.split_once("://") {
        Some((scheme, _)) => MeshPath::UnsupportedScheme(scheme.to_string()),
        None => existing(dir.join(uri)),
    }
}

fn existing(path: PathBuf) -> MeshPath {
    let path = lexically_normal(&path);
    if path.is_file() { MeshPath::Found(path) } else { MeshPath::Missing(path) }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A scratch folder in the temporary directory, emptied first.
    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("lagrange_cad_paths_{name}_{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("create scratch folder");
        dir
    }

    fn touch(path: &Path) {
        std::fs::create_dir_all(path.parent().expect("a parent")).expect("create folders");
        std::fs::write(path, b"solid").expect("write file");
    }

    #[test]
    fn package_next_to_the_urdf_is_found() {
        let dir = scratch("next");
        touch(&dir.join("my_robot/meshes/a.stl"));
        let urdf = dir.join("robot.urdf");
        let found = resolve("package://my_robot/meshes/a.stl", &urdf, &[], false);
        assert_eq!(found, MeshPath::Found(dir.canonicalize().unwrap().join("my_robot/meshes/a.stl")));
    }

    #[test]
    fn package_is_an_ancestor_of_the_urdf() {
        let dir = scratch("ancestor");
        touch(&dir.join("my_robot/meshes/a.stl"));
        let urdf = dir.join("my_robot/urdf/robot.urdf");
        let found = resolve("package://my_robot/meshes/a.stl", &urdf, &[], false);
        assert!(matches!(found, MeshPath::Found(p) if p.ends_with("my_robot/meshes/a.stl")));
    }

    #[test]
    fn package_xml_names_the_package() {
        let dir = scratch("package_xml");
        touch(&dir.join("checkout/meshes/a.stl"));
        std::fs::write(dir.join("checkout/package.xml"), "<package><name>my_robot</name></package>").unwrap();
        let urdf = dir.join("checkout/urdf/robot.urdf");
        let found = resolve("package://my_robot/meshes/a.stl", &urdf, &[], false);
        assert!(matches!(found, MeshPath::Found(p) if p.ends_with("checkout/meshes/a.stl")));
    }

    #[test]
    fn package_paths_are_searched_first() {
        let dir = scratch("paths");
        touch(&dir.join("elsewhere/my_robot/meshes/a.stl"));
        touch(&dir.join("here/my_robot/meshes/a.stl"));
        let urdf = dir.join("here/robot.urdf");
        let found = resolve("package://my_robot/meshes/a.stl", &urdf, &[dir.join("elsewhere")], false);
        assert_eq!(found, MeshPath::Found(dir.join("elsewhere/my_robot/meshes/a.stl")));
        let found = resolve("package://my_robot/meshes/a.stl", &urdf, &[dir.join("elsewhere/my_robot")], false);
        assert_eq!(found, MeshPath::Found(dir.join("elsewhere/my_robot/meshes/a.stl")));
    }

    #[test]
    fn unknown_package_falls_back_to_the_urdf_folders() {
        let dir = scratch("guess");
        touch(&dir.join("arm/meshes/a.stl"));
        let urdf = dir.join("arm/urdf/robot.urdf");
        let found = resolve("package://arm_description/meshes/a.stl", &urdf, &[], false);
        assert!(matches!(found, MeshPath::Guessed { ref package, .. } if package == "arm_description"));
        let found = resolve("package://arm_description/meshes/b.stl", &urdf, &[], false);
        assert_eq!(found, MeshPath::UnknownPackage("arm_description".into()));
    }

    #[test]
    fn files_outside_the_model_folder_and_the_package_paths_are_not_read() {
        let dir = scratch("outside");
        touch(&dir.join("secret/key.stl"));
        touch(&dir.join("models/arm/meshes/a.stl"));
        let urdf = dir.join("models/arm/urdf/robot.urdf");
        std::fs::create_dir_all(dir.join("models/arm/urdf")).unwrap();
        let escape = "../../../secret/key.stl";
        assert!(matches!(resolve(escape, &urdf, &[], false), MeshPath::Outside(p) if p.ends_with("secret/key.stl")));
        let absolute = format!("file://{}", dir.join("secret/key.stl").display());
        assert!(matches!(resolve(&absolute, &urdf, &[], false), MeshPath::Outside(_)));
        assert!(matches!(
            resolve("package://etc/passwd", &urdf, &[], false),
            MeshPath::Outside(_) | MeshPath::UnknownPackage(_) | MeshPath::Missing(_)
        ));
        // Inside: the model's folder and its parent; a package path; or when allowed.
        assert!(matches!(resolve("../meshes/a.stl", &urdf, &[], false), MeshPath::Found(_)));
        assert!(matches!(resolve(escape, &urdf, &[dir.join("secret")], false), MeshPath::Found(_)));
        assert!(matches!(resolve(escape, &urdf, &[], true), MeshPath::Found(_)));
        // A symbolic link inside pointing outside is outside.
        #[cfg(unix)]
        {
            std::os::unix::fs::symlink(dir.join("secret/key.stl"), dir.join("models/arm/meshes/link.stl")).unwrap();
            assert!(matches!(resolve("../meshes/link.stl", &urdf, &[], false), MeshPath::Outside(_)));
        }
    }

    #[test]
    fn relative_absolute_and_other_uris() {
        let dir = scratch("relative");
        touch(&dir.join("meshes/a.stl"));
        let urdf = dir.join("urdf/robot.urdf");
        std::fs::create_dir_all(dir.join("urdf")).unwrap();
        assert!(matches!(resolve("../meshes/a.stl", &urdf, &[], false), MeshPath::Found(_)));
        assert!(matches!(resolve("../meshes/b.stl", &urdf, &[], false), MeshPath::Missing(_)));
        let absolute = format!("file://{}", dir.join("meshes/a.stl").display());
        assert!(matches!(resolve(&absolute, &urdf, &[], false), MeshPath::Found(_)));
        assert_eq!(resolve("http://x/a.stl", &urdf, &[], false), MeshPath::UnsupportedScheme("http".into()));
    }
}
