//! A horizontal ground plane, and its contacts computed in `f64`.

use lagrange::Transform;
use lagrange::contact::{Contact, Touches};
use lagrange_cad::Surface;
use nalgebra::Vector3;
use parry3d::shape::PolygonalFeature;

use super::surface::combine;
use crate::collision::BodyShape;
use crate::convert::{from_real, from_vector, to_vector};

/// The plane z = `height` (world frame, normal +z); everything below it is solid.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ground {
    /// \[m\] height of the plane.
    pub height: f64,
    /// Its surface (friction and restitution, combined with each robot surface by
    /// [`combine`](super::combine)).
    pub surface: Surface,
}

impl Ground {
    /// Appends the contacts of the robot's `shape` posed at `x_world_shape` within `margin` \[m\] of the plane, and returns `true`;
    /// returns `false` for a shape that is neither a ball nor a polygonal-feature map
    /// (a triangle mesh, a compound), which parry's narrow phase must take.
    ///
    /// A ball gives its lowest point; a polygonal shape (box, cylinder, convex hull,
    /// capsule) gives each vertex of its support feature towards −z (a box's face: four
    /// corners), moved by the shape's rounding radius. Distances and points are
    /// computed in `f64` from the `f64` pose: only the shape's dimensions are `f32`.
    pub(super) fn contacts(
        &self,
        shape: &BodyShape,
        x_world_shape: &Transform,
        margin: f64,
        feature: &mut PolygonalFeature,
        contacts: &mut Vec<Contact>,
    ) -> bool {
        let (body, surface) = (shape.body, combine(shape.surface, self.surface));
        let shape = &*shape.shape;
        let mut push = |lowest: Vector3<f64>| {
            let distance = lowest.z - self.height;
            if distance <= margin {
                contacts.push(Contact {
                    body,
                    touches: Touches::Static,
                    point: Vector3::new(lowest.x, lowest.y, 0.5 * (lowest.z + self.height)),
                    normal: Vector3::z(),
                    distance,
                    friction: surface.friction,
                    restitution: surface.restitution,
                });
            }
        };
        if let Some(ball) = shape.as_ball() {
            push(x_world_shape.translation - Vector3::z() * from_real(ball.radius));
            return true;
        }
        let Some((map, rounding)) = shape.as_polygonal_feature_map() else {
            return false;
        };
        let down = x_world_shape.rotation.transpose() * -Vector3::z();
        map.local_support_feature(to_vector(&down), feature);
        for vertex in &feature.vertices[..feature.num_vertices] {
            let corner = x_world_shape.transform_point(&from_vector(*vertex));
            push(corner - Vector3::z() * from_real(rounding));
        }
        true
    }
}
