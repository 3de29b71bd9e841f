//! A rigid body of the world: its shape, density, pose, surface and initial velocity.

use lagrange::Transform;
use lagrange_cad::Surface;
use nalgebra::Vector3;
use parry3d::shape::SharedShape;

use rapier3d::dynamics::{RigidBodyBuilder, RigidBodyHandle};
use rapier3d::geometry::ColliderBuilder;
use rapier3d::pipeline::PhysicsWorld;

use crate::convert::{to_pose, to_real, to_vector};

/// A dynamic rapier body made of one shape of uniform density.
///
/// Its frame is the shape's frame (a box's centre and axes; parry's cylinder is along
/// its y axis); its centre of mass and inertia are the shape's at `density`.
#[derive(Clone)]
pub struct FreeBody {
    /// The shape, in the body's frame \[m\].
    pub shape: SharedShape,
    /// \[kg/m³\] density (a 0.1 m box of 1000 kg/m³ weighs 1 kg).
    pub density: f64,
    /// Pose of the body's frame in the world at the start.
    pub x_world_body: Transform,
    /// Friction and restitution of its surface (combined by averaging with what it
    /// touches, in rapier as in the robots' contacts).
    pub surface: Surface,
    /// \[m/s\] initial velocity of the body frame's origin, world frame.
    pub linear_velocity: Vector3<f64>,
    /// \[rad/s\] initial angular velocity, world frame.
    pub angular_velocity: Vector3<f64>,
}

impl FreeBody {
    /// Inserts the body into `physics`: a dynamic rapier body that never sleeps, with
    /// its shape as a collider of its density and surface. Returns its handle.
    pub(crate) fn insert_into(&self, physics: &mut PhysicsWorld) -> RigidBodyHandle {
        let rigid = RigidBodyBuilder::dynamic()
            .pose(to_pose(&self.x_world_body))
            .linvel(to_vector(&self.linear_velocity))
            .angvel(to_vector(&self.angular_velocity))
            .can_sleep(false);
        let handle = physics.insert_body(rigid);
        let collider = ColliderBuilder::new(self.shape.clone())
            .density(to_real(self.density))
            .friction(to_real(self.surface.friction))
            .restitution(to_real(self.surface.restitution));
        physics.insert_collider(collider, Some(handle));
        handle
    }

    /// A box of sides `sides` \[m\] and `density` \[kg/m³\], its centre and axes at
    /// `x_world_body`, at rest, with the default surface.
    pub fn cuboid(sides: Vector3<f64>, density: f64, x_world_body: Transform) -> Self {
        let half = sides * 0.5;
        Self::at_rest(SharedShape::cuboid(to_real(half.x), to_real(half.y), to_real(half.z)), density, x_world_body)
    }

    /// A body of `shape` and `density` \[kg/m³\] at rest at `x_world_body`, with the
    /// default surface ([`Surface::DEFAULT`]).
    pub fn at_rest(shape: SharedShape, density: f64, x_world_body: Transform) -> Self {
        Self {
            shape,
            density,
            x_world_body,
            surface: Surface::DEFAULT,
            linear_velocity: Vector3::zeros(),
            angular_velocity: Vector3::zeros(),
        }
    }
}

impl std::fmt::Debug for FreeBody {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FreeBody")
            .field("shape", &self.shape.shape_type())
            .field("density", &self.density)
            .field("x_world_body", &self.x_world_body)
            .field("surface", &self.surface)
            .field("linear_velocity", &self.linear_velocity)
            .field("angular_velocity", &self.angular_velocity)
            .finish()
    }
}
