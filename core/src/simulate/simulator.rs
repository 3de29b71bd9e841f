//! The simulator: commands in, motion out, one fixed output step at a time.

use std::sync::Arc;

use nalgebra::DVector;
use thiserror::Error;

use super::command::{Command, Controller, Gains};
use super::integrator::{Integrator, dopri};
use super::layout::Layout;
use super::rhs::{Inputs, LEDGER, evaluate, inverse_columns};
use super::state::SimState;
use super::workspace::{Work, Workspace};
use crate::actuator::{Actuator, Coulomb};
use crate::contact::{
    Contact, ContactDetector, ContactImpulse, ContactSettings, ContactSolver, ExternalBody, Hold, reserved_contacts,
};
use crate::model::{BuildError, JointKind, Model, PositionLimits, validate_model};
use crate::spatial::Force;

/// Why the simulator refused a setting or stopped.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SimError {
    /// The step is not a positive finite number.
    #[error("the time step is {dt} s; expected a positive number")]
    BadStep {
        /// \[s\] the step given.
        dt: f64,
    },
    /// A current or voltage command for a joint without a DC motor.
    #[error(
        "joint `{joint}` has no DC motor, so it cannot take a {command} command; give it a motor or command a torque"
    )]
    NoMotor {
        /// The joint.
        joint: String,
        /// `current` or `voltage`.
        command: &'static str,
    },
    /// A [`Workspace`] made for a model of another shape.
    #[error(
        "robot `{robot}`: the workspace was made for a model of another shape (coordinates, bodies, frames or constraint rows); make one with Workspace::new for this model"
    )]
    WorkspaceMismatch {
        /// The simulated robot.
        robot: String,
    },
    /// A vector of the wrong size.
    #[error("{what} has {got} entries, expected {expected}")]
    Size {
        /// Which vector.
        what: &'static str,
        /// Its length.
        got: usize,
        /// The number of joints.
        expected: usize,
    },
    /// A position or velocity target, a current or a voltage for a coordinate of a
    /// spherical or free-flyer joint, which takes only torques (generalized forces).
    #[error(
        "joint `{joint}` is a {kind} joint: its coordinates take torque commands only (targets, currents and voltages need a joint with one degree of freedom)"
    )]
    NotScalar {
        /// The joint.
        joint: String,
        /// `spherical` or `floating`.
        kind: &'static str,
    },
    /// The model breaks an invariant the simulator relies on (a model changed after
    /// [`crate::ModelBuilder::build`], for example by [`Model::with_actuators`]).
    #[error("robot `{robot}` cannot be simulated: {source}")]
    Model {
        /// The model's name.
        robot: String,
        /// What is wrong, as the builder says it.
        source: BuildError,
    },
    /// Dormand–Prince tolerances that are not finite, a negative relative tolerance or
    /// an absolute tolerance that is not positive (the error of a state entry at 0
    /// would be divided by 0).
    #[error(
        "the Dormand–Prince tolerances are rtol {rtol}, atol {atol}; expected finite numbers, rtol ≥ 0 and atol > 0"
    )]
    BadTolerance {
        /// The relative tolerance given.
        rtol: f64,
        /// The absolute tolerance given.
        atol: f64,
    },
    /// A state to step from whose time or adaptive step size is not a finite number
    /// (≥ 0 for the step size).
    #[error("the state's {what} is {value}; expected a finite number{}", if *what == "time" { "" } else { " ≥ 0" })]
    BadState {
        /// `time` or `step size`.
        what: &'static str,
        /// The value.
        value: f64,
    },
    /// Contact with the adaptive integrator: its error control cannot see the impulses
    /// of contacts, so contact events are not located; a fixed-step integrator is needed.
    #[error(
        "contact needs a fixed-step integrator (euler or rk4): Dormand–Prince's step-size control does not locate contact events"
    )]
    ContactNeedsFixedStep,
    /// An initial state that the loop closures or couplings cannot be brought onto
    /// ([`Simulator::project_state`]).
    #[error("robot `{robot}`: {source}")]
    CannotClose {
        /// The model's name.
        robot: String,
        /// Which closure, by how much.
        source: crate::constraint::ProjectionError,
    },
    /// The state became NaN or infinite.
    #[error("robot `{robot}`: {what} of joint `{joint}` is {value} at t = {time} s")]
    NotFinite {
        /// The model's name.
        robot: String,
        /// The joint.
        joint: String,
        /// `position`, `velocity` or `current`.
        what: &'static str,
        /// The value.
        value: f64,
        /// \[s\] when it was found.
        time: f64,
    },
}

/// Settings that hold over many steps.
struct Config {
    /// Shared between the simulators of identical robots (one copy in cache).
    model: Arc<Model>,
    actuators: Vec<Actuator>,
    commands: Vec<Command>,
    gains: Vec<Gains>,
    controller: Controller,
    external: Vec<Force>,
    has_external: bool,
    coupled_current: bool,
}

/// Which joints are locked and which way friction opposes, decided at each step's start.
struct Modes {
    locked: Vec<bool>,
    direction: Vec<f64>,
}

/// The contacts' buffers and settings.
struct ContactWork {
    settings: ContactSettings,
    contacts: Vec<Contact>,
    solver: ContactSolver,
    /// The free bodies with zero velocity, for the position correction.
    still_bodies: Vec<ExternalBody>,
    /// \[m/s\] the velocities before the contact solve.
    qd_before: DVector<f64>,
    /// The state after the trial move of positions.
    moved: SimState,
    /// The held joints of the step (velocity index and side).
    holds: Vec<(usize, Hold)>,
}

/// Integrates a [`Model`] with its actuators: equation (5.26) with motors, friction
/// that sticks, joint stops, external wrenches and the built-in controller.
///
/// Deterministic: the same state, commands and step give the same bits; a state
/// saved with serde and restored continues exactly as an unbroken run.
pub struct Simulator {
    config: Config,
    modes: Modes,
    /// Boxed, so that [`Self::step_with`] swaps it with a workspace's in O(1).
    work: Box<Work>,
    contact: ContactWork,
    integrator: Integrator,
    dt: f64,
}

