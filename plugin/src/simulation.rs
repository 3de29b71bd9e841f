//! The core simulator of one robot, as a component.

use std::sync::Arc;
use std::time::Duration;

use bevy::asset::AssetId;
use bevy::ecs::component::Component;
use bevy::log::warn;
use bevy::platform::time::Instant;
use lagrange::contact::ContactImpulse;
use lagrange::simulate::{Command, Controller, Gains, Integrator, SimError, SimState, Simulator, Workspace};
use lagrange::{Data, Force, Model, Transform};
use lagrange_rapier::contact::RobotDetector;
use lagrange_rapier::world::World;
use nalgebra::Vector3;

use crate::RobotAsset;
use crate::drag::{DragPull, LinkDrag};

/// One robot's [`Simulator`] and [`SimState`], added by the plugin when the robot
/// spawns; the systems step it. Read it for everything [`crate::JointState`] and
/// [`crate::Actuators`] do not carry (time, energy ledger, accelerations, friction).
///
/// Each fixed step advances the state by `substeps` core steps of
/// `Time<Fixed>::timestep() / substeps` with the plugin's integrator: the same calls as
/// a program driving [`Simulator::step`] itself, so the same bits. A step that
/// produces a NaN or an infinity is undone: the robot stays at its last finite state,
/// stops stepping and is reported ([`crate::RobotDiverged`]).
#[derive(Component)]
pub struct RobotSimulation {
    /// The asset the robot was spawned from.
    asset: AssetId<RobotAsset>,
    simulator: Simulator,
    state: SimState,
    /// The state before the current step, to undo a step that diverged.
    previous: SimState,
    /// Forward kinematics of `state` for the link entities: only `x_world_body` is kept
    /// current (a step copies it from the workspace that computed it).
    data: Data,
    /// Settings kept to rebuild the simulator when the step or the integrator changes.
    controller: Option<(Controller, Vec<Gains>)>,
    wrenches: Vec<(usize, Force)>,
    /// The pull of the robot's [`LinkDrag`] for the current step, if it has one, and
    /// the same force as a wrench on its body (body axes, about the body's origin).
    pull: Option<(DragPull, Force)>,
    failure: Option<Failure>,
    steps: u64,
    /// The robot's collision shapes and contact detection, for stepping in a world
    /// (`None` when its shapes could not be built).
    detector: Option<RobotDetector>,
    /// The generation of the world the detector was given (see
    /// [`crate::LagrangeWorld`]), if any.
    attached: Option<u64>,
    /// Whether the last step was taken in a world (with contacts).
    in_world: bool,
    /// Wall time of the last fixed step's core steps.
    step_time: Duration,
}

/// Why a robot stopped, and whether that has been reported.
struct Failure {
    error: SimError,
    reported: bool,
}

impl RobotSimulation {
    /// A simulator for `model` (of asset `asset`) at `state`, stepping `dt` \[s\] with
    /// `integrator`, and `detector` to find its contacts in a world.
    pub(crate) fn new(
        asset: AssetId<RobotAsset>,
        model: Arc<Model>,
        integrator: Integrator,
        dt: f64,
        mut state: SimState,
        detector: Option<RobotDetector>,
    ) -> Result<Self, SimError> {
        let data = Data::new(&model);
        let mut simulator = Simulator::new(model, integrator, dt)?;
        // A state off the loop closures or couplings is brought onto them (an error
        // names a closure that cannot close).
        simulator.project_state(&mut state)?;
        let mut sim = Self {
            asset,
            simulator,
            previous: state.clone(),
            state,
            data,
            controller: None,
            wrenches: Vec::new(),
            pull: None,
            failure: None,
            steps: 0,
            detector,
            attached: None,
            in_world: false,
            step_time: Duration::ZERO,
        };
        sim.update_kinematics();
        Ok(sim)
    }

    /// The simulated state: time \[s\], q [rad or m], q̇ [rad/s or m/s], motor currents
    /// \[A\] and the energy ledger.
    pub fn state(&self) -> &SimState {
        &self.state
    }

