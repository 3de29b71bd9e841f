//! The world: a box dropped on the ground comes to rest at its half height, one
//! dropped on a static table on the table's top; a floating robot spawned above the
//! ground lands on its four corners, carrying its weight; a box dropped on a robot's
//! link stops on it (the robot's contacts name the box's entity); a dynamic body's
//! `Transform` is its physics pose shown y up (a free fall within 1 mm of g t²/2); bad
//! colliders are left out.
//!
//! Tolerances as `rapier/tests/contact_world.rs`: rapier's own contacts (box on ground,
//! on table) within 0.2 mm and 1e-3 m/s; the core's (robot on ground, box on the
//! robot's plate) within 0.2 mm (RK4: 0.15 mm seen), the robot's contact forces to
//! 1e-6 of its weight, the plate's mean over 100 steps to 2 % (1.0 % seen); a box's slide below 1 mm.

use std::path::Path;

use bevy::prelude::*;
use bevy_lagrange::{
    Collider, DynamicBody, JointState, LagrangePlugin, LagrangeWorld, Robot, RobotAsset, RobotContacts, RobotLink,
    StaticBody, Touching,
};

use crate::common::{app, run_steps, until_spawned};

/// \[s\] the fixed step of these tests.
const DT: f64 = 1e-3;

/// The robot of URDF text `urdf`, with a floating base when `floating`, added as an asset.
fn robot_asset(app: &mut App, name: &str, urdf: &str, floating: bool) -> Handle<RobotAsset> {
    let dir = std::env::temp_dir().join(format!("bevy_lagrange_world_{name}_{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp folder");
    let path = dir.join(format!("{name}.urdf"));
    std::fs::write(&path, urdf).expect("urdf");
    let mut description = lagrange_cad::load(Path::new(&path), &Default::default()).expect("loads");
    if floating {
        description = description.with_floating_base().expect("floats");
    }
    app.world_mut().resource_mut::<Assets<RobotAsset>>().add(RobotAsset::new(description))
}

/// Updates `n` times (one fixed step each).
fn run(app: &mut App, n: usize) {
    for _ in 0..n {
        app.update();
    }
}

#[test]
fn boxes_come_to_rest_on_the_ground_and_on_a_static_table() {
    let mut app = app(LagrangePlugin::new().with_ground(0.0), DT);
    let on_ground = app
        .world_mut()
        .spawn((Collider::cuboid(0.2, 0.2, 0.2), DynamicBody::density(500.0), Transform::from_xyz(1.0, 0.5, -0.5)))
        .id();
    // A table 0.4 m high at x = -1, and a 0.1 m cube above it.
    app.world_mut().spawn((
        Collider::cuboid(0.6, 0.4, 0.6),
        StaticBody::default(),
        Transform::from_xyz(-1.0, 0.2, 0.0),
    ));
    let on_table = app
        .world_mut()
        .spawn((Collider::cuboid(0.1, 0.1, 0.1), DynamicBody::mass(0.5), Transform::from_xyz(-1.0, 0.7, 0.1)))
        .id();
    run(&mut app, 2000);
    let at = |e: Entity| app.world().get::<Transform>(e).expect("body").translation;
    let (a, b) = (at(on_ground), at(on_table));
    assert!((a.y - 0.1).abs() < 2e-4, "box on the ground at y = {}", a.y);
    assert!((a.x - 1.0).abs() < 1e-3 && (a.z + 0.5).abs() < 1e-3, "box slid to {a}");
    assert!((b.y - 0.45).abs() < 2e-4, "box on the table at y = {}", b.y);
    let physics = app.world().resource::<LagrangeWorld>();
    let world = physics.world().expect("a world");
    assert_eq!(world.n_bodies(), 2);
    let cube = physics.body_index(on_table).expect("in the world");
    assert!((world.body_mass(cube).expect("body") - 0.5).abs() < 1e-6, "the cube weighs its mass");
    for k in 0..2 {
        let (v, w) = world.body_velocity(k).expect("body");
        assert!(v.norm() < 1e-3 && w.norm() < 1e-3, "body {k} still moves: {v}, {w}");
    }
}

/// A 2 kg, 0.2 m cube.
const CRATE: &str = r#"<robot name="crate"><link name="body">
  <inertial><mass value="2"/><inertia ixx="0.0133" ixy="0" ixz="0" iyy="0.0133" iyz="0" izz="0.0133"/></inertial>
  <collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link></robot>"#;

#[test]
fn a_floating_robot_spawned_above_the_ground_lands() {
    let mut app = app(LagrangePlugin::new().with_ground(0.0), DT);
    let handle = robot_asset(&mut app, "crate", CRATE, true);
    let start = JointState { q: vec![0.3, -0.2, 0.4, 0.0, 0.0, 0.0, 1.0], qd: vec![0.0; 6] };
    let robot = app.world_mut().spawn((Robot(handle), start, Transform::default())).id();
    until_spawned(&mut app, robot);
    run_steps(&mut app, robot, 2000);
    app.update();
    let q = &app.world().get::<JointState>(robot).expect("state").q;
    assert!((q[2] - 0.1).abs() < 2e-4, "rests at z = {} m", q[2]);
    assert!((q[0] - 0.3).abs() < 1e-6 && (q[1] + 0.2).abs() < 1e-6, "slid to {}, {}", q[0], q[1]);
    let contacts = &app.world().get::<RobotContacts>(robot).expect("contacts").0;
    assert_eq!(contacts.len(), 4, "on its four corners: {contacts:?}");
    assert!(contacts.iter().all(|c| c.with == Touching::Static && c.body == 1));
    let lift: f64 = contacts.iter().map(|c| c.force.z).sum();
    assert!((lift - 2.0 * 9.81).abs() < 1e-6 * 2.0 * 9.81, "carries {lift} N");
    // Its link is shown 0.1 m above Bevy's ground.
    let mut links = app.world_mut().query::<(&RobotLink, &GlobalTransform)>();
    let (_, global) = links.iter(app.world()).find(|(l, _)| l.body == 1).expect("the link");
    assert!((global.translation() - Vec3::new(0.3, 0.1, 0.2)).length() < 2e-4, "shown at {}", global.translation());
}

/// A 1 m × 1 m plate, its top at z = 0.55, on a hinge about z.
const TURNTABLE: &str = r#"<robot name="turntable">
  <link name="base"/>
  <link name="plate">
    <inertial><mass value="5"/><inertia ixx="0.42" ixy="0" ixz="0" iyy="0.42" iyz="0" izz="0.83"/></inertial>
    <collision><geometry><box size="1.0 1.0 0.1"/></geometry></collision></link>
  <joint name="spin" type="continuous"><parent link="base"/><child link="plate"/><origin xyz="0 0 0.5"/><axis xyz="0 0 1"/></joint>
</robot>"#;

#[test]
fn a_box_dropped_on_a_robot_link_stops_on_it() {
    let mut app = app(LagrangePlugin::new(), DT);
    let handle = robot_asset(&mut app, "turntable", TURNTABLE, false);
    let robot = app.world_mut().spawn((Robot(handle), Transform::default())).id();
    let cube = app
        .world_mut()
        .spawn((Collider::cuboid(0.2, 0.2, 0.2), DynamicBody::density(500.0), Transform::from_xyz(0.1, 1.0, 0.05)))
        .id();
    until_spawned(&mut app, robot);
    run_steps(&mut app, robot, 2000);
    app.update();
    let y = app.world().get::<Transform>(cube).expect("cube").translation.y;
    assert!((y - 0.65).abs() < 1e-4, "the box at y = {y}");
    // Over 100 steps the plate carries the box's weight (within 2 %).
    let mut lift = 0.0;
    for _ in 0..100 {
        app.update();
        let contacts = &app.world().get::<RobotContacts>(robot).expect("contacts").0;
        assert!(contacts.iter().all(|c| c.with == Touching::Body(cube)), "{contacts:?}");
        lift += contacts.iter().map(|c| -c.force.z).sum::<f64>() / 100.0;
    }
    assert!((lift - 4.0 * 9.81).abs() < 2e-2 * 4.0 * 9.81, "the plate carries {lift} N");
}

#[test]
fn a_dynamic_body_s_transform_is_its_physics_pose_shown_y_up() {
    let mut app = app(LagrangePlugin::new(), DT);
    let turned = Quat::from_euler(EulerRot::XYZ, 0.3, -0.5, 1.1);
    let start = Transform::from_xyz(0.3, 2.0, -0.4).with_rotation(turned).with_scale(Vec3::splat(2.0));
    let body = app
        .world_mut()
        .spawn((Collider::Cylinder { half_height: 0.1, radius: 0.05 }, DynamicBody::density(1000.0), start))
        .id();
    // A collider that cannot be: left out, with a warning.
    app.world_mut().spawn((Collider::Ball { radius: -1.0 }, DynamicBody::density(1000.0), Transform::default()));
    run(&mut app, 100);
    let shown = *app.world().get::<Transform>(body).expect("body");
    let world = app.world().resource::<LagrangeWorld>().world().expect("a world");
    assert_eq!(world.n_bodies(), 1, "the bad collider is left out");
    let pose = world.body_pose(0).expect("body");
    let t = pose.translation;
    assert!((shown.translation - Vec3::new(t.x as f32, t.z as f32, -t.y as f32)).length() < 1e-6, "{shown:?} {t}");
    // It fell freely (within 1 mm of g t²/2: rapier's substepped symplectic Euler) and
    // did not turn.
    let fall = 9.81 * (100.0 * DT).powi(2) / 2.0;
    assert!((f64::from(shown.translation.y) - (2.0 - fall)).abs() < 1e-3, "at y = {}", shown.translation.y);
    assert!(shown.rotation.angle_between(turned) < 1e-5, "turned to {}", shown.rotation);
    assert_eq!(shown.scale, Vec3::splat(2.0), "the scale is kept");
}
