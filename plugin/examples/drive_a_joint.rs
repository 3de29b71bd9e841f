//! The smallest app: a UR5 from its URDF, its elbow driven by name to a swinging target.
//!
//!     cargo run -p bevy_lagrange --example drive_a_joint

use bevy::prelude::*;
use bevy_lagrange::prelude::*;

fn main() {
    App::new()
        .add_plugins(DefaultPlugins.set(AssetPlugin { file_path: "../assets".into(), ..default() }))
        .add_plugins(LagrangePlugin::new())
        .insert_resource(Time::<Fixed>::from_hz(500.0))
        .add_systems(Startup, setup)
        .add_systems(FixedUpdate, swing_the_elbow.before(LagrangeSystems::Prepare))
        .run();
}

fn setup(mut commands: Commands, server: Res<AssetServer>) {
    commands.spawn(Robot(server.load("ur5/ur5_robot.urdf")));
    commands.spawn((Camera3d::default(), Transform::from_xyz(1.5, 1.0, 1.5).looking_at(Vec3::Y * 0.4, Vec3::Y)));
    commands.spawn((DirectionalLight::default(), Transform::from_xyz(2.0, 4.0, 1.0).looking_at(Vec3::ZERO, Vec3::Y)));
}

/// The joint entity named `elbow_joint` tracks a target that swings ±1 rad.
fn swing_the_elbow(mut commands: Commands, joints: Query<(Entity, &Name), With<RobotJoint>>, time: Res<Time>) {
    let target = time.elapsed_secs_f64().sin();
    for (joint, name) in &joints {
        if name.as_str() == "elbow_joint" {
            commands.entity(joint).insert(JointDrive(Drive::Position { q: target, qd: 0.0 }));
        }
    }
}
