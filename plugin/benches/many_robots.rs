//! 1000 Puma 560s at the demos' 500 Hz with semi-implicit Euler, headless: how fast the
//! plugin steps them on one thread and on two, against the core simulator's own loop:
//! `cargo bench -p bevy_lagrange --no-default-features --bench many_robots`.
//!
//! One iteration is one simulated second: 500 fixed steps of 2 ms (one substep, zero
//! torque) of the 1000 robots falling from qz at rest, so that every variant integrates
//! the same motion. Its wall time is the wall time per simulated second, and its
//! inverse the real-time factor:
//!
//! - `core/1`: 1000 `Simulator`s sharing one `Arc<Model>`, stepped in a plain loop on
//!   one thread with `Simulator::step_with` in one `Workspace` (what the plugin does);
//! - `core/2`: the same split into two halves, one per thread (`std::thread::scope`):
//!   what two threads can give on this machine at best;
//! - `plugin/<pool>`: the plugin's `FixedUpdate` schedule (Prepare, Step, Writeback with
//!   forward kinematics and the 7000 link transforms) run directly in a `MinimalPlugins`
//!   app, with Bevy's task pools set up by `<pool>`:
//!   - `1-thread`: `TaskPoolOptions::with_num_threads(1)`;
//!   - `2-compute-threads`: `TaskPoolOptions::with_num_threads(2)` with the compute
//!     pool's `min_threads` at 2, so that the robots step on both cores.
//!
//! `TaskPoolOptions::with_num_threads(2)` alone (and `DefaultPlugins` on a 2-core
//! machine) is not timed: Bevy splits two threads into one IO, one async-compute and
//! one compute thread (each pool gets at least one), and `par_iter_mut` on a one-thread
//! compute pool runs serially, the `1-thread` path. The bench prints the compute pool
//! that setup gets.
//!
//! Bevy's task pools are process-wide and set once, so each pool setup runs in a child
//! process of this bench (the same binary, with `MANY_ROBOTS_POOL` set); the parent runs
//! the core variants and prints the summary: median wall time per simulated second of
//! every timed run, the real-time factors and the speed-ups of two threads over one.

use std::io::{BufRead, BufReader};
use std::process::{Command, Stdio};
use std::sync::Arc;
use std::time::{Duration, Instant};

use bevy::app::{TaskPoolOptions, TaskPoolThreadAssignmentPolicy};
use bevy::prelude::*;
use bevy::tasks::ComputeTaskPool;
use bevy::time::TimeUpdateStrategy;
use bevy_lagrange::{BuiltinRobot, JointState, LagrangePlugin, RobotSimulation};
use criterion::{BenchmarkId, Criterion, SamplingMode};
use lagrange::simulate::{Integrator, SimState, Simulator, Workspace};
use nalgebra::DVector;

const ROBOTS: usize = 1000;
/// 500 Hz.
const DT: Duration = Duration::from_millis(2);
/// One simulated second.
const STEPS: usize = 500;
const INTEGRATOR: Integrator = Integrator::SemiImplicitEuler;
/// The environment variable naming a child's pool setup.
const POOL_ENV: &str = "MANY_ROBOTS_POOL";
/// The child processes' pool setups, in order (`bevy-2-threads` only reports its pools).
const POOLS: [&str; 3] = ["1-thread", "bevy-2-threads", "2-compute-threads"];
/// How a child hands its result to the parent: `RESULT <variant> <median s> <runs>`.
const RESULT: &str = "RESULT";

fn task_pools(pool: &str) -> TaskPoolOptions {
    match pool {
        "1-thread" => TaskPoolOptions::with_num_threads(1),
        "bevy-2-threads" => TaskPoolOptions::with_num_threads(2),
        "2-compute-threads" => TaskPoolOptions {
            compute: TaskPoolThreadAssignmentPolicy { min_threads: 2, ..TaskPoolOptions::default().compute },
            ..TaskPoolOptions::with_num_threads(2)
        },
        _ => panic!("{POOL_ENV}={pool}: not one of {POOLS:?}"),
    }
}

