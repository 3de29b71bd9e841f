//! The buffers a simulation step works in, and [`Workspace`]: a set of them that many
//! simulators can take turns with.

use nalgebra::{DMatrix, DVector};

use super::layout::Layout;
use super::rhs::Scratch;
use crate::data::Data;
use crate::model::Model;

/// Every buffer a step writes; nothing in it outlives the step (the state, the
/// commands and the modes live elsewhere), so any simulator of a model of the same
/// shape can step in it.
#[derive(Clone, Debug)]
pub(crate) struct Work {
    pub scratch: Scratch,
    /// State at the step's start, at a stage, at the step's end ([`Layout`]).
    pub x: DVector<f64>,
    pub x_stage: DVector<f64>,
    pub x_new: DVector<f64>,
    /// Rates at the stages (tangent vectors).
    pub stages: Vec<DVector<f64>>,
    /// A stage's displacement from `x` (tangent vector).
    pub displacement: DVector<f64>,
    /// [rad/s, m/s] velocities of a stage, before `dexp⁻¹`.
    pub velocity: DVector<f64>,
    pub minv: DMatrix<f64>,
    pub factor: DMatrix<f64>,
    pub column: DVector<f64>,
    /// Joints an impulse stops.
    pub members: Vec<bool>,
    /// [rad/s] velocities at the start of the step.
    pub qd_start: DVector<f64>,
}

impl Work {
    /// Buffers sized for `model`.
    pub fn new(model: &Model) -> Self {
        let n = model.nv();
        let layout = Layout::new(model);
        let (size, tangent) = (layout.state_len(), layout.tangent_len());
        Self {
            scratch: Scratch::new(model),
            x: DVector::zeros(size),
            x_stage: DVector::zeros(size),
            x_new: DVector::zeros(size),
            stages: vec![DVector::zeros(tangent); 7],
            displacement: DVector::zeros(tangent),
            velocity: DVector::zeros(n),
            minv: DMatrix::zeros(n, n),
            factor: DMatrix::zeros(n, n),
            column: DVector::zeros(n),
            members: vec![false; n],
            qd_start: DVector::zeros(n),
        }
    }

    /// Copies what the simulator's accessors read after a step (torques, friction,
    /// accelerations, currents and, for a model with closures or couplings, their
    /// forces and multipliers; without, those stay zero in both) from `other`.
    pub fn copy_outputs_from(&mut self, other: &Work, constrained: bool) {
        let (to, from) = (&mut self.scratch, &other.scratch);
        to.tau.copy_from(&from.tau);
        to.friction.copy_from(&from.friction);
        to.qdd.copy_from(&from.qdd);
        to.current.copy_from(&from.current);
        if constrained {
            let (to, from) = (&mut to.data.constraints, &from.data.constraints);
            to.forces.copy_from(&from.forces);
            to.multipliers.copy_from(&from.multipliers);
        }
    }
}

/// The sizes a workspace's buffers were made for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Shape {
    nq: usize,
    nv: usize,
    bodies: usize,
    frames: usize,
    constraint_rows: usize,
}

impl Shape {
    fn of(model: &Model) -> Self {
        Self {
            nq: model.nq(),
            nv: model.nv(),
            bodies: model.n_bodies(),
            frames: model.frames().len(),
            constraint_rows: model.n_constraint_rows(),
        }
    }
}

/// The working memory of a simulation step, for [`super::Simulator::step_with`]: one
/// per thread, shared by every simulator that thread steps (as Pinocchio's one `Data`
/// per thread). A crowd of robots stepped this way keeps only its states, commands
/// and modes per robot; the step's buffers (the dynamics' `Data` among them, most of
/// what a step touches) stay in the thread's cache instead of being fetched anew for
/// each robot.
#[derive(Clone, Debug)]
pub struct Workspace {
    pub(crate) work: Box<Work>,
    shape: Shape,
}

impl Workspace {
    /// A workspace for simulators of `model`, or of any model with as many
    /// configuration and velocity coordinates, bodies, frames and constraint rows.
    pub fn new(model: &Model) -> Self {
        Self { work: Box::new(Work::new(model)), shape: Shape::of(model) }
    }

    /// Whether simulators of `model` can step in this workspace.
    pub fn fits(&self, model: &Model) -> bool {
        self.shape == Shape::of(model)
    }

    /// The workspace's dynamics buffers, free for any algorithm between steps (a step
    /// overwrites them): forward kinematics after a step, say, in memory that is already
    /// in the thread's cache.
    pub fn data_mut(&mut self) -> &mut Data {
        &mut self.work.scratch.data
    }
}
