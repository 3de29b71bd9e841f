//! How the asset loader reads a robot file: package folders, xacro arguments, repairs,
//! gravity and a floating base (Bevy's loader settings, given with `load_builder`).

use std::path::{Path, PathBuf};

use bevy::log::info;
use lagrange_cad::check::{RepairKind, RepairOptions, repair};
use lagrange_cad::urdf::UrdfOptions;
use lagrange_cad::{Description, GravitySource};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::RobotLoadError;

/// The settings of [`crate::RobotAssetLoader`], given for one load with Bevy's load
/// builder (or a `.meta` file beside the robot file):
///
/// ```no_run
/// # use bevy::prelude::*;
/// # use bevy_lagrange::{RobotAsset, RobotLoaderSettings};
/// # fn setup(server: Res<AssetServer>) {
/// let handle: Handle<RobotAsset> = server
///     .load_builder()
///     .with_settings(|s: &mut RobotLoaderSettings| {
///         s.floating_base = true;
///         s.package_paths.push("robots".into());
///     })
///     .load("solo/solo12.urdf");
/// # }
/// ```
///
/// Bevy keeps one asset per path: a path loaded once with settings and once without is
/// one asset, loaded with the settings of whichever load came first.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct RobotLoaderSettings {
    /// Folders searched first for `package://NAME/…` paths (each the package NAME itself
    /// or a folder containing it); relative ones are under the asset folder. The robot
    /// file's folder and its ancestors are searched after.
    pub package_paths: Vec<PathBuf>,
    /// `(name, value)` of the arguments `$(arg name)` reads in a xacro file; they win
    /// over `<xacro:arg>` defaults.
    pub xacro_args: Vec<(String, String)>,
    /// The repairs of `lagrange check` to apply after import (each logged), in its
    /// order; nothing else is changed.
    pub repairs: Vec<RepairKind>,
    /// \[m/s², the model's frame\] gravity replacing the file's or the format's default
    /// (URDF: (0, 0, −9.81)).
    pub gravity: Option<[f64; 3]>,
    /// Put the model on a floating base (a free-flyer root joint: q gains
    /// [x y z qx qy qz qw] in front, q̇ [vx vy vz wx wy wz]), as a legged robot or a
    /// humanoid needs; a model that has one keeps it.
    pub floating_base: bool,
}

impl RobotLoaderSettings {
    /// The importer's options: the package paths under `assets` (the asset folder) and
    /// the xacro arguments (the gravity is replaced after import, for every format, by
    /// [`RobotLoaderSettings::apply`]).
    pub(crate) fn urdf_options(&self, assets: &Path) -> UrdfOptions {
        UrdfOptions {
            package_paths: self.package_paths.iter().map(|p| assets.join(p)).collect(),
            xacro_args: self.xacro_args.clone(),
            ..UrdfOptions::default()
        }
    }

    /// `description` (read from `path`) with the repairs, the gravity and the floating
    /// base applied, in that order.
    pub(crate) fn apply(&self, mut description: Description, path: &Path) -> Result<Description, RobotLoadError> {
        if !self.repairs.is_empty() {
            let options = RepairOptions { repairs: self.repairs.clone(), ..RepairOptions::default() };
            let (robot, changes) = repair(&description.robot, &options)
                .map_err(|source| RobotLoadError::Repair { path: path.to_path_buf(), source })?;
            for change in changes {
                info!("{}: repaired: {change}", path.display());
            }
            description.robot = robot;
        }
        if let Some(g) = self.gravity {
            // Replaced here rather than through the importer's option, which Simscape
            // files do not read (they state their own).
            description.robot.model = description.robot.model.with_gravity(Vector3::from(g));
            description.robot.gravity_source = GravitySource::Override { by: "RobotLoaderSettings::gravity".into() };
        }
        if self.floating_base {
            description = description
                .with_floating_base()
                .map_err(|source| RobotLoadError::FloatingBase { path: path.to_path_buf(), source })?;
        }
        Ok(description)
    }
}
