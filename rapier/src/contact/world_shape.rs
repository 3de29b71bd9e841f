//! The world's shapes a robot can touch: static ones and those of free bodies.

use lagrange::Transform;
use lagrange_cad::Surface;
use parry3d::shape::SharedShape;

/// A shape that never moves (a table, a wall, a step).
#[derive(Clone)]
pub struct WorldShape {
    /// The shape, in its own frame \[m\].
    pub shape: SharedShape,
    /// Pose of the shape's frame in the world.
    pub x_world_shape: Transform,
    /// Its friction and restitution.
    pub surface: Surface,
}

/// A shape on a free rigid body: its contacts with the robot carry
/// `Touches::External(body)`, the body's index in the `ExternalBody` slice given to
/// [`lagrange::simulate::Simulator::step_with_contacts`] (which must hold it; the
/// [`World`](crate::world::World) gives every body's).
#[derive(Clone)]
pub struct FreeShape {
    /// Index of the body in the step's `ExternalBody` slice.
    pub body: usize,
    /// The shape, in its own frame \[m\].
    pub shape: SharedShape,
    /// Pose of the shape's frame in the world at the start of the step (the owner of the
    /// body updates it before each step).
    pub x_world_shape: Transform,
    /// Its friction and restitution.
    pub surface: Surface,
}

impl std::fmt::Debug for WorldShape {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("WorldShape")
            .field("shape", &self.shape.shape_type())
            .field("x_world_shape", &self.x_world_shape)
            .field("surface", &self.surface)
            .finish()
    }
}

impl std::fmt::Debug for FreeShape {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FreeShape")
            .field("body", &self.body)
            .field("shape", &self.shape.shape_type())
            .field("x_world_shape", &self.x_world_shape)
            .field("surface", &self.surface)
            .finish()
    }
}
