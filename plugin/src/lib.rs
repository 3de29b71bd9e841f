//! # bevy_lagrange — Lagrange robots in Bevy
//!
//! Puts any robot Lagrange can load into a Bevy 0.19 app, driven by the `lagrange`
//! simulator: the dynamics stay in the core, Bevy only drives it (as avian and
//! bevy_rapier do for their engines).
//!
//! - [`LagrangePlugin`] runs the public sets [`LagrangeSystems::Prepare`],
//!   [`LagrangeSystems::Step`] and [`LagrangeSystems::Writeback`] in `FixedUpdate` (or
//!   the schedule you pick), each run one step of `Time<Fixed>::timestep()` in
//!   `substeps` core steps; robots step in parallel (`Query::par_iter_mut`) on Bevy's
//!   compute task pool, each thread in one [`lagrange::simulate::Workspace`] per model
//!   shape, robots of one asset sharing one model — serially when it has one thread, which is what Bevy's default
//!   split gives on up to 3 cores (one IO, one async-compute, the rest compute, each at
//!   least one). On such machines give it every core: set `min_threads` of the
//!   `compute` policy of `TaskPoolPlugin`'s `TaskPoolOptions` to the number of cores
//!   (as the `many_robots` bench does).
//! - [`RobotAsset`]s load from `.urdf` and `.robot.toml` files ([`RobotAssetLoader`],
//!   hot reload with Bevy's file watcher), or come from the built-in library
//!   ([`BuiltinRobot`]).
//! - Thin components: spawn [`Robot`] (or [`BuiltinRobot`]) with a `Transform`; write
//!   [`JointCommand`] (and [`JointState`] to teleport); read [`JointState`] and
//!   [`Actuators`]; [`RobotSimulation`] holds the core simulator and state.
//! - A [`RobotRoot`] child turns the model's up (against gravity: +z for URDF) into
//!   Bevy's +Y with one rotation; under it, one [`RobotLink`] entity per body whose
//!   `Transform` follows forward kinematics, with its meshes (STL, OBJ, Collada DAE)
//!   or primitives and their material colours; robots without visuals (the built-ins)
//!   get rods and balls.
//! - A [`LinkDrag`] on a robot pulls a point of one link towards a target with a
//!   spring (the joints feel Jᵀ F); `LagrangeDragPlugin` (feature `picking`) does it
//!   with the mouse, as MuJoCo's viewer perturbs a body.
//! - The NaN guard: a robot whose state turns NaN or infinite keeps its last finite
//!   state, stops, is logged (`NaN or infinity found in robot … joint …`) and reported
//!   as a [`RobotDiverged`] message.
//!
//! Units are SI (m, rad, s, N m, A, V); joint vectors are in the model's joint order
//! (`model.joints()`); link poses are in the model's frame (z up for URDF), below the
//! root's rotation.
//!
//! | feature | default | what it adds |
//! |---|---|---|
//! | `render` | yes | meshes ([`mesh::TriangleMesh`], through `mesh-loader`), materials, primitives for visual-less robots, debug drawing ([`LagrangeDebugPlugin`], [`LagrangeGizmos`]); pulls `bevy_pbr` and `bevy_gizmos` |
//! | `picking` | yes | dragging a link with the mouse ([`LagrangeDragPlugin`], a [`LinkDrag`] spring); pulls `bevy_picking` with its mesh backend; implies `render` |
//!
//! Without `render` (or when the app has no `Assets<Mesh>` / `Assets<StandardMaterial>`,
//! as under `MinimalPlugins`) the plugin simulates and spawns link entities with
//! transforms only, with the same results.
//!
//! ```no_run
//! use bevy::prelude::*;
//! use bevy_lagrange::{JointCommand, JointState, LagrangePlugin, LagrangeSystems, Robot};
//! use lagrange::simulate::Command;
//!
//! fn setup(mut commands: Commands, server: Res<AssetServer>) {
//!     commands.spawn((Robot(server.load("ur5/ur5_robot.urdf")), Transform::default()));
//! }
//!
//! fn hold_the_elbow(mut robots: Query<(&JointState, &mut JointCommand)>) {
//!     for (state, mut command) in &mut robots {
//!         let mut targets = vec![Command::Torque(0.0); state.q.len()];
//!         targets[2] = Command::Position { q: 1.0, qd: 0.0 };
//!         command.0 = targets;
//!     }
//! }
//!
//! App::new()
//!     .add_plugins((DefaultPlugins, LagrangePlugin::new()))
//!     .insert_resource(Time::<Fixed>::from_hz(1000.0))
//!     .add_systems(Startup, setup)
//!     .add_systems(FixedUpdate, hold_the_elbow.before(LagrangeSystems::Prepare))
//!     .run();
//! ```

