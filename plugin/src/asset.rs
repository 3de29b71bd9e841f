//! The robot asset: a description with its meshes read.

use std::path::Path;

use bevy::asset::Asset;
use bevy::log::warn;
use bevy::reflect::TypePath;
use lagrange::Model;
use lagrange_cad::Description;
use lagrange_cad::urdf::UrdfOptions;
use nalgebra::DVector;

use crate::RobotLoadError;
#[cfg(feature = "render")]
use crate::mesh::{self, TriangleMesh};

/// A robot ready to spawn: a [`Description`] (what [`lagrange_cad::load`] reads from any
/// format, or [`Description::builtin`]) and, with the `render` feature, its visual
/// meshes read. [`crate::RobotAssetLoader`] reads the description and its meshes
/// through Bevy's asset reader; [`RobotAsset::load_file`] and [`RobotAsset::new`] read
/// the meshes from disk. Units SI; joint vectors in the model's joint order.
#[derive(Asset, TypePath, Clone, Debug)]
pub struct RobotAsset {
    /// The robot: name, format, model, geometry, poses, initial state, import report.
    pub description: Description,
    /// The triangle meshes of each of the description's visuals (same index): the
    /// parts of its mesh file, scaled, with normals; empty for primitives and for
    /// meshes that could not be read (logged as warnings).
    #[cfg(feature = "render")]
    pub meshes: Vec<Vec<TriangleMesh>>,
}

/// One visual's mesh file as its reader gave it: the visual's index, the file and its
/// bytes or why they could not be read.
pub(crate) type MeshFile = (usize, std::path::PathBuf, Result<Vec<u8>, String>);

impl RobotAsset {
    /// The built-in robot `name` ([`lagrange::robots::names`]) at its default pose, or
    /// `None` for an unknown name.
    pub fn from_builtin(name: &str) -> Option<Self> {
        Description::builtin(name).map(Self::new)
    }

    /// `description` with its visual meshes read from disk (any path the import
    /// resolved). Import warnings are not logged here (see [`RobotAsset::load_file`]).
    pub fn new(description: Description) -> Self {
        let files = if cfg!(feature = "render") {
            visual_mesh_paths(&description)
                .map(|(index, path)| {
                    let bytes = std::fs::read(&path).map_err(|e| e.to_string());
                    (index, path, bytes)
                })
                .collect()
        } else {
            Vec::new()
        };
        Self::with_mesh_files(description, files)
    }

    /// Reads a robot description file in any format Lagrange reads (URDF, xacro,
    /// Simscape XML or `.robot.toml`, told by its contents) from disk (any path,
    /// outside the asset folder too), with its meshes; add the result to
    /// `Assets<RobotAsset>`. Import warnings are logged.
    pub fn load_file(path: &Path) -> Result<Self, RobotLoadError> {
        let description = lagrange_cad::load(path, &UrdfOptions::default())?;
        log_warnings(&description);
        Ok(Self::new(description))
    }

    /// `description` with the visual mesh files a reader gave (parsed here; a file that
    /// could not be read or parsed is logged and left out).
    pub(crate) fn with_mesh_files(description: Description, files: Vec<MeshFile>) -> Self {
        #[cfg(feature = "render")]
        let meshes = {
            let mut meshes = vec![Vec::new(); description.robot.visuals.len()];
            for (index, path, bytes) in files {
                let scale = match &description.robot.visuals[index].geometry {
                    lagrange_cad::Geometry::Mesh { scale, .. } => [scale.x as f32, scale.y as f32, scale.z as f32],
                    _ => [1.0; 3],
                };
                let link = &description.robot.visuals[index].link;
                match bytes.and_then(|bytes| mesh::parse(&bytes, &path, scale).map_err(|e| e.to_string())) {
                    Ok(parts) => meshes[index] = parts,
                    Err(e) => {
                        warn!("link `{link}`: cannot read the mesh {}: {e}; the visual is left out", path.display())
                    }
                }
            }
            meshes
        };
        #[cfg(not(feature = "render"))]
        drop(files);
        Self {
            description,
            #[cfg(feature = "render")]
            meshes,
        }
    }

    /// The robot's name.
    pub fn name(&self) -> &str {
        &self.description.name
    }

    /// The model that is simulated.
    pub fn model(&self) -> &Model {
        self.description.model()
    }

    /// The pose called `name` [rad or m], if there is one.
    pub fn pose(&self, name: &str) -> Option<&DVector<f64>> {
        self.description.pose(name)
    }
}

/// The visuals' mesh files: (index in the visuals, resolved path).
pub(crate) fn visual_mesh_paths(description: &Description) -> impl Iterator<Item = (usize, std::path::PathBuf)> + '_ {
    description
        .meshes()
        .filter(|m| m.role == lagrange_cad::GeometryRole::Visual)
        .map(|m| (m.index, m.path.to_path_buf()))
}

/// Logs every import warning of `description`.
pub(crate) fn log_warnings(description: &Description) {
    for warning in description.warnings() {
        warn!("{warning}");
    }
}
