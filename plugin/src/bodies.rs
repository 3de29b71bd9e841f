//! Rigid bodies of the world: static ones and dynamic ones.

use bevy::ecs::component::Component;
use bevy::ecs::reflect::ReflectComponent;
use bevy::reflect::Reflect;
use bevy::reflect::std_traits::ReflectDefault;
use bevy::transform::components::Transform;
use lagrange_cad::Surface;

/// A body that never moves (a table, a wall, a step), of the entity's [`crate::Collider`],
/// placed by its `Transform` (in Bevy's world frame: give the entity no parent). Robots
/// and [`DynamicBody`]s touch it. Changing it or its collider rebuilds the world.
/// Reflected as an opaque value (its `Surface` is the importer's type).
#[derive(Component, Reflect, Clone, Copy, Debug, PartialEq)]
#[reflect(opaque, Component, Debug, Default, PartialEq, Clone)]
#[require(Transform)]
pub struct StaticBody {
    /// Friction coefficient and restitution of its surface (averaged with what touches
    /// it).
    pub surface: Surface,
}

impl Default for StaticBody {
    fn default() -> Self {
        Self { surface: Surface::DEFAULT }
    }
}

/// A rigid body moved by rapier3d, of the entity's [`crate::Collider`] and uniform density:
/// its `Transform` (Bevy's world frame: give the entity no parent) is where it starts,
/// and the plugin writes it in [`crate::LagrangeSystems::Writeback`]. Robots push it
/// (their contacts are solved by Lagrange), and it touches the ground, static bodies
/// and other dynamic bodies (rapier's contacts). Changing it or its collider rebuilds
/// the world, keeping every body's pose and velocity. Reflected as an opaque value.
#[derive(Component, Reflect, Clone, Copy, Debug, PartialEq)]
#[reflect(opaque, Component, Debug, PartialEq, Clone)]
#[require(Transform)]
pub struct DynamicBody {
    /// Its mass, as a density or a total.
    pub mass: BodyMass,
    /// Friction coefficient and restitution of its surface (averaged with what touches
    /// it).
    pub surface: Surface,
}

/// How heavy a [`DynamicBody`] is.
#[derive(Reflect, Clone, Copy, Debug, PartialEq)]
#[reflect(Debug, PartialEq, Clone)]
pub enum BodyMass {
    /// \[kg/m³\] density (a 0.1 m cube of 1000 kg/m³ weighs 1 kg).
    Density(f64),
    /// \[kg\] total mass, spread uniformly over the collider.
    Total(f64),
}

impl DynamicBody {
    /// A body of density `density` \[kg/m³\] with the default surface (friction 0.8, no
    /// bounce).
    pub fn density(density: f64) -> Self {
        Self { mass: BodyMass::Density(density), surface: Surface::DEFAULT }
    }

    /// A body of mass `mass` \[kg\] with the default surface.
    pub fn mass(mass: f64) -> Self {
        Self { mass: BodyMass::Total(mass), surface: Surface::DEFAULT }
    }
}

impl BodyMass {
    /// \[kg/m³\] the density of a body of this mass and `volume` \[m³\].
    pub(crate) fn density(self, volume: f64) -> f64 {
        match self {
            Self::Density(density) => density,
            Self::Total(mass) => mass / volume,
        }
    }
}
