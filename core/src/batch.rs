//! Many states or many robots at once, over all cores ([rayon]).
//!
//! - **Many states of one robot**: [`rnea_batch`] and [`aba_batch`] evaluate [`crate::rnea`]
//!   and [`crate::aba`] at every state of a slice. A [`BatchData`] holds one [`Data`] per
//!   chunk; the states are cut into as many contiguous runs of nearly equal length (they
//!   differ by at most one state), and each run is evaluated in order, in one rayon task,
//!   with its chunk's `Data`. Nothing is allocated after [`BatchData::new`] (but for
//!   rayon's queue of jobs, which a call from outside the pool grows now and then).
//! - **Many robots**: [`step_batch`] advances every (simulator, state) pair by one
//!   [`Simulator::step`], the robots cut into one contiguous run per chunk, each run in
//!   one rayon task stepping in its chunk's [`Workspace`] ([`Simulator::step_with`]):
//!   a crowd's step buffers stay in the threads' caches. The robots may be different
//!   models and integrators; those of another shape than the batch's model step in
//!   their own buffers.
//!
//! The results are those of the sequential calls, bit for bit: each state or robot is
//! computed by the same code on its own buffers, whatever the chunk count or the
//! number of threads. The work runs in the current rayon pool: the global one (one
//! thread per core unless `RAYON_NUM_THREADS` says otherwise), or the pool whose
//! [`rayon::ThreadPool::install`] the call is made in.
//!
//! ```
//! use lagrange::{BatchData, aba_batch, rnea_batch};
//! use nalgebra::DVector;
//!
//! let model = lagrange::robots::builtin("puma560").unwrap().model;
//! let n = 100;
//! let q: Vec<_> = (0..n).map(|k| DVector::from_element(6, 0.01 * k as f64)).collect();
//! let qd = vec![DVector::from_element(6, 0.5); n];
//! let qdd = vec![DVector::from_element(6, 1.0); n];
//! let mut batch = BatchData::new(&model); // one chunk per thread of the current pool
//! let mut tau = vec![DVector::zeros(6); n];
//! rnea_batch(&model, &mut batch, &q, &qd, &qdd, &mut tau);
//! let mut qdd_back = vec![DVector::zeros(6); n];
//! aba_batch(&model, &mut batch, &q, &qd, &tau, &mut qdd_back);
//! assert!((&qdd_back[7] - &qdd[7]).amax() < 1e-9);
//! ```

use nalgebra::DVector;
use rayon::prelude::*;
use thiserror::Error;

use crate::algorithms::{aba, rnea};
use crate::data::Data;
use crate::model::Model;
use crate::simulate::{SimError, SimState, Simulator, Workspace};

/// Working memory for evaluating one [`Model`] at many states, or stepping many of its
/// robots, in parallel: one [`Workspace`] (with its [`Data`]) per chunk, sized once, so
/// that [`rnea_batch`], [`aba_batch`] and [`step_batch`] allocate nothing.
///
/// More chunks than threads let rayon balance the load when other work shares the
/// cores; fewer chunks than threads leave threads idle.
#[derive(Clone, Debug)]
pub struct BatchData {
    /// One per chunk.
    workspaces: Vec<Workspace>,
    /// The sizes of the model the buffers were made for.
    n_bodies: usize,
    nv: usize,
}

impl BatchData {
    /// Working memory for `model` with one chunk per thread of the current rayon pool
    /// ([`rayon::current_num_threads`]; call it inside [`rayon::ThreadPool::install`]
    /// to size it for that pool).
    pub fn new(model: &Model) -> Self {
        Self::with_chunks(model, rayon::current_num_threads())
    }

    /// Working memory for `model` with `chunks` chunks (at most `chunks` tasks run at
    /// once).
    ///
    /// # Panics
    /// When `chunks` is 0.
    pub fn with_chunks(model: &Model, chunks: usize) -> Self {
        assert!(chunks > 0, "a batch needs at least one chunk");
        Self { workspaces: vec![Workspace::new(model); chunks], n_bodies: model.n_bodies(), nv: model.nv() }
    }

    /// The number of chunks.
    pub fn chunks(&self) -> usize {
        self.workspaces.len()
    }

