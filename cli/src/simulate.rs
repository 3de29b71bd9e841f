//! `lagrange simulate`: integrate a robot under its commands, write CSV and a PNG.

use std::path::{Path, PathBuf};

use clap::{Args, ValueEnum};
use indicatif::{ProgressBar, ProgressStyle};
use lagrange::Model;
use lagrange::simulate::{Command, Integrator, SimError, SimState, Simulator};
use lagrange_cad::Description;
use nalgebra::DVector;

use crate::command_spec::CommandSchedule;
use crate::friction_args::FrictionArgs;
use crate::plot;
use crate::scene::{Scene, SceneArgs, SceneError};
use crate::source::{self, LoadArgs};
use crate::trajectory::{ContactSample, Trajectory};

/// The integrators on the command line.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum IntegratorName {
    /// Semi-implicit Euler (what games use).
    Euler,
    /// Classical Runge–Kutta, fourth order.
    Rk4,
    /// Adaptive Dormand–Prince 5(4) (MATLAB's ode45), see --rtol, --atol.
    Dopri5,
}

/// Relative tolerance of dopri5 unless `--rtol` says otherwise.
pub(crate) const DEFAULT_RTOL: f64 = 1e-8;
/// Absolute tolerance of dopri5 unless `--atol` says otherwise.
pub(crate) const DEFAULT_ATOL: f64 = 1e-10;

impl IntegratorName {
    /// The integrator of this name; `rtol` and `atol` are dopri5's tolerances.
    pub(crate) fn integrator(self, rtol: f64, atol: f64) -> Integrator {
        match self {
            IntegratorName::Euler => Integrator::SemiImplicitEuler,
            IntegratorName::Rk4 => Integrator::Rk4,
            IntegratorName::Dopri5 => Integrator::DormandPrince { rtol, atol },
        }
    }
}

/// The simulator `simulate` steps (before a controller or scene): `friction` applied to
/// `model`'s actuators (and to the source's joint friction with `--no-friction`), the
/// joint stops enforced unless `no_limits`, zero torque commands; `bench` times it.
pub(crate) fn simulator(
    model: &Model,
    friction: &FrictionArgs,
    no_limits: bool,
    integrator: Integrator,
    dt: f64,
) -> Result<Simulator, SimError> {
    let mut model = friction.apply(model);
    if no_limits {
        model = model.with_limits_enforced(false);
    }
    let sim = Simulator::new(model, integrator, dt)?;
    Ok(if friction.no_friction { sim.without_source_friction() } else { sim })
}

