//! How a comparison closed the model's loops on rapier's side, as reported.

use lagrange::Model;
use serde::Serialize;

use crate::{LOOP_DAMPING_RATIO, LOOP_NATURAL_FREQUENCY, LOOP_PGS_ITERATIONS, LOOP_RELAX_ITERATIONS};

/// The loop closures and couplings of a compared model and how rapier enforces them:
/// each closure an impulse joint between the two links, each coupling a multibody DoF
/// coupling, both solved by rapier's velocity solver after the tree's
/// `generalized_acceleration`, so that rapier's q̈ is Δq̇/dt over a step.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LoopReport {
    /// Each closure's name and kind (`revolute`, …).
    pub closures: Vec<(String, &'static str)>,
    /// Each coupling's follower joint.
    pub couplings: Vec<String>,
    /// PGS iterations of the biased pass per substep ([`LOOP_PGS_ITERATIONS`]).
    pub pgs_iterations: usize,
    /// PGS iterations of the unbiased pass per substep ([`LOOP_RELAX_ITERATIONS`]).
    pub relax_iterations: usize,
    /// \[Hz\] the impulse joints' softness: natural frequency ([`LOOP_NATURAL_FREQUENCY`]).
    pub natural_frequency: f64,
    /// Their damping ratio ([`LOOP_DAMPING_RATIO`]).
    pub damping_ratio: f64,
}

impl LoopReport {
    /// The report of `model`; `None` without loop closures or couplings.
    pub fn of(model: &Model) -> Option<Self> {
        model.has_constraints().then(|| Self {
            closures: model.loops().iter().map(|l| (l.name().to_string(), l.kind().name())).collect(),
            couplings: model.couplings().iter().map(|c| c.spec.follower.clone()).collect(),
            pgs_iterations: LOOP_PGS_ITERATIONS,
            relax_iterations: LOOP_RELAX_ITERATIONS,
            natural_frequency: LOOP_NATURAL_FREQUENCY,
            damping_ratio: LOOP_DAMPING_RATIO,
        })
    }
}
