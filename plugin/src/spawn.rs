//! Robots come alive: built-in names become assets, loaded assets become simulated
//! robots with a root and link entities, changed assets respawn.

use std::collections::HashMap;
use std::sync::Arc;

use bevy::asset::{AssetEvent, AssetId, AssetServer, Assets, Handle};
use bevy::ecs::component::Component;
use bevy::ecs::entity::Entity;
use bevy::ecs::hierarchy::ChildOf;
use bevy::ecs::message::{Message, MessageReader, MessageWriter};
use bevy::ecs::name::Name;
use bevy::ecs::query::{Has, Without};
use bevy::ecs::system::{Commands, Local, Query, Res, ResMut};
use bevy::log::{error, info, warn};
use bevy::math::Vec3;
use bevy::transform::components::Transform;
use lagrange::Model;
use lagrange::simulate::SimState;
use lagrange_rapier::collision::MeshMode;
use lagrange_rapier::contact::RobotDetector;
use nalgebra::DVector;

use crate::bounds::{PlaceOnFloor, robot_bounds};
use crate::clock::CoreStep;
use crate::convert::{to_bevy, up_rotation};
use crate::interpolation::StepPoses;
use crate::joints::AtLimit;
#[cfg(feature = "render")]
use crate::visuals::{VisualAssets, VisualCache};
use crate::{
    Actuators, BuiltinRobot, Ground, JointCommand, JointEffort, JointPosition, JointState, JointVelocity, MotorCurrent,
    Robot, RobotAsset, RobotContacts, RobotJoint, RobotJoints, RobotLink, RobotRoot, RobotSimulation,
};

/// On a robot entity that cannot be spawned (unknown built-in, failed load, a step
/// the simulator refuses): it is not tried again until its handle or asset changes.
#[derive(Component)]
pub(crate) struct SpawnFailed {
    /// The asset that failed (`None` for an unknown built-in).
    asset: Option<AssetId<RobotAsset>>,
}

/// Sent (as a Bevy message: read it with `MessageReader<RobotSpawnFailed>`) once when a
/// robot cannot be spawned: an unknown built-in, an asset that failed to load (the
/// import error, with file, line and column), or a model the simulator refuses. The
/// same text is logged as an error.
#[derive(Message, Clone, Debug, PartialEq)]
pub struct RobotSpawnFailed {
    /// The robot entity.
    pub robot: Entity,
    /// Why it was not spawned.
    pub message: String,
}

/// Sent once when a robot has spawned: its simulation, joints and links exist (from
/// the next system on). Read it with `MessageReader<RobotSpawned>`.
#[derive(Message, Clone, Debug, PartialEq)]
pub struct RobotSpawned {
    /// The robot entity.
    pub robot: Entity,
    /// The model's name.
    pub name: String,
}

/// Logs and reports a robot that cannot be spawned, and marks it so that it is not
/// tried again until its handle or asset changes.
fn spawn_failed(
    commands: &mut Commands,
    out: &mut MessageWriter<RobotSpawnFailed>,
    robot: Entity,
    asset: Option<AssetId<RobotAsset>>,
    message: String,
) {
    error!("{message}");
    commands.entity(robot).insert(SpawnFailed { asset });
    out.write(RobotSpawnFailed { robot, message });
}

/// Built-in robots without their asset handle yet.
type Unresolved = (Without<Robot>, Without<SpawnFailed>);

/// Every robot, spawned (with its simulation and joints) or not, or failed.
type AnyRobot = (
    Entity,
    &'static Robot,
    Option<&'static RobotSimulation>,
    Option<&'static SpawnFailed>,
    Option<&'static RobotJoints>,
);

/// A robot to spawn: its handle, a state given at spawn, whether to place it on the floor.
type ToSpawn = (Entity, &'static Robot, Option<&'static JointState>, Has<PlaceOnFloor>);

/// Robots not spawned yet.
type Unspawned = (Without<RobotSimulation>, Without<SpawnFailed>);

/// Gives each [`BuiltinRobot`] the [`Robot`] handle of its asset (one asset per name).
pub(crate) fn resolve_builtins(
    mut commands: Commands,
    robots: Query<(Entity, &BuiltinRobot), Unresolved>,
    mut assets: ResMut<Assets<RobotAsset>>,
    mut known: Local<HashMap<String, Handle<RobotAsset>>>,
    mut failed: MessageWriter<RobotSpawnFailed>,
) {
    for (entity, BuiltinRobot(name)) in &robots {
        let handle = match known.get(name) {
            Some(handle) => handle.clone(),
            None => match RobotAsset::from_builtin(name) {
                Some(asset) => known.entry(name.clone()).or_insert(assets.add(asset)).clone(),
                None => {
                    let names = lagrange::robots::names().join(", ");
                    let message = format!(
                        "BuiltinRobot(\"{name}\") on {entity}: no such built-in robot; expected one of {names}"
                    );
                    spawn_failed(&mut commands, &mut failed, entity, None, message);
                    continue;
                }
            },
        };
        commands.entity(entity).insert(Robot(handle));
    }
}

