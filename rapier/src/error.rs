//! What can go wrong when building or stepping the rapier twin.

use thiserror::Error;

/// Why the rapier twin refused a setting or stopped.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum RapierError {
    /// The step is not a positive finite number.
    #[error("the time step is {dt} s; expected a positive number")]
    BadStep {
        /// \[s\] the step given.
        dt: f64,
    },
    /// A model without moving joints has nothing to build a multibody from.
    #[error("robot `{robot}` has no moving joint; a rapier multibody needs at least one")]
    NoJoints {
        /// The model's name.
        robot: String,
    },
    /// A spherical joint, or a free-flyer that is not the root: the rapier twin builds
    /// joints with one degree of freedom and a free root.
    #[error(
        "robot `{robot}`: joint `{joint}` is a {kind} joint; the rapier twin builds joints with one degree of freedom and a free-flyer root only"
    )]
    NotScalar {
        /// The model's name.
        robot: String,
        /// The joint.
        joint: String,
        /// `spherical` or `floating`.
        kind: &'static str,
    },
    /// Zero substeps.
    #[error("0 substeps per step; expected at least 1")]
    NoSubsteps,
    /// A vector of the wrong size.
    #[error("{what} has {got} entries, expected {expected} (nq for q, nv for velocities and torques)")]
    Size {
        /// Which vector.
        what: &'static str,
        /// Its length.
        got: usize,
        /// The number of joints.
        expected: usize,
    },
    /// Rapier refused to attach a joint (it would close a loop).
    #[error("rapier refused the multibody joint `{joint}`")]
    JointRefused {
        /// The joint.
        joint: String,
    },
    /// Rapier's state became NaN or infinite.
    #[error("robot `{robot}`: rapier's {what} of joint `{joint}` is {value} at t = {time} s")]
    NotFinite {
        /// The model's name.
        robot: String,
        /// The joint.
        joint: String,
        /// `position` or `velocity`.
        what: &'static str,
        /// The value.
        value: f64,
        /// \[s\] simulated time.
        time: f64,
    },
    /// A body's inertia about its centre of mass is not finite (huge values overflow)
    /// or has no principal axes.
    #[error("robot `{robot}`: the inertia of body `{body}` about its centre of mass is not finite")]
    Inertia {
        /// The model's name.
        robot: String,
        /// The body's link name.
        body: String,
    },
}
