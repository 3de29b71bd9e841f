//! Joint PD holding a pose, the same on both sides.

use lagrange::Model;
use lagrange::simulate::{Command, Controller, Gains, Simulator};
use nalgebra::DVector;

use super::SceneError;
use crate::compare::saturated;

/// τ = kp (q* − q) − kd q̇ on every one-degree-of-freedom joint (a free-flyer's
/// entries are zero), clamped to the effort limits: Lagrange's [`Controller::Pd`]
/// with target velocity zero.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct JointPd {
    /// The target configuration (`nq` entries; a free-flyer's are ignored).
    pub target: DVector<f64>,
    /// [N m/rad, N m s/rad] the gains of every joint.
    pub gains: Gains,
}

impl JointPd {
    /// Gives `simulator` this PD: the PD controller, a position target on each
    /// scalar joint and no force on a free-flyer.
    pub fn drive(&self, simulator: &mut Simulator) -> Result<(), SceneError> {
        let model = simulator.model().clone();
        simulator.set_controller(Controller::Pd, &vec![self.gains; model.nv()])?;
        let commands: Vec<Command> = (0..model.nv())
            .map(|v| match model.scalar_q_index(v) {
                Some(iq) => Command::Position { q: self.target[iq], qd: 0.0 },
                None => Command::Torque(0.0),
            })
            .collect();
        simulator.set_commands(&commands)?;
        Ok(())
    }

    /// [N m or N] the torques at (`q`, `qd`), for the rapier twin.
    pub fn torques(&self, model: &Model, q: &DVector<f64>, qd: &DVector<f64>) -> Result<DVector<f64>, SceneError> {
        let tau = DVector::from_fn(model.nv(), |v, _| match model.scalar_q_index(v) {
            Some(iq) => self.gains.kp * (self.target[iq] - q[iq]) - self.gains.kd * qd[v],
            None => 0.0,
        });
        Ok(saturated(model, &tau)?)
    }
}
