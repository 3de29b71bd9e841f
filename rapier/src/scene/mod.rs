//! Scenes with contact and floating bases, built on both sides and compared.
//!
//! Our side is a [`crate::world::World`] (Lagrange's simulator, the core's contact
//! solve, rapier only for free bodies); rapier's is the [`crate::RapierRobot`] twin with
//! the robot's collision shapes as colliders ([`crate::RapierRobot::attach_colliders`]),
//! a free root for a floating base, and the same ground and boxes, all solved by rapier
//! (soft contacts, `f32`). Both step by the same dt; the robot's joints are held by the
//! same PD, computed on each side from its own state at the start of each step.
//!
//! | scene | compares |
//! |---|---|
//! | [`Scene::HeldArmBox`] | the PD torques holding a two-link arm with a box on it, and the box's rest pose |
//! | [`Scene::QuadrupedStand`] | the Solo-12's base height and orientation after 2 s standing under PD |
//! | [`Scene::FreeFloat`] | the Solo-12's linear and angular momentum floating in zero gravity under joint torques |
//!
//! Each tolerance is stated (and justified) beside its constant in the scene's module.

mod check;
mod error;
pub mod free_float;
pub mod held_arm_box;
mod momentum;
mod pd;
pub mod quadruped_stand;
pub mod solo;
mod twin;

use std::str::FromStr;

pub use check::{Check, SceneReport};
pub use error::SceneError;

/// A scene of `lagrange compare-rapier --scene NAME`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scene {
    /// `held-arm-box` ([`held_arm_box`]).
    HeldArmBox,
    /// `quadruped-stand` ([`quadruped_stand`]).
    QuadrupedStand,
    /// `free-float` ([`free_float`]).
    FreeFloat,
}

impl Scene {
    /// Every scene.
    pub const ALL: [Scene; 3] = [Scene::HeldArmBox, Scene::QuadrupedStand, Scene::FreeFloat];

    /// The scene's name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Scene::HeldArmBox => "held-arm-box",
            Scene::QuadrupedStand => "quadruped-stand",
            Scene::FreeFloat => "free-float",
        }
    }

    /// Builds and runs the scene on both sides.
    pub fn run(self) -> Result<SceneReport, SceneError> {
        match self {
            Scene::HeldArmBox => held_arm_box::run(),
            Scene::QuadrupedStand => quadruped_stand::run(),
            Scene::FreeFloat => free_float::run(),
        }
    }
}

impl FromStr for Scene {
    type Err = SceneError;

    fn from_str(name: &str) -> Result<Self, Self::Err> {
        Scene::ALL.into_iter().find(|s| s.name() == name).ok_or_else(|| SceneError::Unknown {
            name: name.to_string(),
            known: Scene::ALL.map(Scene::name).join(", "),
        })
    }
}
