//! Collision shapes placed in the world, and each body's reach for a broad phase.

use lagrange::Transform;
use parry3d::math::Pose;

use super::BodyShape;
use crate::convert::{from_real, from_vector, to_pose};

/// The world pose of every shape of `shapes` from the body poses `x_world_body`
/// ([`lagrange::Data::x_world_body`] after [`lagrange::forward_kinematics`]), written
/// into `poses` (cleared first; one per shape, in order): `x_world_body[body] ∘
/// x_body_shape`, composed in `f64` and then rounded to parry3d's `f32`.
pub fn world_poses(shapes: &[BodyShape], x_world_body: &[Transform], poses: &mut Vec<Pose>) {
    poses.clear();
    poses.extend(shapes.iter().map(|s| to_pose(&x_world_body[s.body].compose(&s.x_body_shape))));
}

/// \[m\] for each of the model's `n_bodies` bodies, the radius of a sphere about the
/// body frame's origin that holds all its shapes (0 for a body without shapes): two
/// bodies whose origins are farther apart than the sum of their radii do not touch.
pub fn body_radii(n_bodies: usize, shapes: &[BodyShape]) -> Vec<f64> {
    let mut radii = vec![0.0; n_bodies];
    for shape in shapes {
        let sphere = shape.shape.compute_local_bounding_sphere();
        let centre = shape.x_body_shape.transform_point(&from_vector(sphere.center));
        let reach = centre.norm() + from_real(sphere.radius);
        radii[shape.body] = f64::max(radii[shape.body], reach);
    }
    radii
}