/// Spawns every robot whose asset is loaded: the simulation components on the robot
/// entity, a [`RobotRoot`] child and one [`RobotLink`] per body under it (with visuals
/// when a renderer is present).
pub(crate) fn spawn_robots(
    mut commands: Commands,
    robots: Query<ToSpawn, Unspawned>,
    (assets, server, ground): (Res<Assets<RobotAsset>>, Res<AssetServer>, Option<Res<Ground>>),
    step: CoreStep,
    (mut failed, mut spawned): (MessageWriter<RobotSpawnFailed>, MessageWriter<RobotSpawned>),
    mut shared: Local<HashMap<AssetId<RobotAsset>, Arc<Model>>>,
    #[cfg(feature = "render")] mut visuals: VisualAssets,
) {
    let (dt, settings) = (step.dt(), &step.settings);
    for (entity, Robot(handle), joints, on_floor) in &robots {
        let Some(asset) = assets.get(handle) else {
            if let bevy::asset::LoadState::Failed(e) = server.load_state(handle) {
                let message = format!("robot {entity}: its asset failed to load: {e}");
                spawn_failed(&mut commands, &mut failed, entity, Some(handle.id()), message);
            }
            continue;
        };
        let (nq, nv) = (asset.model().nq(), asset.model().nv());
        let state = match joints {
            Some(j) if j.q.len() == nq && j.qd.len() == nv => {
                SimState::new(DVector::from_column_slice(&j.q), DVector::from_column_slice(&j.qd))
            }
            _ => SimState::new(asset.description.initial_q.clone(), asset.description.initial_qd.clone()),
        };
        let detector = detector(asset, &state.q);
        // Robots of one asset share one model (a crowd's working set stays small); a
        // changed asset gets a new one.
        let model = shared.entry(handle.id()).or_insert_with(|| Arc::new(asset.model().clone()));
        if **model != *asset.model() {
            *model = Arc::new(asset.model().clone());
        }
        let sim = match RobotSimulation::new(handle.id(), model.clone(), settings.integrator, dt, state, detector) {
            Ok(sim) => sim,
            Err(e) => {
                let message = format!("robot `{}` ({entity}): cannot be simulated: {e}", asset.name());
                spawn_failed(&mut commands, &mut failed, entity, Some(handle.id()), message);
                continue;
            }
        };
        let lift = if on_floor { floor_lift(asset, &sim, ground.is_some()) } else { 0.0 };
        let root = commands
            .spawn((
                ChildOf(entity),
                RobotRoot { robot: entity },
                Transform::from_rotation(up_rotation(&asset.model().gravity())).with_translation(lift * Vec3::Y),
                Name::new(format!("{} root", asset.name())),
            ))
            .id();
        #[cfg_attr(not(feature = "render"), allow(unused_variables))]
        let links: Vec<Entity> = (0..asset.model().n_bodies())
            .map(|body| {
                let pose = sim.body_pose(body).map(to_bevy).unwrap_or_default();
                let name = Name::new(asset.model().body_name(body).to_string());
                commands.spawn((ChildOf(root), RobotLink { robot: entity, body }, pose, StepPoses::at(pose), name)).id()
            })
            .collect();
        #[cfg(feature = "render")]
        if visuals.available() {
            use bevy::camera::visibility::Visibility;
            commands.entity(entity).insert_if_new(Visibility::default());
            commands.entity(root).insert(Visibility::default());
            for &link in &links {
                commands.entity(link).insert(Visibility::default());
            }
            visuals.spawn(&mut commands, handle.id(), asset, &links);
        }
        let joint_entities = spawn_joints(&mut commands, entity, &sim);
        let joints = JointState { q: sim.state().q.as_slice().to_vec(), qd: sim.state().qd.as_slice().to_vec() };
        let actuators = Actuators { torque: vec![0.0; nv], current: sim.state().current.as_slice().to_vec() };
        let contacts = RobotContacts::default();
        commands
            .entity(entity)
            .insert((sim, joints, actuators, contacts, RobotJoints(joint_entities)))
            .insert_if_new(JointCommand::default());
        spawned.write(RobotSpawned { robot: entity, name: asset.name().to_string() });
    }
}

