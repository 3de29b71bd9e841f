//! What can stop a comparison.

use thiserror::Error;

use crate::RapierError;

/// Why a comparison could not be run.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum CompareError {
    /// The rapier side refused a setting or its state became NaN.
    #[error(transparent)]
    Rapier(#[from] RapierError),
    /// Lagrange's simulator refused a setting or its state became NaN.
    #[error(transparent)]
    Simulator(#[from] lagrange::simulate::SimError),
    /// The initial state of the trajectories cannot be brought onto the model's loop
    /// closures and couplings.
    #[error("the initial state: {0}")]
    CannotClose(#[from] lagrange::constraint::ProjectionError),
    /// A vector of the wrong size.
    #[error("{what} has {got} entries, expected {expected} (one per joint)")]
    Size {
        /// Which vector.
        what: &'static str,
        /// Its length.
        got: usize,
        /// The number of joints.
        expected: usize,
    },
    /// A duration or step that is not a positive finite number.
    #[error("{what} is {value} s; expected a positive number")]
    BadTime {
        /// `the duration` or `the step`.
        what: &'static str,
        /// \[s\] the value given.
        value: f64,
    },
    /// A step longer than the run.
    #[error("the step {dt} s is longer than the duration {duration} s; take a smaller step or a longer duration")]
    StepTooLong {
        /// \[s\] the (largest) step.
        dt: f64,
        /// \[s\] the duration.
        duration: f64,
    },
    /// A convergence study of fewer than two steps.
    #[error("a convergence study needs at least 2 steps, not {levels}")]
    Levels {
        /// The number of steps asked for.
        levels: usize,
    },
}
