//! Contact detection for the core's contact layer: parry3d's narrow phase between one
//! robot's collision shapes and the world.
//!
//! [`RobotDetector`] implements [`lagrange::contact::ContactDetector`]: at the body poses
//! the simulator hands it ([`lagrange::Data::x_world_body`]) it poses the robot's
//! [`BodyShape`](crate::collision::BodyShape)s and finds their contacts with
//!
//! - an optional [`Ground`] plane (normal +z), computed in `f64` from the shape's support
//!   feature (a box flat on the plane gives its four corners) — only the shape's own
//!   dimensions are `f32`;
//! - static world shapes ([`WorldShape`]) and free bodies ([`FreeShape`], whose contacts
//!   carry [`Touches::External`](lagrange::contact::Touches::External) with the body's
//!   index into the step's [`ExternalBody`](lagrange::contact::ExternalBody) slice),
//!   through parry3d's contact manifolds, in parry's `f32`;
//! - the robot's own body pairs of [`collision_pairs`](crate::collision::collision_pairs)
//!   (bodies joined by a joint are never tested); a pair's contacts are on its higher
//!   body, touching the lower (`Touches::Static` when that is the world, body 0).
//!
//! Shapes on body 0 (the world and what is welded to it) meet only free bodies: the
//! ground and static shapes cannot push what does not move.
//!
//! Every contact is world frame: its normal points from the other side into the robot
//! body, its distance is negative when the surfaces interpenetrate, its point is halfway
//! between the two surfaces. Friction and restitution of a contact are the averages of
//! the two surfaces' (rapier's default combine rule, [`combine`]).
//!
//! A bounding-sphere test skips shapes farther apart than the margin; manifolds and
//! parry's workspaces are kept per shape pair, so a detection allocates nothing once
//! every pair has been seen in contact.

mod detector;
mod error;
mod ground;
mod narrow;
mod surface;
mod world_shape;

pub use detector::RobotDetector;
pub use error::ContactError;
pub use ground::Ground;
pub use surface::combine;
pub use world_shape::{FreeShape, WorldShape};
