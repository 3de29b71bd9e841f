//! The ground plane of the world.

use bevy::ecs::reflect::ReflectResource;
use bevy::ecs::resource::Resource;
use bevy::reflect::Reflect;
use lagrange_cad::Surface;

/// A horizontal ground plane under everything (insert it, or use
/// [`crate::LagrangePlugin::with_ground`]): in the physics world the plane z =
/// `height`, shown in Bevy at y = `height`. Robots (with their collision shapes) and
/// [`crate::DynamicBody`]s stand on it. Changing or removing it rebuilds the world.
/// Reflected as an opaque value (its `Surface` is the importer's type).
#[derive(Resource, Reflect, Clone, Copy, Debug, PartialEq)]
#[reflect(opaque, Resource, Debug, PartialEq, Clone)]
pub struct Ground {
    /// \[m\] height of the plane (Bevy's y, the physics world's z).
    pub height: f64,
    /// Friction coefficient and restitution of its surface (averaged with what touches
    /// it).
    pub surface: Surface,
}

impl Ground {
    /// The plane at `height` \[m\] with the default surface (friction 0.8, no bounce).
    pub fn at(height: f64) -> Self {
        Self { height, surface: Surface::DEFAULT }
    }
}
