//! Spatial (6-D) algebra after Featherstone, *Rigid Body Dynamics Algorithms*, ch. 2.
//!
//! [`Motion`] and [`Force`] are distinct types; a [`Transform`] `x_a_b` moves both
//! from frame `b` to frame `a`; a [`SpatialInertia`] maps a velocity to a momentum.

mod factored_inertia;
mod force;
mod inertia;
mod motion;
mod sin_cos;
mod transform;

pub(crate) use factored_inertia::FactoredInertia;
pub use force::Force;
pub use inertia::{SpatialInertia, steiner};
pub use motion::Motion;
pub use sin_cos::{REDUCTION_LIMIT, sin_cos, sin_cos_pair};
pub use transform::{Transform, axis_angle_matrix, skew};
