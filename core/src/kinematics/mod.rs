//! Inverse kinematics and trajectories (the chapter's `ikine`, `ikine6s`, `jtraj` and
//! `ctraj` of the Robotics Toolbox, 5.4.2), one concept per file:
//!
//! | concept | items |
//! |---|---|
//! | numerical inverse kinematics of any frame (Levenberg–Marquardt, joint limits, seeded starts) | [`inverse_kinematics`], [`inverse_kinematics_all`], [`IkOptions`] |
//! | the Puma 560's closed form, all eight configurations (the Toolbox's `ikine_a`) | [`puma_ikine`], [`puma_ikine_all`], [`PumaGeometry`], [`PumaConfiguration`] |
//! | the rotation vector of a rotation (accurate near 0 and π) | [`rotation_log`] |
//! | scalar time scalings: the Toolbox's `trapezoidal` and `quintic` | [`Trapezoidal`], [`Quintic`] |
//! | quintic joint-space trajectory (`jtraj`) | [`jtraj`], [`JointTrajectory`] |
//! | Cartesian straight line, orientation on the SO(3) geodesic (`ctraj`) | [`ctraj`], [`interpolate_pose`], [`pose_velocity`] |

mod ctraj;
mod inverse;
mod jtraj;
mod puma_closed_form;
mod rotation_log;
mod time_scaling;

pub use ctraj::{ctraj, interpolate_pose, pose_velocity};
pub use inverse::{
    IkError, IkMode, IkOptions, IkSolution, default_frame, inverse_kinematics, inverse_kinematics_all, pose_error,
    within_limits,
};
pub use jtraj::{JointTrajectory, jtraj};
pub use puma_closed_form::{
    Arm, Elbow, PumaConfiguration, PumaGeometry, PumaOutOfReach, Wrist, puma_ikine, puma_ikine_all,
};
pub use rotation_log::rotation_log;
pub use time_scaling::{Quintic, ScalarSample, Trapezoidal, linspace};
