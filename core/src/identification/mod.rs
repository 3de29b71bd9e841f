//! Parameter identification, the chapter's (5.40)–(5.43): the torques are linear in the
//! standard parameters, τ = Y(q, q̇, q̈) Θ (5.40); stacking Y over a motion and solving
//! the least squares Θ = (ȲᵀȲ)⁻¹Ȳᵀτ̄ (5.43) identifies the base parameters (the
//! combinations of Θ the torques determine, (5.42) for the RR arm of example 5.4).
//!
//! | step | items |
//! |---|---|
//! | Θ: ten inertial parameters per body, armature and friction per joint | [`StandardParameters`] |
//! | Y(q, q̇, q̈) | [`regressor`] |
//! | base parameters β = A Θ, base regressor | [`BaseParameters`] |
//! | an exciting Fourier trajectory within the limits | [`excite`], [`FourierTrajectory`] |
//! | weighted least squares with standard deviations | [`weighted_least_squares`] |
//! | physical consistency of the result | [`nearest_standard`], [`inconsistencies`] |
//! | q̇, q̈ from logged q | [`zero_phase_lowpass`], [`derivative`] |
//!
//! ```
//! use lagrange::identification::{BaseParameters, StandardParameters, regressor};
//! use lagrange::{Data, robots};
//! use nalgebra::{DMatrix, DVector};
//!
//! let model = robots::builtin("rr_payload").unwrap().model;
//! let parameters = StandardParameters::new(&model, false);
//! let base = BaseParameters::new(&model, &parameters);
//! assert_eq!((parameters.len(), base.rank()), (20, 6));
//! let (q, qd, qdd) = (DVector::from_vec(vec![0.3, -0.2]), DVector::from_vec(vec![1.0, 0.5]), DVector::from_vec(vec![0.2, -1.0]));
//! let mut data = Data::new(&model);
//! let mut y = DMatrix::zeros(2, parameters.len());
//! regressor(&model, &mut data, &parameters, &q, &qd, &qdd, &mut y);
//! let tau = lagrange::rnea(&model, &mut data, &q, &qd, &qdd).clone();
//! let beta = base.project(&parameters.values(&model));
//! assert!((base.reduce(&y) * beta - tau).norm() < 1e-12);
//! ```

mod base;
mod consistency;
mod differentiation;
mod excitation;
mod fourier;
mod least_squares;
mod parameters;
mod regressor;
mod sampling;

pub use base::{BaseParameters, RANK_TOLERANCE};
pub use consistency::{Inconsistency, inconsistencies, nearest_standard};
pub use differentiation::{derivative, zero_phase_lowpass};
pub use excitation::{Excitation, ExcitationOptions, condition_number, excite, feasible};
pub use fourier::FourierTrajectory;
pub use least_squares::{Estimate, LeastSquaresError, weighted_least_squares};
pub use parameters::{Friction, INERTIAL, Inertial, Parameter, StandardParameters};
pub use regressor::regressor;
pub use sampling::{Kronecker, position_range, sample_states};
