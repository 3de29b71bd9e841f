//! Lagrange's side of the comparison: the forward dynamics and the simulator runs that
//! rapier is held against, behind one small trait so that a comparison can be pointed
//! at other dynamics (a test injects a wrong Coriolis term and checks that the
//! comparison fails). [`LagrangeDynamics`], the real ABA and [`Simulator`], is what
//! [`super::validate`] uses.

use lagrange::simulate::{Command, Integrator, SimState, Simulator};
use lagrange::{Data, Model, constrained_aba};
use nalgebra::DVector;

use super::{CompareError, Scenario, comparison_model};

/// Our dynamics as a comparison sees them.
pub trait Dynamics {
    /// The model both sides simulate (rapier's twin is built from it): rigid bodies and
    /// rotor inertia, as [`comparison_model`] makes it.
    fn model(&self) -> &Model;

    /// [rad/s² or m/s²] q̈ = f(q, q̇, τ) at `q` [rad or m], `qd` [rad/s or m/s] under the
    /// joint torques `tau` [N m or N] and gravity.
    fn acceleration(&mut self, q: &DVector<f64>, qd: &DVector<f64>, tau: &DVector<f64>) -> DVector<f64>;

    /// Integrates `run`, calling `sample(q, qd)` with the state after every step (not
    /// with the initial state).
    fn run(&mut self, run: &RunRequest, sample: Sampler) -> Result<(), CompareError>;
}

/// One run asked of a [`Dynamics`]: its scenario's initial state and constant torques
/// (its duration is `steps × dt`), integrated with `integrator` for `steps` steps of
/// `dt` \[s\].
#[derive(Clone, Copy, Debug)]
pub struct RunRequest<'a> {
    /// The integrator.
    pub integrator: Integrator,
    /// Initial state and torques.
    pub scenario: &'a Scenario,
    /// \[s\] the step.
    pub dt: f64,
    /// How many steps.
    pub steps: usize,
}

/// What receives each state [rad or m, rad/s or m/s] of a [`Dynamics::run`].
pub type Sampler<'a> = &'a mut dyn FnMut(&DVector<f64>, &DVector<f64>);

/// The real thing: ABA for q̈ ([`constrained_aba`]: ABA corrected through the
/// Delassus matrix when the model has loop closures or couplings) and Lagrange's [`Simulator`] (source friction off) for the
/// runs, on [`comparison_model`] of the model given.
pub struct LagrangeDynamics {
    model: Model,
    data: Data,
}

impl LagrangeDynamics {
    /// Lagrange's dynamics of `comparison_model(model)`.
    pub fn new(model: &Model) -> Self {
        let model = comparison_model(model);
        let data = Data::new(&model);
        Self { model, data }
    }
}

impl Dynamics for LagrangeDynamics {
    fn model(&self) -> &Model {
        &self.model
    }

    fn acceleration(&mut self, q: &DVector<f64>, qd: &DVector<f64>, tau: &DVector<f64>) -> DVector<f64> {
        constrained_aba(&self.model, &mut self.data, q, qd, tau).clone()
    }

    fn run(&mut self, run: &RunRequest, sample: Sampler) -> Result<(), CompareError> {
        let mut sim = Simulator::new(self.model.clone(), run.integrator, run.dt)?.without_source_friction();
        let commands: Vec<Command> = run.scenario.tau.iter().map(|&t| Command::Torque(t)).collect();
        sim.set_commands(&commands)?;
        let mut state = SimState::new(run.scenario.q0.clone(), run.scenario.qd0.clone());
        for _ in 0..run.steps {
            sim.step(&mut state)?;
            sample(&state.q, &state.qd);
        }
        Ok(())
    }
}
