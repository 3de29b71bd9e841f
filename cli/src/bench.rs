//! `lagrange bench`: nanoseconds per call of the hot algorithms and of one simulation
//! step per integrator, over seeded random states within the joint limits.
//!
//! Each figure is the median of `--batches` timed batches after one untimed warm-up
//! batch; a batch makes `--rounds` passes over the `--states` states, one call per
//! state. The algorithms' batches are taken in turn (one batch of each, then the next),
//! so that every figure samples the whole run; the steps follow, one integrator after
//! the other. With `--against LIB` another implementation's batches (see
//! [`crate::bench_against`]) alternate with ours, each right after ours of the same
//! algorithm, and each algorithm's ratio is the median of the batches' ratios;
//! `tests/benches/compare_pinocchio.sh` times Pinocchio's C++ so.

use std::collections::BTreeMap;
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::Args;
use lagrange::kinematics::default_frame;
use lagrange::simulate::{SimError, SimState};
use lagrange::{Data, Expressed};
use serde::Serialize;

use crate::bench_against::{ALGORITHMS, Against, AgainstError};
use crate::bench_states::{self, States};
use crate::friction_args::FrictionArgs;
use crate::simulate::{self, IntegratorName};
use crate::source::{self, LoadArgs};

/// \[s\] the simulation step timed for each integrator (`simulate`'s default).
const STEP_DT: f64 = 1e-3;

/// Options of `lagrange bench`.
#[derive(Args, Debug)]
pub struct BenchArgs {
    /// Print the figures as JSON on stdout instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Timed batches; each figure is their median.
    #[arg(long, default_value_t = 9, value_parser = clap::value_parser!(u32).range(1..))]
    pub batches: u32,
    /// Random states (within the joint limits) each batch goes through.
    #[arg(long, default_value_t = 256, value_parser = clap::value_parser!(u32).range(1..))]
    pub states: u32,
    /// Passes over the states per batch.
    #[arg(long, default_value_t = 20, value_parser = clap::value_parser!(u32).range(1..))]
    pub rounds: u32,
    /// Seed of the random states (ChaCha8).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// A shared library timing another implementation (the C interface of
    /// `cli/src/bench_against.rs`; `tests/benches/compare_pinocchio.sh` builds one for
    /// Pinocchio): its batches alternate with ours in this process.
    #[arg(long, value_name = "LIB", requires = "against_model")]
    pub against: Option<PathBuf>,
    /// The model `--against`'s library loads (in its own format), the same robot.
    #[arg(long, value_name = "FILE", requires = "against")]
    pub against_model: Option<PathBuf>,
    #[command(flatten)]
    pub friction: FrictionArgs,
}

