//! A headless app with the plugin, stepped one fixed step per update.

use std::path::PathBuf;
use std::time::Duration;

use bevy::prelude::*;
use bevy::time::TimeUpdateStrategy;
use bevy_lagrange::{LagrangePlugin, RobotSimulation};

/// The repository's `assets/` folder.
pub fn assets() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../assets")
}

/// `MinimalPlugins`, the asset plugin on the repository's assets, `plugin`, and a fixed
/// step of `dt` seconds that advances once per `app.update()`.
pub fn app(plugin: LagrangePlugin, dt: f64) -> App {
    app_on(&assets(), plugin, dt)
}

/// [`app`] with the asset plugin on `folder`.
pub fn app_on(folder: &std::path::Path, plugin: LagrangePlugin, dt: f64) -> App {
    app_with(folder, plugin, dt)
}

/// [`app_on`] with any plugins after the asset plugin (the Lagrange plugin among them).
pub fn app_with<M>(folder: &std::path::Path, plugins: impl bevy::app::Plugins<M>, dt: f64) -> App {
    let mut app = App::new();
    let file_path = folder.to_string_lossy().into_owned();
    app.add_plugins((MinimalPlugins, AssetPlugin { file_path, ..default() }, TransformPlugin));
    app.add_plugins(plugins);
    let timestep = Duration::from_secs_f64(dt);
    app.insert_resource(Time::<Fixed>::from_duration(timestep));
    app.insert_resource(TimeUpdateStrategy::ManualDuration(timestep));
    app.finish();
    app.cleanup();
    app
}

/// The fixed steps `robot` has taken (0 before it spawns).
pub fn steps(app: &App, robot: Entity) -> u64 {
    app.world().get::<RobotSimulation>(robot).map_or(0, RobotSimulation::steps)
}

/// Updates until `robot` has taken `n` fixed steps (each update takes at most one).
pub fn run_steps(app: &mut App, robot: Entity, n: u64) {
    for _ in 0..(n + 1000) {
        if steps(app, robot) >= n {
            break;
        }
        app.update();
    }
    assert_eq!(steps(app, robot), n, "the robot took more or fewer steps than asked");
}

/// Updates until `robot` has spawned (its asset loaded); panics after 5000 updates.
pub fn until_spawned(app: &mut App, robot: Entity) {
    for _ in 0..5000 {
        if app.world().get::<RobotSimulation>(robot).is_some() {
            return;
        }
        app.update();
        std::thread::sleep(Duration::from_micros(200));
    }
    panic!("the robot did not spawn");
}