fn inputs<'a>(config: &'a Config, modes: &'a Modes) -> Inputs<'a> {
    Inputs {
        model: &config.model,
        actuators: &config.actuators,
        commands: &config.commands,
        controller: config.controller,
        gains: &config.gains,
        external: &config.external,
        has_external: config.has_external,
        locked: &modes.locked,
        direction: &modes.direction,
        coupled_current: config.coupled_current,
    }
}

impl Simulator {
    /// A simulator for `model` stepping `dt` \[s\] per [`Simulator::step`], with zero
    /// torque commands, computed-torque gains for ω = 10 rad/s, and the source's joint
    /// friction (URDF `<dynamics>`) merged into the actuators' joint-side friction.
    ///
    /// `model` is a [`Model`] or an `Arc<Model>`: simulators of identical robots can share
    /// one model (as Pinocchio's one `Model`, many `Data`), which keeps a crowd's working
    /// set small.
    pub fn new(model: impl Into<Arc<Model>>, integrator: Integrator, dt: f64) -> Result<Self, SimError> {
        let model: Arc<Model> = model.into();
        if !(dt.is_finite() && dt > 0.0) {
            return Err(SimError::BadStep { dt });
        }
        if let Integrator::DormandPrince { rtol, atol } = integrator
            && !(rtol.is_finite() && rtol >= 0.0 && atol.is_finite() && atol > 0.0)
        {
            return Err(SimError::BadTolerance { rtol, atol });
        }
        // The invariants every clamp, division and index below relies on.
        validate_model(&model).map_err(|source| SimError::Model { robot: model.name().to_string(), source })?;
        let n = model.nv();
        // One per velocity coordinate; spherical and free-flyer joints' are ideal.
        let actuators = (0..n)
            .map(|k| model.dof_joint(k))
            .map(|j| Actuator {
                joint_viscous: j.actuator.joint_viscous + j.dynamics.damping,
                joint_coulomb: j.actuator.joint_coulomb + Coulomb::symmetric(j.dynamics.friction),
                ..j.actuator
            })
            .collect::<Vec<_>>();
        // Whether every motor's current can be integrated with the mechanics: its
        // stiffness dt R / L is at most `largest`.
        let stiffness_within = |largest: f64| {
            actuators
                .iter()
                .filter_map(|a| a.motor)
                .all(|m| m.inductance <= 0.0 || dt * m.resistance / m.inductance <= largest)
        };
        let coupled_current = match integrator {
            Integrator::SemiImplicitEuler => false,
            // RK4 is stable for the current while dt R / L stays below ~2.8; beyond, the
            // exact exponential update is used.
            Integrator::Rk4 => stiffness_within(1.0),
            // Dormand–Prince follows any stiffness with steps of about L / R, so a current
            // settling in under 1e-4 of a step would take it 1e4 steps and more per step:
            // beyond, the exact update too (the current is then all but algebraic).
            Integrator::DormandPrince { .. } => stiffness_within(1e4),
        };
        Ok(Self {
            work: Box::new(Work::new(&model)),
            modes: Modes { locked: vec![false; n], direction: vec![0.0; n] },
            contact: ContactWork {
                settings: ContactSettings::default(),
                contacts: Vec::with_capacity(reserved_contacts(&model)),
                solver: ContactSolver::new(&model),
                still_bodies: Vec::new(),
                qd_before: DVector::zeros(n),
                moved: SimState::new(DVector::zeros(model.nq()), DVector::zeros(n)),
                holds: Vec::with_capacity(n),
            },
            config: Config {
                external: vec![Force::zero(); model.n_bodies()],
                has_external: false,
                commands: vec![Command::default(); n],
                gains: vec![Gains::critically_damped(10.0); n],
                controller: Controller::ComputedTorque,
                actuators,
                coupled_current,
                model,
            },
            integrator,
            dt,
        })
    }

    /// Leaves the source's joint friction (URDF `<dynamics>`) out: only the actuators'.
    pub fn without_source_friction(mut self) -> Self {
        let model = &self.config.model;
        self.config.actuators = (0..model.nv()).map(|k| model.dof_joint(k).actuator).collect();
        self
    }

    /// The model being simulated.
    pub fn model(&self) -> &Model {
        &self.config.model
    }

    /// The simulated model as shared with other simulators (see [`Self::new`]).
    pub fn shared_model(&self) -> &Arc<Model> {
        &self.config.model
    }

    /// The actuators as simulated (source friction merged in), one per velocity
    /// coordinate (ideal ones for spherical and free-flyer joints).
    pub fn actuators(&self) -> &[Actuator] {
        &self.config.actuators
    }

    /// \[s\] the output step.
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// The integrator.
    pub fn integrator(&self) -> Integrator {
        self.integrator
    }

    /// Sets the command of velocity coordinate `k` (for a scalar model, joint `k`).
    /// A spherical or free-flyer joint's coordinates take [`Command::Torque`] only: a
    /// generalized force (for a free-flyer: force, then moment, on the base in its axes).
    pub fn set_command(&mut self, k: usize, command: Command) -> Result<(), SimError> {
        let n = self.config.model.nv();
        if k >= n {
            return Err(SimError::Size { what: "the joint index", got: k, expected: n });
        }
        let joint = self.config.model.dof_joint(k);
        if !joint.kind.is_scalar() && !matches!(command, Command::Torque(_)) {
            return Err(SimError::NotScalar { joint: joint.name.clone(), kind: joint.kind.name() });
        }
        let kind = match command {
            Command::Current(_) => Some("current"),
            Command::Voltage(_) => Some("voltage"),
            _ => None,
        };
        if let (Some(kind), None) = (kind, self.config.actuators[k].motor) {
            return Err(SimError::NoMotor { joint: self.config.model.joints()[k].name.clone(), command: kind });
        }
        self.config.commands[k] = command;
        Ok(())
    }

