//! The asset loader for robot descriptions: `.urdf`, `.xacro`, Simscape `.xml` and `.robot.toml` files.

use std::path::PathBuf;

use bevy::asset::io::Reader;
use bevy::asset::{AssetLoader, AsyncReadExt, LoadContext};
use bevy::reflect::TypePath;
use lagrange_cad::ImportError;
use lagrange_cad::urdf::UrdfOptions;
use lagrange_cad::xml_document::DEFAULT_MAX_FILE_SIZE;
use thiserror::Error;

use crate::RobotAsset;
use crate::asset;

/// Loads `.urdf`, `.xacro`, Simscape `.xml` and `.robot.toml` files as [`RobotAsset`]s (registered by
/// [`crate::LagrangePlugin`]). Bevy's file watcher (the `file_watcher` feature) reloads
/// a robot when its file changes.
///
/// The file comes through Bevy's asset reader, refused over 64 MiB as every reader
/// refuses a larger file, and is read by [`lagrange_cad::parse_str`] (the format told
/// by its contents). What it refers to (a robot.toml's `source`, xacro includes,
/// `package://` folders) is looked up on disk from the file's place under the default
/// asset folder, with the importer's path rules; the visual meshes it resolved are
/// then read through the asset reader too, so they reload with the robot.
#[derive(TypePath)]
pub struct RobotAssetLoader {
    /// The default asset source's folder on disk.
    pub(crate) root: PathBuf,
}

/// Why a robot file could not be loaded.
#[derive(Debug, Error)]
pub enum RobotLoadError {
    /// The file could not be read.
    #[error("{}: cannot read the file: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// What the reader said.
        source: std::io::Error,
    },
    /// The file is not UTF-8 text.
    #[error("{}: the file is not UTF-8 text", path.display())]
    NotText {
        /// The file.
        path: PathBuf,
    },
    /// The import failed (the message names file, line, column and what was expected;
    /// boxed, as import errors are large).
    #[error(transparent)]
    Import(Box<ImportError>),
}

impl From<ImportError> for RobotLoadError {
    fn from(error: ImportError) -> Self {
        RobotLoadError::Import(Box::new(error))
    }
}

impl AssetLoader for RobotAssetLoader {
    type Asset = RobotAsset;
    type Settings = ();
    type Error = RobotLoadError;

    async fn load(
        &self,
        reader: &mut dyn Reader,
        _settings: &(),
        load_context: &mut LoadContext<'_>,
    ) -> Result<RobotAsset, RobotLoadError> {
        let path = self.root.join(load_context.path().path());
        let mut bytes = Vec::new();
        let limit = DEFAULT_MAX_FILE_SIZE;
        let mut limited = AsyncReadExt::take(&mut *reader, limit + 1);
        AsyncReadExt::read_to_end(&mut limited, &mut bytes)
            .await
            .map_err(|source| RobotLoadError::Io { path: path.clone(), source })?;
        if bytes.len() as u64 > limit {
            return Err(ImportError::TooLarge { path, size: bytes.len() as u64, limit }.into());
        }
        let text = String::from_utf8(bytes).map_err(|_| RobotLoadError::NotText { path: path.clone() })?;
        let description = lagrange_cad::parse_str(&text, &path, &UrdfOptions::default())?;
        asset::log_warnings(&description);
        let root = std::fs::canonicalize(&self.root).unwrap_or_else(|_| self.root.clone());
        let mut bytes = Vec::new();
        for file in asset::visual_meshes(&description) {
            // Meshes come through the asset reader too (so they reload with the robot):
            // only those under the asset folder have an asset path.
            bytes.push(match file.path.strip_prefix(&root) {
                Ok(asset_path) => {
                    load_context.read_asset_bytes(asset_path.to_path_buf()).await.map_err(|e| e.to_string())
                }
                Err(_) => Err(format!("outside the asset folder {}", root.display())),
            });
        }
        Ok(RobotAsset::with_mesh_bytes(description, bytes))
    }

    fn extensions(&self) -> &[&str] {
        &["urdf", "robot.toml", "xacro", "urdf.xacro", "xml"]
    }
}
