//! Joints as entities: one per moving joint, under its robot, found by `Name`.

use bevy::ecs::change_detection::{DetectChanges, DetectChangesMut, Ref};
use bevy::ecs::component::Component;
use bevy::ecs::entity::Entity;
use bevy::ecs::message::{Message, MessageWriter};
use bevy::ecs::name::Name;
use bevy::ecs::reflect::ReflectComponent;
use bevy::ecs::system::Query;
use bevy::log::warn;
use bevy::reflect::Reflect;
use bevy::reflect::std_traits::ReflectDefault;
use lagrange::simulate::Command;

use crate::RobotSimulation;

/// A moving joint of a robot: an entity spawned with the robot, a child of the robot
/// entity, named (`Name`) as the joint in the description. One-degree-of-freedom joints
/// (revolute, continuous, prismatic) also carry [`JointPosition`], [`JointVelocity`],
/// [`JointEffort`] and [`MotorCurrent`], written in [`crate::LagrangeSystems::Writeback`]
/// only when their value changed (so `Changed<JointPosition>` means the joint moved),
/// and take a [`JointDrive`]. A spherical joint or a floating base has the entity and its
/// name; its coordinates are in the robot's [`crate::JointState`].
#[derive(Component, Reflect, Clone, Copy, Debug, PartialEq, Eq)]
#[reflect(Component, Debug, PartialEq, Clone)]
pub struct RobotJoint {
    /// The robot entity (the one with [`crate::Robot`]).
    pub robot: Entity,
    /// The joint's index in `model.joints()`; it moves body `index + 1`.
    pub index: usize,
    /// Its first velocity coordinate (`model.idx_v(index)`): its entry in
    /// [`crate::JointState::qd`], [`crate::JointCommand`] and [`crate::Actuators`].
    pub dof: usize,
}

/// The robot's joint entities in `model.joints()` order (on the robot entity).
#[derive(Component, Reflect, Clone, Debug, Default, PartialEq)]
#[reflect(Component, Debug, Default, PartialEq, Clone)]
pub struct RobotJoints(pub Vec<Entity>);

/// \[rad or m\] a one-degree-of-freedom joint's position.
#[derive(Component, Reflect, Clone, Copy, Debug, Default, PartialEq)]
#[reflect(Component, Debug, Default, PartialEq, Clone)]
pub struct JointPosition(pub f64);

/// \[rad/s or m/s\] a one-degree-of-freedom joint's velocity.
#[derive(Component, Reflect, Clone, Copy, Debug, Default, PartialEq)]
#[reflect(Component, Debug, Default, PartialEq, Clone)]
pub struct JointVelocity(pub f64);

/// \[N m or N\] the torque (or force) the joint's actuator applied in the last step, as
/// [`crate::Actuators::torque`].
#[derive(Component, Reflect, Clone, Copy, Debug, Default, PartialEq)]
#[reflect(Component, Debug, Default, PartialEq, Clone)]
pub struct JointEffort(pub f64);

/// \[A\] the joint's motor current at the end of the last step (zero without a DC motor).
#[derive(Component, Reflect, Clone, Copy, Debug, Default, PartialEq)]
#[reflect(Component, Debug, Default, PartialEq, Clone)]
pub struct MotorCurrent(pub f64);

/// The command of one joint, on its [`RobotJoint`] entity: applied in
/// [`crate::LagrangeSystems::Prepare`] whenever it changed (after the robot's
/// [`crate::JointCommand`], so it wins for its joint), held until the next. Insert it on
/// the entity whose `Name` is the joint's to drive a joint by name. Reflected as an
/// opaque value (the core's [`Command`] is not reflected).
#[derive(Component, Reflect, Clone, Copy, Debug, PartialEq)]
#[reflect(opaque, Component, Debug, PartialEq, Clone)]
pub struct JointDrive(pub Command);

/// Sent (read it with `MessageReader<JointLimitReached>`) when a one-degree-of-freedom
/// joint with enforced position limits reaches one: once as its position gets to or
/// beyond the limit, again only after it has come back inside.
#[derive(Message, Clone, Debug, PartialEq)]
pub struct JointLimitReached {
    /// The robot entity.
    pub robot: Entity,
    /// The joint's [`RobotJoint`] entity.
    pub joint: Entity,
    /// The joint's name.
    pub name: String,
    /// \[rad or m\] the limit reached (the lower or the upper one).
    pub limit: f64,
    /// \[rad or m\] the joint's position at the end of the step.
    pub position: f64,
}

/// Whether a joint was at (or beyond) a position limit after the last step.
#[derive(Component, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct AtLimit(bool);

/// Sends [`JointLimitReached`] for each joint that got to a limit in the last step.
pub(crate) fn report_joint_limits(
    robots: Query<&RobotSimulation>,
    mut joints: Query<(Entity, &RobotJoint, &Name, &JointPosition, &mut AtLimit)>,
    mut out: MessageWriter<JointLimitReached>,
) {
    for (entity, joint, name, position, mut at_limit) in &mut joints {
        let Ok(sim) = robots.get(joint.robot) else { continue };
        let Some(limits) = sim.model().joints()[joint.index].limits.filter(|l| l.enforced) else { continue };
        let q = position.0;
        let reached = if q <= limits.lower {
            Some(limits.lower)
        } else if q >= limits.upper {
            Some(limits.upper)
        } else {
            None
        };
        if let Some(limit) = reached
            && !at_limit.0
        {
            out.write(JointLimitReached {
                robot: joint.robot,
                joint: entity,
                name: name.to_string(),
                limit,
                position: q,
            });
        }
        at_limit.set_if_neq(AtLimit(reached.is_some()));
    }
}

/// Applies each changed [`JointDrive`] to its robot.
pub(crate) fn apply_joint_drives(
    joints: Query<(Entity, &RobotJoint, Ref<JointDrive>)>,
    mut robots: Query<&mut RobotSimulation>,
) {
    for (entity, joint, drive) in &joints {
        if !drive.is_changed() {
            continue;
        }
        let Ok(mut sim) = robots.get_mut(joint.robot) else { continue };
        if let Err(e) = sim.set_command(joint.dof, drive.0) {
            warn!("joint {entity} of robot `{}`: JointDrive not applied: {e}", sim.model().name());
        }
    }
}

/// Writes each one-degree-of-freedom joint's [`JointPosition`], [`JointVelocity`],
/// [`JointEffort`] and [`MotorCurrent`] from its robot, each only when it changed.
pub(crate) fn write_joint_components(
    robots: Query<&RobotSimulation>,
    mut joints: Query<(&RobotJoint, &mut JointPosition, &mut JointVelocity, &mut JointEffort, &mut MotorCurrent)>,
) {
    joints.par_iter_mut().for_each(|(joint, mut q, mut qd, mut effort, mut current)| {
        let Ok(sim) = robots.get(joint.robot) else { return };
        let state = sim.state();
        let iq = sim.model().idx_q(joint.index);
        q.set_if_neq(JointPosition(state.q[iq]));
        qd.set_if_neq(JointVelocity(state.qd[joint.dof]));
        effort.set_if_neq(JointEffort(sim.simulator().applied_torque()[joint.dof]));
        current.set_if_neq(MotorCurrent(state.current[joint.dof]));
    });
}