    /// Sets every joint's command.
    pub fn set_commands(&mut self, commands: &[Command]) -> Result<(), SimError> {
        let n = self.config.model.nv();
        if commands.len() != n {
            return Err(SimError::Size { what: "the commands", got: commands.len(), expected: n });
        }
        for (k, c) in commands.iter().enumerate() {
            self.set_command(k, *c)?;
        }
        Ok(())
    }

    /// The current commands.
    pub fn commands(&self) -> &[Command] {
        &self.config.commands
    }

    /// Chooses the controller for target commands and its per-joint gains.
    pub fn set_controller(&mut self, controller: Controller, gains: &[Gains]) -> Result<(), SimError> {
        let n = self.config.model.nv();
        if gains.len() != n {
            return Err(SimError::Size { what: "the gains", got: gains.len(), expected: n });
        }
        self.config.controller = controller;
        self.config.gains.copy_from_slice(gains);
        Ok(())
    }

    /// Applies a constant wrench on frame `frame`: force \[N\] and moment about the
    /// frame's origin [N m], in the frame's own axes (it turns with the body), as the
    /// environment applies it *on* the robot (the opposite of the chapter's h_e).
    /// Wrenches on the same body add up.
    ///
    /// # Panics
    /// When `frame` is not a frame index of the model (`model().frames()`).
    pub fn add_external_wrench(&mut self, frame: usize, wrench: Force) {
        let f = &self.config.model.frames()[frame];
        let on_body = f.x_body_frame.act_force(&wrench);
        self.add_body_wrench(f.body, on_body);
    }

    /// Applies a constant wrench on body `body` (`0..model().n_bodies()`; 0 is the
    /// world, on which a wrench does nothing): force \[N\] and moment about the body's
    /// origin [N m], in the body's axes, as the environment applies it on the robot.
    /// Wrenches on the same body add up.
    ///
    /// # Panics
    /// When `body` is not a body index of the model.
    pub fn add_body_wrench(&mut self, body: usize, wrench: Force) {
        self.config.external[body] += wrench;
        self.config.has_external = true;
    }

    /// Removes every external wrench.
    pub fn clear_external_wrenches(&mut self) {
        self.config.external.iter_mut().for_each(|f| *f = Force::zero());
        self.config.has_external = false;
    }

    /// Evaluates the equations of motion at `state` without stepping, so that
    /// [`Self::applied_torque`], [`Self::friction_torque`], [`Self::acceleration`] and
    /// [`Self::motor_current`] describe that state (for output and inspection).
    ///
    /// # Panics
    /// When `state`'s vectors do not have one entry per joint ([`Self::step`] returns
    /// an error for that instead).
    pub fn evaluate(&mut self, state: &SimState) {
        if self.select_modes(state) {
            return;
        }
        self.load(state);
        let inputs = inputs(&self.config, &self.modes);
        let w = &mut self.work;
        evaluate(&inputs, &mut w.scratch, &w.x, &mut w.stages[0]);
    }

    /// \[A\] the motor currents of the last evaluation (commanded, algebraic or the state's).
    pub fn motor_current(&self) -> &DVector<f64> {
        &self.work.scratch.current
    }

    /// [N m] the actuators' joint torques of the last evaluation (after saturation).
    pub fn applied_torque(&self) -> &DVector<f64> {
        &self.work.scratch.tau
    }

    /// [N m] the friction torques of the last evaluation.
    pub fn friction_torque(&self) -> &DVector<f64> {
        &self.work.scratch.friction
    }

    /// [rad/s²] the accelerations of the last evaluation.
    pub fn acceleration(&self) -> &DVector<f64> {
        &self.work.scratch.qdd
    }

    /// \[J\] K + P of `state` (rotor kinetic energy included).
    ///
    /// # Panics
    /// When `state`'s vectors do not have one entry per joint.
    pub fn mechanical_energy(&mut self, state: &SimState) -> f64 {
        let data = &mut self.work.scratch.data;
        crate::kinetic_energy(&self.config.model, data, &state.q, &state.qd)
            + crate::potential_energy(&self.config.model, data, &state.q)
    }

    /// \[J\] energy stored in the motors' inductances, Σ ½ L i².
    pub fn magnetic_energy(&self, state: &SimState) -> f64 {
        self.config
            .actuators
            .iter()
            .zip(state.current.iter())
            .map(|(a, i)| a.motor.map_or(0.0, |m| 0.5 * m.inductance * i * i))
            .sum()
    }

    /// Advances `state` by one output step `dt`, touching nothing.
    pub fn step(&mut self, state: &mut SimState) -> Result<(), SimError> {
        self.check_state(state)?;
        match self.integrator {
            Integrator::SemiImplicitEuler => self.fixed_step(state, self.dt, false),
            Integrator::Rk4 => self.fixed_step(state, self.dt, true),
            Integrator::DormandPrince { rtol, atol } => self.adaptive_step(state, rtol, atol),
        }
        if !matches!(self.integrator, Integrator::DormandPrince { .. }) {
            self.close_constraints(state);
        }
        self.check_finite(state)
    }

    /// [`Self::step`] in `workspace`'s buffers instead of the simulator's own: the same
    /// bits, and the accessors ([`Self::applied_torque`], [`Self::acceleration`], …)
    /// read the same values afterwards. Step many simulators with one workspace per
    /// thread and their steps' buffers stay in that thread's cache: only each robot's
    /// state, commands and modes are fetched (see [`Workspace`]). Refused
    /// ([`SimError::WorkspaceMismatch`]) for a workspace of another model's shape.
    pub fn step_with(&mut self, state: &mut SimState, workspace: &mut Workspace) -> Result<(), SimError> {
        if !workspace.fits(&self.config.model) {
            return Err(SimError::WorkspaceMismatch { robot: self.config.model.name().to_string() });
        }
        std::mem::swap(&mut self.work, &mut workspace.work);
        let result = self.step(state);
        std::mem::swap(&mut self.work, &mut workspace.work);
        self.work.copy_outputs_from(&workspace.work, self.config.model.has_constraints());
        result
    }

