//! The asset loader for robot descriptions: `.urdf`, `.xacro`, `.simscape.xml` and `.robot.toml` files.

use std::path::PathBuf;

use bevy::asset::io::Reader;
use bevy::asset::{AssetLoader, AssetPath, AsyncReadExt, LoadContext};
use bevy::reflect::TypePath;
use lagrange_cad::ImportError;
use lagrange_cad::xml_document::DEFAULT_MAX_FILE_SIZE;
use thiserror::Error;

use crate::asset;
use crate::{RobotAsset, RobotLoaderSettings};

/// Loads `.urdf`, `.xacro`, `.urdf.xacro`, `.simscape.xml` and `.robot.toml` files as
/// [`RobotAsset`]s (registered by [`crate::LagrangePlugin`]), with
/// [`RobotLoaderSettings`]. A Simscape export with a plain `.xml` name loads when the
/// asset type says it is a robot (`server.load::<RobotAsset>("arm.xml")`, or a
/// `Handle<RobotAsset>` the call's result is put in): the loader does not claim every
/// `.xml` file of an untyped or folder load. Bevy's file watcher (the `file_watcher`
/// feature) reloads a robot when its file or one of its meshes changes.
///
/// The file comes through Bevy's asset reader, refused over 64 MiB as every reader
/// refuses a larger file, and is read by [`lagrange_cad::parse_str`] (the format told
/// by its contents). What it refers to (a robot.toml's `source`, xacro includes,
/// `package://` folders) is looked up on disk from the file's place under the default
/// asset folder, with the importer's path rules; the visual mesh files it resolved are
/// then read through the asset reader of the robot's asset source, so they reload with
/// the robot. In an app that renders (Bevy's `Assets<Mesh>` and
/// `Assets<StandardMaterial>` exist when the plugin is finished, as `App::run` does), each part of a mesh
/// file becomes a labelled sub-asset of the robot: `ROBOT#visual3/mesh0` (a
/// [`bevy::mesh::Mesh`]) and `ROBOT#visual3/material0` (a `StandardMaterial`), for
/// the description's fourth visual; a reload keeps those handles and replaces what
/// they hold.
#[derive(TypePath)]
pub struct RobotAssetLoader {
    /// The default asset source's folder on disk.
    pub(crate) root: PathBuf,
    /// Whether mesh parts become `Mesh` and `StandardMaterial` sub-assets (the app
    /// has those asset types), set when the plugin is finished; unset: no sub-assets.
    #[cfg_attr(not(feature = "render"), allow(dead_code))]
    pub(crate) sub_assets: std::sync::Arc<std::sync::OnceLock<bool>>,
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
    /// The model rebuilt by [`RobotLoaderSettings::repairs`] was refused.
    #[error("{}: the repaired model cannot be built: {source}", path.display())]
    Repair {
        /// The file.
        path: PathBuf,
        /// What the model builder said.
        source: lagrange::BuildError,
    },
    /// The model could not be put on the floating base [`RobotLoaderSettings::floating_base`] asks for.
    #[error("{}: the floating-base model cannot be built: {source}", path.display())]
    FloatingBase {
        /// The file.
        path: PathBuf,
        /// What the model builder said.
        source: lagrange::BuildError,
    },
}

impl From<ImportError> for RobotLoadError {
    fn from(error: ImportError) -> Self {
        RobotLoadError::Import(Box::new(error))
    }
}

impl RobotAssetLoader {
    /// The file name endings it loads.
    pub const EXTENSIONS: &'static [&'static str] = &["urdf", "robot.toml", "xacro", "urdf.xacro", "simscape.xml"];
}

impl AssetLoader for RobotAssetLoader {
    type Asset = RobotAsset;
    type Settings = RobotLoaderSettings;
    type Error = RobotLoadError;

    async fn load(
        &self,
        reader: &mut dyn Reader,
        settings: &RobotLoaderSettings,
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
        let description = lagrange_cad::parse_str(&text, &path, &settings.urdf_options(&self.root))?;
        asset::log_warnings(&description);
        let description = settings.apply(description, &path)?;
        let root = std::fs::canonicalize(&self.root).unwrap_or_else(|_| self.root.clone());
        let mut bytes = Vec::new();
        let source = load_context.path().source().clone_owned();
        for file in asset::visual_meshes(&description) {
            // Meshes come through the robot's asset reader too (so they reload with the
            // robot): only those under the asset folder have an asset path.
            bytes.push(match file.path.strip_prefix(&root) {
                Ok(asset_path) => {
                    let asset_path = AssetPath::from_path(asset_path).into_owned().with_source(source.clone());
                    load_context.read_asset_bytes(asset_path).await.map_err(|e| e.to_string())
                }
                Err(_) => Err(format!("outside the asset folder {}", root.display())),
            });
        }
        #[cfg_attr(not(feature = "render"), allow(unused_mut))]
        let mut asset = RobotAsset::with_mesh_bytes(description, bytes);
        #[cfg(feature = "render")]
        if self.sub_assets.get() == Some(&true) {
            crate::sub_assets::add_visual_sub_assets(&mut asset, load_context);
        }
        Ok(asset)
    }

    fn extensions(&self) -> &[&str] {
        Self::EXTENSIONS
    }
}
