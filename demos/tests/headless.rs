//! A headless scripted run (`--headless --frames N`) steps every robot for N frames
//! of 1/60 s of simulated time after spawning them, moves them under their scripts,
//! and exits with success.

use bevy::prelude::*;
use bevy_lagrange::{BuiltinRobot, JointCommand, JointState, LagrangePlugin, RobotSimulation};
use lagrange_demos::app::{DemoSetup, demo_app};
use lagrange_demos::args::HarnessArgs;
use lagrange_demos::autopilot::{Autopilot, AutopilotPlugin};
use lagrange_demos::camera::OrbitCamera;

#[test]
fn a_headless_run_steps_n_frames_moves_the_robots_and_exits() {
    let args = HarnessArgs { frames: Some(30), headless: true, ..HarnessArgs::default() };
    let setup =
        DemoSetup { title: "test".into(), camera: OrbitCamera::new(Vec3::ZERO, 3.0, 0.0, 0.3), ground_size: 4.0 };
    let mut app = demo_app(&setup, &args);
    app.add_plugins((LagrangePlugin::new(), AutopilotPlugin));
    let pilot = Autopilot::sines(vec![0.0; 6], vec![0.5; 6], vec![2.0; 6], vec![0.0; 6]);
    let puma = app
        .world_mut()
        .spawn((BuiltinRobot("puma560".into()), Transform::default(), JointCommand::default(), pilot))
        .id();
    let scara = app.world_mut().spawn((BuiltinRobot("scara".into()), Transform::default())).id();
    let mut exit = None;
    for _ in 0..200 {
        app.update();
        exit = app.should_exit();
        if exit.is_some() {
            break;
        }
    }
    assert_eq!(exit, Some(AppExit::Success));
    let world = app.world_mut();
    let time = world.get::<RobotSimulation>(puma).expect("spawned").state().time;
    // 30 frames of 1/60 s after the frame that spawned the robots (and stepped them
    // through that frame's fixed steps).
    assert!(time > 0.5 - 2e-3 && time < 0.5 + 1.0 / 60.0 + 2e-3, "simulated {time} s");
    let q = &world.get::<JointState>(puma).expect("spawned").q;
    assert!(q.iter().any(|q| q.abs() > 0.1), "the Puma followed its targets: {q:?}");
    let scara_q = &world.get::<JointState>(scara).expect("spawned").q;
    assert!(scara_q[2].abs() > 0.01, "the SCARA's quill fell under gravity: {scara_q:?}");
}

/// A left drag turns the orbit camera, except while it holds a robot's link
/// (`LagrangeDragPlugin`'s `LinkGrab`), which it then pulls instead.
#[test]
fn the_orbit_camera_does_not_turn_while_a_link_is_dragged() {
    use bevy::input::mouse::AccumulatedMouseMotion;
    use bevy::picking::backend::HitData;
    use bevy::picking::events::{DragEnd, DragStart, Pointer};
    use bevy::picking::pointer::{Location, PointerButton, PointerId};
    use bevy_lagrange::{LagrangeDragPlugin, LinkGrab, RobotLink};
    use lagrange_demos::camera::OrbitCameraPlugin;

    let args = HarnessArgs { frames: Some(30), headless: true, ..HarnessArgs::default() };
    let setup =
        DemoSetup { title: "test".into(), camera: OrbitCamera::new(Vec3::ZERO, 3.0, 0.0, 0.3), ground_size: 4.0 };
    let mut app = demo_app(&setup, &args);
    app.add_plugins((LagrangePlugin::new(), LagrangeDragPlugin::default(), OrbitCameraPlugin));
    let robot = app.world_mut().spawn((BuiltinRobot("puma560".into()), Transform::default())).id();
    let camera = app.world_mut().spawn((OrbitCamera::new(Vec3::ZERO, 3.0, 0.0, 0.3), Transform::default())).id();
    while app.world().get::<RobotSimulation>(robot).is_none() {
        app.update();
    }
    let link = {
        let world = app.world_mut();
        let mut links = world.query::<(Entity, &RobotLink)>();
        links.iter(world).find(|(_, l)| l.robot == robot && l.body == 2).map(|(e, _)| e).unwrap()
    };
    let location = || Location {
        target: bevy::camera::NormalizedRenderTarget::None { width: 1280, height: 720 },
        position: Vec2::ZERO,
    };
    // The left button held and the mouse moved 100 pixels, every frame.
    let mut buttons = ButtonInput::<MouseButton>::default();
    buttons.press(MouseButton::Left);
    app.insert_resource(buttons);
    let yaw_after_a_frame = |app: &mut App| {
        app.world_mut().insert_resource(AccumulatedMouseMotion { delta: Vec2::new(100.0, 0.0) });
        let before = app.world().get::<OrbitCamera>(camera).unwrap().yaw;
        app.update();
        app.world().get::<OrbitCamera>(camera).unwrap().yaw - before
    };

    let hit = HitData::new(camera, 1.0, Some(Vec3::ZERO), None);
    let start = DragStart { button: PointerButton::Primary, hit };
    app.world_mut().trigger(Pointer::new(PointerId::Mouse, location(), start, link));
    assert_eq!(app.world().resource::<LinkGrab>().robot(), Some(robot), "the link is held");
    assert_eq!(yaw_after_a_frame(&mut app), 0.0, "holding a link: the camera stays");

    let end = DragEnd { button: PointerButton::Primary, distance: Vec2::ONE };
    app.world_mut().trigger(Pointer::new(PointerId::Mouse, location(), end, link));
    assert!(yaw_after_a_frame(&mut app).abs() > 0.1, "let go: the left drag turns the camera again");
}
