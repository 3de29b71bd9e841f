//! The whole validation of one model: accelerations at rest and in motion,
//! trajectories under gravity (and under given torques) with their convergence study,
//! the verdict against the fixed tolerances.

use lagrange::Model;
use nalgebra::DVector;
use serde::Serialize;

use super::acceleration::{AccelerationCheck, qdd_at_rest, qdd_in_motion};
use super::convergence::{Convergence, study};
use super::poses::{closed_poses, closed_states, random_poses, random_states};
use super::torques::saturated;
use super::{
    CompareError, Dynamics, LagrangeDynamics, LoopReport, MAX_TRAJECTORY_ERROR_RATIO, MIN_CONVERGENCE_ORDER, Scenario,
    Tolerances,
};
use crate::{InertiaFloor, RapierOptions, RapierRobot};

/// \[s\] rapier's step for the accelerations at rest.
pub const AT_REST_DT: f64 = 1e-4;

/// \[s\] the steps of the accelerations in motion.
pub const IN_MOTION_DTS: [f64; 4] = [1e-2, 1e-3, 1e-4, 1e-5];

/// \[s\] the steps of the accelerations in motion for a model with loop closures or
/// couplings: [`IN_MOTION_DTS`] without 1e-5 s. Rapier's q̈ is then Δq̇/dt of `f32`
/// velocities of up to [`IN_MOTION_SPEED`], whose round-off grows as 1/dt: on the
/// four-bar the difference is 5.7e-3, 9.0e-4 and 5.7e-4 at 1e-2, 1e-3 and 1e-4 s, and
/// 1.2e-2 at 1e-5 s.
pub const LOOP_IN_MOTION_DTS: [f64; 3] = [1e-2, 1e-3, 1e-4];

/// [rad/s or m/s] the largest joint speed of the random states in motion.
pub const IN_MOTION_SPEED: f64 = 1.0;

/// What to validate and how finely.
#[derive(Clone, Debug, PartialEq)]
pub struct ValidationOptions {
    /// \[s\] length of each trajectory (1 s by default).
    pub duration: f64,
    /// \[s\] the smallest step of the study; the steps are `2^k` times it, largest first.
    pub smallest_dt: f64,
    /// How many steps the study has (6 by default: 1/240 s down to 1/7680 s).
    pub levels: usize,
    /// [rad or m] initial positions of the trajectories.
    pub initial_q: DVector<f64>,
    /// [rad/s or m/s] initial velocities of the trajectories.
    pub initial_qd: DVector<f64>,
    /// [N m or N] constant joint torques of a second set of trajectories (none by default);
    /// also compared at rest. Saturated at the joints' effort limits for both simulators.
    pub torques: Option<DVector<f64>>,
    /// [rad or m] poses the accelerations at rest are compared at, besides random ones.
    pub poses: Vec<DVector<f64>>,
    /// How many random poses (and random moving states) to add.
    pub random_states: usize,
    /// Seed of the random poses and states.
    pub seed: u64,
}

impl ValidationOptions {
    /// The defaults for `model`: 1 s from rest at `q = 0`, 1/240 s down to 1/7680 s,
    /// no torques, 16 random poses and states.
    pub fn new(model: &Model) -> Self {
        let n = model.nv();
        Self {
            duration: 1.0,
            smallest_dt: 1.0 / 7680.0,
            levels: 6,
            initial_q: lagrange::configuration::neutral(model),
            initial_qd: DVector::zeros(n),
            torques: None,
            poses: Vec::new(),
            random_states: 16,
            seed: 7,
        }
    }

    /// \[s\] the steps of the study, largest first.
    pub fn dts(&self) -> Vec<f64> {
        (0..self.levels).rev().map(|k| self.smallest_dt * 2f64.powi(k as i32)).collect()
    }

    /// The random states [`validate`] compares q̈ in motion at: `random_states` of them,
    /// |q̇| ≤ [`IN_MOTION_SPEED`], seeded by `seed + 1` (the poses at rest use `seed`);
    /// with loop closures or couplings brought onto the constraint manifold
    /// ([`closed_states`]: those that cannot close are dropped).
    pub fn in_motion_states(&self, model: &Model) -> Vec<(DVector<f64>, DVector<f64>)> {
        closed_states(model, random_states(model, self.random_states, IN_MOTION_SPEED, self.seed + 1))
    }

    /// How many simulation steps [`validate`] takes in all (for a progress bar).
    pub fn total_steps(&self) -> u64 {
        let runs = 1 + self.torques.is_some() as u64;
        let per_level: f64 = self.dts().iter().map(|dt| 4.0 * (self.duration / dt).round()).sum();
        runs * ((self.duration / self.smallest_dt).round() + per_level) as u64
    }
}