/// What went wrong in `bench`.
#[derive(Debug, thiserror::Error)]
pub enum BenchError {
    /// The model did not load.
    #[error(transparent)]
    Source(#[from] source::SourceError),
    /// The robot has no moving joint.
    #[error("robot `{name}` has no moving joint: there is nothing to time (`lagrange inspect` shows its links)")]
    NothingToMove {
        /// The robot's name.
        name: String,
    },
    /// The simulator refused the model or a state.
    #[error(transparent)]
    Sim(#[from] SimError),
    /// The `--against` library failed.
    #[error(transparent)]
    Against(#[from] AgainstError),
    /// Writing the JSON failed.
    #[error("cannot write the output: {0}")]
    Output(#[from] serde_json::Error),
}

/// The figures, as `--json` prints them: median nanoseconds per call.
#[derive(Serialize)]
struct Report {
    model: String,
    nq: usize,
    nv: usize,
    /// The frame of `jacobian_ns` (world axes, about the frame's origin).
    frame: String,
    /// Whether the binary was built without optimisations (figures meaningless).
    debug_build: bool,
    batches: u32,
    states: u32,
    rounds: u32,
    /// Calls per batch: `states × rounds`.
    calls_per_batch: u64,
    seed: u64,
    /// \[s\] the simulation step.
    step_dt: f64,
    rnea_ns: f64,
    crba_ns: f64,
    aba_ns: f64,
    bias_ns: f64,
    coriolis_ns: f64,
    jacobian_ns: f64,
    step_euler_ns: f64,
    step_rk4_ns: f64,
    step_dopri5_ns: f64,
    /// The `--against` library's figures, when one was given.
    #[serde(skip_serializing_if = "Option::is_none")]
    against: Option<AgainstReport>,
}

/// The `--against` library's figures and the ratios to ours.
#[derive(Serialize)]
struct AgainstReport {
    /// The library's name for itself.
    name: String,
    library: PathBuf,
    model: PathBuf,
    /// \[ns\] per call, median over the batches: `rnea_ns` … `jacobian_ns`, `crba_upper_ns`.
    #[serde(flatten)]
    ns: BTreeMap<String, f64>,
    /// Per algorithm (`rnea` … `jacobian`): ours / theirs, batch by batch.
    ratios: BTreeMap<String, Ratios>,
}

/// The ratios ours / theirs of the batches taken one after the other.
#[derive(Serialize)]
struct Ratios {
    median: f64,
    low: f64,
    high: f64,
}

/// Runs `lagrange bench`.
pub fn run(model_path: &Path, args: &BenchArgs, load: &LoadArgs) -> Result<(), BenchError> {
    if cfg!(debug_assertions) {
        eprintln!(
            "warning: this `lagrange` is a debug build; its timings say nothing (build with `cargo build --release`)"
        );
    }
    // As `eval` loads it: coupled joints are independent unless asked (Pinocchio's contract).
    let load = LoadArgs { mimic: Some(load.mimic.unwrap_or(source::Mimic::Independent)), ..load.clone() };
    let loaded = source::load(model_path, &load)?;
    for warning in loaded.warnings() {
        eprintln!("warning: {warning}");
    }
    let model = args.friction.apply(loaded.model());
    if model.nv() == 0 {
        return Err(BenchError::NothingToMove { name: loaded.name.clone() });
    }
    let states = bench_states::draw(&model, args.states as usize, args.seed);
    let timer = Timer { batches: args.batches, rounds: args.rounds, states: states.len() };
    let frame = default_frame(&model);
    let frame_name = &model.frames()[frame].name;
    let mut against = match (&args.against, &args.against_model) {
        (Some(library), Some(their_model)) => {
            Some(Against::open(library, their_model, frame_name, args.states, args.seed, model.nv())?)
        }
        _ => None,
    };
    let mut data = Data::new(&model);
    let d = &mut data;
    let m = &model;
    let s = &states;
    // One batch of our algorithm `k` (the order of the figures below); each arm its own
    // closure, so every batch loop calls its algorithm directly.
    let mut ours = |k: usize| match k {
        0 => timer.batch_ns(|i| black_box(lagrange::rnea(m, d, &s.q[i], &s.qd[i], &s.qdd[i])[0])),
        1 => timer.batch_ns(|i| black_box(lagrange::crba(m, d, &s.q[i])[(0, 0)])),
        2 => timer.batch_ns(|i| black_box(lagrange::aba(m, d, &s.q[i], &s.qd[i], &s.tau[i])[0])),
        3 => timer.batch_ns(|i| black_box(lagrange::bias(m, d, &s.q[i], &s.qd[i])[0])),
        4 => timer.batch_ns(|i| black_box(lagrange::coriolis_matrix(m, d, &s.q[i], &s.qd[i])[(0, 0)])),
        _ => timer.batch_ns(|i| {
            lagrange::frame_jacobian(m, d, &s.q[i], frame, Expressed::World);
            black_box(d.jacobian[(0, 0)])
        }),
    };
    const OURS: usize = 6;
    // Ours and theirs alternate, algorithm by algorithm (theirs after ours), then theirs
    // alone for the algorithms we do not time.
    let mut times = match &mut against {
        None => timer.round_robin(OURS, ours),
        Some(theirs) => timer.round_robin(OURS + ALGORITHMS.len(), |k| match k {
            k if k < 2 * OURS && k % 2 == 0 => ours(k / 2),
            k if k < 2 * OURS => theirs.batch_ns(k / 2, args.rounds),
            k => theirs.batch_ns(k - OURS, args.rounds),
        }),
    };
    // Ours k at 2k and theirs at 2k + 1, theirs alone after them.
    let (our_times, their_times) = match &against {
        None => (times, Vec::new()),
        Some(_) => {
            let alone = times.split_off(2 * OURS);
            let (ours, theirs): (Vec<_>, Vec<_>) = times.into_iter().enumerate().partition(|(k, _)| k % 2 == 0);
            (ours.into_iter().map(|(_, t)| t).collect(), theirs.into_iter().map(|(_, t)| t).chain(alone).collect())
        }
    };
    let against = against.map(|theirs| against_report(theirs.name.clone(), args, &our_times, &their_times));
    let [rnea_ns, crba_ns, aba_ns, bias_ns, coriolis_ns, jacobian_ns] =
        std::array::from_fn(|k| median(our_times[k].clone()));
    let [step_euler_ns, step_rk4_ns, step_dopri5_ns] =
        [IntegratorName::Euler, IntegratorName::Rk4, IntegratorName::Dopri5]
            .map(|name| time_step(&loaded, args, name, &states, &timer));
    let report = Report {
        model: loaded.name.clone(),
        nq: model.nq(),
        nv: model.nv(),
        frame: frame_name.clone(),
        debug_build: cfg!(debug_assertions),
        batches: args.batches,
        states: args.states,
        rounds: args.rounds,
        calls_per_batch: u64::from(args.states) * u64::from(args.rounds),
        seed: args.seed,
        step_dt: STEP_DT,
        rnea_ns,
        crba_ns,
        aba_ns,
        bias_ns,
        coriolis_ns,
        jacobian_ns,
        step_euler_ns: step_euler_ns?,
        step_rk4_ns: step_rk4_ns?,
        step_dopri5_ns: step_dopri5_ns?,
        against,
    };
    if args.json {
        crate::eval::write_json(&report, false)?;
    } else {
        print_table(&report);
    }
    Ok(())
}

/// Median ns of one `simulate`-built step with integrator `name` (zero torque commands),
/// each call starting from state `i` at rest time 0; dopri5 carries its step size
/// over from the previous call, as a running simulation does.
fn time_step(
    loaded: &lagrange_cad::Description,
    args: &BenchArgs,
    name: IntegratorName,
    states: &States,
    timer: &Timer,
) -> Result<f64, BenchError> {
    let integrator = name.integrator(simulate::DEFAULT_RTOL, simulate::DEFAULT_ATOL);
    // The friction switches were applied to the loaded model; `simulator` applies them again
    // (idempotent) and drops the source's friction with --no-friction.
    let mut sim = simulate::simulator(loaded.model(), &args.friction, false, integrator, STEP_DT)?;
    let mut work = SimState::new(states.q[0].clone(), states.qd[0].clone());
    // One untimed step per state first: a state the simulator refuses is an error, not a panic.
    for i in 0..states.len() {
        reset(&mut work, states, i);
        sim.step(&mut work)?;
    }
    Ok(timer.median_ns(|i| {
        reset(&mut work, states, i);
        // Checked above for every state; a failure here would only skew the figure.
        let _ = black_box(sim.step(&mut work));
    }))
}

/// `work` at state `i`: time 0, no current, an empty ledger, allocation-free.
fn reset(work: &mut SimState, states: &States, i: usize) {
    work.time = 0.0;
    work.q.copy_from(&states.q[i]);
    work.qd.copy_from(&states.qd[i]);
    work.current.fill(0.0);
    work.energy = Default::default();
}

/// The batch setup: `batches` timed batches of `rounds` passes over `states` states.
struct Timer {
    batches: u32,
    rounds: u32,
    states: usize,
}

impl Timer {
    /// \[ns\] the time per call of `call(i)` (i the state) in one batch.
    fn batch_ns<T>(&self, mut call: impl FnMut(usize) -> T) -> f64 {
        let start = Instant::now();
        for _ in 0..self.rounds {
            for i in 0..self.states {
                black_box(call(black_box(i)));
            }
        }
        start.elapsed().as_secs_f64() * 1e9 / (f64::from(self.rounds) * self.states as f64)
    }

    /// \[ns\] the median time per call of `call(i)` over the timed batches, after one
    /// untimed warm-up batch.
    fn median_ns<T>(&self, mut call: impl FnMut(usize) -> T) -> f64 {
        self.batch_ns(&mut call);
        median((0..self.batches).map(|_| self.batch_ns(&mut call)).collect())
    }

    /// \[ns\] per call in every timed batch of each of `n` timed things, the batches
    /// taken in turn (one of each, then the next of each, after one untimed round), so
    /// that each figure samples the whole run and a moment when the machine is slower
    /// weighs on every figure alike. `batch_of(k)` times one batch of thing `k`.
    fn round_robin(&self, n: usize, mut batch_of: impl FnMut(usize) -> f64) -> Vec<Vec<f64>> {
        (0..n).for_each(|k| {
            batch_of(k);
        });
        let mut times = vec![Vec::with_capacity(self.batches as usize); n];
        for _ in 0..self.batches {
            for (k, t) in times.iter_mut().enumerate() {
                t.push(batch_of(k));
            }
        }
        times
    }
}

/// The `--against` figures: `theirs[k]` the library's batch times of [`ALGORITHMS`]`[k]`,
/// `ours[k]` ours (taken just before theirs) of the first ones.
fn against_report(name: String, args: &BenchArgs, ours: &[Vec<f64>], theirs: &[Vec<f64>]) -> AgainstReport {
    let ns = ALGORITHMS.iter().zip(theirs).map(|(a, t)| (format!("{a}_ns"), median(t.clone()))).collect();
    let ratios = ALGORITHMS
        .iter()
        .zip(ours.iter().zip(theirs))
        .map(|(a, (o, t))| {
            let r: Vec<f64> = o.iter().zip(t).map(|(o, t)| o / t).collect();
            let (low, high) = r.iter().fold((f64::INFINITY, 0.0_f64), |(l, h), &x| (l.min(x), h.max(x)));
            (a.to_string(), Ratios { median: median(r), low, high })
        })
        .collect();
    AgainstReport {
        name,
        library: args.against.clone().unwrap_or_default(),
        model: args.against_model.clone().unwrap_or_default(),
        ns,
        ratios,
    }
}

/// The median of `times` (the upper one of an even count).
fn median(mut times: Vec<f64>) -> f64 {
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

fn print_table(r: &Report) {
    println!(
        "{} (nq {}, nv {}): median ns per call of {} batches of {} passes over {} random states (seed {})",
        r.model, r.nq, r.nv, r.batches, r.rounds, r.states, r.seed
    );
    let jacobian = format!("frame_jacobian ({})", r.frame);
    let euler = format!("step euler (dt {} s)", r.step_dt);
    let rows = [
        ("rnea", r.rnea_ns),
        ("crba", r.crba_ns),
        ("aba", r.aba_ns),
        ("bias", r.bias_ns),
        ("coriolis_matrix", r.coriolis_ns),
        (jacobian.as_str(), r.jacobian_ns),
        (euler.as_str(), r.step_euler_ns),
        ("step rk4", r.step_rk4_ns),
        ("step dopri5", r.step_dopri5_ns),
    ];
    for (name, ns) in rows {
        println!("  {name:<40} {ns:>12.0} ns");
    }
    if let Some(a) = &r.against {
        println!(
            "{} in the same process, its batches after ours: ns per call, ours / theirs (the median of the batches' ratios, lowest–highest)",
            a.name
        );
        for (name, ns) in ALGORITHMS.iter().map(|k| (k, a.ns[&format!("{k}_ns")])) {
            match a.ratios.get(*name) {
                Some(q) => println!("  {name:<40} {ns:>12.0} ns {:>8.2} ({:.2}–{:.2})", q.median, q.low, q.high),
                None => println!("  {name:<40} {ns:>12.0} ns"),
            }
        }
    }
}
