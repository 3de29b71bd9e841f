//! Why a contact detector could not be set up.

use thiserror::Error;

use crate::collision::CollisionError;

/// A detector that could not be built or given a shape.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum ContactError {
    /// A collision shape of the robot could not be made.
    #[error(transparent)]
    Collision(#[from] CollisionError),
    /// parry3d has no contact manifold for this pair of shape types.
    #[error(
        "parry3d computes no contact manifold between a {first} and a {second}; expected convex shapes, triangle meshes or compounds"
    )]
    Unsupported {
        /// The robot's shape type (parry's name).
        first: String,
        /// The other shape type.
        second: String,
    },
    /// A shape on a body the model does not have.
    #[error("collision shape {index} is on body {body}, but the model has {n_bodies} bodies")]
    NoSuchBody {
        /// The shape's index.
        index: usize,
        /// The body it names.
        body: usize,
        /// The model's number of bodies (world included).
        n_bodies: usize,
    },
    /// A coefficient out of its range or not finite.
    #[error("{what} is {value}; expected a finite number in {range}")]
    Coefficient {
        /// `friction`, `restitution` or `ground height`.
        what: &'static str,
        /// The value given.
        value: f64,
        /// The range expected.
        range: &'static str,
    },
}
