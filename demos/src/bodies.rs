//! Meshes for the world's bodies: each entity with a [`Collider`] gets a mesh of its
//! shape (drawn where the plugin puts it), in its [`BodyColor`].

use bevy::prelude::*;
use bevy_lagrange::Collider;

/// The colour a body is drawn in (grey without one).
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct BodyColor(pub Color);

/// Gives every new [`Collider`] entity its mesh and material (windowed demos only).
pub struct BodyVisualsPlugin;

impl Plugin for BodyVisualsPlugin {
    fn build(&self, app: &mut App) {
        app.add_systems(Update, draw_bodies);
    }
}

/// A mesh of each new body's collider, in its colour.
fn draw_bodies(
    mut commands: Commands,
    bodies: Query<(Entity, &Collider, Option<&BodyColor>), Added<Collider>>,
    mut meshes: ResMut<Assets<Mesh>>,
    mut materials: ResMut<Assets<StandardMaterial>>,
) {
    for (entity, collider, color) in &bodies {
        let base_color = color.map_or(Color::srgb(0.5, 0.5, 0.52), |c| c.0);
        let material = StandardMaterial { base_color, perceptual_roughness: 0.7, ..default() };
        commands.entity(entity).insert((Mesh3d(meshes.add(collider.mesh())), MeshMaterial3d(materials.add(material))));
    }
}
