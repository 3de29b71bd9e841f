//! The scripted run behind `--frames N [--screenshot FILE] [--early-screenshot M:FILE]`
//! and `--headless`: a fixed 1/60 s of simulated time per frame, a PNG of the window
//! after frame M (and the run goes on) and after the last frame, then exit (status 1
//! when a PNG cannot be written).
//!
//! The N frames start only when the scene is ready: every robot spawned and, with
//! a window, every render pipeline compiled for a few frames in a row (a software
//! renderer takes seconds to compile its shaders). The simulation clock is held from
//! the frame that spawned the robots until then, so a run always ends at the same
//! simulated time: N/60 s after that first frame's steps.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use bevy::prelude::*;
use bevy::render::render_resource::PipelineCache;
use bevy::render::view::screenshot::{Screenshot, ScreenshotCaptured};
use bevy::render::{ExtractSchedule, MainWorld, RenderApp};
use bevy::time::TimeUpdateStrategy;
use bevy_lagrange::{BuiltinRobot, Robot};

use crate::args::HarnessArgs;
use bevy_lagrange::{JointState, RobotSimulation};

/// \[s\] simulated time per frame of a scripted run.
pub const FRAME_SECONDS: f64 = 1.0 / 60.0;

/// Runs the scripted part of [`HarnessArgs`]; does nothing for an interactive run.
pub struct HarnessPlugin {
    /// The parsed flags.
    pub args: HarnessArgs,
}

/// Frames in a row the scene must be ready before the N frames start.
const READY_FRAMES: u32 = 5;
/// Frames the warm-up may take at most; after them the N frames start anyway.
const MAX_WARM_UP_FRAMES: u32 = 3000;

/// How far a scripted run is.
#[derive(Resource, Debug)]
struct Script {
    /// Frames to run.
    frames: u32,
    /// Frames finished so far (after the warm-up).
    done: u32,
    /// Where the screenshot goes, if one is asked for.
    screenshot: Option<PathBuf>,
    /// A screenshot after this frame, without exiting.
    early_screenshot: Option<(u32, PathBuf)>,
    /// `None` once the scene is ready; else (frames waited, frames ready in a row).
    warm_up: Option<(u32, u32)>,
    /// Wall time when the N frames started.
    started: Option<Instant>,
}

/// Whether the renderer has no pipeline left to compile (written from the render
/// world at each extraction).
#[derive(Resource, Debug, Default)]
struct PipelinesReady(bool);

impl Plugin for HarnessPlugin {
    fn build(&self, app: &mut App) {
        let Some(frames) = self.args.frames else { return };
        app.insert_resource(TimeUpdateStrategy::ManualDuration(Duration::from_secs_f64(FRAME_SECONDS)))
            .insert_resource(Script {
                frames,
                done: 0,
                screenshot: self.args.screenshot.clone(),
                early_screenshot: self.args.early_screenshot.clone(),
                warm_up: Some((0, 0)),
                started: None,
            })
            .add_systems(Last, advance_script);
        if let Some(render_app) = app.get_sub_app_mut(RenderApp) {
            render_app.add_systems(ExtractSchedule, report_pipelines);
            app.init_resource::<PipelinesReady>();
        }
    }
}

/// Copies the render world's "nothing left to compile" into [`PipelinesReady`].
fn report_pipelines(mut main_world: ResMut<MainWorld>, pipelines: Res<PipelineCache>) {
    if let Some(mut ready) = main_world.get_resource_mut::<PipelinesReady>() {
        ready.0 = pipelines.waiting_pipelines().next().is_none();
    }
}

/// Robots the plugin has not spawned yet.
type Unspawned = (Or<(With<Robot>, With<BuiltinRobot>)>, Without<RobotSimulation>);