fn app(pool: &str) -> App {
    let mut app = App::new();
    let pools = TaskPoolPlugin { task_pool_options: task_pools(pool) };
    app.add_plugins((
        MinimalPlugins.set(pools),
        AssetPlugin::default(),
        LagrangePlugin::new().with_integrator(INTEGRATOR),
    ));
    app.insert_resource(Time::<Fixed>::from_duration(DT));
    app.insert_resource(TimeUpdateStrategy::ManualDuration(DT));
    app.finish();
    app.cleanup();
    for i in 0..ROBOTS {
        app.world_mut().spawn((BuiltinRobot("puma560".into()), Transform::from_xyz(i as f32, 0.0, 0.0)));
    }
    while app.world_mut().query::<&RobotSimulation>().iter(app.world()).count() < ROBOTS {
        app.update();
    }
    app
}

/// Teleports every robot of `app` to `q0` at rest (applied in the next Prepare).
fn reset(app: &mut App, q0: &DVector<f64>) {
    let mut robots = app.world_mut().query::<&mut JointState>();
    for mut joints in robots.iter_mut(app.world_mut()) {
        joints.q.copy_from_slice(q0.as_slice());
        joints.qd.iter_mut().for_each(|v| *v = 0.0);
    }
}

/// Criterion's `iter_custom` body: `iters` runs on `subject`, each after `reset`, timed
/// without it; each run's wall time is also pushed onto `runs`.
fn timed<T>(
    iters: u64,
    subject: &mut T,
    runs: &mut Vec<Duration>,
    reset: impl Fn(&mut T),
    run: impl Fn(&mut T),
) -> Duration {
    let mut total = Duration::ZERO;
    for _ in 0..iters {
        reset(subject);
        let start = Instant::now();
        run(subject);
        let elapsed = start.elapsed();
        runs.push(elapsed);
        total += elapsed;
    }
    total
}

/// Quick: ten samples of one or a few runs each (a run is about a second).
fn criterion() -> Criterion {
    Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(8))
        .configure_from_args()
}

fn median(runs: &mut [Duration]) -> Duration {
    runs.sort();
    runs[runs.len() / 2]
}

/// The puma's qz and one core simulator's state after `STEPS` steps from it at rest.
fn reference() -> (DVector<f64>, SimState) {
    let puma = lagrange::robots::builtin("puma560").unwrap();
    let q0 = puma.default_pose().clone();
    let mut state = SimState::at_rest(q0.clone());
    let mut sim = Simulator::new(puma.model.clone(), INTEGRATOR, DT.as_secs_f64()).unwrap();
    for _ in 0..STEPS {
        sim.step(&mut state).unwrap();
    }
    (q0, state)
}

/// A child: the plugin with the task pools of `pool`. Prints its result line.
fn child(pool: &str) {
    if pool == "bevy-2-threads" {
        task_pools(pool).create_default_pools();
        let threads = ComputeTaskPool::get().thread_num();
        println!("plugin/{pool}: compute task pool of {threads} thread(s), not timed (serial below 2)");
        return;
    }
    let (q0, end) = reference();
    let mut app = app(pool);
    let threads = ComputeTaskPool::get().thread_num();
    println!("plugin/{pool}: compute task pool of {threads} thread(s)");
    let mut c = criterion();
    let mut group = c.benchmark_group("many_robots_1000_puma560_500_steps");
    group.sampling_mode(SamplingMode::Flat);
    let mut runs = Vec::new();
    group.bench_function(BenchmarkId::new("plugin", pool), |b| {
        b.iter_custom(|iters| {
            timed(
                iters,
                &mut app,
                &mut runs,
                |app| reset(app, &q0),
                |app| (0..STEPS).for_each(|_| app.world_mut().run_schedule(FixedUpdate)),
            )
        })
    });
    group.finish();
    if runs.is_empty() {
        return; // filtered out
    }
    // Every robot integrated the same second as the core's loop, bit for bit.
    let mut robots = app.world_mut().query::<&RobotSimulation>();
    for sim in robots.iter(app.world()) {
        assert!(sim.diverged().is_none(), "a robot diverged: {:?}", sim.diverged());
        assert_eq!(sim.state().q, end.q, "a robot's q after {STEPS} steps differs from the core's");
        assert_eq!(sim.state().qd, end.qd, "a robot's q̇ after {STEPS} steps differs from the core's");
    }
    let n = runs.len();
    println!("{RESULT} plugin/{pool} {} {n}", median(&mut runs).as_secs_f64());
}

