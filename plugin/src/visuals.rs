//! Bevy meshes and materials for a robot's visuals, made once per asset.

use std::collections::HashMap;
use std::f32::consts::FRAC_PI_2;

use bevy::asset::{AssetId, Assets, Handle};
use bevy::color::Color;
use bevy::ecs::entity::Entity;
use bevy::ecs::hierarchy::ChildOf;
use bevy::ecs::resource::Resource;
use bevy::ecs::system::{Commands, ResMut, SystemParam};
use bevy::log::warn;
use bevy::math::primitives::{Cuboid, Cylinder, Sphere};
use bevy::math::{Quat, Vec3};
use bevy::mesh::{Mesh, Mesh3d};
use bevy::pbr::{MeshMaterial3d, StandardMaterial};
use bevy::transform::components::Transform;
use lagrange_cad::Geometry;

use crate::RobotAsset;
use crate::asset::placement_in_body;
use crate::convert::{to_bevy, vec3};
use crate::skeleton::{Piece, skeleton};

/// sRGB colour of a visual without a material.
pub(crate) const GREY: [f32; 4] = [0.7, 0.7, 0.72, 1.0];
/// sRGB colours of the skeleton of a robot without visuals.
const ROD: [f32; 4] = [0.55, 0.62, 0.75, 1.0];
const JOINT: [f32; 4] = [0.95, 0.55, 0.15, 1.0];

/// One shape to spawn under a link entity.
#[derive(Clone)]
struct Prepared {
    body: usize,
    transform: Transform,
    mesh: Handle<Mesh>,
    material: Handle<StandardMaterial>,
}

/// The prepared visuals of every asset spawned so far, and one material per colour.
#[derive(Resource, Default)]
pub(crate) struct VisualCache {
    robots: HashMap<AssetId<RobotAsset>, Vec<Prepared>>,
    materials: HashMap<[u32; 4], Handle<StandardMaterial>>,
    unit_rod: Option<Handle<Mesh>>,
    unit_ball: Option<Handle<Mesh>>,
}

impl VisualCache {
    /// Forgets an asset's visuals (it changed or went away).
    pub(crate) fn forget(&mut self, id: AssetId<RobotAsset>) {
        self.robots.remove(&id);
    }
}

/// What spawning visuals needs; headless (no `Assets<Mesh>` or no
/// `Assets<StandardMaterial>`) robots get no visuals.
#[derive(SystemParam)]
pub(crate) struct VisualAssets<'w> {
    meshes: Option<ResMut<'w, Assets<Mesh>>>,
    materials: Option<ResMut<'w, Assets<StandardMaterial>>>,
    cache: ResMut<'w, VisualCache>,
}

impl VisualAssets<'_> {
    /// Whether visuals can be spawned (a renderer's assets exist).
    pub(crate) fn available(&self) -> bool {
        self.meshes.is_some() && self.materials.is_some()
    }

    /// Spawns the visuals of asset `id` under `links` (one entity per body).
    pub(crate) fn spawn(
        &mut self,
        commands: &mut Commands,
        id: AssetId<RobotAsset>,
        asset: &RobotAsset,
        links: &[Entity],
    ) {
        let (Some(meshes), Some(materials)) = (self.meshes.as_deref_mut(), self.materials.as_deref_mut()) else {
            return;
        };
        let cache = &mut *self.cache;
        if !cache.robots.contains_key(&id) {
            let prepared = prepare(cache, meshes, materials, asset);
            cache.robots.insert(id, prepared);
        }
        for p in cache.robots.get(&id).into_iter().flatten() {
            let Some(&link) = links.get(p.body) else { continue };
            commands.spawn((ChildOf(link), Mesh3d(p.mesh.clone()), MeshMaterial3d(p.material.clone()), p.transform));
        }
    }
}