    /// The simulator (model, actuators, commands, step, integrator, and the torques,
    /// friction and accelerations of its last evaluation).
    pub fn simulator(&self) -> &Simulator {
        &self.simulator
    }

    /// The asset the robot was spawned from.
    pub fn asset(&self) -> AssetId<RobotAsset> {
        self.asset
    }

    /// The model being simulated.
    pub fn model(&self) -> &Model {
        self.simulator.model()
    }

    /// How many fixed steps the robot has taken (each of `substeps` core steps).
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// The error that stopped the robot, if it diverged.
    pub fn diverged(&self) -> Option<&SimError> {
        self.failure.as_ref().map(|f| &f.error)
    }

    /// The contacts of the last core step, with their impulses \[N s\] and mean forces
    /// \[N\] on the robot, world frame; empty when it was not taken in a world.
    pub fn contacts(&self) -> &[ContactImpulse] {
        if self.in_world { self.simulator.contacts() } else { &[] }
    }

    /// Pose of body `body` in the model's frame (`x_world_body`, \[m\]) at the current
    /// state (forward kinematics after each step and teleport), or `None` past the
    /// last body.
    pub fn body_pose(&self, body: usize) -> Option<&Transform> {
        self.data.x_world_body.get(body)
    }

    /// Each loop closure's frames A and B in the model's world frame (they coincide
    /// when the loop is closed), at the last step's configuration.
    pub fn loop_frames(&self) -> impl Iterator<Item = (Transform, Transform)> + '_ {
        self.simulator.model().loops().iter().map(|l| lagrange::constraint::loop_frames(&self.data, l))
    }

    /// Chooses the controller that tracks position and velocity commands, and its
    /// gains (one per joint); see [`Simulator::set_controller`].
    pub fn set_controller(&mut self, controller: Controller, gains: &[Gains]) -> Result<(), SimError> {
        self.simulator.set_controller(controller, gains)?;
        self.controller = Some((controller, gains.to_vec()));
        Ok(())
    }

    /// Applies a constant wrench on frame `frame` of the model, force \[N\] and moment
    /// [N m] about the frame's origin in the frame's axes, as the environment applies it
    /// on the robot; see [`Simulator::add_external_wrench`].
    ///
    /// # Panics
    /// When `frame` is not a frame index of the model.
    pub fn add_external_wrench(&mut self, frame: usize, wrench: Force) {
        self.simulator.add_external_wrench(frame, wrench);
        self.wrenches.push((frame, wrench));
    }

    /// Removes every external wrench (a [`LinkDrag`]'s pull stays).
    pub fn clear_external_wrenches(&mut self) {
        self.wrenches.clear();
        load_wrenches(&mut self.simulator, &self.wrenches, self.pull.as_ref());
    }

    /// What the robot's [`LinkDrag`] applied in the last fixed step (`None` without one).
    pub fn drag_pull(&self) -> Option<&DragPull> {
        self.pull.as_ref().map(|(pull, _)| pull)
    }

    /// The pull of `drag` towards `target` [m, model frame] at the current state, and
    /// that force as a wrench on the dragged body (body axes, about its origin); `None`
    /// for the base or a body the model does not have.
    pub(crate) fn spring_pull(&mut self, drag: &LinkDrag, target: Vector3<f64>) -> Option<(DragPull, Force)> {
        let body = drag.body;
        if body == 0 || body >= self.model().n_bodies() {
            return None;
        }
        let r = drag.point_in_body;
        let lever = Vector3::new(r.x, r.y, r.z);
        let x = &self.data.x_world_body[body];
        let point = x.transform_point(&lever);
        let rotation_body_world = x.rotation.transpose();
        lagrange::point_jacobian(self.simulator.model(), &mut self.data, body, &point);
        let velocity = self.data.jacobian.fixed_rows::<3>(0) * &self.state.qd;
        let force = drag.stiffness * (target - point) - drag.damping * velocity;
        let force_in_body = rotation_body_world * force;
        Some((DragPull { body, point, target, force }, Force::new(force_in_body, lever.cross(&force_in_body))))
    }

    /// Replaces the drag's pull (for the coming step) with `pull` (from
    /// [`Self::spring_pull`]).
    pub(crate) fn set_drag_pull(&mut self, pull: Option<(DragPull, Force)>) {
        if pull.is_none() && self.pull.is_none() {
            return;
        }
        self.pull = pull;
        load_wrenches(&mut self.simulator, &self.wrenches, self.pull.as_ref());
    }

    /// Wall time its last fixed step took (its core steps, contacts included; zero for a
    /// stopped robot).
    pub fn step_time(&self) -> Duration {
        self.step_time
    }

    /// \[J\] its mechanical energy T + V now (kinetic and gravitational potential;
    /// stops, contacts and motors store none).
    pub fn mechanical_energy(&mut self) -> f64 {
        let model = self.simulator.model();
        lagrange::kinetic_energy(model, &mut self.data, &self.state.q, &self.state.qd)
            + lagrange::potential_energy(model, &mut self.data, &self.state.q)
    }

    /// Sets the command of velocity coordinate `k` (a one-degree-of-freedom joint's).
    pub(crate) fn set_command(&mut self, k: usize, command: Command) -> Result<(), SimError> {
        self.simulator.set_command(k, command)
    }

    /// Sets every joint's command (model joint order).
    pub(crate) fn set_commands(&mut self, commands: &[Command]) -> Result<(), SimError> {
        self.simulator.set_commands(commands)
    }

    /// Whether `q`, `qd` hold other values (bit for bit) than the state.
    pub(crate) fn differs_from(&self, q: &[f64], qd: &[f64]) -> bool {
        let same =
            |a: &[f64], b: &[f64]| a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits());
        !(same(q, self.state.q.as_slice()) && same(qd, self.state.qd.as_slice()))
    }

    /// Moves the robot to `q`, `qd` (of the model's size) and lets a stopped robot go on.
    pub(crate) fn teleport(&mut self, q: &[f64], qd: &[f64]) {
        self.state.q.copy_from_slice(q);
        self.state.qd.copy_from_slice(qd);
        self.update_kinematics();
        if self.failure.take().is_some() {
            self.state.current.iter_mut().filter(|i| !i.is_finite()).for_each(|i| *i = 0.0);
        }
    }

    /// One fixed step alone (no contacts): `substeps` core steps of `dt` \[s\] with
    /// `integrator`, rebuilding the simulator first when either changed. Does nothing for
    /// a stopped robot; a failed step restores the state before it and stops the robot.
    /// The core steps run in `workspace` (which must fit the model).
    pub(crate) fn advance(&mut self, integrator: Integrator, dt: f64, substeps: u32, workspace: &mut Workspace) {
        if !self.begin_step(integrator, dt) {
            return;
        }
        self.in_world = false;
        let start = Instant::now();
        for _ in 0..substeps {
            let result = self.simulator.step_with(&mut self.state, workspace);
            if !self.record(result) {
                self.step_time = start.elapsed();
                return;
            }
        }
        self.step_time = start.elapsed();
        self.end_step(Some(workspace));
    }

    /// Starts a fixed step of core steps of `dt` \[s\] with `integrator` (rebuilding
    /// the simulator when either changed): whether the robot steps (it is not stopped).
    pub(crate) fn begin_step(&mut self, integrator: Integrator, dt: f64) -> bool {
        if self.failure.is_some() {
            return false;
        }
        if let Err(error) = self.configure(integrator, dt) {
            self.failure = Some(Failure { error, reported: false });
            return false;
        }
        copy_state(&mut self.previous, &self.state);
        self.step_time = Duration::ZERO;
        true
    }

    /// Gives the detector the world of generation `generation`, unless it has it.
    pub(crate) fn join(&mut self, world: &World, generation: u64) {
        if self.attached == Some(generation) {
            return;
        }
        self.attached = Some(generation);
        let Some(detector) = &mut self.detector else { return };
        detector.clear_world();
        if let Err(e) = world.attach(detector) {
            warn!(
                "robot `{}`: its collision shapes cannot meet the world's ({e}); it touches nothing",
                self.model().name()
            );
            self.detector = None;
        }
    }

    /// One core step with contacts in `world`, between its `begin_step` and `end_step`
    /// (after [`Self::join`]); a robot without collision shapes steps without. Does
    /// nothing for a stopped robot.
    pub(crate) fn substep_in(&mut self, world: &mut World) {
        if self.failure.is_some() {
            return;
        }
        self.in_world = true;
        let start = Instant::now();
        let result = match &mut self.detector {
            Some(detector) => {
                world.place_free_shapes(detector);
                self.simulator.step_with_contacts(&mut self.state, detector, world.external_bodies_mut())
            }
            None => self.simulator.step(&mut self.state),
        };
        self.step_time += start.elapsed();
        self.record(result);
    }

    /// Whether a core step succeeded; a failed one restores the state before the fixed
    /// step and stops the robot.
    fn record(&mut self, result: Result<(), SimError>) -> bool {
        let Err(error) = result else { return true };
        self.failure = Some(Failure { error, reported: false });
        copy_state(&mut self.state, &self.previous);
        false
    }

    /// Ends a fixed step begun by [`Self::begin_step`] (unless the robot stopped in it):
    /// forward kinematics of the new state, in `workspace`'s buffers when there is one
    /// (already in the thread's cache; the world poses are then copied to the robot's).
    pub(crate) fn end_step(&mut self, workspace: Option<&mut Workspace>) {
        if self.failure.is_some() {
            return;
        }
        self.steps += 1;
        // Here rather than in Writeback: the state is still in the cache.
        match workspace {
            Some(workspace) => {
                let data = workspace.data_mut();
                lagrange::forward_kinematics(self.simulator.model(), data, &self.state.q);
                self.data.x_world_body.copy_from_slice(&data.x_world_body);
            }
            None => self.update_kinematics(),
        }
    }

    /// A failure not reported yet, marked as reported.
    pub(crate) fn take_unreported(&mut self) -> Option<&SimError> {
        let failure = self.failure.as_mut().filter(|f| !f.reported)?;
        failure.reported = true;
        Some(&failure.error)
    }

    /// Whether a failure is waiting to be reported.
    pub(crate) fn has_unreported(&self) -> bool {
        self.failure.as_ref().is_some_and(|f| !f.reported)
    }

    /// Forward kinematics of the current state (for [`Self::body_pose`]).
    fn update_kinematics(&mut self) {
        lagrange::forward_kinematics(self.simulator.model(), &mut self.data, &self.state.q);
    }

    /// A new simulator when the step or integrator differs, with the commands,
    /// controller and wrenches of the old one.
    fn configure(&mut self, integrator: Integrator, dt: f64) -> Result<(), SimError> {
        if self.simulator.integrator() == integrator && self.simulator.dt().to_bits() == dt.to_bits() {
            return Ok(());
        }
        let mut simulator = Simulator::new(self.simulator.shared_model().clone(), integrator, dt)?;
        simulator.set_commands(self.simulator.commands())?;
        if let Some((controller, gains)) = &self.controller {
            simulator.set_controller(*controller, gains)?;
        }
        load_wrenches(&mut simulator, &self.wrenches, self.pull.as_ref());
        self.simulator = simulator;
        Ok(())
    }
}

/// Gives `simulator` exactly the constant `wrenches` (frame, wrench) and the drag's
/// `pull` (its wrench on its body).
fn load_wrenches(simulator: &mut Simulator, wrenches: &[(usize, Force)], pull: Option<&(DragPull, Force)>) {
    simulator.clear_external_wrenches();
    for (frame, wrench) in wrenches {
        simulator.add_external_wrench(*frame, *wrench);
    }
    if let Some((pull, wrench)) = pull {
        simulator.add_body_wrench(pull.body, *wrench);
    }
}

/// `to` = `from` without allocating (`SimState`'s derived `clone_from` reallocates).
fn copy_state(to: &mut SimState, from: &SimState) {
    to.time = from.time;
    to.q.copy_from(&from.q);
    to.qd.copy_from(&from.qd);
    to.current.copy_from(&from.current);
    to.energy = from.energy;
    to.step_size = from.step_size;
}