/// The parent: the core variants, then one child per pool setup, then the summary.
fn parent() {
    let (q0, end) = reference();
    let puma = lagrange::robots::builtin("puma560").unwrap();
    let start = SimState::at_rest(q0);
    let model = Arc::new(puma.model.clone());
    let mut sims: Vec<(Simulator, SimState)> = (0..ROBOTS)
        .map(|_| (Simulator::new(model.clone(), INTEGRATOR, DT.as_secs_f64()).unwrap(), start.clone()))
        .collect();
    let step_all = |sims: &mut [(Simulator, SimState)]| {
        // One workspace per thread (made once per run: 60 kB, nothing next to a second
        // of stepping).
        let mut workspace = Workspace::new(&model);
        for _ in 0..STEPS {
            for (sim, state) in sims.iter_mut() {
                sim.step_with(state, &mut workspace).unwrap();
            }
        }
    };
    let reset = |sims: &mut Vec<(Simulator, SimState)>| sims.iter_mut().for_each(|(_, s)| s.clone_from(&start));
    let mut results: Vec<(String, f64, usize)> = Vec::new();
    let mut c = criterion();
    let mut group = c.benchmark_group("many_robots_1000_puma560_500_steps");
    group.sampling_mode(SamplingMode::Flat);
    for threads in [1, 2] {
        let mut runs = Vec::new();
        group.bench_function(BenchmarkId::new("core", threads), |b| {
            b.iter_custom(|iters| {
                timed(iters, &mut sims, &mut runs, reset, |sims| {
                    if threads == 1 {
                        step_all(sims);
                    } else {
                        let (a, b) = sims.split_at_mut(ROBOTS / 2);
                        std::thread::scope(|s| {
                            s.spawn(|| step_all(a));
                            step_all(b);
                        });
                    }
                })
            })
        });
        if !runs.is_empty() {
            assert!(sims.iter().all(|(_, s)| s.q == end.q && s.qd == end.qd));
            let n = runs.len();
            results.push((format!("core/{threads}"), median(&mut runs).as_secs_f64(), n));
        }
    }
    group.finish();
    drop(c);

    let exe = std::env::current_exe().expect("the bench's own path");
    for pool in POOLS {
        let mut child = Command::new(&exe)
            .args(std::env::args_os().skip(1))
            .env(POOL_ENV, pool)
            .stdout(Stdio::piped())
            .spawn()
            .expect("a child bench process");
        for line in BufReader::new(child.stdout.take().unwrap()).lines() {
            let line = line.unwrap();
            match line.strip_prefix(RESULT) {
                Some(result) => {
                    let fields: Vec<&str> = result.split_whitespace().collect();
                    results.push((fields[0].to_string(), fields[1].parse().unwrap(), fields[2].parse().unwrap()));
                }
                None => println!("{line}"),
            }
        }
        assert!(child.wait().unwrap().success(), "the child bench `{pool}` failed");
    }

    println!();
    println!(
        "{ROBOTS} Puma 560s, semi-implicit Euler, {} Hz: {STEPS} steps (one simulated second) per run",
        1.0 / DT.as_secs_f64()
    );
    println!("  {:28} {:>6} {:>22} {:>17}", "variant", "runs", "median wall time [s]", "real-time factor");
    for (name, wall, n) in &results {
        println!("  {name:28} {n:>6} {wall:>22.3} {:>16.2}×", 1.0 / wall);
    }
    let wall = |name: &str| results.iter().find(|r| r.0 == name).map(|r| r.1);
    for (what, one, two) in [("core", "core/1", "core/2"), ("plugin", "plugin/1-thread", "plugin/2-compute-threads")] {
        if let (Some(one), Some(two)) = (wall(one), wall(two)) {
            println!("  speed-up of 2 threads over 1, {what}: {:.2}×", one / two);
        }
    }
}

fn main() {
    match std::env::var(POOL_ENV) {
        Ok(pool) => child(&pool),
        Err(_) => {
            parent();
            criterion().final_summary();
        }
    }
}
