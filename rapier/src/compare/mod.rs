//! Lagrange against its rapier twin: accelerations, trajectories, convergence and
//! energy, judged by fixed tolerances ([`Tolerances::FIXED`]).
//!
//! Every comparison is of the rigid bodies plus rotor inertia (armature): friction,
//! DC motors and joint stops are left out on both sides ([`comparison_model`]), and a
//! URDF's `<dynamics>` too. Our side is a [`Dynamics`]: [`LagrangeDynamics`] (ABA and
//! Lagrange's simulator) unless a caller supplies another ([`validate_with`]).
//!
//! | what | function | measure | passes when |
//! |---|---|---|---|
//! | q̈ at rest, dt = 1e-4 s | [`qdd_at_rest`] | [`relative_error`] = \|q̈_rapier − q̈_ours\|∞ / max(1, \|q̈_ours\|∞) | ≤ [`QDD_AT_REST_TOLERANCE`] |
//! | q̈ in motion, dt = 1e-2 … 1e-5 s | [`qdd_in_motion`] | the same, per step | ≤ [`qdd_in_motion_tolerance`]`(dt)` |
//! | trajectories under gravity and torques | [`simulate`] | [`Trajectory::max_error`] [rad or m] | at the smallest step, ≤ [`MAX_TRAJECTORY_ERROR_RATIO`] × our Euler's |
//! | convergence over the step, energy drift | [`study`], [`fit_order`] | fitted order, [`Trajectory::energy_drift`] \[J\] | order ≥ [`MIN_CONVERGENCE_ORDER`] |
//! | all of it | [`validate`] | [`Validation`] | all four |

mod acceleration;
mod convergence;
mod dynamics;
mod error;
mod loops;
mod poses;
mod scenario;
mod step_label;
mod tolerances;
mod torques;
mod trajectory;
mod validation;

use lagrange::{Actuator, Model};

pub use acceleration::{AccelerationCheck, qdd_at_rest, qdd_in_motion, rapier_acceleration, relative_error};
pub use convergence::{Convergence, ConvergenceRow, REFERENCE, fit_order, study};
pub use dynamics::{Dynamics, LagrangeDynamics, RunRequest, Sampler};
pub use error::CompareError;
pub use loops::LoopReport;
pub use poses::{closed_poses, closed_states, random_poses, random_states};
pub use scenario::Scenario;
pub use step_label::step_label;
pub use tolerances::{
    MAX_TRAJECTORY_ERROR_RATIO, MIN_CONVERGENCE_ORDER, QDD_AT_REST_TOLERANCE, QDD_IN_MOTION_FLOOR,
    QDD_IN_MOTION_PER_SECOND, Tolerances, qdd_in_motion_tolerance,
};
pub use torques::{saturated, unit_acceleration_torques};
pub use trajectory::{Engine, Trajectory, simulate};
pub use validation::{
    AT_REST_DT, FloorReport, IN_MOTION_DTS, IN_MOTION_SPEED, LOOP_IN_MOTION_DTS, Run, TrajectoryCheck, Validation,
    ValidationOptions, validate, validate_with,
};

/// `model` as both simulators compare it: the actuators' friction and DC motors
/// removed (gear ratio and rotor inertia kept), joint limits not enforced.
pub fn comparison_model(model: &Model) -> Model {
    model.map_actuators(|a| Actuator { motor: None, ..a.without_friction() }).with_limits_enforced(false)
}
