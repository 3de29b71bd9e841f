//! The physics world: the ground, the static and dynamic bodies, and the robots'
//! place in it (`lagrange_rapier::world`).

use bevy::ecs::entity::Entity;
use bevy::ecs::lifecycle::RemovedComponents;
use bevy::ecs::query::{Changed, Or, With};
use bevy::ecs::resource::Resource;
use bevy::ecs::system::{Query, Res, ResMut};
use bevy::log::warn;
use bevy::math::Quat;
use bevy::transform::components::Transform;
use lagrange::Transform as Pose;
use lagrange_rapier::contact::WorldShape;
use lagrange_rapier::world::{FreeBody, World};
use nalgebra::Vector3;

use crate::clock::CoreStep;
use crate::convert::{from_bevy, to_bevy, up_rotation};
use crate::{Collider, DynamicBody, Ground, StaticBody};

/// \[m/s²\] gravity of the physics world, its frame: z up, as URDF models (the
/// robots fall under their own model's gravity, −9.81 m/s² along z for URDF).
pub const WORLD_GRAVITY: Vector3<f64> = Vector3::new(0.0, 0.0, -9.81);

/// The physics world the robots live in when there is a [`Ground`] or any
/// [`StaticBody`] or [`DynamicBody`]: a `lagrange_rapier` [`World`] of the ground and
/// bodies (rapier3d steps the bodies), whose bodies the robots touch through their
/// collision shapes (Lagrange solves those contacts, every robot in turn, in
/// [`crate::LagrangeSystems::Step`]). Built again from the entities whenever the ground,
/// a body or the step changes (in [`crate::LagrangeSystems::Prepare`]).
///
/// Its frame is z up; Bevy shows it y up by the rotation that shows a z-up robot
/// ([`LagrangeWorld::x_bevy_world`]): a robot in the world should be spawned with the
/// identity `Transform` (a fixed base stands at the world's origin; a floating base's
/// pose is in its `JointState`). Robots do not touch each other.
#[derive(Resource, Default)]
pub struct LagrangeWorld {
    world: Option<World>,
    /// Bumped at every rebuild: robots attach their detectors again.
    generation: u64,
    /// The entity of each dynamic body, by its index in the world.
    bodies: Vec<Entity>,
    /// What the world was built from: the ground and the step \[s\].
    built_for: Option<(Option<Ground>, f64)>,
}

impl LagrangeWorld {
    /// The world, or `None` when there is neither ground nor bodies (robots then step
    /// alone, without contacts).
    pub fn world(&self) -> Option<&World> {
        self.world.as_ref()
    }

    /// The entity of the world's dynamic body `k` (the `k` of its robots' contacts).
    pub fn body_entity(&self, k: usize) -> Option<Entity> {
        self.bodies.get(k).copied()
    }

    /// The index in the world of the dynamic body on `entity`, if it is in it.
    pub fn body_index(&self, entity: Entity) -> Option<usize> {
        self.bodies.iter().position(|e| *e == entity)
    }

    /// The rotation that shows the physics world (z up) in Bevy's world (y up): −90°
    /// about x.
    pub fn x_bevy_world() -> Quat {
        up_rotation(&WORLD_GRAVITY)
    }

    /// The world and how many times it has been built (for the robots' detectors).
    pub(crate) fn world_mut(&mut self) -> Option<(&mut World, u64)> {
        self.world.as_mut().map(|w| (w, self.generation))
    }
}

/// A body entity's pose in the physics world, from its Bevy `Transform`.
fn to_world(transform: &Transform) -> Pose {
    let mut t = *transform;
    t.rotation = LagrangeWorld::x_bevy_world().inverse() * t.rotation;
    t.translation = LagrangeWorld::x_bevy_world().inverse() * t.translation;
    from_bevy(&t)
}

/// Bodies whose shape, kind or mass changed (or appeared).
type ChangedBodies = Or<(Changed<Collider>, Changed<StaticBody>, Changed<DynamicBody>)>;