    /// The chunks' working memory: after a batch, chunk `c`'s [`Data`] holds what the
    /// algorithm left for the last state of its run (states are split as the module
    /// documentation says; a chunk with no state, when there are fewer states than
    /// chunks, keeps what it held).
    pub fn data(&self) -> impl ExactSizeIterator<Item = &Data> {
        self.workspaces.iter().map(|w| &w.work.scratch.data)
    }

    /// Panics with a clear message when `model` is not the size these buffers were made for.
    fn check(&self, model: &Model) {
        assert!(
            self.n_bodies == model.n_bodies() && self.nv == model.nv(),
            "the BatchData was made for a model with {} bodies and {} degrees of freedom; model `{}` has {} and {}",
            self.n_bodies,
            self.nv,
            model.name(),
            model.n_bodies(),
            model.nv()
        );
    }
}

/// Joint torques τ = D(q) q̈ + C(q, q̇) q̇ + φ(q) ([N m or N], as [`crate::rnea`]) at every
/// state `(q[i], qd[i], qdd[i])` ([rad or m], [rad/s or m/s], [rad/s² or m/s²]),
/// written to `tau_out[i]`, in parallel over `batch`'s chunks. Bit for bit the
/// result of [`crate::rnea`] called state after state.
///
/// # Panics
/// Before any work, with a message naming the slice (and the state): when `qd`, `qdd`
/// or `tau_out` has not as many entries as `q`, when a `q[i]` has not `nq` entries or
/// a `qd[i]`, `qdd[i]` or `tau_out[i]` not `nv`, or when `batch` was made for a model
/// of another size.
pub fn rnea_batch(
    model: &Model,
    batch: &mut BatchData,
    q: &[DVector<f64>],
    qd: &[DVector<f64>],
    qdd: &[DVector<f64>],
    tau_out: &mut [DVector<f64>],
) {
    batch.check(model);
    states(model, q, &[("qd", qd), ("qdd", qdd)], ("tau_out", tau_out));
    split(&mut batch.workspaces, tau_out, 0, &|w, i, tau| {
        tau.copy_from(rnea(model, &mut w.work.scratch.data, &q[i], &qd[i], &qdd[i]))
    });
}

/// Joint accelerations q̈ = D⁻¹(τ − C q̇ − φ) ([rad/s² or m/s²], as [`crate::aba`]) produced
/// by torques `tau[i]` ([N m or N]) at `(q[i], qd[i])` ([rad or m], [rad/s or m/s]),
/// written to `qdd_out[i]`, in parallel over `batch`'s chunks. Bit for bit the result
/// of [`crate::aba`] called state after state.
///
/// # Panics
/// Before any work, with a message naming the slice (and the state): when `qd`, `tau`
/// or `qdd_out` has not as many entries as `q`, when a `q[i]` has not `nq` entries or
/// a `qd[i]`, `tau[i]` or `qdd_out[i]` not `nv`, or when `batch` was made for a model
/// of another size.
pub fn aba_batch(
    model: &Model,
    batch: &mut BatchData,
    q: &[DVector<f64>],
    qd: &[DVector<f64>],
    tau: &[DVector<f64>],
    qdd_out: &mut [DVector<f64>],
) {
    batch.check(model);
    states(model, q, &[("qd", qd), ("tau", tau)], ("qdd_out", qdd_out));
    split(&mut batch.workspaces, qdd_out, 0, &|w, i, qdd| {
        qdd.copy_from(aba(model, &mut w.work.scratch.data, &q[i], &qd[i], &tau[i]))
    });
}

/// The size checks of a batch: every slice as long as `q`, every vector of the right length.
fn states(model: &Model, q: &[DVector<f64>], joint: &[(&str, &[DVector<f64>])], out: (&str, &[DVector<f64>])) {
    let n = q.len();
    for &(what, v) in joint.iter().chain([&out]) {
        assert_eq!(v.len(), n, "{what} has {} states, q has {n}", v.len());
    }
    for (i, q) in q.iter().enumerate() {
        assert_eq!(
            q.len(),
            model.nq(),
            "q[{i}] has {} entries, model `{}` has {} configuration coordinates",
            q.len(),
            model.name(),
            model.nq()
        );
    }
    for &(what, v) in joint.iter().chain([&out]) {
        for (i, v) in v.iter().enumerate() {
            assert_eq!(
                v.len(),
                model.nv(),
                "{what}[{i}] has {} entries, model `{}` has {} degrees of freedom",
                v.len(),
                model.name(),
                model.nv()
            );
        }
    }
}

