//! Simulation: motors, friction, stops and time integration of (5.26),
//! D q̈ + C q̇ + F_v q̇ + F_c sgn(q̇) + φ + Jᵀ h_e = τ.
//!
//! A [`Simulator`] holds the model, the actuators, the commands and every buffer; a
//! [`SimState`] holds what changes (time, q, q̇, motor currents, the energy ledger).
//! [`Simulator::step`] advances the state by one output step with the chosen
//! [`Integrator`]; [`Simulator::step_with`] steps in a [`Workspace`] shared by many
//! simulators (one per thread), which keeps a crowd of robots in cache.
//!
//! - **Motors**: torque, current or voltage commands; a DC motor's current is a state
//!   when its inductance is positive (integrated with the mechanics by RK4 and
//!   Dormand–Prince, or by the exact exponential update for semi-implicit Euler, RK4
//!   steps with dt R / L > 1 and Dormand–Prince steps with dt R / L > 1e4),
//!   algebraic as in (5.13) otherwise. Effort limits saturate the
//!   joint torque.
//! - **Friction that sticks**: a joint at rest with Coulomb friction is held while the
//!   torque needed to hold it stays within its static band; when a slipping joint's
//!   velocity reaches zero it is stopped there (no chatter, no creep).
//! - **Stops**: enforced joint limits are plastic: a joint reaching one is stopped by
//!   an impulse (kinetic energy only decreases) and held while pushed into it.
//! - **Energy ledger**: electrical input, resistive and friction losses, actuator and
//!   external work and impact losses are integrated with the state, so a run's
//!   energy balance can be audited.

mod command;
mod integrator;
mod layout;
mod rhs;
mod simulator;
mod state;
mod workspace;

pub use command::{Command, Controller, Gains};
pub use integrator::Integrator;
pub use simulator::{SimError, Simulator};
pub use state::{EnergyLedger, SimState};
pub use workspace::Workspace;