/// One set of trajectories and its study.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Run {
    /// `gravity` (zero torque) or `torques`.
    pub name: &'static str,
    /// [N m or N] the constant joint torques applied (after saturation).
    pub torques: Vec<f64>,
    /// Rapier's error at the smallest step against our semi-implicit Euler's.
    pub trajectory: TrajectoryCheck,
    /// The convergence study.
    pub convergence: Convergence,
}

/// Rapier's trajectory error at the smallest step of a study, judged against
/// Lagrange's semi-implicit Euler at the same step (the same first-order scheme).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TrajectoryCheck {
    /// \[s\] the smallest step.
    pub dt: f64,
    /// [rad or m] rapier's largest position error (one substep per step).
    pub rapier_error: f64,
    /// [rad or m] Lagrange's semi-implicit Euler's.
    pub euler_error: f64,
    /// `rapier_error / euler_error`; NaN (`null`) when the run does not move.
    pub ratio: f64,
    /// The largest ratio that passes, [`MAX_TRAJECTORY_ERROR_RATIO`].
    pub tolerance: f64,
    /// Whether the ratio is within the tolerance; a run that does not move has no
    /// error to judge and passes (the validation then needs another run that moves:
    /// its convergence order is NaN otherwise).
    pub passed: bool,
}

impl TrajectoryCheck {
    /// The check of `convergence`'s smallest step (its last row).
    pub fn of(convergence: &Convergence) -> Self {
        let last = convergence.rows.last();
        let rapier_error = last.map_or(f64::NAN, |r| r.rapier_error);
        let euler_error = last.map_or(f64::NAN, |r| r.euler_error);
        let ratio = if convergence.moved { rapier_error / euler_error } else { f64::NAN };
        Self {
            dt: last.map_or(f64::NAN, |r| r.dt),
            rapier_error,
            euler_error,
            ratio,
            tolerance: MAX_TRAJECTORY_ERROR_RATIO,
            passed: !convergence.moved || ratio <= MAX_TRAJECTORY_ERROR_RATIO,
        }
    }
}

/// A principal moment raised for rapier, as reported.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FloorReport {
    /// The body's link name.
    pub link: String,
    /// [kg m²] the inertia added about each principal axis.
    pub added: [f64; 3],
}

/// Everything one validation measured.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Validation {
    /// The model's name.
    pub model: String,
    /// Degrees of freedom.
    pub dof: usize,
    /// max over the poses of |q̈_rapier − q̈_ours|∞ / max(1, |q̈_ours|∞) at rest, dt = 1e-4 s.
    pub qdd_max_rel_error_at_rest: f64,
    /// Whether q̈ in motion is within [`super::qdd_in_motion_tolerance`] at every step
    /// of [`IN_MOTION_DTS`].
    pub qdd_in_motion_passed: bool,
    /// The smallest order fitted to rapier's trajectory errors (one substep per step)
    /// over the runs that move; NaN (`null` in JSON) when none moves.
    pub convergence_order: f64,
    /// [rad or m] rapier's largest position error at the smallest step, over the runs.
    pub trajectory_max_error: f64,
    /// The largest [`TrajectoryCheck::ratio`] over the runs that move; NaN (`null`) when
    /// none moves.
    pub trajectory_error_ratio: f64,
    /// Whether every fixed tolerance holds: q̈ at rest, q̈ in motion at every step, the
    /// convergence order and the trajectory error of every run that moves (and at
    /// least one run moves).
    pub passed: bool,
    /// The tolerances.
    pub tolerances: Tolerances,
    /// The accelerations at rest.
    pub at_rest: AccelerationCheck,
    /// The accelerations in motion, one check per step of [`IN_MOTION_DTS`]
    /// ([`LOOP_IN_MOTION_DTS`] with loop closures or couplings).
    pub in_motion: Vec<AccelerationCheck>,
    /// The trajectory runs.
    pub runs: Vec<Run>,
    /// Principal moments raised for rapier (see [`crate::PRINCIPAL_MOMENT_FLOOR`]).
    pub inertia_floors: Vec<FloorReport>,
    /// The loop closures and couplings and how rapier closed them; `None` (`null`)
    /// for a tree.
    pub loops: Option<LoopReport>,
}

