//! Robots and rapier3d rigid bodies in one world.
//!
//! A [`World`] owns robots ([`WorldRobot`]: a [`lagrange::simulate::Simulator`], its
//! state and its [`RobotDetector`](crate::contact::RobotDetector)) and a rapier3d world
//! of static and dynamic rigid bodies ([`FreeBody`]). One [`World::step`]:
//!
//! 1. each dynamic body becomes an [`ExternalBody`](lagrange::contact::ExternalBody)
//!    whose velocity is *predicted* to the end of the step without contacts (v + g dt,
//!    ω unchanged) and whose pose (given to each robot's detector) is the one it would
//!    reach with it (centre of mass moved by v dt, turned by ω dt), since the core
//!    detects at the robot's poses after its smooth step;
//! 2. each robot, in turn, takes its smooth step and its contact solve
//!    ([`Simulator::step_with_contacts`](lagrange::simulate::Simulator::step_with_contacts)),
//!    which changes the velocities of the bodies it touches by its contact impulses
//!    (a second robot sees the first's changes);
//! 3. each body is given the velocity change the robots made (final − predicted) on
//!    top of its velocity at the start of the step — the robots' impulses divided by its
//!    mass and inertia;
//! 4. rapier steps, adding gravity and solving the contacts between bodies and with
//!    the ground and static shapes itself.
//!
//! The robots' links are not rapier colliders: a robot's contacts are solved by the core
//! alone, the bodies' among themselves by rapier alone, so no contact is solved twice.
//! Limitations: robots do not touch each other; rapier's bodies never sleep (a sleeping
//! body would not feel the robot); the coupling is explicit across the two solvers
//! (within one step a robot's impulse and rapier's body–body contacts do not see each
//! other).

mod contact_world;
mod error;
mod free_body;
mod robot;

pub use contact_world::World;
pub use error::WorldError;
pub use free_body::FreeBody;
pub use robot::WorldRobot;
