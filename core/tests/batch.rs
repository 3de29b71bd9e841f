//! The batch API against the sequential calls, bit for bit: `rnea_batch` and
//! `aba_batch` for several chunk counts and state counts (0, 1, counts the chunks do
//! not divide), `step_batch` for robots of different models and integrators (in the
//! chunks' workspaces or their own), its errors, and the size checks' messages.

mod common;

use common::*;
use lagrange::simulate::{Integrator, SimError, SimState, Simulator};
use lagrange::*;
use nalgebra::DVector;

const CHUNKS: [usize; 4] = [1, 2, 3, 7];
/// State counts: none, one, fewer than the chunks, not divisible by 2, 3 or 7.
const COUNTS: [usize; 6] = [0, 1, 2, 5, 10, 23];

/// The models checked: a random tree, a random floating tree (nq ≠ nv), the Puma 560.
fn models() -> Vec<Model> {
    vec![random_tree(11, 7), random_floating_tree(12, 5), robots::builtin("puma560").unwrap().model]
}

/// `n` random states `(q, v1, v2)` of `model` (`v1`, `v2` with `nv` entries).
type States = (Vec<DVector<f64>>, Vec<DVector<f64>>, Vec<DVector<f64>>);

fn states(model: &Model, n: usize, seed: u64) -> States {
    let mut r = rng(seed);
    let mut out: States = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..n {
        out.0.push(random_configuration(&mut r, model, 2.0));
        out.1.push(random_vector(&mut r, model.nv(), 2.0));
        out.2.push(random_vector(&mut r, model.nv(), 5.0));
    }
    out
}

fn assert_bits(got: &[DVector<f64>], want: &[DVector<f64>], what: &str) {
    assert_eq!(got.len(), want.len(), "{what}: counts differ");
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        let (g, w): (Vec<u64>, Vec<u64>) =
            (g.iter().map(|x| x.to_bits()).collect(), w.iter().map(|x| x.to_bits()).collect());
        assert_eq!(g, w, "{what}: state {i} differs");
    }
}

/// Every model, chunk count and state count: `batch(model, batch_data, q, v1, v2, out)`
/// against `single(model, data, q, v1, v2)` called state after state with one `Data`.
fn check(
    name: &str,
    batch: impl Fn(&Model, &mut BatchData, &[DVector<f64>], &[DVector<f64>], &[DVector<f64>], &mut [DVector<f64>]),
    single: impl Fn(&Model, &mut Data, &DVector<f64>, &DVector<f64>, &DVector<f64>) -> DVector<f64>,
) {
    for (m, model) in models().iter().enumerate() {
        let mut data = Data::new(model);
        for chunks in CHUNKS {
            let mut batch_data = BatchData::with_chunks(model, chunks);
            assert_eq!(batch_data.chunks(), chunks);
            for n in COUNTS {
                let (q, v1, v2) = states(model, n, 100 * m as u64 + n as u64);
                let want: Vec<_> = (0..n).map(|i| single(model, &mut data, &q[i], &v1[i], &v2[i])).collect();
                // Filled with NaN: every entry must be written.
                let mut got = vec![DVector::from_element(model.nv(), f64::NAN); n];
                batch(model, &mut batch_data, &q, &v1, &v2, &mut got);
                assert_bits(&got, &want, &format!("{name} on `{}`, {chunks} chunks, {n} states", model.name()));
            }
        }
    }
}

#[test]
fn rnea_batch_equals_rnea_bit_for_bit() {
    check("rnea_batch", rnea_batch, |model, data, q, qd, qdd| rnea(model, data, q, qd, qdd).clone());
}

#[test]
fn aba_batch_equals_aba_bit_for_bit() {
    check("aba_batch", aba_batch, |model, data, q, qd, tau| aba(model, data, q, qd, tau).clone());
}