/// Validates `model` (made friction-free and without enforced limits by
/// [`super::comparison_model`]) against its rapier twin, our side being
/// [`LagrangeDynamics`]; `progress(done, total)` is called as simulation steps complete
/// (see [`ValidationOptions::total_steps`]).
pub fn validate(
    model: &Model,
    options: &ValidationOptions,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<Validation, CompareError> {
    validate_with(&mut LagrangeDynamics::new(model), options, progress)
}

/// [`validate`] with `dynamics` as our side: rapier's twin is built from
/// `dynamics.model()` (which should be a [`super::comparison_model`]: rapier has no
/// friction, motors or stops), and every acceleration and trajectory of ours comes
/// from `dynamics`.
pub fn validate_with(
    dynamics: &mut dyn Dynamics,
    options: &ValidationOptions,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<Validation, CompareError> {
    let model = dynamics.model().clone();
    let n = model.nv();
    if !(options.duration.is_finite() && options.duration > 0.0) {
        return Err(CompareError::BadTime { what: "the duration", value: options.duration });
    }
    if options.levels < 2 {
        return Err(CompareError::Levels { levels: options.levels });
    }
    let dts = options.dts();
    if !(options.smallest_dt.is_finite() && options.smallest_dt > 0.0) {
        return Err(CompareError::BadTime { what: "the step", value: options.smallest_dt });
    }
    if let Some(&largest) = dts.first().filter(|dt| **dt > options.duration) {
        return Err(CompareError::StepTooLong { dt: largest, duration: options.duration });
    }
    let torques = options.torques.as_ref().map(|t| saturated(&model, t)).transpose()?;
    let zero = DVector::zeros(n);

    let mut poses = options.poses.clone();
    poses.push(options.initial_q.clone());
    poses.extend(random_poses(&model, options.random_states, options.seed));
    let poses = closed_poses(&model, poses);
    let mut torque_sets = vec![zero.clone()];
    torque_sets.extend(torques.clone());
    let at_rest = qdd_at_rest(dynamics, &poses, &torque_sets, AT_REST_DT)?;
    let states = options.in_motion_states(&model);
    let in_motion_dts: &[f64] = if model.has_constraints() { &LOOP_IN_MOTION_DTS } else { &IN_MOTION_DTS };
    let in_motion = qdd_in_motion(dynamics, &states, in_motion_dts)?;

    let total = options.total_steps();
    let mut done = 0;
    let mut tick = || {
        done += 1;
        if done % 512 == 0 || done == total {
            progress(done, total);
        }
    };
    // Both sides start from the same closed state.
    let (mut q0, mut qd0) = (options.initial_q.clone(), options.initial_qd.clone());
    if model.has_constraints() {
        let mut data = lagrange::Data::new(&model);
        lagrange::project_configuration(&model, &mut data, &mut q0)?;
        lagrange::project_velocity(&model, &mut data, &q0, &mut qd0);
    }
    let mut runs = Vec::new();
    for (name, tau) in std::iter::once(("gravity", zero)).chain(torques.map(|t| ("torques", t))) {
        let scenario = Scenario { q0: q0.clone(), qd0: qd0.clone(), tau: tau.clone(), duration: options.duration };
        let convergence = study(dynamics, &scenario, &dts, &mut tick)?;
        let trajectory = TrajectoryCheck::of(&convergence);
        runs.push(Run { name, torques: tau.iter().copied().collect(), trajectory, convergence });
    }

    let moving: Vec<f64> = runs.iter().filter(|r| r.convergence.moved).map(|r| r.convergence.rapier_order).collect();
    let convergence_order = if moving.is_empty() { f64::NAN } else { moving.into_iter().fold(f64::INFINITY, nan_min) };
    let trajectory_max_error = runs.iter().map(|r| r.trajectory.rapier_error).fold(0.0, nan_max);
    let moving_checks: Vec<&TrajectoryCheck> =
        runs.iter().filter(|r| r.convergence.moved).map(|r| &r.trajectory).collect();
    let trajectory_error_ratio =
        if moving_checks.is_empty() { f64::NAN } else { moving_checks.iter().map(|c| c.ratio).fold(0.0, nan_max) };
    let qdd_in_motion_passed = in_motion.iter().all(|c| c.passed);
    // A NaN order (nothing moves) fails.
    let passed = at_rest.passed
        && qdd_in_motion_passed
        && convergence_order >= MIN_CONVERGENCE_ORDER
        && runs.iter().all(|r| r.trajectory.passed);
    let floors = RapierRobot::new(&model, RapierOptions::with_dt(AT_REST_DT))?
        .inertia_floors()
        .iter()
        .map(|f: &InertiaFloor| FloorReport { link: model.body_name(f.body).to_string(), added: f.added.into() })
        .collect();
    Ok(Validation {
        model: model.name().to_string(),
        dof: n,
        qdd_max_rel_error_at_rest: at_rest.max_rel_error,
        qdd_in_motion_passed,
        convergence_order,
        trajectory_max_error,
        trajectory_error_ratio,
        passed,
        tolerances: Tolerances::FIXED,
        at_rest,
        in_motion,
        runs,
        inertia_floors: floors,
        loops: LoopReport::of(&model),
    })
}

fn nan_min(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() { f64::NAN } else { a.min(b) }
}

fn nan_max(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() { f64::NAN } else { a.max(b) }
}