    /// Advances `state` by one step `dt` with contact: the smooth step, then the
    /// contacts `detector` finds at the new poses solved as one velocity-level problem
    /// (see [`crate::contact`]) together with the joint stops and Coulomb sticking (one
    /// solve: a joint against its stop is a one-sided row, a sticking or locked joint a
    /// two-sided one; their losses are then booked in the ledger's `contact`), with the
    /// free `bodies` the robot may touch (their velocities, predicted to the step's end,
    /// change by the contacts' impulses). The contact impulses act as constant forces over the
    /// step: positions move by the share of the velocity change the integrator gives a
    /// constant acceleration (dt for semi-implicit Euler, dt/2 for RK4). Penetration
    /// beyond [`ContactSettings::slop`] is corrected by moving positions only. The
    /// contacts never leave the robot and the bodies it touches with more energy than
    /// they had at the step's start or after its smooth part, whichever is more: the
    /// move of positions is scaled down until they do not — except to push out of a
    /// penetration deeper than [`ContactSettings::margin`], which no step's motion makes
    /// (an initial state inside an obstacle).
    /// Refused for Dormand–Prince ([`SimError::ContactNeedsFixedStep`]).
    ///
    /// Allocates nothing after the first step (which sizes the buffers of the free
    /// bodies) while the detector finds at most 8 contacts per moving body, the
    /// capacity reserved by [`Self::new`]; a step with more grows the buffers once.
    /// The detector's own allocations are its own.
    pub fn step_with_contacts(
        &mut self,
        state: &mut SimState,
        detector: &mut dyn ContactDetector,
        bodies: &mut [ExternalBody],
    ) -> Result<(), SimError> {
        let rk4 = match self.integrator {
            Integrator::SemiImplicitEuler => false,
            Integrator::Rk4 => true,
            Integrator::DormandPrince { .. } => return Err(SimError::ContactNeedsFixedStep),
        };
        self.check_state(state)?;
        // Sized for the free bodies at the first step (a no-op after).
        self.contact.still_bodies.clear();
        self.contact.still_bodies.reserve(bodies.len());
        let start = self.mechanical_energy(state);
        self.smooth_fixed_step(state, self.dt, rk4);
        self.clamp_past_stops(state);
        let stopping = self.select_held(state);
        let k = if rk4 { 0.5 * self.dt } else { self.dt };
        if !self.solve_contacts(state, detector, bodies, k, start) && stopping {
            self.stop_joints(state);
        }
        self.close_constraints(state);
        self.check_finite(state)
    }

    /// The contacts of the last [`Self::step_with_contacts`], with their impulses and
    /// mean forces on the robot.
    pub fn contacts(&self) -> &[ContactImpulse] {
        self.contact.solver.results()
    }

    /// The contact solver's settings.
    pub fn contact_settings(&self) -> &ContactSettings {
        &self.contact.settings
    }

    /// Changes the contact solver's settings.
    pub fn set_contact_settings(&mut self, settings: ContactSettings) {
        self.contact.settings = settings;
    }

    /// Brings `state` onto the loop closures' and couplings' manifold: positions by
    /// [`crate::project_configuration`], then velocities by [`crate::project_velocity`]
    /// (each the least change in the kinetic-energy metric). Call it on an initial
    /// state; [`Self::step`] does it after every step. Returns the largest residual
    /// left [m or rad]; an error names the closure that cannot close.
    pub fn project_state(&mut self, state: &mut SimState) -> Result<f64, SimError> {
        self.check_state(state)?;
        let model = &self.config.model;
        let data = &mut self.work.scratch.data;
        let residual = crate::project_configuration(model, data, &mut state.q)
            .map_err(|source| SimError::CannotClose { robot: model.name().to_string(), source })?;
        crate::project_velocity(model, data, &state.q, &mut state.qd);
        Ok(residual)
    }

    /// [m or rad] the largest loop-closure or coupling residual of `state` (0 without
    /// constraints): the `loop_residual` of the simulation's CSV.
    pub fn constraint_residual(&mut self, state: &SimState) -> f64 {
        if !self.config.model.has_constraints() {
            return 0.0;
        }
        crate::constraint_residual(&self.config.model, &mut self.work.scratch.data, &state.q).amax()
    }

    /// [N m or N] the joint-space forces Jᵀ λ the loop closures and couplings applied in
    /// the last evaluation ([`crate::constraint::ConstraintData::forces`]).
    pub fn constraint_forces(&self) -> &DVector<f64> {
        &self.work.scratch.data.constraints.forces
    }

    /// [N or N m] the multipliers λ of the last evaluation, per equality row
    /// ([`crate::constraint::ConstraintData::multipliers`]): a coupling's is the
    /// follower's joint torque or force.
    pub fn constraint_multipliers(&self) -> &DVector<f64> {
        &self.work.scratch.data.constraints.multipliers
    }

    /// Projects the state after a step onto the constraint manifold (drift of one step:
    /// one or two Gauss–Newton iterations). A state that cannot close is left at the
    /// nearest configuration; its residual shows in [`Self::constraint_residual`]. The
    /// projection only removes kinetic energy (the least-change projection in the
    /// kinetic-energy metric): what a stop's impulse or a contact gave the loop that it
    /// cannot take is booked, with the round-off of a smooth step, as `impacts`. Joints
    /// held after the step keep their positions and zero velocities: with the plastic
    /// impulse that stopped them this is the least-change projection onto the held
    /// joints and the loops together.
    fn close_constraints(&mut self, state: &mut SimState) {
        if !self.config.model.has_constraints() {
            return;
        }
        let before = self.mechanical_energy(state);
        let model = &self.config.model;
        // The joints held after the step (on a stop, sticking) stay where they are.
        let held = Some(self.work.members.as_slice());
        let data = &mut self.work.scratch.data;
        let _left_open = crate::constraint::project_configuration_holding(model, data, &mut state.q, held);
        crate::constraint::project_velocity_holding(model, data, &state.q, &mut state.qd, held);
        state.energy.impacts += before - self.mechanical_energy(state);
    }