/// Runs `f(workspace, i, &mut out[i - first])` for every entry of `out` (state `i` of
/// the batch is `first + ` its index in `out`), the entries cut into one contiguous run
/// per workspace, of lengths proportional to the number of workspaces on each side of
/// every cut (so runs differ by at most one entry); the halves run as a [`rayon::join`].
fn split<O: Send>(
    workspaces: &mut [Workspace],
    out: &mut [O],
    first: usize,
    f: &(impl Fn(&mut Workspace, usize, &mut O) + Sync),
) {
    if out.is_empty() {
        return;
    }
    if let [workspace] = workspaces {
        for (k, o) in out.iter_mut().enumerate() {
            f(workspace, first + k, o);
        }
        return;
    }
    let half = workspaces.len() / 2;
    let at = out.len() * half / workspaces.len();
    let (left, right) = workspaces.split_at_mut(half);
    let (out_left, out_right) = out.split_at_mut(at);
    rayon::join(|| split(left, out_left, first, f), || split(right, out_right, first + at, f));
}

/// The failure of a [`step_batch`]: the first robot (lowest index) whose step failed,
/// and how many failed.
#[derive(Debug, Error, Clone, PartialEq)]
#[error("robot {robot} of the batch (the first of {failed} whose step failed): {source}")]
pub struct BatchStepError {
    /// The index of the robot in the batch.
    pub robot: usize,
    /// How many robots' steps failed (at least 1).
    pub failed: usize,
    /// Why that robot's step failed.
    #[source]
    pub source: SimError,
}

/// Advances every robot `states[i]` by one output step of `simulators[i]`
/// ([`Simulator::step`]: its integrator and step dt \[s\]), the robots in parallel: cut
/// into contiguous runs, one per chunk of `batch` (of at most ⌈n / chunks⌉ robots), each
/// run stepped in order in its chunk's [`Workspace`] ([`Simulator::step_with`]; a robot
/// whose model has another shape than `batch`'s steps in its own buffers).
///
/// Every robot is stepped, whether or not others fail; each ends bit for bit as
/// `simulators[i].step(&mut states[i])` leaves it (a robot whose step fails too: its
/// state untouched when the state was refused, NaN entries when it diverged), and the
/// simulators' accessors read what they would. The error, if any, names the failed
/// robot of lowest index and counts the failures; check the others' states (or step
/// them alone) to find them all. Allocates nothing beyond what the steps do.
///
/// # Panics
/// When `states` and `simulators` differ in length.
pub fn step_batch(
    simulators: &mut [Simulator],
    states: &mut [SimState],
    batch: &mut BatchData,
) -> Result<(), BatchStepError> {
    assert_eq!(
        states.len(),
        simulators.len(),
        "states has {} entries, simulators has {}",
        states.len(),
        simulators.len()
    );
    let run = simulators.len().div_ceil(batch.chunks()).max(1);
    simulators
        .par_chunks_mut(run)
        .zip(states.par_chunks_mut(run))
        .zip(batch.workspaces.par_iter_mut())
        .enumerate()
        .map(|(c, ((simulators, states), workspace))| {
            let mut first: Option<BatchStepError> = None;
            for (k, (sim, state)) in simulators.iter_mut().zip(states).enumerate() {
                let stepped =
                    if workspace.fits(sim.model()) { sim.step_with(state, workspace) } else { sim.step(state) };
                if let Err(source) = stepped {
                    match &mut first {
                        Some(e) => e.failed += 1,
                        None => first = Some(BatchStepError { robot: c * run + k, failed: 1, source }),
                    }
                }
            }
            first
        })
        // rayon keeps the operands of a reduction in order: `a` comes before `b`.
        .reduce(
            || None,
            |a, b| match (a, b) {
                (Some(mut a), Some(b)) => {
                    a.failed += b.failed;
                    Some(a)
                }
                (a, b) => a.or(b),
            },
        )
        .map_or(Ok(()), Err)
}
