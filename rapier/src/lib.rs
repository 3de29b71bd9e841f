//! # lagrange_rapier — the same robot, built from rapier3d multibody joints
//!
//! A [`lagrange::Model`] built a second time as a rapier3d 0.36 multibody
//! ([`RapierRobot`]), and the comparisons that hold Lagrange's dynamics against it
//! ([`compare`]): accelerations at rest and in motion, trajectories under gravity and
//! under torques, a convergence study over the step and each simulator's energy drift,
//! judged by fixed tolerances ([`compare::Tolerances::FIXED`]: q̈ at rest, q̈ in motion
//! within a bound proportional to the step, the convergence order, and the trajectory
//! error at the smallest step against our own semi-implicit Euler's), so that the
//! velocity-dependent terms are judged too. `lagrange compare-rapier MODEL` runs it all.
//!
//! ```
//! use lagrange_rapier::{RapierOptions, RapierRobot};
//! use lagrange::{Data, aba};
//! use nalgebra::DVector;
//!
//! let model = lagrange::robots::builtin("puma560").unwrap().model;
//! let model = lagrange_rapier::compare::comparison_model(&model); // no friction, no stops
//! let mut robot = RapierRobot::new(&model, RapierOptions::single_substep(1e-4))?;
//! let q = DVector::from_vec(vec![0.1, -0.7, 0.4, 0.2, -0.3, 0.5]);
//! robot.set_state(&q, &DVector::zeros(6))?;
//! robot.step()?;
//! let ours = aba(&model, &mut Data::new(&model), &q, &DVector::zeros(6), &DVector::zeros(6)).clone();
//! let error = lagrange_rapier::compare::relative_error(&robot.generalized_acceleration(), &ours);
//! assert!(error < 1e-5); // f32 round-off
//! # Ok::<(), lagrange_rapier::RapierError>(())
//! ```
//!
//! [`RapierRobot::attach_colliders`] puts those shapes on the twin's links, and
//! [`scene`] builds scenes with contact and floating bases on both sides
//! (`lagrange compare-rapier --scene NAME`).
//!
//! [`collision`] turns a robot's collision geometry into parry3d shapes on the model's
//! bodies, with the body pairs to test; [`contact`] finds a robot's contacts with them
//! (the core's [`lagrange::contact::ContactDetector`]); [`world`] steps robots and
//! rapier3d rigid bodies together, coupled by those contacts.
//!
//! ## How the model maps onto rapier
//!
//! | Lagrange | rapier |
//! |---|---|
//! | body 0 (the world, and what is welded to it) | a fixed rigid body at the origin, the multibody's root |
//! | a free-flyer root joint (a floating base) | the base's dynamic rigid body as the multibody's root: rapier's free root, its 6 DoFs first; our `[x y z qx qy qz qw]` and `[v ω]` (base axes, of the base frame's origin) as its pose at the base's centre of mass and its world-frame velocities of that centre |
//! | moving body `i` | a dynamic rigid body whose frame is body `i`'s frame moved to its centre of mass (same axes); mass and principal moments as its mass properties, the principal axes as their frame; no collider, never asleep, no damping |
//! | revolute / continuous / prismatic joint `k` | a multibody joint free about / along the x axis of two anchor frames, both with x along the joint axis: `local_frame1` = the joint's placement seen from the parent's centre of mass, `local_frame2` = the child's body frame seen from its own |
//! | `q[k]`, `qd[k]` | the joint's coordinate (`coords()[3]` revolute, `[0]` prismatic) and its generalized velocity: the same numbers, same zero, same sign |
//! | armature r² I_m | `Multibody::armature_mut()` per DoF |
//! | joint torque τ_k | equal and opposite body forces: ±τ axis as torques (revolute) or as forces through the child's centre of mass (prismatic), so that τ_k is the only generalized force they make |
//! | gravity | the world's gravity |
//! | loop closure (`Model::loops`) | an impulse joint between the rigid bodies of body A and body B (the world's fixed body for body 0): `local_frame1` = frame A seen from A's centre of mass, `local_frame2` = frame B seen from B's, both turned so that x is the closure's axis; locked axes per kind ([`locked_axes`]: revolute, prismatic, spherical and weld as rapier's joints of those names, cylindrical `LIN_Y LIN_Z ANG_Y ANG_Z`, planar `LIN_X ANG_Y ANG_Z`); softness [`LOOP_NATURAL_FREQUENCY`] with [`LOOP_DAMPING_RATIO`] (rapier's joint default) |
//! | coupling `q_f = m q_l + o` (`Model::couplings`) | a multibody DoF coupling (`Multibody::add_dof_coupling`), leader as DoF 1, `coeff = m`, `offset = o` |
//!
//! All `f64` ↔ `f32` conversions live in one private module; going to rapier rounds to
//! `f32`, coming back widens exactly.
//!
//! ## What agrees, what differs and why
//!
//! - **At rest** (q̇ = 0) rapier's `generalized_acceleration` after a step of 1e-4 s
//!   with one substep is D(q)⁻¹ (τ − φ(q)) to `f32` precision: relative differences of
//!   1e-7 to 5e-5 on every built-in robot, the UR5 and the CAD samples (3e-4 on a sample
//!   whose impossible inertia, a negative I_xx, leaves D(q) ill-conditioned).
//! - **Semi-implicit Coriolis and gyroscopic terms.** Rapier's multibody mass matrix
//!   is "augmented" with `dt` times the derivative of the gyroscopic forces ω × Iω and of
//!   the Coriolis terms (a linearly implicit step that keeps fast spinning links stable),
//!   and it checks that this does not inject energy, falling back to the plain mass
//!   matrix when it does. Its q̈ in motion therefore differs from ABA's by O(dt · |q̇|):
//!   up to 2.5 times dt \[s\] relative at |q̇| ≤ 1 rad/s (4.6 times on an
//!   ill-conditioned sample), shrinking linearly with the step; it is judged within
//!   [`compare::qdd_in_motion_tolerance`].
//! - **Substeps.** A rapier step of `dt` runs `num_solver_iterations` (4 by default)
//!   semi-implicit Euler substeps of `dt / 4`; [`RapierRobot::generalized_acceleration`]
//!   is the one of the last substep, evaluated where that substep began. Trajectories
//!   are first order in the step either way; four substeps are about four times as
//!   accurate. Body forces (our joint torques) stay fixed in world axes through a
//!   step's substeps.
//! - **Damping defaults.** Rapier gives every angular multibody DoF a damping of
//!   0.1 N m s/rad by default; it is set to zero here, as are the bodies' damping.
//! - **`f32`.** Rapier's state, masses and inertias are single precision: accelerations
//!   agree to ~1e-6 relative, and a trajectory's round-off grows with the number of
//!   steps, so below about 1/10000 s per substep a fast coordinate (the 4.9 m fall of
//!   a prismatic joint in 1 s) stops converging: at 1/7680 s with 4 substeps (1/30720 s
//!   each), rapier's error is larger than at 1/3840 s. The judged convergence study therefore uses one
//!   substep per step (the same scheme as Lagrange's semi-implicit Euler), and reports
//!   rapier's default substeps beside it.
//! - **Inverse inertia in `f32`.** Rapier stores each body's *inverse* principal
//!   moments and re-inverts the world tensor every step; a zero moment (a thin rod, a
//!   planar link given only I_zz) makes that tensor singular and rapier then drops the
//!   body's rotational inertia altogether, or, when round-off leaves it barely
//!   invertible, makes it huge: without a floor, q̈ at rest is off by 28 % to 140 % on
//!   the geared arm and the planar RR arms, and NaN or infinite at some poses of the
//!   Puma 560 and the SCARA. A tiny moment multiplies the round-off by the condition
//!   number (5 % error with a floor of 1e-7, 4e-4 with 1e-5). Principal
//!   moments below [`PRINCIPAL_MOMENT_FLOOR`] (1e-3) of the body's largest are raised to
//!   it ([`RapierRobot::inertia_floors`] lists them). On the built-in robots these are
//!   axes the link never turns about (planar arms, the Puma's first link), so the
//!   dynamics are unchanged.
//! - **Massless bodies** need nothing special: rapier treats a zero mass and an
//!   all-zero tensor as contributing nothing, as the recursive algorithms do. A moving
//!   massless leaf without armature leaves D(q) singular for both.
//! - **Closed loops.** Rapier's multibody is the tree; it computes the tree's
//!   `generalized_acceleration` and then its velocity solver applies the impulse joints
//!   and DoF couplings, so its constrained q̈ is Δq̇/dt over a step
//!   ([`RapierRobot::velocity_change_rate`]). With loops the twin runs
//!   [`LOOP_PGS_ITERATIONS`] (50) biased and [`LOOP_RELAX_ITERATIONS`] (50) unbiased
//!   Gauss–Seidel iterations per substep (rapier's default 1 + 1 leaves the four-bar's
//!   q̈ 97 % off at dt = 1e-4 s, 10 + 10 still 8e-4; the softness hardly matters once
//!   converged). The four-bar's q̈ at rest then agrees with `constrained_aba` to 2.7e-6
//!   (crank 30°) and 3.6e-6 (crank 90°), at most 5.5e-6 over 19 closed poses, at
//!   dt = 1e-4 s with one substep: the `f32` floor, as for trees. In motion, the solve
//!   keeps J(q) q̇ = 0 with the Jacobian of the step's start, so the first step from a
//!   state with J q̇ = 0 misses the drift J̇ q̇ (8 % of q̈ on the four-bar at
//!   |q̇| ≤ 1 rad/s, at every step); later steps carry it through the change of J, and
//!   the comparison reads rapier's second step ([`compare::qdd_in_motion`]). Δq̇/dt of
//!   `f32` velocities loses digits as 1/dt, so loops are compared in motion down to
//!   1e-4 s ([`compare::LOOP_IN_MOTION_DTS`]). Over a trajectory that one-step lag of
//!   the tangent makes rapier's first-order error 3.6 times our semi-implicit Euler's
//!   with one substep (above [`compare::MAX_TRAJECTORY_ERROR_RATIO`]: the four-bar's
//!   comparison fails on that alone) and 0.95 times with its default 4 substeps.
//! - **Not compared**: friction, DC motors and joint stops (rapier's joint friction,
//!   motors and limits are constraints of its velocity solver, not the same models), and
//!   a URDF's `<dynamics>`; see [`compare::comparison_model`].

#![warn(missing_docs)]

mod closure;
mod colliders;
pub mod collision;
pub mod compare;
pub mod contact;
mod convert;
mod error;
mod fixed_body;
mod free_root;
mod joint;
mod mass;
mod options;
mod robot;
pub mod scene;
pub mod world;

pub use closure::{
    LOOP_DAMPING_RATIO, LOOP_NATURAL_FREQUENCY, LOOP_PGS_ITERATIONS, LOOP_RELAX_ITERATIONS, locked_axes,
};
pub use colliders::ROBOT_GROUP;
pub use error::RapierError;
pub use mass::{InertiaFloor, PRINCIPAL_MOMENT_FLOOR};
pub use options::{RAPIER_DEFAULT_SUBSTEPS, RapierOptions};
pub use robot::RapierRobot;