    fn check_state(&self, state: &SimState) -> Result<(), SimError> {
        let (nq, nv) = (self.config.model.nq(), self.config.model.nv());
        for (what, v, n) in [("q", &state.q, nq), ("qd", &state.qd, nv), ("current", &state.current, nv)] {
            if v.len() != n {
                return Err(SimError::Size { what, got: v.len(), expected: n });
            }
        }
        if !state.time.is_finite() {
            return Err(SimError::BadState { what: "time", value: state.time });
        }
        if !(state.step_size.is_finite() && state.step_size >= 0.0) {
            return Err(SimError::BadState { what: "step size", value: state.step_size });
        }
        Ok(())
    }

    fn load(&mut self, state: &SimState) {
        let layout = Layout::new(&self.config.model);
        let n = layout.nv;
        let x = &mut self.work.x;
        x.rows_mut(0, layout.nq).copy_from(&state.q);
        x.rows_mut(layout.qd(0), n).copy_from(&state.qd);
        x.rows_mut(layout.current(0), n).copy_from(&state.current);
        x.rows_mut(layout.ledger(0), LEDGER).fill(0.0);
    }

    /// Copies `work.x_new` into `state` (ledger increments added) with the exact
    /// current update; stops and sticking are the caller's.
    fn store(&mut self, state: &mut SimState, h: f64) {
        let layout = Layout::new(&self.config.model);
        let n = layout.nv;
        self.work.qd_start.copy_from(&state.qd);
        let x = &self.work.x_new;
        state.q.copy_from(&x.rows(0, layout.nq));
        crate::configuration::normalize(&self.config.model, state.q.as_mut_slice());
        for k in 0..n {
            state.qd[k] = if self.modes.locked[k] { 0.0 } else { x[layout.qd(k)] };
            state.current[k] = x[layout.current(k)];
        }
        for k in 0..n {
            self.refresh_current(state, k, self.work.qd_start[k], h);
        }
        let e = &mut state.energy;
        e.electrical += x[layout.ledger(0)];
        e.resistive += x[layout.ledger(1)];
        e.friction += x[layout.ledger(2)];
        e.actuator_work += x[layout.ledger(3)];
        e.external_work += x[layout.ledger(4)];
        state.time += h;
    }

    /// The motor current at the end of a step: commanded (current drive), algebraic
    /// at the new speed (L = 0), integrated with the state, or (when not coupled) the
    /// exact exponential update over `h` at the step's mean motor speed.
    fn refresh_current(&self, state: &mut SimState, k: usize, qd_start: f64, h: f64) {
        let a = &self.config.actuators[k];
        let Some(m) = a.motor else { return };
        state.current[k] = match self.config.commands[k] {
            Command::Current(i) => m.saturate_current(i),
            Command::Voltage(v) if m.inductance <= 0.0 => {
                m.saturate_current(m.algebraic_current(m.saturate_voltage(v), a.gear_ratio * state.qd[k]))
            }
            Command::Voltage(v) if !self.config.coupled_current => {
                let omega = a.gear_ratio * 0.5 * (qd_start + state.qd[k]);
                m.saturate_current(m.exact_current(m.saturate_voltage(v), state.current[k], omega, h))
            }
            Command::Voltage(_) => state.current[k],
            _ => 0.0,
        };
    }

    fn fixed_step(&mut self, state: &mut SimState, h: f64, rk4: bool) {
        self.smooth_fixed_step(state, h, rk4);
        self.stops_and_sticking(state);
    }

    /// One fixed step of the smooth dynamics, stops and sticking left to the caller.
    fn smooth_fixed_step(&mut self, state: &mut SimState, h: f64, rk4: bool) {
        let evaluated = self.select_modes(state);
        self.load(state);
        let inputs = inputs(&self.config, &self.modes);
        let model = &self.config.model;
        let layout = Layout::new(model);
        let w = &mut self.work;
        if rk4 {
            let weights = [1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0];
            let offsets = [0.0, 0.5, 0.5, 1.0];
            for (s, offset) in offsets.iter().enumerate() {
                w.displacement.fill(0.0);
                if s > 0 {
                    w.displacement.axpy(offset * h, &w.stages[s - 1], 1.0);
                }
                // Stage 0 is at x itself (x ⊕ 0 = x exactly when every joint has one
                // degree of freedom): the mode selection's evaluation, if it left one.
                if !(s == 0 && evaluated && model.is_scalar()) {
                    stage(&inputs, w, &layout, s);
                }
            }
            w.displacement.fill(0.0);
            for (s, weight) in weights.iter().enumerate() {
                w.displacement.axpy(weight * h, &w.stages[s], 1.0);
            }
        } else {
            if !evaluated {
                evaluate(&inputs, &mut w.scratch, &w.x, &mut w.stages[0]);
            }
            w.displacement.copy_from(&w.stages[0]);
            w.displacement.scale_mut(h);
            // Semi-implicit: positions move with the new velocities.
            for k in 0..layout.nv {
                w.displacement[k] = h * (w.x[layout.qd(k)] + w.displacement[layout.nv + k]);
            }
        }
        layout.advance(model, &w.x, &w.displacement, &mut w.x_new);
        self.store(state, h);
    }