fn prepare(
    cache: &mut VisualCache,
    meshes: &mut Assets<Mesh>,
    materials: &mut Assets<StandardMaterial>,
    asset: &RobotAsset,
) -> Vec<Prepared> {
    if asset.description.robot.visuals.is_empty() {
        return skeleton(asset.model()).iter().map(|piece| prepare_piece(cache, meshes, materials, piece)).collect();
    }
    let mut out = Vec::new();
    for (i, visual) in asset.description.robot.visuals.iter().enumerate() {
        let Some((body, x_body_visual)) = placement_in_body(asset.model(), visual) else {
            warn!("robot `{}`: no link `{}` for a visual; left out", asset.name(), visual.link);
            continue;
        };
        let transform = to_bevy(&x_body_visual);
        let declared = declared_color(asset, visual);
        let mut shape = |mesh: Mesh, transform: Transform, color: [f32; 4]| Prepared {
            body,
            transform,
            mesh: meshes.add(mesh),
            material: material(cache, materials, color),
        };
        match &visual.geometry {
            Geometry::Box { size } => {
                let s = vec3(size);
                out.push(shape(Cuboid::new(s.x, s.y, s.z).into(), transform, declared.unwrap_or(GREY)));
            }
            Geometry::Cylinder { radius, length } => {
                // Bevy's cylinder stands along y, URDF's along z.
                let along_z = transform * Transform::from_rotation(Quat::from_rotation_x(FRAC_PI_2));
                let cylinder = Cylinder::new(*radius as f32, *length as f32);
                out.push(shape(cylinder.into(), along_z, declared.unwrap_or(GREY)));
            }
            Geometry::Sphere { radius } => {
                out.push(shape(Sphere::new(*radius as f32).into(), transform, declared.unwrap_or(GREY)));
            }
            Geometry::Mesh { .. } => {
                // Loaded by the asset loader: its parts are sub-assets of the robot file.
                for part in asset.sub_assets.get(i).into_iter().flatten() {
                    out.push(Prepared { body, transform, mesh: part.mesh.clone(), material: part.material.clone() });
                }
                if asset.sub_assets.get(i).is_some_and(|parts| !parts.is_empty()) {
                    continue;
                }
                for part in asset.meshes.get(i).into_iter().flatten() {
                    let color = declared.or(part.color).unwrap_or(GREY);
                    out.push(shape(part.to_mesh(), transform, color));
                }
            }
        }
    }
    out
}

fn prepare_piece(
    cache: &mut VisualCache,
    meshes: &mut Assets<Mesh>,
    materials: &mut Assets<StandardMaterial>,
    piece: &Piece,
) -> Prepared {
    match piece {
        Piece::Rod { body, to, radius } => {
            let rod = cache.unit_rod.get_or_insert_with(|| meshes.add(Cylinder::new(1.0, 1.0))).clone();
            let to = vec3(to);
            let r = *radius as f32;
            let transform = Transform {
                translation: 0.5 * to,
                rotation: Quat::from_rotation_arc(Vec3::Y, to.normalize()),
                scale: Vec3::new(r, to.length(), r),
            };
            Prepared { body: *body, transform, mesh: rod, material: material(cache, materials, ROD) }
        }
        Piece::Joint { body, radius } => {
            let ball = cache.unit_ball.get_or_insert_with(|| meshes.add(Sphere::new(1.0))).clone();
            let transform = Transform::from_scale(Vec3::splat(*radius as f32));
            Prepared { body: *body, transform, mesh: ball, material: material(cache, materials, JOINT) }
        }
    }
}

/// The colour `visual`'s material gives in `asset`'s description (sRGB), if any.
pub(crate) fn declared_color(asset: &RobotAsset, visual: &lagrange_cad::LinkGeometry) -> Option<[f32; 4]> {
    let material = visual.material.as_deref().and_then(|m| asset.description.robot.material(m))?;
    material.color.map(|c| c.map(|x| x as f32))
}

/// The material of a visual of sRGB colour `rgba`.
pub(crate) fn standard_material(rgba: [f32; 4]) -> StandardMaterial {
    let [r, g, b, a] = rgba;
    let mut material = StandardMaterial::from(Color::srgba(r, g, b, a));
    material.perceptual_roughness = 0.6;
    material
}

/// The material of sRGB colour `rgba`, made once.
fn material(
    cache: &mut VisualCache,
    materials: &mut Assets<StandardMaterial>,
    rgba: [f32; 4],
) -> Handle<StandardMaterial> {
    let key = rgba.map(f32::to_bits);
    cache.materials.entry(key).or_insert_with(|| materials.add(standard_material(rgba))).clone()
}
