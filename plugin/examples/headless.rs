//! Headless: the built-in Puma 560 falls for one simulated second under
//! `MinimalPlugins` (no window, no renderer), then its joint angles are printed.
//!
//!     cargo run -p bevy_lagrange --example headless

use std::time::Duration;

use bevy::prelude::*;
use bevy::time::TimeUpdateStrategy;
use bevy_lagrange::prelude::*;

fn main() {
    let step = Duration::from_millis(2);
    let mut app = App::new();
    app.add_plugins((MinimalPlugins, AssetPlugin::default(), LagrangePlugin::new()))
        .insert_resource(Time::<Fixed>::from_duration(step))
        // One fixed step per update, as fast as the machine goes.
        .insert_resource(TimeUpdateStrategy::ManualDuration(step));
    let puma = app.world_mut().spawn(BuiltinRobot("puma560".into())).id();
    while app.world().get::<RobotSimulation>(puma).is_none_or(|sim| sim.state().time < 1.0) {
        app.update();
    }
    let sim = app.world().get::<RobotSimulation>(puma).expect("spawned");
    let degrees: Vec<String> = sim.state().q.iter().map(|q| format!("{:.1}", q.to_degrees())).collect();
    println!("after {:.3} s ({} steps): q = [{}] deg", sim.state().time, sim.steps(), degrees.join(", "));
}
