//! The physics clock beside Bevy's: pause, single steps and slow motion of the robots
//! alone (the app, its camera and its UI go on).

use bevy::ecs::reflect::ReflectResource;
use bevy::ecs::resource::Resource;
use bevy::ecs::system::{Res, ResMut, SystemParam};
use bevy::reflect::Reflect;
use bevy::reflect::std_traits::ReflectDefault;
use bevy::time::{Fixed, Time};

use crate::LagrangeSettings;

/// Whether and how fast the robots advance. Each run of the plugin's schedule (one fixed
/// step of `Time<Fixed>`) advances every robot by `time_scale` × the fixed step, or, when
/// paused, not at all unless a single step was asked for ([`LagrangeClock::step_once`]).
/// Bevy's own `Time<Virtual>` still pauses and scales the whole app, the robots with it;
/// this clock pauses the physics alone.
#[derive(Resource, Reflect, Clone, Copy, Debug, PartialEq)]
#[reflect(Resource, Debug, Default, PartialEq, Clone)]
pub struct LagrangeClock {
    /// No robot steps (their state, commands and entities stay as they are).
    pub paused: bool,
    /// Simulated seconds per second of the fixed clock (1 real time, 0.1 ten times slower);
    /// a positive finite number, else 1. Changing it rebuilds the simulators for the new
    /// step, as a changed `Time<Fixed>` step does.
    pub time_scale: f64,
    /// Fixed steps still to take while paused.
    pending: u32,
}

impl Default for LagrangeClock {
    fn default() -> Self {
        Self { paused: false, time_scale: 1.0, pending: 0 }
    }
}

impl LagrangeClock {
    /// While paused, takes exactly one more fixed step (at the next run of the plugin's
    /// schedule); one per call. Does nothing while running.
    pub fn step_once(&mut self) {
        if self.paused {
            self.pending += 1;
        }
    }

    /// The scale actually used: `time_scale`, or 1 when it is not a positive finite number.
    pub fn scale(&self) -> f64 {
        if self.time_scale.is_finite() && self.time_scale > 0.0 { self.time_scale } else { 1.0 }
    }
}

/// The core step of every robot: the fixed step, scaled by the clock, cut into the
/// settings' substeps.
#[derive(SystemParam)]
pub(crate) struct CoreStep<'w> {
    pub(crate) settings: Res<'w, LagrangeSettings>,
    time: Res<'w, Time<Fixed>>,
    clock: Res<'w, LagrangeClock>,
}

impl CoreStep<'_> {
    /// Core steps per fixed step (at least 1).
    pub(crate) fn substeps(&self) -> u32 {
        self.settings.substeps.max(1)
    }

    /// \[s\] one core step: `Time<Fixed>::timestep() × time_scale / substeps`.
    pub(crate) fn dt(&self) -> f64 {
        self.time.timestep().as_secs_f64() * self.clock.scale() / f64::from(self.substeps())
    }
}

/// Whether the robots step in this run of the schedule; takes one pending single step.
#[derive(Resource, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct StepThisRun(pub(crate) bool);

/// Decides [`StepThisRun`] from the clock (first in [`crate::LagrangeSystems::Step`]).
pub(crate) fn tick(mut clock: ResMut<LagrangeClock>, mut this_run: ResMut<StepThisRun>) {
    this_run.0 = if !clock.paused {
        true
    } else if clock.pending > 0 {
        clock.pending -= 1;
        true
    } else {
        false
    };
}

/// Run condition of the stepping systems.
pub(crate) fn stepping(this_run: Res<StepThisRun>) -> bool {
    this_run.0
}