#[test]
fn batch_data_sized_from_the_pool_in_use() {
    let model = robots::builtin("puma560").unwrap().model;
    let (q, qd, qdd) = states(&model, 37, 5);
    let mut data = Data::new(&model);
    let want: Vec<_> = (0..q.len()).map(|i| rnea(&model, &mut data, &q[i], &qd[i], &qdd[i]).clone()).collect();
    for threads in [1, 2, 4] {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        let mut batch = pool.install(|| BatchData::new(&model));
        assert_eq!(batch.chunks(), threads);
        let mut tau = vec![DVector::zeros(6); q.len()];
        pool.install(|| rnea_batch(&model, &mut batch, &q, &qd, &qdd, &mut tau));
        assert_bits(&tau, &want, &format!("rnea_batch in a pool of {threads} threads"));
        // The last chunk's Data holds the last state's wrenches.
        assert_eq!(batch.data().last().unwrap().tau, want[q.len() - 1]);
    }
}

/// `k` robots: Puma 560s and random trees, with each integrator.
fn robots_to_step(k: usize) -> (Vec<Simulator>, Vec<SimState>) {
    let puma = robots::builtin("puma560").unwrap();
    let tree = random_tree(21, 5);
    let integrators =
        [Integrator::SemiImplicitEuler, Integrator::Rk4, Integrator::DormandPrince { rtol: 1e-8, atol: 1e-10 }];
    let mut r = rng(9);
    (0..k)
        .map(|i| {
            let model = if i % 2 == 0 { puma.model.clone() } else { tree.clone() };
            let q = random_configuration(&mut r, &model, 1.0);
            let qd = random_vector(&mut r, model.nv(), 1.0);
            let sim = Simulator::new(model, integrators[i % 3], 2e-3).unwrap();
            (sim, SimState::new(q, qd))
        })
        .unzip()
}

/// The batch's model for [`robots_to_step`]: the Puma's (the random trees step in
/// their own buffers).
fn puma_batch(chunks: usize) -> BatchData {
    BatchData::with_chunks(&robots::builtin("puma560").unwrap().model, chunks)
}

#[test]
fn step_batch_equals_step_bit_for_bit() {
    for (k, chunks) in [(0, 1), (1, 2), (2, 1), (7, 3), (20, 2), (20, 7)] {
        let (mut sims, mut states) = robots_to_step(k);
        let (mut alone, mut alone_states) = robots_to_step(k);
        let mut batch = puma_batch(chunks);
        for _ in 0..5 {
            step_batch(&mut sims, &mut states, &mut batch).unwrap();
            for (sim, state) in alone.iter_mut().zip(&mut alone_states) {
                sim.step(state).unwrap();
            }
        }
        for (i, (got, want)) in states.iter().zip(&alone_states).enumerate() {
            let what = format!("robot {i} of {k} in {chunks} chunks");
            assert_bits(
                &[got.q.clone(), got.qd.clone(), got.current.clone()],
                &[want.q.clone(), want.qd.clone(), want.current.clone()],
                &what,
            );
            assert_eq!(got.time.to_bits(), want.time.to_bits());
            assert_eq!(got.step_size.to_bits(), want.step_size.to_bits());
            assert_eq!(got.energy, want.energy);
            let (sim, sim_alone) = (&sims[i], &alone[i]);
            assert_bits(
                &[sim.applied_torque().clone(), sim.friction_torque().clone(), sim.acceleration().clone()],
                &[
                    sim_alone.applied_torque().clone(),
                    sim_alone.friction_torque().clone(),
                    sim_alone.acceleration().clone(),
                ],
                &format!("{what}: the accessors"),
            );
        }
    }
}

