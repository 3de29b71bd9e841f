//! The plugin: assets, components, system sets and their systems.

use std::sync::{Arc, OnceLock};

use bevy::app::{App, FixedUpdate, Plugin, PreUpdate, RunFixedMainLoop, RunFixedMainLoopSystems};
use bevy::asset::io::file::FileAssetReader;
use bevy::asset::{AssetApp, AssetPlugin};
use bevy::ecs::intern::Interned;
use bevy::ecs::reflect::ReflectResource;
use bevy::ecs::resource::Resource;
use bevy::ecs::schedule::{IntoScheduleConfigs, ScheduleLabel};
use bevy::reflect::Reflect;
use lagrange::simulate::Integrator;

use crate::clock::{StepThisRun, stepping, tick};
use crate::contacts::write_contacts;
use crate::drag::apply_link_drags;
use crate::guard::report_failures;
use crate::interpolation::{Interpolation, interpolate_links};
use crate::joints::{apply_joint_drives, report_joint_limits, write_joint_components};
use crate::spawn::{despawn_changed, resolve_builtins, spawn_robots};
use crate::step::{apply_inputs, step_robots};
use crate::world::{sync_world, write_body_transforms};
use crate::writeback::{write_joint_states, write_link_transforms};
use crate::{
    Actuators, BodyMass, BuiltinRobot, Collider, DynamicBody, Ground, JointCommand, JointDrive, JointEffort,
    JointLimitReached, JointPosition, JointState, JointVelocity, LagrangeClock, LagrangeSystems, LagrangeWorld,
    LinkDrag, MotorCurrent, NoInterpolation, PlaceOnFloor, Robot, RobotAsset, RobotAssetLoader, RobotContacts,
    RobotDiverged, RobotJoint, RobotJoints, RobotLink, RobotRoot, RobotSpawnFailed, RobotSpawned, StaticBody,
};

/// Simulates robots with Lagrange in a Bevy app.
///
/// Registers [`RobotAsset`] and its loader (`.urdf`, `.robot.toml`), the
/// [`RobotDiverged`] and [`RobotSpawnFailed`] messages and the [`LagrangeSettings`] resource, and runs
/// [`LagrangeSystems::Prepare`], [`LagrangeSystems::Step`] and
/// [`LagrangeSystems::Writeback`] in that order in its schedule ([`FixedUpdate`] by
/// default). Each run of the schedule is one step of `Time<Fixed>::timestep()`, made of
/// `substeps` core steps, whatever the schedule (the fixed clock's step is used in
/// `Update` too). Needs Bevy's `AssetPlugin` (added before this plugin) and a time
/// plugin (`MinimalPlugins` or `DefaultPlugins`).
///
/// ```no_run
/// use bevy::prelude::*;
/// use bevy_lagrange::{BuiltinRobot, LagrangePlugin};
///
/// App::new()
///     .add_plugins((MinimalPlugins, AssetPlugin::default(), LagrangePlugin::new().with_substeps(2)))
///     .insert_resource(Time::<Fixed>::from_hz(1000.0))
///     .add_systems(Startup, |mut commands: Commands| {
///         commands.spawn((BuiltinRobot("puma560".into()), Transform::default()));
///     })
///     .run();
/// ```
#[derive(Debug, Clone)]
pub struct LagrangePlugin {
    schedule: Interned<dyn ScheduleLabel>,
    substeps: u32,
    integrator: Integrator,
    ground: Option<Ground>,
    interpolation: Option<bool>,
}

/// Whether the loader makes mesh sub-assets, known once the plugin is finished (an app
/// updated by hand without `App::finish` loads without them).
#[derive(Resource)]
struct SubAssets(Arc<OnceLock<bool>>);

/// The simulation settings of every robot, from [`LagrangePlugin`]; change them at run
/// time (each robot's simulator is rebuilt, commands, controller and wrenches kept).
/// Reflected as an opaque value (the core's `Integrator` is not reflected).
#[derive(Resource, Reflect, Clone, Copy, Debug, PartialEq)]
#[reflect(opaque, Resource, Debug, PartialEq, Clone)]
pub struct LagrangeSettings {
    /// Core steps per fixed step (at least 1): each is `Time<Fixed>::timestep() / substeps`.
    pub substeps: u32,
    /// The integrator of every robot.
    pub integrator: Integrator,
}

impl Default for LagrangePlugin {
    fn default() -> Self {
        Self::new()
    }
}

impl LagrangePlugin {
    /// In [`FixedUpdate`], one substep, RK4 (a Puma 560 step takes about 7 µs: at 1 kHz,
    /// well over a hundred robots fit on one core, and the motion is fourth-order
    /// accurate, as the `lagrange` tool's default).
    pub fn new() -> Self {
        Self {
            schedule: FixedUpdate.intern(),
            substeps: 1,
            integrator: Integrator::Rk4,
            ground: None,
            interpolation: None,
        }
    }

    /// Runs the systems in `label` instead of [`FixedUpdate`] (for example
    /// `FixedPostUpdate`, or `Update` for one step per frame).
    pub fn in_schedule(mut self, label: impl ScheduleLabel) -> Self {
        self.schedule = label.intern();
        self
    }

    /// `n` core steps per fixed step (0 counts as 1).
    pub fn with_substeps(mut self, n: u32) -> Self {
        self.substeps = n.max(1);
        self
    }

