//! Loader settings: the Solo-12 quadruped's URDF loaded on a floating base with the
//! Moon's gravity, headless; it falls for half a simulated second and its base height is
//! printed.
//!
//!     cargo run -p bevy_lagrange --example loader_settings

use std::time::Duration;

use bevy::prelude::*;
use bevy::time::TimeUpdateStrategy;
use bevy_lagrange::prelude::*;

fn main() {
    let step = Duration::from_millis(2);
    let mut app = App::new();
    app.add_plugins((MinimalPlugins, AssetPlugin { file_path: "../assets".into(), ..default() }))
        .add_plugins(LagrangePlugin::new())
        .insert_resource(Time::<Fixed>::from_duration(step))
        .insert_resource(TimeUpdateStrategy::ManualDuration(step));
    let solo: Handle<RobotAsset> = app
        .world()
        .resource::<AssetServer>()
        .load_builder()
        .with_settings(|s: &mut RobotLoaderSettings| {
            s.floating_base = true; // q gains [x y z qx qy qz qw] in front
            s.gravity = Some([0.0, 0.0, -1.62]); // [m/s²] the Moon's
        })
        .load("example-robot-data/robots/solo_description/robots/solo12.urdf");
    let robot = app.world_mut().spawn(Robot(solo)).id();
    while app.world().get::<RobotSimulation>(robot).is_none_or(|sim| sim.state().time < 0.5) {
        app.update();
        if let Some(failed) = app.world().resource::<Messages<RobotSpawnFailed>>().iter_current_update_messages().next()
        {
            panic!("{}", failed.message);
        }
    }
    let sim = app.world().get::<RobotSimulation>(robot).expect("spawned");
    let model = sim.model();
    println!(
        "{}: nq {}, nv {}, gravity {:?} m/s²; after {:.3} s the base is at z = {:.4} m (fell {:.4} m)",
        model.name(),
        model.nq(),
        model.nv(),
        model.gravity().as_slice(),
        sim.state().time,
        sim.state().q[2],
        -sim.state().q[2],
    );
}
