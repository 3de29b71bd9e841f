//! What the world refuses.

use thiserror::Error;

use crate::contact::ContactError;

/// Why a world could not be built, given a body or a robot, or stepped.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum WorldError {
    /// The step is not a positive finite number.
    #[error("the world's time step is {dt} s; expected a positive number")]
    BadStep {
        /// \[s\] the step given.
        dt: f64,
    },
    /// A robot's simulator steps with another step than the world.
    #[error("robot `{robot}` steps by {robot_dt} s but the world by {world_dt} s; expected the same step")]
    StepMismatch {
        /// The robot's name.
        robot: String,
        /// \[s\] the simulator's step.
        robot_dt: f64,
        /// \[s\] the world's.
        world_dt: f64,
    },
    /// A robot's model falls under another gravity than the world's.
    #[error("robot `{robot}` has gravity {gravity:?} m/s² but the world {world:?} m/s²; expected the same")]
    GravityMismatch {
        /// The robot's name.
        robot: String,
        /// \[m/s²\] the model's gravity.
        gravity: [f64; 3],
        /// \[m/s²\] the world's.
        world: [f64; 3],
    },
    /// A body's density is not a positive finite number.
    #[error("a free body's density is {density} kg/m³; expected a positive number")]
    BadDensity {
        /// \[kg/m³\] the density given.
        density: f64,
    },
    /// A shape or surface the contact detector refuses.
    #[error(transparent)]
    Contact(#[from] ContactError),
    /// A robot's simulator refused the step (an integrator that cannot take contacts,
    /// a state that became NaN).
    #[error(transparent)]
    Sim(#[from] lagrange::simulate::SimError),
}
