//! The simulation state: what a run needs to continue bit for bit.

use nalgebra::DVector;

/// \[J\] energy that has flowed through the actuators since the start of the run.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct EnergyLedger {
    /// \[J\] electrical energy supplied to the motors, ∫ v i dt.
    pub electrical: f64,
    /// \[J\] energy lost in the windings, ∫ R i² dt.
    pub resistive: f64,
    /// \[J\] energy dissipated by joint and motor friction, ∫ f(q̇) q̇ dt.
    pub friction: f64,
    /// \[J\] mechanical work of torque and current commands and the controller, ∫ τ q̇ dt.
    pub actuator_work: f64,
    /// \[J\] work of external wrenches on the robot.
    pub external_work: f64,
    /// \[J\] mechanical energy removed by joint stops (putting a joint that passed its
    /// stop during a step back on it, and the impulse that stops it) and by stopping
    /// joints that stick.
    pub impacts: f64,
    /// \[J\] mechanical energy the contacts changed: their impulses and the position
    /// correction of penetrations ([`crate::simulate::Simulator::step_with_contacts`]).
    /// Against static shapes it is ≤ 0 up to the correction's potential energy;
    /// against free bodies it includes the energy handed to them.
    #[cfg_attr(feature = "serde", serde(default))]
    pub contact: f64,
}

/// Time, joint state, motor currents, energy ledger and the adaptive step size.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SimState {
    /// \[s\] simulated time.
    pub time: f64,
    /// [rad or m] configuration (`nq` entries; quaternions for spherical and
    /// free-flyer joints, see [`crate::configuration`]).
    pub q: DVector<f64>,
    /// [rad/s or m/s] joint velocities (`nv` entries).
    pub qd: DVector<f64>,
    /// \[A\] motor currents (a state when the inductance is positive; the algebraic
    /// value of (5.13) otherwise; zero for joints without a motor).
    pub current: DVector<f64>,
    /// The energy that has flowed so far.
    pub energy: EnergyLedger,
    /// \[s\] the adaptive integrator's next internal step (0: not chosen yet).
    pub step_size: f64,
}

impl SimState {
    /// A robot at `q` (`nq` entries) moving with `qd` (`nv` entries), at time 0, no
    /// motor current, an empty ledger.
    pub fn new(q: DVector<f64>, qd: DVector<f64>) -> Self {
        let nv = qd.len();
        Self { time: 0.0, q, qd, current: DVector::zeros(nv), energy: EnergyLedger::default(), step_size: 0.0 }
    }

    /// A robot whose joints all have one degree of freedom (`nq = nv`) at rest at `q`;
    /// a floating base or spherical joint needs [`Self::new`] with `nv` zeros.
    pub fn at_rest(q: DVector<f64>) -> Self {
        let n = q.len();
        Self::new(q, DVector::zeros(n))
    }
}
