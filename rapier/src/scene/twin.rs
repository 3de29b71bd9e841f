//! The rapier side of a scene: the twin with the robot's colliders, a ground.

use lagrange::{Model, Transform};
use lagrange_cad::Description;
use nalgebra::{DVector, Vector3};
use parry3d::shape::SharedShape;
use rapier3d::geometry::ColliderHandle;

use super::SceneError;
use crate::collision::{MeshMode, body_shapes};
use crate::contact::Ground;
use crate::fixed_body::insert_fixed;
use crate::{RapierOptions, RapierRobot};

/// The twin of `model` (the comparison model of `description`) stepping by `dt` \[s\]
/// with rapier's default 4 substeps (as [`crate::world::World`] steps rapier), with
/// `description`'s collision shapes as colliders (convex hulls of meshes, as our
/// detector takes them), at (`q`, `qd`); and its colliders.
pub(crate) fn twin(
    description: &Description,
    model: &Model,
    dt: f64,
    q: &DVector<f64>,
    qd: &DVector<f64>,
) -> Result<(RapierRobot, Vec<ColliderHandle>), SceneError> {
    let mut robot = RapierRobot::new(model, RapierOptions::with_dt(dt))?;
    let shapes = body_shapes(&description.robot, &description.collision, MeshMode::ConvexHull)?;
    let colliders = robot.attach_colliders(&shapes);
    robot.set_state(q, qd)?;
    Ok((robot, colliders))
}

/// Adds `ground` to the twin's world as [`crate::world::World::set_ground`] makes it:
/// a fixed half-space below z = `height` with the ground's surface.
pub(crate) fn add_ground(robot: &mut RapierRobot, ground: &Ground) {
    let x_world_ground = Transform::from_translation(Vector3::new(0.0, 0.0, ground.height));
    let halfspace = SharedShape::halfspace(parry3d::math::Vector::Z);
    insert_fixed(robot.world_mut(), halfspace, &x_world_ground, ground.surface);
}
