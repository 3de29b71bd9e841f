//! Robot files load as assets: a URDF with meshes spawns its link entities (and,
//! with the `render` feature, reads its meshes); a robot.toml starts at its initial
//! state; an unknown built-in is refused.

use crate::common::{app, app_on, assets, until_spawned};
use bevy::prelude::*;
use bevy_lagrange::{
    BuiltinRobot, JointState, LagrangePlugin, Robot, RobotAsset, RobotLink, RobotRoot, RobotSimulation,
    RobotSpawnFailed,
};

#[test]
fn ur5_with_meshes_loads_and_spawns_its_links() {
    let mut app = app(LagrangePlugin::new(), 1e-3);
    let handle: Handle<RobotAsset> = app.world().resource::<AssetServer>().load("ur5/ur5_robot.urdf");
    let robot = app.world_mut().spawn((Robot(handle.clone()), Transform::default())).id();
    until_spawned(&mut app, robot);
    app.update();

    let asset = app.world().resource::<Assets<RobotAsset>>().get(&handle).unwrap();
    assert_eq!(asset.model().nv(), 6);
    assert_eq!(asset.description.robot.visuals.len(), 7);
    #[cfg(feature = "render")]
    for (visual, meshes) in asset.description.robot.visuals.iter().zip(&asset.meshes) {
        let triangles: usize = meshes.iter().map(|m| m.indices.len() / 3).sum();
        assert!(triangles > 100, "link `{}`: {triangles} triangles", visual.link);
        for m in meshes {
            assert_eq!(m.normals.len(), m.positions.len());
        }
    }
    let bodies = asset.model().n_bodies();
    let names: Vec<String> = (0..bodies).map(|b| asset.model().body_name(b).to_string()).collect();

    let world = app.world_mut();
    let (root, root_parent) = {
        let mut q = world.query::<(Entity, &RobotRoot, &ChildOf, &Transform)>();
        let (root, marker, parent, transform) = q.single(world).unwrap();
        assert_eq!(marker.robot, robot);
        // Z up becomes Bevy's Y up.
        assert!((transform.rotation * Vec3::Z - Vec3::Y).length() < 1e-6);
        (root, parent.parent())
    };
    assert_eq!(root_parent, robot);
    let mut q = world.query::<(&RobotLink, &ChildOf, &Name)>();
    let mut links: Vec<(usize, String)> = q
        .iter(world)
        .map(|(link, parent, name)| {
            assert_eq!(link.robot, robot);
            assert_eq!(parent.parent(), root);
            (link.body, name.as_str().to_string())
        })
        .collect();
    links.sort();
    assert_eq!(links, names.into_iter().enumerate().collect::<Vec<_>>());
}

#[test]
fn robot_toml_starts_at_its_initial_state() {
    let mut app = app(LagrangePlugin::new(), 1e-3);
    let handle = app.world().resource::<AssetServer>().load("rr_arm.robot.toml");
    let robot = app.world_mut().spawn((Robot(handle), Transform::default())).id();
    until_spawned(&mut app, robot);
    let sim = app.world().get::<RobotSimulation>(robot).unwrap();
    assert_eq!(sim.model().nv(), 2);
    assert!(sim.model().joints()[0].actuator.motor.is_some());
    // The rr_arm's gravity is −y: y up already, no rotation.
    let mut q = app.world_mut().query::<(&RobotRoot, &Transform)>();
    let (_, transform) = q.single(app.world()).unwrap();
    assert_eq!(transform.rotation, Quat::IDENTITY);
}

#[test]
fn load_file_reads_any_path() {
    let asset = RobotAsset::load_file(&assets().join("rr_arm.robot.toml")).unwrap();
    assert_eq!(asset.name(), "rr_arm");
    assert_eq!(asset.pose("hanging").map(|q| q.len()), Some(2));
    let missing = RobotAsset::load_file(&assets().join("nope.urdf")).unwrap_err();
    assert!(missing.to_string().contains("nope.urdf"), "{missing}");
}

#[test]
fn a_given_joint_state_is_the_initial_state() {
    let mut app = app(LagrangePlugin::new(), 1e-3);
    let q = vec![0.1, 0.2, 0.3, 0.4, 0.5, 0.6];
    let joints = JointState { q: q.clone(), qd: vec![0.0; 6] };
    let robot = app.world_mut().spawn((BuiltinRobot("puma560".into()), joints, Transform::default())).id();
    until_spawned(&mut app, robot);
    let sim = app.world().get::<RobotSimulation>(robot).unwrap();
    assert!(sim.steps() <= 1, "spawned and stepped at most once");
    for (a, b) in sim.state().q.iter().zip(&q) {
        assert!((a - b).abs() < 1e-3, "{}", sim.state().q);
    }
}

