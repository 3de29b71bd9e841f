//! The plugin's diagnostics: step times, real-time factor and energy in Bevy's store.

use crate::common::{app_with, assets, run_steps, until_spawned};
use bevy::diagnostic::{DiagnosticPath, DiagnosticsStore};
use bevy::prelude::*;
use bevy_lagrange::prelude::*;

#[test]
fn step_time_real_time_factor_and_energy_are_published() {
    let mut app = app_with(&assets(), (LagrangePlugin::new(), LagrangeDiagnosticsPlugin), 1e-3);
    let robots: Vec<Entity> = (0..2).map(|_| app.world_mut().spawn(BuiltinRobot("puma560".into())).id()).collect();
    for &robot in &robots {
        until_spawned(&mut app, robot);
    }
    run_steps(&mut app, robots[0], 50);
    let store = app.world().resource::<DiagnosticsStore>();
    let value =
        |path: DiagnosticPath| store.get(&path).and_then(|d| d.value()).unwrap_or_else(|| panic!("no {path:?}"));
    let total = value(LagrangeDiagnosticsPlugin::STEP_TIME);
    let each: Vec<f64> = robots.iter().map(|&r| value(LagrangeDiagnosticsPlugin::robot_step_time(r))).collect();
    assert!(each.iter().all(|&t| t > 0.0 && t < 100.0), "{each:?} ms");
    assert!((total - each.iter().sum::<f64>()).abs() <= 1e-9 * total, "{total} ms, robots {each:?}");
    let rtf = value(LagrangeDiagnosticsPlugin::REAL_TIME_FACTOR);
    assert!(rtf > 0.0 && rtf.is_finite(), "{rtf}");
    let energy = value(LagrangeDiagnosticsPlugin::ENERGY);
    let mut want = 0.0;
    for &robot in &robots {
        want += app.world_mut().get_mut::<RobotSimulation>(robot).unwrap().mechanical_energy();
    }
    assert_eq!(energy, want, "the sum of T + V");
}
