//! Physical consistency of identified base parameters.
//!
//! Base parameters β fix only r combinations of the p standard parameters. Of the
//! standard parameters that reproduce β (A Θ = β), we take the one nearest the
//! model's nominal Θ₀ in the Euclidean norm (SI units):
//! Θ* = Θ₀ + Aᵀ (A Aᵀ)⁻¹ (β − A Θ₀). The identification is **physically consistent**
//! when Θ* is: every body the model gives mass has mass > 0, a body the model leaves
//! massless stays massless (|m| ≤ tolerance); every body's rotational inertia about its
//! centre of mass (about its origin for a massless body) has principal moments ≥ 0
//! that satisfy the triangle inequality (the largest at most the sum of the other two);
//! every armature and viscous coefficient is ≥ 0, every positive Coulomb or static level
//! ≥ 0 and every negative one ≤ 0. The tolerance is 1e-9 of the largest |Θ₀| entry.

use nalgebra::{DMatrix, DVector};

use super::base::BaseParameters;
use super::parameters::{Friction, INERTIAL, Parameter, StandardParameters, inertia_of};

/// A way in which standard parameters are not those of real bodies and actuators.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Inconsistency {
    /// A body's mass is not positive (or a massless body gained mass).
    #[error("{body}: mass {mass:.6e} kg (the model's is {nominal:.6e} kg)")]
    Mass {
        /// The body's link.
        body: String,
        /// \[kg\]
        mass: f64,
        /// \[kg\] the model's.
        nominal: f64,
    },
    /// A body's inertia about its centre of mass is not a physical tensor.
    #[error(
        "{body}: principal moments {principal:?} kg m² about the centre of mass are negative or violate the triangle inequality"
    )]
    Inertia {
        /// The body's link.
        body: String,
        /// [kg m²] ascending.
        principal: [f64; 3],
    },
    /// An actuator coefficient has the wrong sign.
    #[error("{parameter} = {value:.6e} has the wrong sign")]
    Sign {
        /// The parameter's name.
        parameter: String,
        /// Its value.
        value: f64,
    },
}

/// Θ* = Θ₀ + Aᵀ (A Aᵀ)⁻¹ (β − A Θ₀): the standard parameters nearest `nominal` whose
/// base parameters are `beta`.
pub fn nearest_standard(base: &BaseParameters, nominal: &DVector<f64>, beta: &DVector<f64>) -> DVector<f64> {
    let a: DMatrix<f64> = base.map();
    let gap = beta - &a * nominal;
    let aat = &a * a.transpose();
    // A has the identity in the kept columns, so A Aᵀ is positive definite.
    let step = aat.cholesky().map_or_else(|| DVector::zeros(gap.len()), |c| c.solve(&gap));
    nominal + a.transpose() * step
}

/// Every inconsistency of the standard parameters `theta` (see the module's
/// definition), judged against the model's `nominal` ones.
///
/// # Panics
/// When `theta` or `nominal` does not have one entry per parameter.
pub fn inconsistencies(
    parameters: &StandardParameters,
    nominal: &DVector<f64>,
    theta: &DVector<f64>,
) -> Vec<Inconsistency> {
    assert!(theta.len() == parameters.len() && nominal.len() == parameters.len(), "one value per parameter");
    let tol = 1e-9 * nominal.amax().max(f64::MIN_POSITIVE);
    let names = parameters.names();
    let body_of = |name: &str| name.rsplit_once('.').map_or(name, |(body, _)| body).to_string();
    let mut out = Vec::new();
    let mut i = 0;
    while i < parameters.len() {
        match parameters.parameters()[i] {
            Parameter::Body { .. } => {
                let values: Vec<f64> = theta.rows(i, INERTIAL.len()).iter().copied().collect();
                let body = body_of(&names[i]);
                let (mass, nominal_mass) = (values[0], nominal[i]);
                let massive = nominal_mass > tol;
                if (massive && mass <= 0.0) || (!massive && mass.abs() > tol) {
                    out.push(Inconsistency::Mass { body: body.clone(), mass, nominal: nominal_mass });
                }
                let principal = crate::inertia::principal_moments(&inertia_of(&values).inertia_com());
                if principal[0] < -tol || principal[2] > principal[0] + principal[1] + tol {
                    out.push(Inconsistency::Inertia { body, principal });
                }
                i += INERTIAL.len();
            }
            Parameter::Joint { which, .. } => {
                let value = theta[i];
                let wrong = match which {
                    Friction::Armature | Friction::Viscous | Friction::Coulomb(true) | Friction::Static(true) => {
                        value < -tol
                    }
                    Friction::Coulomb(false) | Friction::Static(false) => value > tol,
                };
                if wrong {
                    out.push(Inconsistency::Sign { parameter: names[i].clone(), value });
                }
                i += 1;
            }
        }
    }
    out
}
