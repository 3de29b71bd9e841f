//! What can stop a scene.

use thiserror::Error;

use crate::RapierError;
use crate::collision::CollisionError;
use crate::contact::ContactError;
use crate::world::WorldError;

/// Why a scene could not be built or run.
#[derive(Debug, Error)]
pub enum SceneError {
    /// No scene has this name.
    #[error("no scene `{name}`; expected one of {known}")]
    Unknown {
        /// The name given.
        name: String,
        /// The scenes' names.
        known: String,
    },
    /// A bundled robot did not load (boxed: the import error is large).
    #[error("cannot load the scene's robot: {0}")]
    Import(Box<lagrange_cad::ImportError>),
    /// A robot model could not be built (a floating base added).
    #[error(transparent)]
    Build(#[from] lagrange::BuildError),
    /// A collision shape could not be made.
    #[error(transparent)]
    Collision(#[from] CollisionError),
    /// The contact detector refused a shape.
    #[error(transparent)]
    Contact(#[from] ContactError),
    /// Our world refused a setting or a step.
    #[error(transparent)]
    World(#[from] WorldError),
    /// Lagrange's simulator refused a setting.
    #[error(transparent)]
    Sim(#[from] lagrange::simulate::SimError),
    /// The rapier twin refused a setting or its state became NaN.
    #[error(transparent)]
    Rapier(#[from] RapierError),
    /// The joint torques could not be saturated (a size mismatch).
    #[error(transparent)]
    Compare(#[from] crate::compare::CompareError),
}

impl From<lagrange_cad::ImportError> for SceneError {
    fn from(error: lagrange_cad::ImportError) -> Self {
        SceneError::Import(Box::new(error))
    }
}