    /// A [`Ground`] plane at `height` \[m\] (Bevy's y) with the default surface: robots
    /// and bodies then live in a [`LagrangeWorld`] and stand on it.
    pub fn with_ground(mut self, height: f64) -> Self {
        self.ground = Some(Ground::at(height));
        self
    }

    /// Whether the links' `Transform`s are blended between the last two fixed steps
    /// every frame (after the fixed main loop), so that motion is smooth whatever the
    /// frame rate: the drawn pose lags the physics by one step. By default on when the
    /// plugin runs in [`FixedUpdate`] in an app that renders (the `render` feature and
    /// Bevy's `Assets<Mesh>`), off otherwise, so a headless run reads each step's poses
    /// as they are. Inside the fixed schedule, after [`LagrangeSystems::Writeback`], a
    /// link's `Transform` is always the step's pose. A robot entity with
    /// [`crate::NoInterpolation`] opts out.
    pub fn with_interpolation(mut self, on: bool) -> Self {
        self.interpolation = Some(on);
        self
    }

    /// The integrator (RK4 by default).
    pub fn with_integrator(mut self, integrator: Integrator) -> Self {
        self.integrator = integrator;
        self
    }
}

impl Plugin for LagrangePlugin {
    fn build(&self, app: &mut App) {
        let Some(assets) = app.get_added_plugins::<AssetPlugin>().first().map(|p| p.file_path.clone()) else {
            panic!("LagrangePlugin needs Bevy's AssetPlugin: add AssetPlugin (or DefaultPlugins) before it");
        };
        let root = FileAssetReader::get_base_path().join(assets);
        let sub_assets = Arc::new(OnceLock::new());
        if let Some(ground) = self.ground {
            app.insert_resource(ground);
        }
        app.register_type::<Robot>()
            .register_type::<BuiltinRobot>()
            .register_type::<JointState>()
            .register_type::<JointCommand>()
            .register_type::<Actuators>()
            .register_type::<RobotRoot>()
            .register_type::<RobotLink>()
            .register_type::<RobotJoint>()
            .register_type::<RobotJoints>()
            .register_type::<JointPosition>()
            .register_type::<JointVelocity>()
            .register_type::<JointEffort>()
            .register_type::<MotorCurrent>()
            .register_type::<JointDrive>()
            .register_type::<RobotContacts>()
            .register_type::<StaticBody>()
            .register_type::<DynamicBody>()
            .register_type::<BodyMass>()
            .register_type::<Collider>()
            .register_type::<Ground>()
            .register_type::<NoInterpolation>()
            .register_type::<PlaceOnFloor>()
            .register_type::<LinkDrag>()
            .register_type::<LagrangeSettings>()
            .register_type::<LagrangeClock>();
        app.init_asset::<RobotAsset>()
            .register_asset_loader(RobotAssetLoader { root, sub_assets: sub_assets.clone() })
            .insert_resource(SubAssets(sub_assets))
            .add_message::<RobotDiverged>()
            .add_message::<RobotSpawnFailed>()
            .add_message::<RobotSpawned>()
            .add_message::<JointLimitReached>()
            .init_resource::<LagrangeClock>()
            .init_resource::<StepThisRun>()
            .insert_resource(LagrangeSettings { substeps: self.substeps, integrator: self.integrator })
            .init_resource::<LagrangeWorld>()
            .insert_resource(Interpolation(self.interpolation.unwrap_or(false)))
            .add_systems(RunFixedMainLoop, interpolate_links.in_set(RunFixedMainLoopSystems::AfterFixedMainLoop))
            .configure_sets(
                self.schedule,
                (LagrangeSystems::Prepare, LagrangeSystems::Step, LagrangeSystems::Writeback).chain(),
            )
            .add_systems(PreUpdate, despawn_changed)
            .add_systems(
                self.schedule,
                (
                    (resolve_builtins, spawn_robots, sync_world, apply_inputs, apply_joint_drives, apply_link_drags)
                        .chain()
                        .in_set(LagrangeSystems::Prepare),
                    (tick, (step_robots, report_failures).chain().run_if(stepping))
                        .chain()
                        .in_set(LagrangeSystems::Step),
                    (
                        write_joint_states,
                        write_joint_components,
                        report_joint_limits,
                        write_link_transforms,
                        write_body_transforms,
                        write_contacts,
                    )
                        .chain()
                        .in_set(LagrangeSystems::Writeback),
                ),
            );
        #[cfg(feature = "render")]
        app.init_resource::<crate::visuals::VisualCache>();
    }

    fn finish(&self, app: &mut App) {
        // The renderer's assets exist only once every plugin is built: the loader makes
        // sub-assets of them, and interpolation is on by default, only in an app that
        // renders (with the fixed schedule).
        #[cfg(feature = "render")]
        let renders = app.world().contains_resource::<bevy::asset::Assets<bevy::mesh::Mesh>>()
            && app.world().contains_resource::<bevy::asset::Assets<bevy::pbr::StandardMaterial>>();
        #[cfg(not(feature = "render"))]
        let renders = false;
        let _ = app.world().resource::<SubAssets>().0.set(renders);
        if self.interpolation.is_none() {
            let fixed = self.schedule == FixedUpdate.intern();
            app.insert_resource(Interpolation(renders && fixed));
        }
    }
}