#[test]
fn step_batch_names_the_first_failed_robot_and_steps_the_others() {
    let (mut sims, mut states) = robots_to_step(9);
    let (mut alone, mut alone_states) = robots_to_step(9);
    // Robots 3 and 6 have a velocity of the wrong size: refused, left as they are.
    for s in [&mut states, &mut alone_states] {
        s[3].qd = DVector::zeros(2);
        s[6].qd = DVector::zeros(3);
    }
    let before = states.clone();
    let err = step_batch(&mut sims, &mut states, &mut puma_batch(2)).unwrap_err();
    assert_eq!(err.robot, 3);
    assert_eq!(err.failed, 2);
    assert!(matches!(err.source, SimError::Size { what: _, got: 2, expected: _ }), "{:?}", err.source);
    assert!(err.to_string().starts_with("robot 3 of the batch (the first of 2 whose step failed): "), "{err}");
    for (i, (sim, state)) in alone.iter_mut().zip(&mut alone_states).enumerate() {
        assert_eq!(sim.step(state).is_err(), i == 3 || i == 6);
    }
    assert_eq!(states, alone_states);
    assert_eq!(states[3], before[3]);
    assert_eq!(states[6], before[6]);
}

#[test]
#[should_panic(expected = "qd has 2 states, q has 3")]
fn rnea_batch_panics_on_a_missing_state() {
    let model = robots::builtin("puma560").unwrap().model;
    let (q, qd, qdd) = states(&model, 3, 1);
    let mut tau = vec![DVector::zeros(6); 3];
    rnea_batch(&model, &mut BatchData::with_chunks(&model, 2), &q, &qd[..2], &qdd, &mut tau);
}

#[test]
#[should_panic(expected = "qdd_out has 4 states, q has 3")]
fn aba_batch_panics_on_an_output_of_the_wrong_length() {
    let model = robots::builtin("puma560").unwrap().model;
    let (q, qd, tau) = states(&model, 3, 1);
    let mut qdd = vec![DVector::zeros(6); 4];
    aba_batch(&model, &mut BatchData::with_chunks(&model, 2), &q, &qd, &tau, &mut qdd);
}

#[test]
#[should_panic(expected = "tau[1] has 5 entries, model `puma560` has 6 degrees of freedom")]
fn aba_batch_panics_on_a_vector_of_the_wrong_size() {
    let model = robots::builtin("puma560").unwrap().model;
    let (q, qd, mut tau) = states(&model, 3, 1);
    tau[1] = DVector::zeros(5);
    let mut qdd = vec![DVector::zeros(6); 3];
    aba_batch(&model, &mut BatchData::with_chunks(&model, 2), &q, &qd, &tau, &mut qdd);
}

#[test]
#[should_panic(expected = "q[2] has 6 entries, model `random_12_5` has")]
fn rnea_batch_panics_on_a_configuration_of_the_wrong_size() {
    let model = random_floating_tree(12, 5);
    let (mut q, qd, qdd) = states(&model, 3, 1);
    q[2] = DVector::zeros(6);
    let mut tau = vec![DVector::zeros(model.nv()); 3];
    rnea_batch(&model, &mut BatchData::with_chunks(&model, 3), &q, &qd, &qdd, &mut tau);
}

#[test]
#[should_panic(expected = "the BatchData was made for a model with")]
fn rnea_batch_panics_on_another_model() {
    let model = robots::builtin("puma560").unwrap().model;
    let other = random_tree(3, 4);
    let (q, qd, qdd) = states(&model, 3, 1);
    let mut tau = vec![DVector::zeros(6); 3];
    rnea_batch(&model, &mut BatchData::with_chunks(&other, 2), &q, &qd, &qdd, &mut tau);
}

#[test]
#[should_panic(expected = "a batch needs at least one chunk")]
fn batch_data_needs_a_chunk() {
    BatchData::with_chunks(&random_tree(3, 4), 0);
}

#[test]
#[should_panic(expected = "states has 2 entries, simulators has 3")]
fn step_batch_panics_on_a_missing_state() {
    let (mut sims, mut states) = robots_to_step(3);
    step_batch(&mut sims, &mut states[..2], &mut puma_batch(1)).ok();
}
