//! Bringing a state onto the constraint manifold: positions by Gauss–Newton on the
//! residual, velocities by one projection, each move the smallest in the metric of
//! the mass matrix (`δ = −D⁻¹ Jᵀ A⁺ e`).

use nalgebra::DVector;
use thiserror::Error;

use super::dynamics::{correct, factor};
use super::rows::{constraint_residual, fill_jacobian};
use crate::data::Data;
use crate::model::Model;
use crate::{crba, forward_kinematics};

/// [m or rad] a residual this small counts as closed; the Gauss–Newton iterations stop
/// there.
const CONVERGED: f64 = 1e-13;

/// Largest number of Gauss–Newton iterations.
const MAX_ITERATIONS: usize = 50;

/// [m or rad] a closure or coupling left open by more than this after the projection
/// cannot be closed: a row the rank tolerance drops as dependent is not corrected, so
/// a nearly redundant closure (the iCub wrist's axes miss a common point by 6e-5 rad)
/// may stay open by less than this.
pub const CLOSURE_TOLERANCE: f64 = 1e-5;

/// Why a configuration could not be brought onto the constraint manifold.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ProjectionError {
    /// The projection still leaves a row open.
    #[error(
        "{what} `{name}` cannot close: projecting onto it leaves it open by {residual:.3e} {unit} (more than {CLOSURE_TOLERANCE:e}); its two frames are too far apart for the mechanism to bring together, or the state is far from any closed one"
    )]
    CannotClose {
        /// `loop closure` or `coupling of`.
        what: &'static str,
        /// The closure's name, or the follower joint's.
        name: String,
        /// The largest row's residual.
        residual: f64,
        /// `m` or `rad`.
        unit: &'static str,
    },
}

/// Moves `q` onto the constraint manifold (e(q) = 0) by Gauss–Newton steps that each
/// change q the least in the kinetic-energy metric; returns the largest residual left
/// [m or rad]. Rows dependent at the solution are left as they are (see
/// [`CLOSURE_TOLERANCE`]). Allocates nothing, except the error (it names the closure).
pub fn project_configuration(model: &Model, data: &mut Data, q: &mut DVector<f64>) -> Result<f64, ProjectionError> {
    project_configuration_holding(model, data, q, None).map_err(|open| cannot_close(model, open.row, open.residual))
}

/// A constraint row a projection left open.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct LeftOpen {
    /// The row with the largest residual.
    pub row: usize,
    /// [m or rad] its residual.
    pub residual: f64,
}

/// [`project_configuration`] with the `held` velocity coordinates kept where they are
/// (a joint on its stop). Allocates nothing, also when the loop stays open (the
/// simulator projects after every step, and a state that cannot close is left at the
/// nearest configuration): the named error is [`project_configuration`]'s.
pub(crate) fn project_configuration_holding(
    model: &Model,
    data: &mut Data,
    q: &mut DVector<f64>,
    held: Option<&[bool]>,
) -> Result<f64, LeftOpen> {
    if !model.has_constraints() {
        return Ok(0.0);
    }
    let mut previous = f64::INFINITY;
    for _ in 0..MAX_ITERATIONS {
        let residual = constraint_residual(model, data, q).amax();
        // Stop when closed, or when a step no longer helps (dependent rows left).
        if residual <= CONVERGED || residual >= 0.5 * previous && residual < CLOSURE_TOLERANCE {
            break;
        }
        previous = residual;
        fill_jacobian(model, data);
        crba(model, data, q);
        factor(data, held);
        data.constraints.rhs.copy_from(&data.constraints.residual);
        data.constraints.rhs.neg_mut();
        correct(data);
        let c = &mut data.constraints;
        crate::configuration::integrate(model, q.as_slice(), c.step.as_slice(), c.q.as_mut_slice());
        q.copy_from(&c.q);
    }
    let residual = constraint_residual(model, data, q);
    let row = residual.iamax();
    let largest = residual[row].abs();
    if largest <= CLOSURE_TOLERANCE {
        return Ok(largest);
    }
    Err(LeftOpen { row, residual: largest })
}

/// The error naming the closure or coupling of row `row`.
fn cannot_close(model: &Model, row: usize, residual: f64) -> ProjectionError {
    let mut first = 0;
    for l in model.loops() {
        let rows = l.kind().rows();
        if row < first + rows {
            let linear = row - first < l.kind().linear().count();
            let unit = if linear { "m" } else { "rad" };
            return ProjectionError::CannotClose { what: "loop closure", name: l.name().to_string(), residual, unit };
        }
        first += rows;
    }
    let c = &model.couplings()[row - first];
    let unit = if model.dof_joint(c.follower).kind.is_rotational() { "rad" } else { "m" };
    ProjectionError::CannotClose { what: "coupling of", name: c.spec.follower.clone(), residual, unit }
}

/// Removes from `qd` its part that breaks the velocity rows (J q̇ = 0 afterwards), the
/// smallest change in kinetic energy's metric: q̇ ← q̇ − D⁻¹ Jᵀ A⁺ J q̇. Allocates nothing.
pub fn project_velocity(model: &Model, data: &mut Data, q: &DVector<f64>, qd: &mut DVector<f64>) {
    project_velocity_holding(model, data, q, qd, None);
}

/// [`project_velocity`] with the `held` coordinates' velocities kept (zero for a joint
/// a stop or static friction holds): with the plastic impulse that stopped them, the
/// least-change projection onto the held joints and the loops together (projections
/// onto nested subspaces compose).
pub(crate) fn project_velocity_holding(
    model: &Model,
    data: &mut Data,
    q: &DVector<f64>,
    qd: &mut DVector<f64>,
    held: Option<&[bool]>,
) {
    if !model.has_constraints() {
        return;
    }
    forward_kinematics(model, data, q);
    fill_jacobian(model, data);
    crba(model, data, q);
    factor(data, held);
    let c = &mut data.constraints;
    c.rhs.gemv(-1.0, &c.jacobian, qd, 0.0);
    correct(data);
    qd.axpy(1.0, &data.constraints.step, 1.0);
}
