//! The robot model: joints, frames, loop closures and couplings, the constant
//! [`Model`] and its [`ModelBuilder`].

mod builder;
mod closure;
mod frame;
mod joint;
#[allow(clippy::module_inception)]
mod model;

pub(crate) use builder::validate_model;
pub use builder::{BuildError, JointSpec, JointType, ModelBuilder, ROOT_JOINT, UNIVERSE};
pub use closure::{Components, CouplingSpec, JointCoupling, LoopClosure, LoopKind, LoopSpec};
pub use frame::{Frame, FrameKind};
pub(crate) use joint::quaternion_of;
pub use joint::{Joint, JointDynamics, JointKind, PositionLimits};
pub use model::Model;
