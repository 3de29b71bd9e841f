//! One run of either simulator under constant joint torques, sampled at every step.

use lagrange::simulate::Integrator;
use lagrange::{Data, Model, kinetic_energy, potential_energy};
use nalgebra::DVector;
use serde::Serialize;

use super::{CompareError, Dynamics, RunRequest, Scenario};
use crate::{RapierOptions, RapierRobot};

/// Which simulator runs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Engine {
    /// Rapier's multibody with this many substeps per step.
    Rapier {
        /// Substeps per step (rapier's default is 4).
        substeps: usize,
    },
    /// Lagrange's simulator with this integrator (through [`Dynamics::run`]).
    Lagrange(Integrator),
}

impl Engine {
    /// A short name for tables: `rapier`, `euler`, `rk4`, `dopri5`.
    pub fn name(&self) -> &'static str {
        match self {
            Engine::Rapier { .. } => "rapier",
            Engine::Lagrange(integrator) => integrator.name(),
        }
    }
}

/// A sampled run: the initial state, then the state after every step.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Trajectory {
    /// \[s\] the step.
    pub dt: f64,
    /// \[s\] sample times.
    pub time: Vec<f64>,
    /// [rad or m] positions, per sample, per joint.
    pub q: Vec<Vec<f64>>,
    /// [rad/s or m/s] velocities.
    pub qd: Vec<Vec<f64>>,
    /// \[J\] K + P (Lagrange's energies of the run's state; rotor kinetic energy included).
    pub energy: Vec<f64>,
    /// \[J\] work of the joint torques since the start, ∫ τ·q̇ dt (trapezoidal rule).
    pub work: Vec<f64>,
}

impl Trajectory {
    /// \[J\] the largest departure from the energy balance, |E(t) − E(0) − W(t)|.
    pub fn energy_drift(&self) -> f64 {
        let e0 = self.energy.first().copied().unwrap_or(0.0);
        self.energy.iter().zip(&self.work).map(|(e, w)| (e - e0 - w).abs()).fold(0.0, f64::max)
    }

    /// [rad or m] the largest position difference from `reference`, over every sample
    /// of this run and every coordinate of `model`'s configuration difference
    /// ([`lagrange::configuration::difference`]: a floating base's in its tangent space).
    /// `reference` must be sampled at a step that divides this run's.
    pub fn max_error(&self, model: &Model, reference: &Trajectory) -> f64 {
        let stride = (self.dt / reference.dt).round().max(1.0) as usize;
        let mut d = vec![0.0; model.nv()];
        self.q
            .iter()
            .enumerate()
            .filter_map(|(k, q)| reference.q.get(k * stride).map(|r| (q, r)))
            .map(|(q, r)| {
                lagrange::configuration::difference(model, r, q, &mut d);
                d.iter().fold(0.0, |m: f64, e| if e.is_nan() || m.is_nan() { f64::NAN } else { m.max(e.abs()) })
            })
            // NaN-propagating maximum: a diverged run is never "close".
            .fold(0.0, |m: f64, e| if e.is_nan() || m.is_nan() { f64::NAN } else { m.max(e) })
    }
}

/// Runs `scenario` with `engine` at the step `dt` \[s\]: rapier's twin of
/// `dynamics.model()`, or `dynamics` itself with a Lagrange integrator. `progress` is
/// called after every step.
pub fn simulate(
    dynamics: &mut dyn Dynamics,
    engine: Engine,
    scenario: &Scenario,
    dt: f64,
    progress: &mut dyn FnMut(),
) -> Result<Trajectory, CompareError> {
    let (nq, n) = (dynamics.model().nq(), dynamics.model().nv());
    for (what, v, n) in [("q0", &scenario.q0, nq), ("qd0", &scenario.qd0, n), ("tau", &scenario.tau, n)] {
        if v.len() != n {
            return Err(CompareError::Size { what, got: v.len(), expected: n });
        }
    }
    if !(dt.is_finite() && dt > 0.0) {
        return Err(CompareError::BadTime { what: "the step", value: dt });
    }
    if !(scenario.duration.is_finite() && scenario.duration > 0.0) {
        return Err(CompareError::BadTime { what: "the duration", value: scenario.duration });
    }
    if dt > scenario.duration {
        return Err(CompareError::StepTooLong { dt, duration: scenario.duration });
    }
    let steps = (scenario.duration / dt).round() as usize;
    let mut trajectory = Trajectory {
        dt,
        time: Vec::with_capacity(steps + 1),
        q: Vec::with_capacity(steps + 1),
        qd: Vec::with_capacity(steps + 1),
        energy: Vec::new(),
        work: Vec::new(),
    };
    let mut sample = |q: &DVector<f64>, qd: &DVector<f64>| {
        trajectory.time.push(trajectory.q.len() as f64 * dt);
        trajectory.q.push(q.iter().copied().collect());
        trajectory.qd.push(qd.iter().copied().collect());
    };
    sample(&scenario.q0, &scenario.qd0);
    match engine {
        Engine::Rapier { substeps } => {
            let mut robot = RapierRobot::new(dynamics.model(), RapierOptions { dt, substeps })?;
            robot.set_state(&scenario.q0, &scenario.qd0)?;
            robot.set_torques(&scenario.tau)?;
            for _ in 0..steps {
                robot.step()?;
                sample(&robot.q(), &robot.qd());
                progress();
            }
        }
        Engine::Lagrange(integrator) => {
            let mut sample_and_tick = |q: &DVector<f64>, qd: &DVector<f64>| {
                sample(q, qd);
                progress();
            };
            dynamics.run(&RunRequest { integrator, scenario, dt, steps }, &mut sample_and_tick)?;
        }
    }
    energy_balance(dynamics.model(), &mut trajectory, &scenario.tau);
    Ok(trajectory)
}

/// Fills `trajectory`'s energies \[J\] (K + P of `model` at each sample) and the work of
/// the constant torques `tau` since the start, ∫ τ·q̇ dt by the trapezoidal rule.
fn energy_balance(model: &Model, trajectory: &mut Trajectory, tau: &DVector<f64>) {
    let mut data = Data::new(model);
    let power = |qd: &[f64]| -> f64 { tau.iter().zip(qd).map(|(t, v)| t * v).sum() };
    let mut work = 0.0;
    for (k, (q, qd)) in trajectory.q.iter().zip(&trajectory.qd).enumerate() {
        if k > 0 {
            work += 0.5 * (power(qd) + power(&trajectory.qd[k - 1])) * trajectory.dt;
        }
        let (q, qd) = (DVector::from_column_slice(q), DVector::from_column_slice(qd));
        let energy = kinetic_energy(model, &mut data, &q, &qd) + potential_energy(model, &mut data, &q);
        trajectory.energy.push(energy);
        trajectory.work.push(work);
    }
}
