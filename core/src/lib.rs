//! # Lagrange — reduced-coordinate robot dynamics
//!
//! A robot is a constant [`Model`] (built with [`ModelBuilder`]) and a
//! [`Data`] of preallocated buffers. The algorithms are free functions after
//! Featherstone's *Rigid Body Dynamics Algorithms* that write into `Data` and
//! allocate nothing:
//!
//! | quantity | function |
//! |---|---|
//! | poses, velocities, accelerations | [`forward_kinematics`], [`forward_kinematics_motion`], [`update_frame_placements`] |
//! | Jacobians (linear rows first, world axes or local) | [`frame_jacobian`], [`body_com_jacobian`], [`point_jacobian`], [`frame_jacobian_derivative_times_velocity`] |
//! | centre of mass | [`center_of_mass`], [`center_of_mass_jacobian`] |
//! | τ = D q̈ + C q̇ + φ − Jᵀ f_ext | [`rnea`], [`rnea_with_external`] |
//! | D(q) | [`crba`] |
//! | q̈ | [`aba`], [`aba_with_external`] |
//! | φ(q), C q̇ + φ | [`gravity_vector`], [`bias`] |
//! | q̈ with loops closed and joints coupled, λ | [`constrained_aba`] ([`constraint`]) |
//! | c_ijk, C(q, q̇) | [`christoffel_symbols`], [`coriolis_matrix`] |
//! | J̇; Λ, μ, p and D_X, C_X, φ_X of a task (5.3) | [`frame_jacobian_time_variation`]; [`operational_space`] |
//! | K, P | [`kinetic_energy`], [`potential_energy`] |
//! | h_g, A_g | [`centroidal_momentum`], [`centroidal_map`] |
//! | τ = Y(q, q̇, q̈) Θ, base parameters, least squares (5.40)–(5.43) | [`identification`] |
//! | RNEA, ABA over many states, a step of many robots, on all cores | [`rnea_batch`], [`aba_batch`], [`step_batch`] |
//!
//! [`kinematics`] holds inverse kinematics (numerical, and the Puma 560's closed form)
//! and the Toolbox's `jtraj` / `ctraj` trajectories.
//!
//! [`textbook`] is the chapter's Euler–Lagrange path, an independent reference;
//! [`inertia`] holds the rigid-body inertia formulas of section 5.1.
//!
//! Units are SI. Joint vectors are in the model's joint order ([`Model::joints`]).
//! A floating base or a spherical joint makes `q` longer than `q̇` (quaternions):
//! [`configuration`] holds every operation on `q` (`integrate`, `difference`,
//! `neutral`, `normalize`), with Pinocchio's conventions.
//!
//! ```
//! use lagrange::{ModelBuilder, JointSpec, JointType, JointKind, SpatialInertia, Transform, Data, rnea};
//! use nalgebra::{DVector, Matrix3, Vector3};
//!
//! // A 1 kg point mass on a 1 m massless arm, rotating about z.
//! let mut b = ModelBuilder::new("pendulum");
//! b.add_link("base", SpatialInertia::zero())
//!  .add_link("arm", SpatialInertia::from_mass_com_inertia(1.0, Vector3::new(1.0, 0.0, 0.0), Matrix3::zeros()))
//!  .add_joint(JointSpec::new("shoulder", JointType::Moving(JointKind::Revolute), "base", "arm",
//!                            Transform::identity(), Vector3::z()));
//! let model = b.build().unwrap();
//! let mut data = Data::new(&model);
//! let tau = rnea(&model, &mut data, &DVector::zeros(1), &DVector::zeros(1), &DVector::from_element(1, 2.0));
//! assert!((tau[0] - 2.0).abs() < 1e-12); // I q̈ = m l² q̈
//! ```

#![warn(missing_docs)]

pub mod actuator;
mod algorithms;
pub mod batch;
pub mod configuration;
pub mod constraint;
pub mod contact;
mod data;
pub mod dh;
pub mod identification;
pub mod inertia;
pub mod kinematics;
mod model;
pub mod robots;
pub mod simulate;
pub mod spatial;
pub mod textbook;

pub use actuator::Actuator;
pub use algorithms::*;
pub use batch::{BatchData, BatchStepError, aba_batch, rnea_batch, step_batch};
pub use constraint::{
    constrained_aba, constraint_drift, constraint_jacobian, constraint_rank, constraint_residual,
    project_configuration, project_velocity,
};
pub use data::Data;
pub use model::{
    BuildError, Components, CouplingSpec, Frame, FrameKind, Joint, JointCoupling, JointDynamics, JointKind, JointSpec,
    JointType, LoopClosure, LoopKind, LoopSpec, Model, ModelBuilder, PositionLimits, ROOT_JOINT, UNIVERSE,
};
pub use spatial::{Force, Motion, SpatialInertia, Transform};
