//! The public system sets.

use bevy::ecs::schedule::SystemSet;

/// The phases of one simulation step, in this order, in the plugin's schedule
/// ([`bevy::app::FixedUpdate`] by default). Order your systems against them: write
/// [`crate::JointCommand`] or [`crate::JointState`] before `Prepare`, read the results after
/// `Writeback`.
#[derive(SystemSet, Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum LagrangeSystems {
    /// Spawns robots whose asset has loaded (their link entities and visuals), then
    /// applies changed [`crate::JointCommand`]s, teleports from [`crate::JointState`]
    /// and computes each [`crate::LinkDrag`]'s pull.
    Prepare,
    /// Advances every robot by one fixed step (in parallel), then reports the robots
    /// that diverged ([`crate::RobotDiverged`]).
    Step,
    /// Writes [`crate::JointState`], [`crate::Actuators`] and the link entities'
    /// `Transform`s (forward kinematics).
    Writeback,
}
