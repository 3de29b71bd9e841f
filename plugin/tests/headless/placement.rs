//! The box around a robot's visuals, and `PlaceOnFloor`: a fixed-base robot that hangs
//! below its origin is raised (its root child only) so that its lowest point meets the
//! floor at the robot entity's height; a floating base is left where its q puts it.

use bevy::prelude::*;
use bevy_lagrange::{LagrangePlugin, PlaceOnFloor, Robot, RobotAsset, RobotLink, RobotRoot, robot_bounds};
use lagrange_cad::urdf::UrdfOptions;

use crate::common::{app, until_spawned};

/// A base with a 0.2 m box hanging 0.5 m below its origin and a link 0.8 m below it
/// (z up): the lowest point is the link's origin, at z = −0.8 m.
const HANGING: &str = r#"<robot name="hanging">
  <link name="base">
    <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.5"/><geometry><box size="0.2 0.2 0.2"/></geometry></visual>
  </link>
  <link name="foot">
    <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="ankle" type="revolute">
    <parent link="base"/><child link="foot"/><origin xyz="0 0 -0.8"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
</robot>"#;

fn hanging() -> RobotAsset {
    let description = lagrange_cad::parse_str(HANGING, "hanging.urdf".as_ref(), &UrdfOptions::default()).unwrap();
    RobotAsset::new(description)
}

fn close(a: Vec3, b: Vec3) -> bool {
    (a - b).abs().max_element() < 1e-6
}

#[test]
fn the_bounds_hold_the_visuals_and_body_origins_in_bevy_axes() {
    let asset = hanging();
    let (lo, hi) = robot_bounds(&asset, &asset.description.initial_q).unwrap();
    // z up becomes Bevy's y up (and the model's y Bevy's −z).
    assert!(close(lo, Vec3::new(-0.1, -0.8, -0.1)), "{lo}");
    assert!(close(hi, Vec3::new(0.1, 0.0, 0.1)), "{hi}");
    assert!(robot_bounds(&asset, &nalgebra::DVector::zeros(3)).is_none(), "a q of the wrong length");
}

/// Spawns `asset` at `transform` (with `PlaceOnFloor` when `place`) and runs a few
/// updates; the robot, its root's translation and its lowest link's world height.
fn spawn(asset: RobotAsset, transform: Transform, place: bool) -> (Transform, Vec3, f32) {
    let mut app = app(LagrangePlugin::new(), 1e-3);
    let handle = app.world_mut().resource_mut::<Assets<RobotAsset>>().add(asset);
    let mut robot = app.world_mut().spawn((Robot(handle), transform));
    if place {
        robot.insert(PlaceOnFloor);
    }
    let robot = robot.id();
    until_spawned(&mut app, robot);
    app.update();
    let mut roots = app.world_mut().query::<(&RobotRoot, &Transform)>();
    let root = roots.iter(app.world()).next().unwrap().1.translation;
    let mut links = app.world_mut().query::<(&RobotLink, &GlobalTransform)>();
    let lowest = links.iter(app.world()).map(|(_, g)| g.translation().y).fold(f32::INFINITY, f32::min);
    (*app.world().get::<Transform>(robot).unwrap(), root, lowest)
}

#[test]
fn place_on_floor_raises_the_root_of_a_hanging_robot_only() {
    let at = Transform::from_xyz(2.0, 1.0, 0.0);
    let (robot, root, lowest) = spawn(hanging(), at, true);
    assert_eq!(robot, at, "the robot entity's Transform is the user's");
    assert!(close(root, Vec3::new(0.0, 0.8, 0.0)), "{root}");
    assert!((lowest - 1.0).abs() < 1e-5, "the lowest link origin stands at the entity's height: {lowest}");

    let (_, root, lowest) = spawn(hanging(), at, false);
    assert_eq!(root, Vec3::ZERO, "not asked: nothing moves");
    assert!((lowest - 0.2).abs() < 1e-5, "{lowest}");

    let floating = hanging().description.with_floating_base().unwrap();
    let (_, root, _) = spawn(RobotAsset::new(floating), at, true);
    assert_eq!(root, Vec3::ZERO, "a floating base stays where its q puts it");
}