    fn adaptive_step(&mut self, state: &mut SimState, rtol: f64, atol: f64) {
        let t_end = state.time + self.dt;
        let n = self.config.model.nv();
        if state.step_size <= 0.0 {
            state.step_size = self.dt;
        }
        let mut rejections = 0;
        while state.time < t_end {
            let remaining = t_end - state.time;
            let clipped = state.step_size >= remaining;
            let h = if clipped { remaining } else { state.step_size };
            self.select_modes(state);
            self.load(state);
            let inputs = inputs(&self.config, &self.modes);
            let model = &self.config.model;
            let layout = Layout::new(model);
            let w = &mut self.work;
            for s in 0..7 {
                w.displacement.fill(0.0);
                for j in 0..s {
                    let a = dopri::A[s][j];
                    if a != 0.0 {
                        w.displacement.axpy(a * h, &w.stages[j], 1.0);
                    }
                }
                stage(&inputs, w, &layout, s);
            }
            w.displacement.fill(0.0);
            for s in 0..7 {
                if dopri::B[s] != 0.0 {
                    w.displacement.axpy(dopri::B[s] * h, &w.stages[s], 1.0);
                }
            }
            layout.advance(model, &w.x, &w.displacement, &mut w.x_new);
            // Error norm over the configuration's displacement, q̇ and currents.
            let mut sum = 0.0;
            for i in 0..3 * n {
                let err: f64 = (0..7).map(|s| dopri::E[s] * w.stages[s][i]).sum::<f64>() * h;
                let magnitude = if i < n {
                    position_magnitude(model, &w.x, &w.x_new, i)
                } else {
                    let at = layout.nq + i - n;
                    w.x[at].abs().max(w.x_new[at].abs())
                };
                let scale = atol + rtol * magnitude;
                sum += (err / scale).powi(2);
            }
            let norm = (sum / (3 * n).max(1) as f64).sqrt();
            let factor = if norm == 0.0 { 5.0 } else { (0.9 * norm.powf(-0.2)).clamp(0.2, 5.0) };
            if norm <= 1.0 || rejections > 50 || h < 1e-14 * self.dt.max(1.0) {
                rejections = 0;
                self.store(state, h);
                self.stops_and_sticking(state);
                self.close_constraints(state);
                if !clipped {
                    state.step_size = h * factor.min(5.0);
                }
                if clipped {
                    // Land exactly on the output time.
                    state.time = t_end;
                }
            } else {
                rejections += 1;
                state.step_size = h * factor.min(1.0);
            }
        }
    }

    /// Finds the contacts at `state`'s poses and solves them (see
    /// [`Self::step_with_contacts`]); `k` [s] is how far positions move per unit of
    /// velocity change, `start` \[J\] the robot's energy at the step's start.
    /// Whether there were contacts (otherwise nothing was done, held joints included).
    fn solve_contacts(
        &mut self,
        state: &mut SimState,
        detector: &mut dyn ContactDetector,
        bodies: &mut [ExternalBody],
        k: f64,
        start: f64,
    ) -> bool {
        let model = &self.config.model;
        let c = &mut self.contact;
        let data = &mut self.work.scratch.data;
        crate::crba(model, data, &state.q);
        c.contacts.clear();
        detector.detect(model, data, c.settings.margin, &mut c.contacts);
        c.solver.begin();
        if c.contacts.is_empty() {
            return false;
        }
        // The held joints join the solve: one-sided against a stop, two-sided otherwise.
        c.holds.clear();
        for (v, _) in self.work.members.iter().enumerate().filter(|(_, m)| **m) {
            let hold = match enforced_limits(model, v, &state.q) {
                Some((l, q)) if q <= l.lower => Hold::Lower,
                Some((l, q)) if q >= l.upper => Hold::Upper,
                _ => Hold::Both,
            };
            c.holds.push((v, hold));
        }
        let energy = |data: &mut crate::Data, state: &SimState| {
            crate::kinetic_energy(model, data, &state.q, &state.qd) + crate::potential_energy(model, data, &state.q)
        };
        // The energies recompute the poses of `state.q` and leave D(q) in place.
        let before = energy(data, state);
        let bodies_before: f64 = bodies.iter().map(kinetic_energy_of).sum();
        c.solver.prepare(model, data, &c.contacts, &c.holds, bodies);
        // Velocity targets: an open contact may close to touching by the step's end; a
        // touching one stops (or bounces back, for an impact faster than the threshold).
        for (i, contact) in c.contacts.iter().enumerate() {
            let u = c.solver.relative_velocity(i, contact, &state.qd, bodies).x;
            let target = if contact.distance > 0.0 {
                u - contact.distance / k
            } else if u < -c.settings.restitution_threshold {
                -contact.restitution * u
            } else {
                0.0
            };
            c.solver.set_target(i, target);
        }
        c.qd_before.copy_from(&state.qd);
        c.solver.warm_start(&c.contacts, &mut state.qd, bodies);
        c.solver.solve_velocities(&c.contacts, &mut state.qd, bodies, &c.settings, true);
        c.solver.zero_held(&mut state.qd);
        for (i, contact) in c.contacts.iter().enumerate() {
            let impulse = c.solver.world_impulse(i);
            c.solver.results.push(ContactImpulse { contact: *contact, impulse, force: impulse / self.dt });
        }
        // The positions' move: the velocity change as under a constant force over the
        // step (k Δq̇), plus the penetration beyond the slop, corrected by positions only
        // (the free bodies held still).
        let mut shift_by = std::mem::take(&mut c.solver.pseudo_velocity);
        shift_by.fill(0.0);
        let (slop, correction) = (c.settings.slop, c.settings.correction);
        if c.contacts.iter().any(|contact| contact.distance < -slop) {
            c.still_bodies.clear();
            c.still_bodies.extend(bodies.iter().map(|b| ExternalBody {
                linear_velocity: nalgebra::Vector3::zeros(),
                angular_velocity: nalgebra::Vector3::zeros(),
                ..*b
            }));
            for (i, contact) in c.contacts.iter().enumerate() {
                c.solver.set_target(i, correction * (-contact.distance - slop).max(0.0) / self.dt);
            }
            c.solver.reset_impulses();
            c.solver.solve_velocities(&c.contacts, &mut shift_by, &mut c.still_bodies, &c.settings, false);
            shift_by.scale_mut(self.dt);
        }
        shift_by.zip_zip_apply(&c.qd_before, &state.qd, |s, before, after| *s += k * (after - before));
        // Contact must not add energy: the move is scaled down until the robot and the
        // bodies it touches have no more than at the step's start or before the solve.
        let bodies_after: f64 = bodies.iter().map(kinetic_energy_of).sum();
        let available = before.max(start) + bodies_before - bodies_after;
        let unmoved = energy(data, state);
        let moved = &mut c.moved;
        moved.q.copy_from(&state.q);
        moved.qd.copy_from(&state.qd);
        shift(model, &mut self.work.scratch.q, moved, &shift_by);
        let moved_energy = energy(data, moved);
        // Deeper than the margin, a penetration cannot come from one step's motion (an
        // initial state inside an obstacle): it is pushed out even if that lifts it.
        let deep = c.contacts.iter().any(|contact| contact.distance < -c.settings.margin);
        if moved_energy <= available || deep {
            state.q.copy_from(&moved.q);
            state.qd.copy_from(&moved.qd);
        } else if unmoved < available {
            shift_by.scale_mut((available - unmoved) / (moved_energy - unmoved));
            shift(model, &mut self.work.scratch.q, state, &shift_by);
        }
        c.solver.pseudo_velocity = shift_by;
        crate::configuration::normalize(model, state.q.as_mut_slice());
        state.energy.contact += energy(data, state) - before;
        true
    }

