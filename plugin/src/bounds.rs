//! How much room a robot takes: the box around its visuals at a pose, and the opt-in
//! placement that stands a fixed-base robot on the floor.

use bevy::ecs::component::Component;
use bevy::ecs::reflect::ReflectComponent;
use bevy::math::Vec3;
use bevy::reflect::Reflect;
use lagrange::{Data, Transform, forward_kinematics};
use lagrange_cad::Geometry;
use nalgebra::{DVector, Vector3};

use crate::RobotAsset;
use crate::asset::placement_in_body;
use crate::convert::{up_rotation, vec3};

/// On a robot entity (yours to add): when it spawns, its [`crate::RobotRoot`] is raised
/// or lowered so that the robot's lowest point at its initial pose
/// ([`robot_bounds`]) lies at the robot entity's origin, where a floor at the entity's
/// height meets it: a humanoid whose URDF hangs from its pelvis stands instead of
/// hanging below the ground. Only the root child moves; the robot entity's `Transform`
/// is yours and is never changed, and a floating base is left where its q puts it (its
/// simulated pose is the truth, and contact with a ground would disagree with a
/// shifted picture).
#[derive(Component, Reflect, Clone, Copy, Debug, Default, PartialEq)]
#[reflect(Component, Debug, PartialEq, Clone)]
pub struct PlaceOnFloor;

/// The smallest axis-aligned box \[m\] (lowest and highest corner) holding `asset`'s
/// robot at joint positions `q` ([rad or m], the model's order), in the robot entity's
/// frame (Bevy's axes: the model's up turned to +Y, as the plugin shows it): every
/// body origin, the corners of the boxes around its primitive visuals and, with the
/// `render` feature, every vertex of the visual meshes that were read. `None` when `q`
/// has the wrong length or a pose is not finite.
pub fn robot_bounds(asset: &RobotAsset, q: &DVector<f64>) -> Option<(Vec3, Vec3)> {
    let model = asset.model();
    if q.len() != model.nq() {
        return None;
    }
    let mut data = Data::new(model);
    forward_kinematics(model, &mut data, q);
    let mut points: Vec<Vector3<f64>> = data.x_world_body.iter().map(|x| x.translation).collect();
    for (i, visual) in asset.description.robot.visuals.iter().enumerate() {
        let Some((body, x_body_visual)) = placement_in_body(model, visual) else { continue };
        let x_world_visual = data.x_world_body[body].compose(&x_body_visual);
        let corners = |half: Vector3<f64>, points: &mut Vec<Vector3<f64>>| {
            for k in 0..8 {
                let sign = |bit: usize| if k & bit == 0 { -1.0 } else { 1.0 };
                let corner = Vector3::new(sign(1) * half.x, sign(2) * half.y, sign(4) * half.z);
                points.push(x_world_visual.transform_point(&corner));
            }
        };
        match &visual.geometry {
            Geometry::Box { size } => corners(size / 2.0, &mut points),
            Geometry::Cylinder { radius, length } => corners(Vector3::new(*radius, *radius, length / 2.0), &mut points),
            Geometry::Sphere { radius } => corners(Vector3::repeat(*radius), &mut points),
            Geometry::Mesh { .. } => mesh_points(asset, i, &x_world_visual, &mut points),
        }
    }
    let up = up_rotation(&model.gravity());
    let shown = points.iter().map(|p| up * vec3(p));
    let (lo, hi) = shown.fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(lo, hi), p| (lo.min(p), hi.max(p)));
    (lo.is_finite() && hi.is_finite()).then_some((lo, hi))
}

/// The vertices of visual `index`'s mesh parts, placed by `x_world_visual`.
#[cfg(feature = "render")]
fn mesh_points(asset: &RobotAsset, index: usize, x_world_visual: &Transform, points: &mut Vec<Vector3<f64>>) {
    for part in asset.meshes.get(index).into_iter().flatten() {
        let placed = part.positions.iter().map(|p| x_world_visual.transform_point(&Vector3::from(p.map(f64::from))));
        points.extend(placed);
    }
}

/// Without the `render` feature no mesh is read: only the body origins count.
#[cfg(not(feature = "render"))]
fn mesh_points(_: &RobotAsset, _: usize, _: &Transform, _: &mut Vec<Vector3<f64>>) {}
