//! How the batch API scales with threads: `rnea_batch` and `aba_batch` over 4096 random
//! states of the Puma 560 and the UR5, and one 2 ms semi-implicit Euler step of 1000
//! Puma 560s (`step_batch`; also of 30, a working set 33 times smaller), each in rayon
//! pools of 1 and 2 threads (one chunk per thread; the state batches also with 2 threads
//! and 16 chunks, ids `2x16`): `cargo bench -p lagrange_tests --bench batch_scaling`.

use std::path::PathBuf;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use lagrange::simulate::{Integrator, SimState, Simulator};
use lagrange::{BatchData, Model, aba_batch, rnea_batch, step_batch};
use lagrange_cad::urdf::{self, UrdfOptions};
use nalgebra::DVector;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::{ThreadPool, ThreadPoolBuilder};

const STATES: usize = 4096;
/// The robots of the many-robot step: 1000, and 30 (a working set 33 times smaller).
const ROBOTS: [usize; 2] = [1000, 30];
const THREADS: [usize; 2] = [1, 2];

fn pool(threads: usize) -> ThreadPool {
    ThreadPoolBuilder::new().num_threads(threads).build().expect("a rayon pool")
}

fn random(rng: &mut ChaCha8Rng, n: usize, scale: f64) -> DVector<f64> {
    DVector::from_fn(n, |_, _| rng.random_range(-scale..scale))
}

fn bench_states(c: &mut Criterion, name: &str, model: &Model) {
    let n = model.nv();
    assert_eq!(model.nq(), n, "one degree of freedom per joint");
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let q: Vec<_> = (0..STATES).map(|_| random(&mut rng, n, std::f64::consts::PI)).collect();
    let qd: Vec<_> = (0..STATES).map(|_| random(&mut rng, n, 2.0)).collect();
    let qdd: Vec<_> = (0..STATES).map(|_| random(&mut rng, n, 5.0)).collect();
    let mut out = vec![DVector::zeros(n); STATES];
    let mut group = c.benchmark_group(format!("batch/{name}"));
    group.throughput(Throughput::Elements(STATES as u64));
    // One chunk per thread, and two threads with 16 chunks (rayon can then move work
    // off a thread the OS has descheduled).
    for (threads, chunks) in THREADS.map(|t| (t, t)).into_iter().chain([(2, 16)]) {
        let pool = pool(threads);
        let mut batch = BatchData::with_chunks(model, chunks);
        let id = if threads == chunks { format!("{threads}") } else { format!("{threads}x{chunks}") };
        group.bench_function(BenchmarkId::new("rnea", &id), |b| {
            b.iter(|| pool.install(|| rnea_batch(model, &mut batch, &q, &qd, &qdd, &mut out)))
        });
        group.bench_function(BenchmarkId::new("aba", &id), |b| {
            b.iter(|| pool.install(|| aba_batch(model, &mut batch, &q, &qd, &qdd, &mut out)))
        });
    }
    group.finish();
}

fn bench_robots(c: &mut Criterion, robots: usize) {
    let puma = lagrange::robots::builtin("puma560").unwrap();
    let qn = puma.pose("qn").unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let start: Vec<_> =
        (0..robots).map(|_| SimState::new(qn + random(&mut rng, 6, 0.5), random(&mut rng, 6, 1.0))).collect();
    let mut sims: Vec<_> =
        (0..robots).map(|_| Simulator::new(puma.model.clone(), Integrator::SemiImplicitEuler, 2e-3).unwrap()).collect();
    let mut states = start.clone();
    let mut group = c.benchmark_group(format!("batch/puma560 x{robots}"));
    group.throughput(Throughput::Elements(robots as u64));
    for threads in THREADS {
        let pool = pool(threads);
        let mut batch = pool.install(|| BatchData::new(&puma.model));
        group.bench_function(BenchmarkId::new("step euler 2 ms", threads), |b| {
            b.iter(|| {
                // Back to the start after each simulated second.
                if states[0].time > 1.0 {
                    for (s, s0) in states.iter_mut().zip(&start) {
                        s.clone_from(s0);
                    }
                }
                pool.install(|| step_batch(&mut sims, &mut states, &mut batch)).unwrap();
            })
        });
    }
    group.finish();
}

fn batch_scaling(c: &mut Criterion) {
    let puma = lagrange::robots::builtin("puma560").unwrap().model;
    bench_states(c, "puma560", &puma);
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../assets/ur5/ur5_robot.urdf");
    let ur5 = urdf::load(&path, &UrdfOptions::default()).unwrap().model;
    bench_states(c, "ur5", &ur5);
    for robots in ROBOTS {
        bench_robots(c, robots);
    }
}

criterion_group!(benches, batch_scaling);
criterion_main!(benches);