/// Options of `lagrange simulate`.
#[derive(Args, Debug)]
pub struct SimulateArgs {
    /// \[s\] simulated time.
    #[arg(long, default_value_t = 10.0)]
    pub duration: f64,
    /// \[s\] output (and fixed integration) step.
    #[arg(long, default_value_t = 1e-3)]
    pub dt: f64,
    /// Time integrator.
    #[arg(long, value_enum, default_value_t = IntegratorName::Rk4)]
    pub integrator: IntegratorName,
    /// Relative tolerance of dopri5.
    #[arg(long, default_value_t = DEFAULT_RTOL)]
    pub rtol: f64,
    /// Absolute tolerance of dopri5.
    #[arg(long, default_value_t = DEFAULT_ATOL)]
    pub atol: f64,
    /// Commands: `KIND:V1,V2,…` (per joint, or one value for all), `JOINT=KIND:V`, or a
    /// CSV file with header `time,KIND:JOINT,…` (held between rows) or `time,q:JOINT,…`
    /// with optional `qd:JOINT,…` (what `lagrange trajectory` writes: position targets
    /// with velocity feed-forward, interpolated between rows). KIND: torque [N m],
    /// current \[A\], voltage \[V\], position \[rad\] (tracked by computed torque), velocity
    /// [rad/s]. Repeatable; default zero torque.
    #[arg(long = "command", value_name = "SPEC")]
    pub commands: Vec<String>,
    /// Initial state: a named pose of the model (e.g. `qz`), or `q=V1,V2,…` and
    /// `qd=V1,V2,…`; repeatable. Default: the model's default pose, at rest.
    #[arg(long = "initial", value_name = "STATE")]
    pub initial: Vec<String>,
    /// Track position and velocity targets with per-joint PD, τ = KP (q* − q) + KD (q̇* − q̇)
    /// [N m/rad, N m s/rad], instead of computed torque (which cannot see contact forces:
    /// a standing robot needs PD).
    #[arg(long, value_name = "KP,KD", value_parser = parse_gains)]
    pub pd: Option<(f64, f64)>,
    #[command(flatten)]
    pub friction: FrictionArgs,
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Keep joint limits for reference but do not enforce them as stops.
    #[arg(long)]
    pub no_limits: bool,
    /// Write the trajectory here (time, q, qd, tau, qdd, currents, energy per step).
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Draw joint positions, velocities, currents or torques, and energy here.
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

/// What went wrong in `simulate`.
#[derive(Debug, thiserror::Error)]
pub enum SimulateError {
    /// The model did not load.
    #[error(transparent)]
    Source(#[from] source::SourceError),
    /// A bad `--command`.
    #[error(transparent)]
    Command(#[from] crate::command_spec::CommandError),
    /// A bad `--initial`.
    #[error("--initial `{spec}`: {problem}")]
    Initial {
        /// The argument.
        spec: String,
        /// What is wrong.
        problem: String,
    },
    /// The robot has no moving joint (a sensor head, a drone body without propellers).
    #[error(
        "robot `{name}` has no moving joint: there is nothing to move, so nothing is simulated \
         (`lagrange inspect` shows its links)"
    )]
    NothingToMove {
        /// The robot's name.
        name: String,
    },
    /// The simulator refused a setting or the state became NaN.
    #[error(transparent)]
    Sim(#[from] lagrange::simulate::SimError),
    /// The world of `--ground` and `--drop` could not be built or stepped.
    #[error(transparent)]
    Scene(#[from] SceneError),
    /// Writing an output failed.
    #[error("cannot write {path}: {source}")]
    Write {
        /// The file.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// Drawing failed.
    #[error(transparent)]
    Plot(#[from] plot::PlotError),
}

/// Runs `lagrange simulate`.
pub fn run(model_path: &Path, args: &SimulateArgs, load: &LoadArgs) -> Result<(), SimulateError> {
    let loaded = source::load(model_path, load)?;
    for warning in loaded.warnings() {
        eprintln!("warning: {warning}");
    }
    if loaded.model().nv() == 0 {
        return Err(SimulateError::NothingToMove { name: loaded.name.clone() });
    }
    let integrator = args.integrator.integrator(args.rtol, args.atol);
    let mut sim = simulator(loaded.model(), &args.friction, args.no_limits, integrator, args.dt)?;
    let schedule = CommandSchedule::parse(sim.model(), &args.commands)?;
    if let Some((kp, kd)) = args.pd {
        let gains = vec![lagrange::simulate::Gains { kp, kd }; sim.model().nv()];
        sim.set_controller(lagrange::simulate::Controller::Pd, &gains)?;
    }
    let mut state = initial_state(&loaded, &args.initial)?;
    close_loops(&mut sim, &mut state)?;
    let mut scene = Scene::new(&args.scene, &loaded, sim, state)?;
    let steps = (args.duration / args.dt).round() as u64;
    let (sim, state) = scene.robot();
    let mut commands = vec![Command::default(); sim.model().nv()];
    let mut trajectory = Trajectory::new(sim, args.scene.wants_world());
    schedule.at(0.0, &mut commands);
    sim.set_commands(&commands)?;
    trajectory.record(sim, state, ContactSample::default());
    let progress = progress_bar(steps);
    for step in 0..steps {
        let (sim, state) = scene.robot();
        schedule.at(state.time, &mut commands);
        sim.set_commands(&commands)?;
        scene.step()?;
        let contact = scene.contacts().map_or_else(ContactSample::default, ContactSample::of);
        let (sim, state) = scene.robot();
        trajectory.record(sim, state, contact);
        if step % 256 == 0 {
            progress.set_position(step);
        }
    }
    progress.finish_and_clear();
    let (sim, state) = scene.robot();
    summarize(sim, state, &trajectory);
    if let Some(path) = &args.csv {
        std::fs::write(path, trajectory.to_csv())
            .map_err(|source| SimulateError::Write { path: path.display().to_string(), source })?;
        eprintln!("wrote {}", path.display());
    }
    if let Some(path) = &args.plot {
        plot::draw(&trajectory, loaded.model().name(), path)?;
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}

fn progress_bar(steps: u64) -> ProgressBar {
    // Short runs finish before a bar would be readable.
    if steps < 2000 {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(steps);
    bar.set_style(
        ProgressStyle::with_template("{spinner} simulating [{bar:40}] {pos}/{len} steps, {eta} left")
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    bar
}

/// The initial state from `--initial`, or the model's default.
fn initial_state(loaded: &Description, specs: &[String]) -> Result<SimState, SimulateError> {
    let (nq, nv) = (loaded.model().nq(), loaded.model().nv());
    let mut q = loaded.initial_q.clone();
    let mut qd = loaded.initial_qd.clone();
    for spec in specs {
        let error = |problem: String| SimulateError::Initial { spec: spec.clone(), problem };
        if let Some((name, values)) = spec.split_once('=') {
            let values: Vec<f64> = values
                .split(',')
                .map(|v| v.trim().parse::<f64>().map_err(|_| error(format!("`{v}` is not a number"))))
                .collect::<Result<_, _>>()?;
            let (expected, what) = match name.trim() {
                "q" => (nq, "configuration coordinates"),
                "qd" => (nv, "degrees of freedom"),
                other => return Err(error(format!("`{other}` is neither q nor qd"))),
            };
            if values.len() != expected {
                return Err(error(format!("{} values, the model has {expected} {what}", values.len())));
            }
            let mut values = DVector::from_vec(values);
            if name.trim() == "q" {
                lagrange::configuration::normalize(loaded.model(), values.as_mut_slice());
                q = values;
            } else {
                qd = values;
            }
        } else {
            let pose = loaded.poses.iter().find(|(name, _)| name == spec.trim()).ok_or_else(|| {
                let names: Vec<&str> = loaded.poses.iter().map(|(n, _)| n.as_str()).collect();
                error(format!(
                    "no pose of that name; the model's poses are {}",
                    if names.is_empty() { "none".to_string() } else { names.join(", ") }
                ))
            })?;
            q = pose.1.clone();
        }
    }
    Ok(SimState::new(q, qd))
}

/// Brings the initial state onto the loop closures and couplings, saying so when it
/// moves it (an error names a closure that cannot close).
fn close_loops(sim: &mut Simulator, state: &mut SimState) -> Result<(), SimulateError> {
    if !sim.model().has_constraints() {
        return Ok(());
    }
    let open = sim.constraint_residual(state);
    let before = state.q.clone();
    let left = sim.project_state(state)?;
    let mut moved = DVector::zeros(sim.model().nv());
    lagrange::configuration::difference(sim.model(), before.as_slice(), state.q.as_slice(), moved.as_mut_slice());
    if open > 1e-9 {
        eprintln!(
            "note: the initial state left the loop closures or couplings open by {open:.3e}; projected onto them (q moved by {:.3e}, {left:.1e} left)",
            moved.amax()
        );
    }
    Ok(())
}

/// A few lines on stderr: where the robot ended and where its energy went.
fn summarize(sim: &Simulator, state: &SimState, trajectory: &Trajectory) {
    let q: Vec<String> = state.q.iter().map(|v| format!("{v:.4}")).collect();
    eprintln!(
        "{}: {:.3} s with {} (dt {} s), final q = [{}]",
        sim.model().name(),
        state.time,
        sim.integrator().name(),
        sim.dt(),
        q.join(", ")
    );
    let e = &state.energy;
    let first = trajectory.mechanical_energy.first().copied().unwrap_or(0.0);
    let last = trajectory.mechanical_energy.last().copied().unwrap_or(0.0);
    eprintln!(
        "energy: mechanical {:.6} → {:.6} J; electrical in {:.6} J, resistive {:.6} J, friction {:.6} J, actuator work {:.6} J, impacts {:.6} J",
        first, last, e.electrical, e.resistive, e.friction, e.actuator_work, e.impacts
    );
    if let Some(contacts) = &trajectory.contacts {
        let last = contacts.last().map_or(0, |c| c.count);
        let most = contacts.iter().map(|c| c.count).max().unwrap_or(0);
        let deepest = contacts.iter().map(|c| c.penetration).fold(0.0, f64::max);
        eprintln!(
            "contacts: {last} at the end, at most {most} at once; largest penetration {deepest:.3e} m; contact energy {:.6} J",
            e.contact
        );
    }
}

/// `KP,KD`: two finite numbers ≥ 0.
fn parse_gains(text: &str) -> Result<(f64, f64), String> {
    let numbers: Vec<f64> = text
        .split(',')
        .map(|v| v.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| format!("`{text}` is not two numbers KP,KD"))?;
    match numbers[..] {
        [kp, kd] if kp.is_finite() && kd.is_finite() && kp >= 0.0 && kd >= 0.0 => Ok((kp, kd)),
        _ => Err(format!("`{text}`: expected KP,KD, two finite numbers ≥ 0 [N m/rad, N m s/rad]")),
    }
}