    /// Decides which joints are held for the coming step: those at rest with Coulomb
    /// friction or against a stop, as long as the torque needed to hold them stays
    /// within the static friction band (or pushes into the stop). The others slip,
    /// friction opposing their motion or, at rest, their impending motion. Returns
    /// whether its last evaluation, left in `work.x`, `work.stages[0]` and the scratch, is
    /// the one at `state` with the modes chosen (the step's first evaluation).
    fn select_modes(&mut self, state: &SimState) -> bool {
        let n = self.config.model.nv();
        let mut any = false;
        for k in 0..n {
            let qd = state.qd[k];
            self.modes.direction[k] = qd.signum() * (qd != 0.0) as u8 as f64;
            let candidate = qd == 0.0 && (self.config.actuators[k].has_coulomb() || self.at_limit(state, k).is_some());
            self.modes.locked[k] = candidate;
            any |= candidate;
        }
        if !any {
            return false;
        }
        self.load(state);
        for _ in 0..=n {
            let inputs = inputs(&self.config, &self.modes);
            let w = &mut self.work;
            evaluate(&inputs, &mut w.scratch, &w.x, &mut w.stages[0]);
            let mut worst: Option<(usize, f64, f64)> = None;
            for k in 0..n {
                if !self.modes.locked[k] {
                    continue;
                }
                let needed = self.work.scratch.holding[k];
                let band = if self.config.actuators[k].has_coulomb() {
                    self.config.actuators[k].static_band()
                } else {
                    Coulomb::default()
                };
                let (mut lo, mut hi) = (band.negative, band.positive);
                match self.at_limit(state, k) {
                    Some(Bound::Lower) => lo = f64::NEG_INFINITY,
                    Some(Bound::Upper) => hi = f64::INFINITY,
                    None => {}
                }
                let (violation, direction) = if needed > hi {
                    (needed - hi, 1.0)
                } else if needed < lo {
                    (lo - needed, -1.0)
                } else {
                    continue;
                };
                if worst.is_none_or(|(_, v, _)| violation > v) {
                    worst = Some((k, violation, direction));
                }
            }
            match worst {
                Some((k, _, direction)) => {
                    self.modes.locked[k] = false;
                    self.modes.direction[k] = direction;
                }
                None => return true,
            }
        }
        false
    }

    fn at_limit(&self, state: &SimState, k: usize) -> Option<Bound> {
        let (limits, q) = enforced_limits(&self.config.model, k, &state.q)?;
        if q <= limits.lower {
            Some(Bound::Lower)
        } else if q >= limits.upper {
            Some(Bound::Upper)
        } else {
            None
        }
    }

    /// After a step: joints past a stop are put back on it; joints that hit a stop, or
    /// whose velocity crossed zero against Coulomb friction, are stopped by a plastic
    /// impulse that keeps locked joints at rest (kinetic energy can only go down).
    /// The mechanical energy both change is booked as impact losses, so the ledger
    /// balances.
    fn stops_and_sticking(&mut self, state: &mut SimState) {
        self.clamp_past_stops(state);
        if self.select_held(state) {
            self.stop_joints(state);
        }
    }

    /// Puts the joints that passed a stop during the step back on it, booking the
    /// mechanical energy that changes as impact losses.
    fn clamp_past_stops(&mut self, state: &mut SimState) {
        let nv = self.config.model.nv();
        if (0..nv).any(|k| past_stop(&self.config.model, k, &state.q).is_some()) {
            let before = self.mechanical_energy(state);
            for k in 0..nv {
                if let Some((l, i)) = past_stop(&self.config.model, k, &state.q) {
                    // Enforced limits have lower ≤ upper, both finite (`validate_model`
                    // in `Simulator::new`), so the clamp cannot panic.
                    debug_assert!(l.lower <= l.upper, "joint {k}: inverted enforced limits");
                    state.q[i] = state.q[i].clamp(l.lower, l.upper);
                }
            }
            state.energy.impacts += before - self.mechanical_energy(state);
        }
    }

    /// Marks in `work.members` the joints held after the step: those against a stop
    /// moving into it, those whose velocity crossed zero against Coulomb friction, and
    /// the locked ones. Whether any but locked ones must be stopped.
    fn select_held(&mut self, state: &SimState) -> bool {
        let model = &self.config.model;
        let mut any = false;
        for (k, member) in self.work.members.iter_mut().enumerate() {
            let at_stop = enforced_limits(model, k, &state.q)
                .is_some_and(|(l, q)| (q <= l.lower && state.qd[k] < 0.0) || (q >= l.upper && state.qd[k] > 0.0));
            let d = self.modes.direction[k];
            let crossed = self.config.actuators[k].has_coulomb() && d != 0.0 && state.qd[k] * d < 0.0;
            *member = at_stop || crossed || self.modes.locked[k];
            any |= at_stop || crossed;
        }
        any
    }

