//! Collision geometry of an imported robot as parry3d shapes on the model's bodies.
//!
//! A link's collision shapes ([`lagrange_cad::Robot::collisions`]) belong to the body
//! the link was merged into ([`lagrange::Frame::body`]); each [`BodyShape`] keeps its
//! placement in that body's frame, so that [`world_poses`] places every shape from the
//! body poses of [`lagrange::forward_kinematics`]. [`collision_pairs`] gives the body
//! pairs to test: every pair of bodies with shapes, except bodies joined by a joint
//! and pairs whose links an SRDF or a robot.toml disables
//! ([`lagrange_cad::Collision`]).
//!
//! | description | parry3d shape |
//! |---|---|
//! | box of sides (x, y, z) | `Cuboid` of half-extents (x, y, z) / 2 |
//! | cylinder along z | `Cylinder` (along y) of half-height length / 2, turned by +90° about x |
//! | sphere | `Ball` |
//! | mesh (scale applied) | the convex hull of its vertices ([`MeshMode::ConvexHull`], the default) or the triangle mesh itself ([`MeshMode::TriMesh`]) |
//!
//! Placements in a body ([`BodyShape::x_body_shape`]) are composed in `f64`; parry3d
//! computes in `f32`, so shapes, world poses and volumes are good to about 1e-6
//! relative (the tests hold volumes to 2e-6 of their closed forms).

mod error;
mod pairs;
mod pose;
mod shapes;

pub use error::CollisionError;
pub use pairs::{CollisionPairs, ExcludedPair, Exclusion, collision_pairs};
pub use pose::{body_radii, world_poses};
pub use shapes::{BodyShape, MeshMode, body_shapes};