#[test]
fn an_unknown_builtin_is_refused_and_not_retried() {
    let mut app = app(LagrangePlugin::new(), 1e-3);
    let robot = app.world_mut().spawn((BuiltinRobot("nope".into()), Transform::default())).id();
    for _ in 0..5 {
        app.update();
    }
    assert!(app.world().get::<RobotSimulation>(robot).is_none());
    assert!(app.world().get::<Robot>(robot).is_none());
}

#[test]
fn a_missing_file_is_refused_and_reported() {
    let mut app = app(LagrangePlugin::new(), 1e-3);
    let handle = app.world().resource::<AssetServer>().load("missing.urdf");
    let robot = app.world_mut().spawn((Robot(handle), Transform::default())).id();
    let mut reports = Vec::new();
    for _ in 0..2000 {
        app.update();
        let messages = app.world().resource::<Messages<RobotSpawnFailed>>();
        reports.extend(messages.iter_current_update_messages().cloned());
        if !reports.is_empty() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_micros(500));
    }
    assert_eq!(reports.len(), 1, "one report of the failed load");
    assert_eq!(reports[0].robot, robot);
    assert!(reports[0].message.contains("missing.urdf"), "{}", reports[0].message);
    for _ in 0..3 {
        app.update();
        let messages = app.world().resource::<Messages<RobotSpawnFailed>>();
        assert_eq!(messages.iter_current_update_messages().count(), 0, "reported once");
    }
    assert!(app.world().get::<RobotSimulation>(robot).is_none());
}

/// Updates `app` until a [`RobotSpawnFailed`] is sent; its text.
fn spawn_failure(app: &mut App) -> String {
    for _ in 0..2000 {
        app.update();
        let messages = app.world().resource::<Messages<RobotSpawnFailed>>();
        if let Some(failure) = messages.iter_current_update_messages().next() {
            return failure.message.clone();
        }
        std::thread::sleep(std::time::Duration::from_micros(500));
    }
    panic!("no RobotSpawnFailed was sent");
}

#[test]
fn an_asset_over_the_size_limit_is_refused_as_every_reader_refuses_it() {
    let dir = std::env::temp_dir().join(format!("bevy_lagrange_large_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let limit = lagrange_cad::xml_document::DEFAULT_MAX_FILE_SIZE;
    std::fs::File::create(dir.join("huge.urdf")).unwrap().set_len(limit + 1).unwrap();
    let mut app = app_on(&dir, LagrangePlugin::new(), 1e-3);
    let handle = app.world().resource::<AssetServer>().load("huge.urdf");
    app.world_mut().spawn((Robot(handle), Transform::default()));
    let message = spawn_failure(&mut app);
    assert!(message.contains("huge.urdf") && message.contains("limit"), "{message}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn replacing_the_handle_respawns_the_robot() {
    let mut app = app(LagrangePlugin::new(), 1e-3);
    let robot = app.world_mut().spawn((BuiltinRobot("puma560".into()), Transform::default())).id();
    until_spawned(&mut app, robot);
    let scara = app.world_mut().resource_mut::<Assets<RobotAsset>>().add(RobotAsset::from_builtin("scara").unwrap());
    app.world_mut().entity_mut(robot).insert(Robot(scara));
    for _ in 0..3 {
        app.update();
    }
    let sim = app.world().get::<RobotSimulation>(robot).unwrap();
    assert_eq!(sim.model().name(), "scara");
    let mut roots = app.world_mut().query::<&RobotRoot>();
    assert_eq!(roots.iter(app.world()).count(), 1);
    let mut links = app.world_mut().query::<&RobotLink>();
    assert_eq!(links.iter(app.world()).count(), 4);
}

#[test]
fn a_modified_asset_respawns_the_robot_as_a_hot_reload_does() {
    let mut app = app(LagrangePlugin::new(), 1e-3);
    let handle = app.world_mut().resource_mut::<Assets<RobotAsset>>().add(RobotAsset::from_builtin("puma560").unwrap());
    let robot = app.world_mut().spawn((Robot(handle.clone()), Transform::default())).id();
    until_spawned(&mut app, robot);
    let q = [0.3, -0.2, 0.1, 0.0, 0.0, 0.0];
    {
        let mut assets = app.world_mut().resource_mut::<Assets<RobotAsset>>();
        let Some(mut asset) = assets.get_mut(&handle) else { panic!("the asset is there") };
        asset.description.initial_q.copy_from_slice(&q);
    }
    for _ in 0..3 {
        app.update();
    }
    let sim = app.world().get::<RobotSimulation>(robot).unwrap();
    assert!(sim.steps() <= 2, "respawned: {} steps", sim.steps());
    for (a, b) in sim.state().q.iter().zip(&q) {
        assert!((a - b).abs() < 1e-3, "{}", sim.state().q);
    }
    let mut roots = app.world_mut().query::<&RobotRoot>();
    assert_eq!(roots.iter(app.world()).count(), 1);
}
