//! Which standard parameters `regressor`, `excite` and `identify` use, and the model
//! checks they share.

use clap::Args;
use lagrange::identification::{BaseParameters, StandardParameters};
use lagrange::{Actuator, Model};

/// `--rigid` and `--actuators`.
#[derive(Args, Clone, Copy, Debug, Default)]
pub struct ParameterArgs {
    /// Rigid-body parameters only (ten per body), even when the model has actuators.
    #[arg(long, conflicts_with = "actuators")]
    pub rigid: bool,
    /// Add each joint's armature, viscous and Coulomb ± friction (and Stribeck static
    /// levels) to Θ even when the model's actuators are ideal. By default they are in Θ
    /// when some joint has an actuator or joint friction.
    #[arg(long)]
    pub actuators: bool,
}

/// Why a model cannot be identified.
#[derive(Debug, thiserror::Error)]
pub enum ModelError {
    /// A spherical or floating joint.
    #[error("robot `{name}`: identification takes joints with one degree of freedom; `{joint}` is a {kind} joint")]
    NotScalar {
        /// The robot.
        name: String,
        /// The joint.
        joint: String,
        /// Its kind.
        kind: String,
    },
    /// Loops or couplings: the torques are not the tree's.
    #[error(
        "robot `{name}` has loop closures or coupled joints, whose forces the regressor leaves out; identify the open tree (`--mimic independent` for couplings)"
    )]
    Constrained {
        /// The robot.
        name: String,
    },
    /// Nothing moves.
    #[error("robot `{name}` has no moving joint: there is nothing to identify")]
    NothingToMove {
        /// The robot.
        name: String,
    },
}

impl ParameterArgs {
    /// The standard parameters of `model` these switches select, and their base set.
    pub fn parameters(&self, model: &Model) -> Result<(StandardParameters, BaseParameters), ModelError> {
        let name = model.name().to_string();
        if model.nv() == 0 {
            return Err(ModelError::NothingToMove { name });
        }
        if let Some(j) = model.joints().iter().find(|j| !j.kind.is_scalar()) {
            return Err(ModelError::NotScalar { name, joint: j.name.clone(), kind: j.kind.name().to_string() });
        }
        if model.has_constraints() {
            return Err(ModelError::Constrained { name });
        }
        let declared = model
            .joints()
            .iter()
            .any(|j| j.actuator != Actuator::default() || j.dynamics.damping != 0.0 || j.dynamics.friction != 0.0);
        let parameters = StandardParameters::new(model, !self.rigid && (self.actuators || declared));
        let base = BaseParameters::new(model, &parameters);
        Ok((parameters, base))
    }
}
