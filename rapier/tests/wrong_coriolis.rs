//! The comparison judges the velocity-dependent terms: with a deliberately wrong
//! Coriolis term on our side (10 % too much C(q, q̇) q̇), q̈ at rest still agrees with
//! rapier, but q̈ in motion and the trajectories do not, and the validation fails; 1 %
//! too much still fails q̈ in motion at the smallest step.

use lagrange::simulate::Integrator;
use lagrange::{Data, Model, bias, gravity_vector};
use lagrange_rapier::compare::{
    CompareError, Dynamics, IN_MOTION_DTS, LagrangeDynamics, MIN_CONVERGENCE_ORDER, RunRequest, Sampler, Validation,
    ValidationOptions, qdd_in_motion, unit_acceleration_torques, validate_with,
};
use nalgebra::DVector;

/// Lagrange's dynamics with `extra` × C(q, q̇) q̇ added to the velocity terms, so that
/// q̈ = D⁻¹ (τ − (1 + extra) C q̇ − g); integrated by hand (our simulator knows nothing
/// of the mutation).
struct WrongCoriolis {
    real: LagrangeDynamics,
    data: Data,
    extra: f64,
}

impl WrongCoriolis {
    fn new(model: &Model, extra: f64) -> Self {
        let real = LagrangeDynamics::new(model);
        let data = Data::new(real.model());
        Self { real, data, extra }
    }

    /// RK4 over `dt` in `substeps` equal parts.
    fn rk4(&mut self, q: &mut DVector<f64>, qd: &mut DVector<f64>, tau: &DVector<f64>, dt: f64, substeps: usize) {
        let h = dt / substeps as f64;
        for _ in 0..substeps {
            let k1v = self.acceleration(q, qd, tau);
            let k1q = qd.clone();
            let (q2, qd2) = (&*q + &k1q * (h / 2.0), &*qd + &k1v * (h / 2.0));
            let k2v = self.acceleration(&q2, &qd2, tau);
            let k2q = qd2;
            let (q3, qd3) = (&*q + &k2q * (h / 2.0), &*qd + &k2v * (h / 2.0));
            let k3v = self.acceleration(&q3, &qd3, tau);
            let k3q = qd3;
            let (q4, qd4) = (&*q + &k3q * h, &*qd + &k3v * h);
            let k4v = self.acceleration(&q4, &qd4, tau);
            let k4q = qd4;
            *q += (k1q + k2q * 2.0 + k3q * 2.0 + k4q) * (h / 6.0);
            *qd += (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (h / 6.0);
        }
    }
}

impl Dynamics for WrongCoriolis {
    fn model(&self) -> &Model {
        self.real.model()
    }

    fn acceleration(&mut self, q: &DVector<f64>, qd: &DVector<f64>, tau: &DVector<f64>) -> DVector<f64> {
        let model = self.real.model();
        let bias = bias(model, &mut self.data, q, qd).clone();
        let velocity_terms = bias - gravity_vector(model, &mut self.data, q);
        self.real.acceleration(q, qd, &(tau - velocity_terms * self.extra))
    }

    fn run(&mut self, run: &RunRequest, sample: Sampler) -> Result<(), CompareError> {
        let (tau, dt) = (&run.scenario.tau, run.dt);
        let (mut q, mut qd) = (run.scenario.q0.clone(), run.scenario.qd0.clone());
        for _ in 0..run.steps {
            match run.integrator {
                Integrator::SemiImplicitEuler => {
                    qd += self.acceleration(&q, &qd, tau) * dt;
                    q += &qd * dt;
                }
                // The reference: RK4 in 8 substeps, far below the step's own error.
                Integrator::DormandPrince { .. } => self.rk4(&mut q, &mut qd, tau, dt, 8),
                _ => self.rk4(&mut q, &mut qd, tau, dt, 1),
            }
            sample(&q, &qd);
        }
        Ok(())
    }
}

/// The Puma 560 from rest at its default pose, under gravity and under
/// unit-acceleration torques: the full study `compare-rapier` runs (1 s, 1/240 s …
/// 1/7680 s).
fn puma_validation(extra: f64) -> Validation {
    let robot = lagrange::robots::builtin("puma560").unwrap();
    let mut dynamics = WrongCoriolis::new(&robot.model, extra);
    let mut options = ValidationOptions::new(&robot.model);
    options.initial_q = robot.default_pose().clone();
    options.torques = Some(unit_acceleration_torques(dynamics.model(), &options.initial_q).unwrap());
    validate_with(&mut dynamics, &options, &mut |_, _| {}).unwrap()
}

fn summary(v: &Validation) -> String {
    let motion: Vec<String> =
        v.in_motion.iter().map(|c| format!("dt {:e}: {:.2e} (≤ {:.2e})", c.dt, c.max_rel_error, c.tolerance)).collect();
    format!(
        "at rest {:.2e}; in motion {}; order {:.3}; trajectory ratio {:.2}; passed {}",
        v.qdd_max_rel_error_at_rest,
        motion.join(", "),
        v.convergence_order,
        v.trajectory_error_ratio,
        v.passed
    )
}

#[test]
fn the_unmutated_wrapper_passes() {
    // The hand-written integrators are a fair stand-in for our simulator.
    let v = puma_validation(0.0);
    eprintln!("correct Coriolis: {}", summary(&v));
    assert!(v.passed, "{}", summary(&v));
}

#[test]
fn ten_percent_too_much_coriolis_fails_in_motion_and_on_trajectories() {
    let v = puma_validation(0.1);
    eprintln!("Coriolis × 1.1: {}", summary(&v));
    // At rest the velocity terms vanish: the mutation is invisible there.
    assert!(v.at_rest.passed, "{}", summary(&v));
    // In motion it shows at the small steps, where rapier's own O(dt) difference is small.
    assert!(!v.qdd_in_motion_passed, "{}", summary(&v));
    assert!(v.in_motion.iter().filter(|c| c.dt <= 1e-3).all(|c| !c.passed), "{}", summary(&v));
    // Rapier's trajectories no longer converge to ours at the step's rate.
    assert!(v.runs.iter().all(|r| !r.trajectory.passed), "{}", summary(&v));
    assert!(v.convergence_order < MIN_CONVERGENCE_ORDER, "{}", summary(&v));
    assert!(!v.passed);
}

#[test]
fn one_percent_too_much_coriolis_fails_in_motion_at_the_smallest_step() {
    // The in-motion check alone (no trajectories): at dt = 1e-5 s its tolerance is
    // 1.1e-3, and 1 % of the Puma's velocity terms is about 1.5e-3 of its q̈.
    let robot = lagrange::robots::builtin("puma560").unwrap();
    let mut wrong = WrongCoriolis::new(&robot.model, 0.01);
    // The states `validate` takes.
    let states = ValidationOptions::new(wrong.model()).in_motion_states(wrong.model());
    let checks = qdd_in_motion(&mut wrong, &states, &IN_MOTION_DTS).unwrap();
    let smallest = checks.last().unwrap();
    eprintln!(
        "Coriolis × 1.01 at dt = {:e} s: {:.2e} (≤ {:.2e})",
        smallest.dt, smallest.max_rel_error, smallest.tolerance
    );
    assert!(!smallest.passed, "{smallest:?}");
    let mut right = WrongCoriolis::new(&robot.model, 0.0);
    assert!(qdd_in_motion(&mut right, &states, &IN_MOTION_DTS).unwrap().iter().all(|c| c.passed));
}
