//! A fixed rapier body carrying one collider: a ground or a static shape.

use lagrange::Transform;
use lagrange_cad::Surface;
use parry3d::shape::SharedShape;
use rapier3d::dynamics::{RigidBodyBuilder, RigidBodyHandle};
use rapier3d::geometry::ColliderBuilder;
use rapier3d::pipeline::PhysicsWorld;

use crate::convert::{to_pose, to_real};

/// Inserts into `physics` a fixed body at `x_world_shape` with `shape` as its
/// collider, of `surface`'s friction and restitution.
pub(crate) fn insert_fixed(
    physics: &mut PhysicsWorld,
    shape: SharedShape,
    x_world_shape: &Transform,
    surface: Surface,
) -> RigidBodyHandle {
    let body = physics.insert_body(RigidBodyBuilder::fixed().pose(to_pose(x_world_shape)));
    let collider =
        ColliderBuilder::new(shape).friction(to_real(surface.friction)).restitution(to_real(surface.restitution));
    physics.insert_collider(collider, Some(body));
    body
}