    /// Zeroes the velocities of the joints [`Self::select_held`] marked with one
    /// generalized impulse Δq̇ = M⁻¹ Eλ: Gauss–Seidel on λ. Allocates nothing.
    fn stop_joints(&mut self, state: &mut SimState) {
        let n = self.config.model.nv();
        let model = &self.config.model;
        let w = &mut self.work;
        let before = crate::kinetic_energy(model, &mut w.scratch.data, &state.q, &state.qd);
        crate::crba(model, &mut w.scratch.data, &state.q);
        w.factor.copy_from(&w.scratch.data.mass_matrix);
        inverse_columns(&mut w.factor, &w.members, &mut w.minv, &mut w.column);
        for _ in 0..100 {
            let mut largest = 0.0_f64;
            for (k, &member) in w.members.iter().enumerate() {
                if member && state.qd[k] != 0.0 {
                    let residual = state.qd[k];
                    largest = largest.max(residual.abs());
                    let scale = residual / w.minv[(k, k)];
                    for j in 0..n {
                        state.qd[j] -= scale * w.minv[(j, k)];
                    }
                }
            }
            if largest < 1e-15 {
                break;
            }
        }
        for (qd, &member) in state.qd.iter_mut().zip(&w.members) {
            if member {
                *qd = 0.0;
            }
        }
        let after = crate::kinetic_energy(model, &mut w.scratch.data, &state.q, &state.qd);
        state.energy.impacts += (before - after).max(0.0);
    }

    fn check_finite(&self, state: &SimState) -> Result<(), SimError> {
        let model = &self.config.model;
        for (what, v) in [("position", &state.q), ("velocity", &state.qd), ("current", &state.current)] {
            if let Some(k) = v.iter().position(|x| !x.is_finite()) {
                let joint = if what == "position" {
                    (0..model.n_joints()).rev().find(|&j| model.idx_q(j) <= k).unwrap_or(0)
                } else {
                    model.dof_body(k) - 1
                };
                return Err(SimError::NotFinite {
                    robot: model.name().to_string(),
                    joint: model.joints()[joint].name.clone(),
                    what,
                    value: v[k],
                    time: state.time,
                });
            }
        }
        Ok(())
    }
}

/// Which stop a joint rests against.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Bound {
    Lower,
    Upper,
}

/// The enforced limits of velocity coordinate `k`'s joint, if it has one degree of
/// freedom and enforced limits, with its position [rad or m] in `q`.
fn enforced_limits(model: &Model, k: usize, q: &DVector<f64>) -> Option<(PositionLimits, f64)> {
    let joint = model.dof_joint(k);
    let limits = joint.limits.filter(|l| l.enforced && joint.kind != JointKind::Continuous)?;
    Some((limits, q[model.scalar_q_index(k)?]))
}

/// The enforced limits of velocity coordinate `k`'s joint when its position lies past
/// them, with the position's index in `q`.
fn past_stop(model: &Model, k: usize, q: &DVector<f64>) -> Option<(PositionLimits, usize)> {
    let (limits, position) = enforced_limits(model, k, q)?;
    let index = model.scalar_q_index(k)?;
    (!(limits.lower..=limits.upper).contains(&position)).then_some((limits, index))
}

/// \[J\] kinetic energy of a free body.
fn kinetic_energy_of(body: &ExternalBody) -> f64 {
    if !body.mass.is_finite() {
        return 0.0;
    }
    0.5 * body.mass * body.linear_velocity.norm_squared()
        + 0.5 * body.angular_velocity.dot(&(body.inertia * body.angular_velocity))
}

/// Moves `state.q` by `displacement` (`q ⊕ displacement`, `scratch` a copy buffer) and
/// carries the velocities along ([`crate::configuration::transport_velocity`]).
fn shift(model: &Model, scratch: &mut DVector<f64>, state: &mut SimState, displacement: &DVector<f64>) {
    scratch.copy_from(&state.q);
    crate::configuration::integrate(model, scratch.as_slice(), displacement.as_slice(), state.q.as_mut_slice());
    crate::configuration::transport_velocity(model, displacement.as_slice(), state.qd.as_mut_slice());
}

/// Evaluates stage `s` at `x ⊕ displacement` into `stages[s]`, whose velocity block
/// becomes the displacement's rate `dexp⁻¹(displacement) q̇` (Runge–Kutta–Munthe-Kaas;
/// the identity for joints with one degree of freedom).
fn stage(inputs: &Inputs, w: &mut Work, layout: &Layout, s: usize) {
    let model = inputs.model;
    layout.advance(model, &w.x, &w.displacement, &mut w.x_stage);
    evaluate(inputs, &mut w.scratch, &w.x_stage, &mut w.stages[s]);
    if !model.is_scalar() {
        let n = layout.nv;
        w.velocity.copy_from(&w.stages[s].rows(0, n));
        crate::configuration::dexp_inverse(
            model,
            &w.displacement.as_slice()[..n],
            w.velocity.as_slice(),
            &mut w.stages[s].as_mut_slice()[..n],
        );
    }
}

/// The size of the position that velocity coordinate `k` moves, for the relative
/// error tolerance: |q| of a one-degree-of-freedom joint, |x|, |y| or |z| of a
/// free-flyer's origin for its linear coordinates, 1 for rotations.
fn position_magnitude(model: &Model, x0: &DVector<f64>, x1: &DVector<f64>, k: usize) -> f64 {
    let joint = model.dof_body(k) - 1;
    let (iq, iv) = (model.idx_q(joint), model.idx_v(joint));
    match model.joints()[joint].kind {
        JointKind::FreeFlyer if k - iv < 3 => x0[iq + k - iv].abs().max(x1[iq + k - iv].abs()),
        JointKind::FreeFlyer | JointKind::Spherical => 1.0,
        _ => x0[iq].abs().max(x1[iq].abs()),
    }
}
