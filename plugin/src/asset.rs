//! The robot asset: a description with its meshes read.

use std::path::Path;

use bevy::asset::Asset;
use bevy::log::warn;
use bevy::reflect::TypePath;
use lagrange::Model;
use lagrange_cad::urdf::UrdfOptions;
use lagrange_cad::{Description, GeometryRole, MeshReference};
use nalgebra::DVector;

use crate::RobotLoadError;
#[cfg(feature = "render")]
use crate::mesh::{self, TriangleMesh};
#[cfg(feature = "render")]
use crate::sub_assets::VisualSubAssets;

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
    /// For an asset the loader made in an app that renders, the handles of each
    /// visual's mesh parts and materials as sub-assets of the robot file (same indices
    /// as `meshes`); empty otherwise, and the meshes are made when the robot spawns.
    #[cfg(feature = "render")]
    pub sub_assets: Vec<Vec<VisualSubAssets>>,
}

/// A mesh file's bytes as a reader gave them, or why it could not read them.
pub(crate) type MeshBytes = Result<Vec<u8>, String>;

impl RobotAsset {
    /// The built-in robot `name` ([`lagrange::robots::names`]) at its default pose, or
    /// `None` for an unknown name.
    pub fn from_builtin(name: &str) -> Option<Self> {
        Description::builtin(name).map(Self::new)
    }

    /// `description` with its visual meshes read from disk (any path the import
    /// resolved). Import warnings are not logged here (see [`RobotAsset::load_file`]).
    pub fn new(description: Description) -> Self {
        let bytes = visual_meshes(&description).map(|m| std::fs::read(m.path).map_err(|e| e.to_string())).collect();
        Self::with_mesh_bytes(description, bytes)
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

    /// `description` with the bytes a reader gave for each of its
    /// [`visual_meshes`], in that order (parsed here; a file that could not be read or
    /// parsed is logged and left out).
    pub(crate) fn with_mesh_bytes(description: Description, bytes: Vec<MeshBytes>) -> Self {
        #[cfg(feature = "render")]
        let meshes = {
            let mut meshes = vec![Vec::new(); description.robot.visuals.len()];
            for (file, bytes) in visual_meshes(&description).zip(bytes) {
                let scale = file.scale.map(|c| c as f32).into();
                match bytes.and_then(|bytes| mesh::parse(&bytes, file.path, scale).map_err(|e| e.to_string())) {
                    Ok(parts) => meshes[file.index] = parts,
                    Err(e) => warn!(
                        "link `{}`: cannot read the mesh {}: {e}; the visual is left out",
                        file.link,
                        file.path.display()
                    ),
                }
            }
            meshes
        };
        #[cfg(not(feature = "render"))]
        drop(bytes);
        Self {
            description,
            #[cfg(feature = "render")]
            meshes,
            #[cfg(feature = "render")]
            sub_assets: Vec::new(),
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

/// The body that carries `shape` and the shape's placement in that body's frame, or
/// `None` when the model has no link of its name.
pub(crate) fn placement_in_body(
    model: &Model,
    shape: &lagrange_cad::LinkGeometry,
) -> Option<(usize, lagrange::Transform)> {
    let frame = &model.frames()[model.frame_id(&shape.link)?];
    Some((frame.body, frame.x_body_frame.compose(&shape.origin)))
}

/// The visual meshes `description` resolved, which a reader reads (none without the
/// `render` feature: nothing would show them).
pub(crate) fn visual_meshes(description: &Description) -> impl Iterator<Item = MeshReference<'_>> {
    description.meshes().filter(|m| cfg!(feature = "render") && m.role == GeometryRole::Visual)
}

/// Logs every import warning of `description`.
pub(crate) fn log_warnings(description: &Description) {
    for warning in description.warnings() {
        warn!("{warning}");
    }
}
