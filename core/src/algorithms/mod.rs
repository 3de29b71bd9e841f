//! The dynamics algorithms, one per file, each a free function `(model, data, …)`
//! that writes into [`crate::Data`] and allocates nothing.

mod aba;
mod center_of_mass;
mod centroidal;
mod check;
mod christoffel;
mod coriolis;
mod crba;
mod energy;
mod jacobian;
mod jacobian_derivative;
mod kinematics;
mod operational_space;
mod rnea;

pub use aba::{aba, aba_locked, aba_with_external};
pub use center_of_mass::{center_of_mass, center_of_mass_jacobian};
pub use centroidal::{CentroidalMomentum, centroidal_map, centroidal_momentum};
pub use christoffel::christoffel_symbols;
pub(crate) use coriolis::CoriolisFactor;
pub use coriolis::coriolis_matrix;
pub use crba::crba;
pub use energy::{kinetic_energy, potential_energy};
pub use jacobian::{body_com_jacobian, frame_jacobian, point_jacobian};
pub use jacobian_derivative::frame_jacobian_time_variation;
pub use kinematics::{
    Expressed, forward_kinematics, forward_kinematics_motion, frame_classical_acceleration,
    frame_jacobian_derivative_times_velocity, frame_placement, frame_velocity, update_frame_placements,
};
pub use operational_space::{
    DEFAULT_MAX_CONDITION, OperationalSpace, OperationalSpaceError, Task, TaskMatrix, TaskVector, operational_space,
};
pub use rnea::{bias, gravity_vector, rnea, rnea_with_external};
