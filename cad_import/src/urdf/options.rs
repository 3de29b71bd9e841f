//! Options of the URDF reader.

use std::path::PathBuf;

use nalgebra::Vector3;

/// How to read a URDF file.
#[derive(Clone, Debug, PartialEq)]
pub struct UrdfOptions {
    /// Folders searched first for `package://NAME/…` mesh paths: each is either the
    /// package NAME itself (its folder name or its `package.xml` says NAME) or
    /// contains a folder NAME. The URDF's folder and its ancestors are searched after.
    pub package_paths: Vec<PathBuf>,
    /// [m/s², world frame] gravitational acceleration of a URDF or DH model (neither
    /// format can state it); (0, 0, −9.81) by default. A Simscape file is not read
    /// with it: it takes its exporting tool's default ([`crate::gravity`]); a
    /// robot.toml's `gravity` replaces both.
    pub gravity: Vector3<f64>,
    /// `(name, value)` of the xacro args `$(arg name)` reads when the file is xacro
    /// (see [`crate::xacro`]); they win over `<xacro:arg>` defaults.
    pub xacro_args: Vec<(String, String)>,
    /// Read mesh files (and xacro includes) outside the model's folder (the URDF's
    /// folder and its parent) and the package paths. `false` by default: such a mesh is reported
    /// ([`crate::WarningKind::MeshOutsideRoot`]) and not read, so a model from an
    /// untrusted source cannot point the importer at other files.
    pub allow_outside_paths: bool,
}

impl Default for UrdfOptions {
    fn default() -> Self {
        Self {
            package_paths: Vec::new(),
            gravity: Vector3::new(0.0, 0.0, -9.81),
            xacro_args: Vec::new(),
            allow_outside_paths: false,
        }
    }
}