/// Builds the world again when the ground, a body or the step changed.
#[allow(clippy::too_many_arguments)]
pub(crate) fn sync_world(
    mut physics: ResMut<LagrangeWorld>,
    ground: Option<Res<Ground>>,
    step: CoreStep,
    statics: Query<(Entity, &Collider, &StaticBody, &Transform)>,
    dynamics: Query<(Entity, &Collider, &DynamicBody, &Transform)>,
    changed: Query<(), (ChangedBodies, With<Collider>)>,
    mut removed: (RemovedComponents<Collider>, RemovedComponents<StaticBody>, RemovedComponents<DynamicBody>),
) {
    let dt = step.dt();
    let ground = ground.map(|g| *g);
    let removed = removed.0.read().count() + removed.1.read().count() + removed.2.read().count() > 0;
    if physics.built_for == Some((ground, dt)) && changed.is_empty() && !removed {
        return;
    }
    let old = physics.world.take();
    let old_bodies = std::mem::take(&mut physics.bodies);
    physics.built_for = Some((ground, dt));
    physics.generation += 1;
    if ground.is_none() && statics.is_empty() && dynamics.is_empty() {
        return;
    }
    let mut world = match World::new(dt, WORLD_GRAVITY) {
        Ok(world) => world,
        Err(e) => {
            warn!("the physics world cannot be built: {e}");
            return;
        }
    };
    if let Some(g) = ground {
        let plane = lagrange_rapier::contact::Ground { height: g.height, surface: g.surface };
        if let Err(e) = world.set_ground(plane) {
            warn!("Ground {g:?}: left out: {e}");
        }
    }
    for (entity, collider, body, transform) in &statics {
        let Some(shape) = collider.shape() else {
            warn!("StaticBody {entity}: {collider:?} needs positive finite dimensions; left out");
            continue;
        };
        let shape = WorldShape { shape, x_world_shape: to_world(transform), surface: body.surface };
        if let Err(e) = world.add_static(shape) {
            warn!("StaticBody {entity}: left out: {e}");
        }
    }
    for (entity, collider, body, transform) in &dynamics {
        let Some(shape) = collider.shape() else {
            warn!("DynamicBody {entity}: {collider:?} needs positive finite dimensions; left out");
            continue;
        };
        let volume = f64::from(shape.mass_properties(1.0).mass());
        let mut free = FreeBody::at_rest(shape, body.mass.density(volume), to_world(transform));
        free.surface = body.surface;
        // A body already simulated keeps its pose and velocity (its centre of mass is its
        // frame's origin: the shapes are centred).
        let before = old_bodies.iter().position(|e| *e == entity);
        if let (Some(k), Some(old)) = (before, &old)
            && let (Some(pose), Some((v, w))) = (old.body_pose(k), old.body_velocity(k))
        {
            free.x_world_body = pose;
            free.linear_velocity = v;
            free.angular_velocity = w;
        }
        match world.add_body(free) {
            Ok(_) => physics.bodies.push(entity),
            Err(e) => warn!("DynamicBody {entity}: left out: {e}"),
        }
    }
    physics.world = Some(world);
}

/// Sets each dynamic body entity's `Transform` (translation and rotation; its scale
/// is kept) to the body's pose in the world, shown y up.
pub(crate) fn write_body_transforms(physics: Res<LagrangeWorld>, mut bodies: Query<&mut Transform, With<DynamicBody>>) {
    let Some(world) = physics.world() else { return };
    for (k, entity) in physics.bodies.iter().enumerate() {
        let (Some(pose), Ok(mut transform)) = (world.body_pose(k), bodies.get_mut(*entity)) else { continue };
        let shown = to_bevy(&pose);
        transform.translation = LagrangeWorld::x_bevy_world() * shown.translation;
        transform.rotation = LagrangeWorld::x_bevy_world() * shown.rotation;
    }
}
