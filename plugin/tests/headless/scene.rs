//! A robot saved with Bevy's world serialization (a `.scn.ron` text: its asset path,
//! state and placement, by reflection) and loaded into another app comes back where
//! it was, moving as it was: the next step is the same, bit for bit.

use bevy::ecs::entity::EntityHashMap;
use bevy::prelude::*;
use bevy::world_serialization::DynamicWorldBuilder;
use bevy::world_serialization::serde::WorldDeserializer;
use bevy_lagrange::prelude::*;
use serde::de::DeserializeSeed;

use crate::common::{app, run_steps, steps, until_spawned};

/// The robot entity's reflected components that describe it: the asset, the state
/// and where it stands.
fn save(app: &App, robot: Entity) -> String {
    let registry = app.world().resource::<AppTypeRegistry>().read();
    let saved = DynamicWorldBuilder::from_world(app.world(), &registry)
        .deny_all()
        .allow_component::<Robot>()
        .allow_component::<JointState>()
        .allow_component::<Transform>()
        .extract_entity(robot)
        .build();
    saved.serialize(&registry).expect("the robot serializes")
}

/// Writes the saved text into `app`'s world (the handle loads from its path); the
/// robot entity.
fn load(app: &mut App, text: &str) -> Entity {
    let world = app.world_mut();
    let registry = world.resource::<AppTypeRegistry>().clone();
    let mut server = world.resource::<AssetServer>().clone();
    let mut deserializer = ron::de::Deserializer::from_str(text).expect("RON");
    let loaded = WorldDeserializer { type_registry: &registry.read(), load_from_path: &mut server }
        .deserialize(&mut deserializer)
        .expect("the saved robot deserializes");
    let mut entities = EntityHashMap::default();
    loaded.write_to_world(world, &mut entities).expect("written into the world");
    assert_eq!(entities.len(), 1);
    *entities.values().next().unwrap()
}

#[test]
fn a_reflected_robot_round_trips_through_a_saved_world() {
    // Bevy's own types are registered by their plugins' reflection auto-registration
    // (`DefaultPlugins` in a full Bevy); under this lean build, by hand.
    let mut first = app(LagrangePlugin::new(), 1e-3);
    first.register_type::<Transform>();
    let handle = first.world().resource::<AssetServer>().load("ur5/ur5_robot.urdf");
    let placed = Transform::from_xyz(1.0, 0.5, -2.0).with_rotation(Quat::from_rotation_y(0.7));
    let robot = first.world_mut().spawn((Robot(handle), placed)).id();
    until_spawned(&mut first, robot);
    let start = steps(&first, robot);
    run_steps(&mut first, robot, start + 200);
    first.world_mut().resource_mut::<LagrangeClock>().paused = true;
    let text = save(&first, robot);
    assert!(text.contains("ur5/ur5_robot.urdf"), "the asset is saved by its path:\n{text}");
    assert!(text.contains("bevy_lagrange::components::JointState"), "{text}");
    let saved = first.world().get::<JointState>(robot).unwrap().clone();
    assert!(saved.qd.iter().any(|v| v.abs() > 0.1), "saved while falling: {:?}", saved.qd);

    let mut second = app(LagrangePlugin::new(), 1e-3);
    second.register_type::<Transform>();
    second.world_mut().resource_mut::<LagrangeClock>().paused = true;
    let copy = load(&mut second, &text);
    until_spawned(&mut second, copy);
    second.update();
    assert_eq!(*second.world().get::<Transform>(copy).unwrap(), placed, "where it stood:\n{text}");
    let loaded = second.world().get::<JointState>(copy).unwrap();
    assert_eq!(loaded.q, saved.q, "q, bit for bit (RON writes every digit)");
    assert_eq!(loaded.qd, saved.qd, "q̇, bit for bit");

    // One more step in each app: the same motion.
    for app in [&mut first, &mut second] {
        app.world_mut().resource_mut::<LagrangeClock>().step_once();
        app.update();
    }
    let (a, b) = (first.world().get::<JointState>(robot).unwrap(), second.world().get::<JointState>(copy).unwrap());
    assert_ne!(a.q, saved.q, "the step moved the arm");
    assert_eq!((&a.q, &a.qd), (&b.q, &b.qd), "the next step, bit for bit");
}
