//! Contact between a robot and the world, solved in joint space.
//!
//! The core takes contacts as rows — a robot body, what it touches, a point, a normal,
//! a signed distance, friction and restitution — and knows no geometry: a
//! [`ContactDetector`] (parry3d's narrow phase in `lagrange_rapier`) finds them at the
//! poses the simulator hands it. Each step the simulator solves all of them as one
//! velocity-level problem with Coulomb friction cones (`solver.rs`): the robot through
//! its Delassus operator `J D⁻¹ Jᵀ`, each free body it touches ([`ExternalBody`])
//! through its mass and inertia, so the impulses on robot and body are equal and
//! opposite.

mod detector;
mod row;
mod solver;

pub use detector::{ContactDetector, NoContacts};
pub use row::{Contact, ContactSettings, ExternalBody, Touches};
pub use solver::ContactImpulse;
pub(crate) use solver::{ContactSolver, Hold, reserved_contacts};
