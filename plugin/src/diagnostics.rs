//! Diagnostics through `bevy_diagnostic`: step time (all robots and each robot), the
//! real-time factor and the robots' mechanical energy.

use std::time::Duration;

use bevy::app::{App, FixedPostUpdate, Plugin, Update};
use bevy::diagnostic::{Diagnostic, DiagnosticMeasurement, DiagnosticPath, DiagnosticsStore, RegisterDiagnostic};
use bevy::ecs::entity::Entity;
use bevy::ecs::resource::Resource;
use bevy::ecs::system::{Local, Query, Res, ResMut};
use bevy::platform::time::Instant;
use bevy::time::{Real, Time};

use crate::RobotSimulation;
use crate::clock::StepThisRun;

/// Publishes the plugin's figures as Bevy diagnostics (add it beside
/// [`crate::LagrangePlugin`] in its default fixed schedule; read them from `DiagnosticsStore`, or log them with Bevy's
/// `LogDiagnosticsPlugin`):
///
/// - [`Self::STEP_TIME`] \[ms\]: the wall time of one fixed step of every robot, the sum
///   of their own step times (on several threads the wall clock sees less);
/// - [`Self::REAL_TIME_FACTOR`]: simulated seconds per real second over the last frame
///   (the furthest robot's time), 1 in real time;
/// - [`Self::ENERGY`] \[J\]: the sum of the robots' mechanical energies T + V;
/// - per robot, [`Self::robot_step_time`] \[ms\], added as robots spawn.
pub struct LagrangeDiagnosticsPlugin;

impl LagrangeDiagnosticsPlugin {
    /// \[ms\] one fixed step of every robot.
    pub const STEP_TIME: DiagnosticPath = DiagnosticPath::const_new("lagrange/step_time");
    /// Simulated time per real time.
    pub const REAL_TIME_FACTOR: DiagnosticPath = DiagnosticPath::const_new("lagrange/real_time_factor");
    /// \[J\] the robots' mechanical energy.
    pub const ENERGY: DiagnosticPath = DiagnosticPath::const_new("lagrange/energy");

    /// \[ms\] one fixed step of robot `robot` (`lagrange/robot/<entity>/step_time`).
    pub fn robot_step_time(robot: Entity) -> DiagnosticPath {
        DiagnosticPath::new(format!("lagrange/robot/{robot}/step_time"))
    }
}

impl Plugin for LagrangeDiagnosticsPlugin {
    fn build(&self, app: &mut App) {
        app.register_diagnostic(Diagnostic::new(Self::STEP_TIME).with_suffix(" ms"))
            .register_diagnostic(Diagnostic::new(Self::REAL_TIME_FACTOR))
            .register_diagnostic(Diagnostic::new(Self::ENERGY).with_suffix(" J"))
            .init_resource::<StepTimes>()
            .add_systems(FixedPostUpdate, collect_step_times)
            .add_systems(Update, publish);
    }
}

/// Each robot's step times over the fixed steps since the last frame.
#[derive(Resource, Default)]
struct StepTimes {
    robots: Vec<(Entity, Duration)>,
    steps: u32,
}

/// Adds each robot's last step time (after the plugin's schedule, when the robots
/// stepped).
fn collect_step_times(
    robots: Query<(Entity, &RobotSimulation)>,
    stepped: Res<StepThisRun>,
    mut times: ResMut<StepTimes>,
) {
    if !stepped.0 {
        return;
    }
    times.steps += 1;
    for (entity, sim) in &robots {
        match times.robots.iter_mut().find(|(e, _)| *e == entity) {
            Some((_, t)) => *t += sim.step_time(),
            None => times.robots.push((entity, sim.step_time())),
        }
    }
}

/// Publishes the frame's figures.
fn publish(
    mut store: ResMut<DiagnosticsStore>,
    mut times: ResMut<StepTimes>,
    mut robots: Query<(Entity, &mut RobotSimulation)>,
    real: Res<Time<Real>>,
    mut last: Local<Option<(f64, f64)>>,
) {
    let now = Instant::now();
    let mut measure = |path: &DiagnosticPath, value: f64| {
        if store.get(path).is_none() {
            // A robot's own figure, the first time.
            store.add(Diagnostic::new(path.clone()).with_suffix(" ms"));
        }
        if let Some(diagnostic) = store.get_mut(path).filter(|d| d.is_enabled) {
            diagnostic.add_measurement(DiagnosticMeasurement { time: now, value });
        }
    };
    let steps = std::mem::take(&mut times.steps);
    if steps > 0 {
        let per_step = |t: Duration| t.as_secs_f64() * 1e3 / f64::from(steps);
        let total: Duration = times.robots.iter().map(|(_, t)| *t).sum();
        measure(&LagrangeDiagnosticsPlugin::STEP_TIME, per_step(total));
        for (robot, time) in times.robots.drain(..) {
            measure(&LagrangeDiagnosticsPlugin::robot_step_time(robot), per_step(time));
        }
    }
    let sim_time = robots.iter().map(|(_, sim)| sim.state().time).fold(f64::NEG_INFINITY, f64::max);
    let wall = real.elapsed_secs_f64();
    if let Some((last_sim, last_wall)) = *last
        && wall > last_wall
        && sim_time.is_finite()
    {
        measure(&LagrangeDiagnosticsPlugin::REAL_TIME_FACTOR, (sim_time - last_sim) / (wall - last_wall));
    }
    *last = sim_time.is_finite().then_some((sim_time, wall));
    if !robots.is_empty() {
        let energy: f64 = robots.iter_mut().map(|(_, mut sim)| sim.mechanical_energy()).sum();
        measure(&LagrangeDiagnosticsPlugin::ENERGY, energy);
    }
}
