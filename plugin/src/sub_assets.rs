//! A loaded robot's mesh parts and their materials as labelled sub-assets of the robot
//! file (`ROBOT#visual3/mesh0`, `ROBOT#visual3/material0`), so that they live in Bevy's
//! asset system: addressable by path, replaced in place on reload.

use bevy::asset::{Handle, LoadContext};
use bevy::mesh::Mesh;
use bevy::pbr::StandardMaterial;

use crate::RobotAsset;
use crate::visuals::{GREY, declared_color, standard_material};

/// The sub-asset handles of one part of a visual's mesh file.
#[derive(Clone, Debug)]
pub struct VisualSubAssets {
    /// `ROBOT#visual{i}/mesh{j}`: the part's triangles, \[m\] in the visual's frame.
    pub mesh: Handle<Mesh>,
    /// `ROBOT#visual{i}/material{j}`: its colour (the description's material, else the
    /// file's, else grey).
    pub material: Handle<StandardMaterial>,
}

/// The label of visual `visual`'s part `part` (`visual3/mesh0`).
pub fn mesh_label(visual: usize, part: usize) -> String {
    format!("visual{visual}/mesh{part}")
}

/// The label of the material of visual `visual`'s part `part` (`visual3/material0`).
pub fn material_label(visual: usize, part: usize) -> String {
    format!("visual{visual}/material{part}")
}

/// Adds every mesh part of `asset` and its material to `load_context` as labelled
/// sub-assets and keeps their handles in [`RobotAsset::sub_assets`].
pub(crate) fn add_visual_sub_assets(asset: &mut RobotAsset, load_context: &mut LoadContext) {
    let mut all = Vec::with_capacity(asset.meshes.len());
    for (i, parts) in asset.meshes.iter().enumerate() {
        let declared = asset.description.robot.visuals.get(i).and_then(|visual| declared_color(asset, visual));
        let handles = parts.iter().enumerate().map(|(j, part)| VisualSubAssets {
            mesh: load_context.add_labeled_asset(mesh_label(i, j), part.to_mesh()),
            material: load_context
                .add_labeled_asset(material_label(i, j), standard_material(declared.or(part.color).unwrap_or(GREY))),
        });
        all.push(handles.collect());
    }
    asset.sub_assets = all;
}
