//! A robot in the world: its simulator, its state and its contact detector.

use lagrange::contact::ContactImpulse;
use lagrange::simulate::{SimState, Simulator};

use crate::contact::RobotDetector;

/// One robot of a [`super::World`].
pub struct WorldRobot {
    pub(super) simulator: Simulator,
    pub(super) state: SimState,
    pub(super) detector: RobotDetector,
}

impl WorldRobot {
    /// The robot's simulator (its model, commands, step).
    pub fn simulator(&self) -> &Simulator {
        &self.simulator
    }

    /// The simulator, to change the robot's commands between steps.
    pub fn simulator_mut(&mut self) -> &mut Simulator {
        &mut self.simulator
    }

    /// The robot's state (time, q, q̇, currents, energy ledger).
    pub fn state(&self) -> &SimState {
        &self.state
    }

    /// The state, to set it between steps.
    pub fn state_mut(&mut self) -> &mut SimState {
        &mut self.state
    }

    /// The simulator and the state together, to evaluate the robot at its state.
    pub fn parts_mut(&mut self) -> (&mut Simulator, &mut SimState) {
        (&mut self.simulator, &mut self.state)
    }

    /// The robot's contact detector (its shapes, ground, world and free shapes).
    pub fn detector(&self) -> &RobotDetector {
        &self.detector
    }

    /// The contacts of the last step with their impulses \[N s\] and mean forces \[N\]
    /// on the robot, world frame.
    pub fn contacts(&self) -> &[ContactImpulse] {
        self.simulator.contacts()
    }
}
