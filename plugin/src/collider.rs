//! The shape of a world body.

use bevy::ecs::component::Component;
use bevy::ecs::reflect::ReflectComponent;
use bevy::math::Vec3;
use bevy::reflect::Reflect;
use parry3d::shape::SharedShape;

/// The collision shape of a [`crate::StaticBody`] or [`crate::DynamicBody`], in the
/// entity's own frame (its `Transform`'s axes, scale ignored), centred on its origin.
/// Dimensions in \[m\], `f32` as rapier's and parry's.
#[derive(Component, Reflect, Clone, Copy, Debug, PartialEq)]
#[reflect(Component, Debug, PartialEq, Clone)]
pub enum Collider {
    /// A box.
    Cuboid {
        /// \[m\] half its sides along the entity's x, y and z.
        half_extents: Vec3,
    },
    /// A ball.
    Ball {
        /// \[m\]
        radius: f32,
    },
    /// A cylinder along the entity's y axis (as Bevy's `Cylinder` mesh and parry's).
    Cylinder {
        /// \[m\] half its length.
        half_height: f32,
        /// \[m\]
        radius: f32,
    },
}

impl Collider {
    /// A box of sides `x`, `y`, `z` \[m\] (twice the half extents).
    pub fn cuboid(x: f32, y: f32, z: f32) -> Self {
        Self::Cuboid { half_extents: Vec3::new(x, y, z) / 2.0 }
    }

    /// The parry shape, or `None` when a dimension is not a positive finite number.
    pub(crate) fn shape(&self) -> Option<SharedShape> {
        let positive = |d: &[f32]| d.iter().all(|x| x.is_finite() && *x > 0.0);
        match *self {
            Self::Cuboid { half_extents: h } if positive(&h.to_array()) => Some(SharedShape::cuboid(h.x, h.y, h.z)),
            Self::Ball { radius } if positive(&[radius]) => Some(SharedShape::ball(radius)),
            Self::Cylinder { half_height, radius } if positive(&[half_height, radius]) => {
                Some(SharedShape::cylinder(half_height, radius))
            }
            _ => None,
        }
    }

    /// A Bevy mesh of the shape (in the entity's frame), to draw the body.
    #[cfg(feature = "render")]
    pub fn mesh(&self) -> bevy::mesh::Mesh {
        use bevy::math::primitives::{Cuboid, Cylinder, Sphere};
        match *self {
            Self::Cuboid { half_extents } => Cuboid { half_size: half_extents }.into(),
            Self::Ball { radius } => Sphere::new(radius).into(),
            Self::Cylinder { half_height, radius } => Cylinder { radius, half_height }.into(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shapes_with_bad_dimensions_are_refused() {
        assert!(Collider::cuboid(0.2, 0.4, 0.6).shape().is_some_and(|s| s.as_cuboid().is_some()));
        assert!(Collider::Ball { radius: 0.1 }.shape().is_some());
        assert!(Collider::Cylinder { half_height: 0.1, radius: 0.2 }.shape().is_some());
        assert!(Collider::cuboid(0.2, -0.4, 0.6).shape().is_none());
        assert!(Collider::Ball { radius: f32::NAN }.shape().is_none());
        assert!(Collider::Cylinder { half_height: 0.0, radius: 0.2 }.shape().is_none());
    }
}