/// Waits for the scene (holding the clock once the robots are spawned), then counts
/// frames; after the last one asks for the screenshot (whose observer exits) or,
/// without one, prints the robots' states and exits.
#[allow(clippy::too_many_arguments)]
fn advance_script(
    mut commands: Commands,
    mut script: ResMut<Script>,
    robots: Query<(Option<&Name>, &JointState, &RobotSimulation)>,
    unspawned: Query<(), Unspawned>,
    pipelines: Option<Res<PipelinesReady>>,
    mut time: ResMut<Time<Virtual>>,
    mut exit: MessageWriter<AppExit>,
) {
    if let Some((waited, ready)) = script.warm_up {
        let spawned = unspawned.is_empty() && !robots.is_empty();
        if spawned && !time.is_paused() {
            time.pause();
        }
        // Without a renderer there is nothing to compile.
        let needed = if pipelines.is_some() { READY_FRAMES } else { 1 };
        let ready = if spawned && pipelines.as_ref().is_none_or(|p| p.0) { ready + 1 } else { 0 };
        if ready >= needed || waited >= MAX_WARM_UP_FRAMES {
            if ready < needed {
                warn!("the scene was not ready after {waited} frames; starting the {} frames anyway", script.frames);
            }
            time.unpause();
            script.warm_up = None;
            script.started = Some(Instant::now());
        } else {
            script.warm_up = Some((waited + 1, ready));
        }
        return;
    }
    script.done += 1;
    if let Some((frame, path)) = &script.early_screenshot
        && *frame == script.done
        && *frame < script.frames
    {
        commands.spawn(Screenshot::primary_window()).observe(save(path.clone(), false));
    }
    if script.done != script.frames.max(1) {
        return;
    }
    if let Some(started) = script.started {
        let seconds = started.elapsed().as_secs_f64();
        println!("{}", frame_time_line(script.done, seconds));
    }
    match script.screenshot.clone() {
        Some(path) => {
            commands.spawn(Screenshot::primary_window()).observe(save(path, true));
        }
        None => {
            for (name, joints, sim) in &robots {
                println!("{}", final_state_line(name.map_or("robot", |n| n.as_str()), sim.state().time, joints));
            }
            exit.write(AppExit::Success);
        }
    }
}

/// The wall time of a scripted run's N frames: `frames: N in S s of wall time, M ms per
/// frame` (the render check reports the gallery's).
pub fn frame_time_line(frames: u32, seconds: f64) -> String {
    format!(
        "frames: {frames} in {seconds:.2} s of wall time, {:.1} ms per frame",
        1e3 * seconds / f64::from(frames.max(1))
    )
}

/// One robot's state after a headless run: `name t=… q=[…] qd=[…]`.
pub fn final_state_line(name: &str, time: f64, joints: &JointState) -> String {
    let list = |v: &[f64]| v.iter().map(|x| format!("{x:.6}")).collect::<Vec<_>>().join(", ");
    format!("{name}: t = {time:.4} s, q = [{}], qd = [{}]", list(&joints.q), list(&joints.qd))
}

/// The observer that writes the captured frame to `path` as an RGB PNG and, when
/// `last`, ends the app with success; a PNG that cannot be written ends it with
/// status 1 and the reason on stderr.
fn save(path: PathBuf, last: bool) -> impl FnMut(On<ScreenshotCaptured>, MessageWriter<AppExit>) {
    move |captured, mut exit| match save_png(&captured.image, &path) {
        Ok(()) => {
            info!("screenshot saved to {}", path.display());
            if last {
                exit.write(AppExit::Success);
            }
        }
        Err(message) => {
            error!("cannot save the screenshot {}: {message}", path.display());
            exit.write(AppExit::error());
        }
    }
}

/// Writes `image` to `path` without its alpha channel (which holds brightness
/// when HDR is on).
fn save_png(image: &Image, path: &Path) -> Result<(), String> {
    let rgb = image.clone().try_into_dynamic().map_err(|e| e.to_string())?.to_rgb8();
    rgb.save(path).map_err(|e| e.to_string())
}
