//! The robot's collision shapes as colliders on the rapier twin's links.

use lagrange::Transform;
use rapier3d::geometry::{ColliderBuilder, ColliderHandle, Group, InteractionGroups, InteractionTestMode};

use crate::RapierRobot;
use crate::collision::BodyShape;
use crate::convert::{to_pose, to_real};

/// The collision group of the twin's colliders: they meet every other collider (the
/// ground, boxes) but not each other, so the robot never touches itself in rapier.
pub const ROBOT_GROUP: Group = Group::GROUP_32;

impl RapierRobot {
    /// Attaches `shapes` ([`crate::collision::body_shapes`]) as colliders: a shape on
    /// body `i ≥ 1` to that body's rigid body, placed at `x_body_shape` seen from the
    /// body's centre of mass (the rigid body's frame: the body frame moved to it, same
    /// axes); a shape on body 0 to the world's fixed body. Each has zero density (the
    /// link's mass properties stay the model's), its surface's friction and restitution,
    /// and [`ROBOT_GROUP`] for membership and as the one group it ignores: the links
    /// never touch each other in rapier (no self-collision), while the core tests the
    /// pairs of [`crate::collision::collision_pairs`]. Returns the colliders, in order.
    pub fn attach_colliders(&mut self, shapes: &[BodyShape]) -> Vec<ColliderHandle> {
        let groups = InteractionGroups::new(ROBOT_GROUP, Group::ALL ^ ROBOT_GROUP, InteractionTestMode::And);
        shapes
            .iter()
            .map(|s| {
                let (parent, x_rigid_body) = if s.body == 0 {
                    (self.world_body(), Transform::identity())
                } else {
                    (self.rigid_body(s.body), Transform::from_translation(-self.center_of_mass(s.body)))
                };
                let collider = ColliderBuilder::new(s.shape.clone())
                    .position(to_pose(&x_rigid_body.compose(&s.x_body_shape)))
                    .density(0.0)
                    .friction(to_real(s.surface.friction))
                    .restitution(to_real(s.surface.restitution))
                    .collision_groups(groups);
                self.world_mut().insert_collider(collider, Some(parent))
            })
            .collect()
    }
}