#![warn(missing_docs)]

mod asset;
mod bodies;
mod bounds;
mod clock;
mod collider;
mod components;
mod contacts;
mod convert;
mod diagnostics;
mod drag;
#[cfg(feature = "render")]
mod gizmos;
mod ground;
mod guard;
mod interpolation;
mod joints;
mod loader;
mod loader_settings;
#[cfg(feature = "render")]
pub mod mesh;
#[cfg(feature = "picking")]
mod picking;
mod plugin;
mod sets;
mod simulation;
#[cfg(feature = "render")]
mod skeleton;
mod spawn;
mod step;
#[cfg(feature = "render")]
mod sub_assets;
#[cfg(feature = "render")]
mod visuals;
mod world;
mod writeback;

pub use asset::RobotAsset;
pub use bodies::{BodyMass, DynamicBody, StaticBody};
pub use bounds::{PlaceOnFloor, robot_bounds};
pub use clock::LagrangeClock;
pub use collider::Collider;
pub use components::{Actuators, BuiltinRobot, JointCommand, JointState, Robot, RobotLink, RobotRoot};
pub use contacts::{RobotContact, RobotContacts, Touching};
pub use diagnostics::LagrangeDiagnosticsPlugin;
pub use drag::{DragPull, LinkDrag};
#[cfg(feature = "render")]
pub use gizmos::{LagrangeDebugPlugin, LagrangeGizmos};
pub use ground::Ground;
pub use guard::RobotDiverged;
pub use interpolation::NoInterpolation;
pub use joints::{
    JointDrive, JointEffort, JointLimitReached, JointPosition, JointVelocity, MotorCurrent, RobotJoint, RobotJoints,
};
pub use loader::{RobotAssetLoader, RobotLoadError};
pub use loader_settings::RobotLoaderSettings;
#[cfg(feature = "picking")]
pub use picking::{LagrangeDragPlugin, LinkGrab};
pub use plugin::{LagrangePlugin, LagrangeSettings};
pub use sets::LagrangeSystems;
pub use simulation::RobotSimulation;
pub use spawn::{RobotSpawnFailed, RobotSpawned};
#[cfg(feature = "render")]
pub use sub_assets::{VisualSubAssets, material_label, mesh_label};
pub use world::{LagrangeWorld, WORLD_GRAVITY};

/// What a user of the plugin needs, with the core's types that appear in its components
/// (`use bevy_lagrange::prelude::*;`: no direct dependency on `lagrange` needed).
pub mod prelude {
    pub use crate::{
        Actuators, BuiltinRobot, Collider, DynamicBody, Ground, JointCommand, JointDrive, JointEffort,
        JointLimitReached, JointPosition, JointState, JointVelocity, LagrangeClock, LagrangeDiagnosticsPlugin,
        LagrangePlugin, LagrangeSettings, LagrangeSystems, LinkDrag, MotorCurrent, NoInterpolation, PlaceOnFloor,
        Robot, RobotAsset, RobotContacts, RobotDiverged, RobotJoint, RobotJoints, RobotLink, RobotLoaderSettings,
        RobotRoot, RobotSimulation, RobotSpawnFailed, RobotSpawned, StaticBody,
    };
    /// The core's [`lagrange::simulate::Command`] (a torque, current, voltage or
    /// position / velocity target) under another name: Bevy's prelude has a `Command`
    /// trait, and two glob imports of one name would make every use ambiguous.
    pub use lagrange::simulate::Command as Drive;
    pub use lagrange::simulate::{Controller, Gains, Integrator};
    /// A repair of `lagrange check`, for [`crate::RobotLoaderSettings::repairs`].
    pub use lagrange_cad::check::RepairKind;

    #[cfg(feature = "render")]
    pub use crate::{LagrangeDebugPlugin, LagrangeGizmos};
    #[cfg(feature = "picking")]
    pub use crate::{LagrangeDragPlugin, LinkGrab};
}
