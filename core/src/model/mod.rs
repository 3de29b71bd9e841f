//! The robot model: joints, frames, the constant [`Model`] and its [`ModelBuilder`].

mod builder;
mod frame;
mod joint;
#[allow(clippy::module_inception)]
mod model;

pub(crate) use builder::validate_model;
pub use builder::{BuildError, JointSpec, JointType, ModelBuilder, ROOT_JOINT, UNIVERSE};
pub use frame::{Frame, FrameKind};
pub(crate) use joint::quaternion_of;
pub use joint::{Joint, JointDynamics, JointKind, PositionLimits};
pub use model::Model;
