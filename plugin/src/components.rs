//! The thin components a user puts on a robot entity and reads back.

use bevy::asset::Handle;
#[cfg(feature = "render")]
use bevy::camera::visibility::Visibility;
use bevy::ecs::component::Component;
use bevy::ecs::entity::Entity;
use bevy::ecs::reflect::ReflectComponent;
use bevy::reflect::Reflect;
use bevy::reflect::std_traits::ReflectDefault;
use bevy::transform::components::Transform;
use lagrange::simulate::Command;

use crate::RobotAsset;

/// A simulated robot from a loaded [`RobotAsset`] (a `.urdf` or `.robot.toml` file, or
/// one added to `Assets<RobotAsset>`). `commands.spawn(Robot(handle))` is enough: it
/// requires a `Transform` (and `Visibility` with the `render` feature), [`JointState`],
/// [`JointCommand`] and [`Actuators`]; once the asset is loaded the plugin fills them,
/// adds [`crate::RobotSimulation`] and a child [`RobotRoot`] that carries the link
/// entities.
///
/// Replacing the handle, or the file changing on disk (with Bevy's file watcher on),
/// respawns the robot from the new asset at its initial state.
#[derive(Component, Reflect, Clone, Debug)]
#[reflect(Component, Debug, Clone)]
#[require(Transform, JointState, JointCommand, Actuators)]
#[cfg_attr(feature = "render", require(Visibility))]
pub struct Robot(pub Handle<RobotAsset>);

/// A built-in robot of [`lagrange::robots::names`] (`"puma560"`, `"scara"`, …), spawned
/// like a [`Robot`] whose asset is [`RobotAsset::from_builtin`]; the plugin adds the
/// [`Robot`] handle. An unknown name is logged as an error, listing the known ones.
#[derive(Component, Reflect, Clone, Debug, PartialEq, Eq)]
#[reflect(Component, Debug, PartialEq, Clone)]
#[require(Transform, JointState, JointCommand, Actuators)]
#[cfg_attr(feature = "render", require(Visibility))]
pub struct BuiltinRobot(pub String);

/// The joint positions and velocities, in the model's joint order
/// (`model.joints()`): `q` [rad or m] with `nq` entries (a floating base's
/// `[x, y, z, qx, qy, qz, qw]` first, see `lagrange::configuration`), `qd`
/// [rad/s or m/s] with `nv`.
///
/// Written in [`crate::LagrangeSystems::Writeback`]. Writing it yourself teleports the
/// robot: in the next [`crate::LagrangeSystems::Prepare`] a state that differs from the
/// simulated one replaces it (and restarts a robot stopped by the NaN guard). Present
/// before the robot spawns and of the right size, it is the initial state instead of
/// the asset's.
#[derive(Component, Reflect, Clone, Debug, Default, PartialEq)]
#[reflect(Component, Debug, Default, PartialEq, Clone)]
pub struct JointState {
    /// [rad or m] joint positions (`nq` entries).
    pub q: Vec<f64>,
    /// [rad/s or m/s] joint velocities (`nv` entries).
    pub qd: Vec<f64>,
}

/// The command of every joint, in the model's joint order: torque [N m or N], motor
/// current \[A\] or voltage \[V\], or a position / velocity target for the simulator's
/// controller. Read in [`crate::LagrangeSystems::Prepare`] whenever it changed; each
/// command holds until the next. Empty (the default) leaves the commands as they are
/// (zero torque at spawn).
///
/// Reflected as an opaque value (the core's [`Command`] is not reflected).
#[derive(Component, Reflect, Clone, Debug, Default, PartialEq)]
#[reflect(opaque, Component, Debug, Default, PartialEq, Clone)]
pub struct JointCommand(pub Vec<Command>);

/// What the actuators did in the last step, in the model's joint order (read only:
/// written in [`crate::LagrangeSystems::Writeback`]).
#[derive(Component, Reflect, Clone, Debug, Default, PartialEq)]
#[reflect(Component, Debug, Default, PartialEq, Clone)]
pub struct Actuators {
    /// [N m or N] joint torques applied by the actuators (after saturation), as the
    /// integrator's last evaluation in the step computed them (for RK4 its fourth stage).
    pub torque: Vec<f64>,
    /// \[A\] motor currents at the end of the step (zero for joints without a DC motor).
    pub current: Vec<f64>,
}

/// The child of a robot entity that turns the model's frame into Bevy's: its
/// rotation takes the model's up (against gravity, +z when there is none) to Bevy's
/// +Y. Its children are the robot's [`RobotLink`] entities.
#[derive(Component, Reflect, Clone, Copy, Debug, PartialEq, Eq)]
#[reflect(Component, Debug, PartialEq, Clone)]
pub struct RobotRoot {
    /// The robot entity (the one with [`Robot`]).
    pub robot: Entity,
}

/// A link entity: one per body of the model (body 0 is the base, welded to the
/// world), a child of the robot's [`RobotRoot`]. Its `Transform` is the body's pose in
/// the model's frame (`x_world_body`), from forward kinematics in
/// [`crate::LagrangeSystems::Writeback`]; its children carry the body's visuals.
#[derive(Component, Reflect, Clone, Copy, Debug, PartialEq, Eq)]
#[reflect(Component, Debug, PartialEq, Clone)]
pub struct RobotLink {
    /// The robot entity (the one with [`Robot`]).
    pub robot: Entity,
    /// Body index in the model (`0..model.n_bodies()`); body `i ≥ 1` is moved by joint
    /// `i - 1` of `model.joints()`, whose coordinates in [`JointState`] start at
    /// `model.idx_q(i - 1)` and `model.idx_v(i - 1)`.
    pub body: usize,
}