/// One [`RobotJoint`] entity per moving joint of `sim`'s model under `robot`, named as
/// the joint, with the state components for one-degree-of-freedom joints.
fn spawn_joints(commands: &mut Commands, robot: Entity, sim: &RobotSimulation) -> Vec<Entity> {
    let (model, state) = (sim.model(), sim.state());
    model
        .joints()
        .iter()
        .enumerate()
        .map(|(index, joint)| {
            let dof = model.idx_v(index);
            let mut entity =
                commands.spawn((ChildOf(robot), RobotJoint { robot, index, dof }, Name::new(joint.name.clone())));
            if joint.kind.is_scalar() {
                entity.insert((
                    JointPosition(state.q[model.idx_q(index)]),
                    JointVelocity(state.qd[dof]),
                    JointEffort(0.0),
                    MotorCurrent(state.current[dof]),
                    AtLimit::default(),
                ));
            }
            entity.id()
        })
        .collect()
}

/// \[m\] how far [`PlaceOnFloor`] raises the root of a robot about to spawn with `sim`:
/// its lowest point at the initial pose to the robot entity's height; 0 for a floating
/// base or a robot that lives in a world with a ground (`in_world`), whose simulated
/// poses are the truth (warned).
fn floor_lift(asset: &RobotAsset, sim: &RobotSimulation, in_world: bool) -> f32 {
    if asset.model().has_floating_base() || in_world {
        warn!(
            "robot `{}`: PlaceOnFloor leaves a {} where it is",
            asset.name(),
            if in_world { "robot in a world with a ground" } else { "floating base" }
        );
        return 0.0;
    }
    robot_bounds(asset, &sim.state().q).map_or(0.0, |(lowest, _)| -lowest.y)
}

/// The contact detector of `asset`'s collision shapes (meshes as convex hulls), with
/// the body pairs that overlap at `q` not tested (CAD hulls of neighbouring links
/// overlap by design), or `None` (logged) when its shapes cannot be built.
fn detector(asset: &RobotAsset, q: &DVector<f64>) -> Option<RobotDetector> {
    let description = &asset.description;
    let mut detector = match RobotDetector::from_robot(&description.robot, &description.collision, MeshMode::ConvexHull)
    {
        Ok(detector) => detector,
        Err(e) => {
            warn!("robot `{}`: its collision shapes cannot be built ({e}); it touches nothing", asset.name());
            return None;
        }
    };
    let model = asset.model();
    for [a, b] in detector.disable_pairs_touching_at(model, q) {
        info!(
            "robot `{}`: links `{}` and `{}` overlap at the initial state; their pair is not tested for self-collision",
            asset.name(),
            model.body_name(a),
            model.body_name(b)
        );
    }
    Some(detector)
}

/// Takes apart robots whose asset changed (hot reload) or whose [`Robot`] handle was
/// replaced, so that [`spawn_robots`] builds them again at the initial state; lets a
/// failed robot try again when its handle or asset changes.
pub(crate) fn despawn_changed(
    mut commands: Commands,
    mut events: MessageReader<AssetEvent<RobotAsset>>,
    robots: Query<AnyRobot>,
    roots: Query<(Entity, &RobotRoot)>,
    #[cfg(feature = "render")] mut cache: ResMut<VisualCache>,
) {
    let (mut changed, mut added) = (Vec::new(), Vec::new());
    for event in events.read() {
        match *event {
            AssetEvent::Modified { id } | AssetEvent::Removed { id } => {
                #[cfg(feature = "render")]
                cache.forget(id);
                changed.push(id);
            }
            // A load that failed before and now succeeds (the file was fixed).
            AssetEvent::Added { id } => added.push(id),
            _ => {}
        }
    }
    for (entity, Robot(handle), sim, failed, joints) in &robots {
        let id = handle.id();
        if failed.is_some_and(|f| f.asset != Some(id) || added.contains(&id) || changed.contains(&id)) {
            commands.entity(entity).remove::<SpawnFailed>();
        }
        if sim.is_some_and(|s| s.asset() != id || changed.contains(&id)) {
            commands
                .entity(entity)
                .remove::<(RobotSimulation, JointState, JointCommand, Actuators, RobotContacts, RobotJoints)>();
            for &joint in joints.map(|j| &j.0[..]).unwrap_or_default() {
                commands.entity(joint).despawn();
            }
            for (root, _) in roots.iter().filter(|(_, r)| r.robot == entity) {
                commands.entity(root).despawn();
            }
        }
    }
}
