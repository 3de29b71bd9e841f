//! The model's loop closures and joint couplings on rapier's side: a closure is an
//! impulse joint between two links of the multibody, a coupling a multibody DoF
//! coupling.
//!
//! Rapier computes the tree's `generalized_acceleration` first and then solves the
//! impulse joints (and DoF couplings) in its velocity solver, so the constrained q̈ is
//! only seen as Δq̇/dt over a step ([`crate::RapierRobot::velocity_change_rate`]).

use lagrange::{JointCoupling, LoopClosure, LoopKind, Model, Transform};
use nalgebra::Vector3;
use rapier3d::dynamics::{
    GenericJoint, GenericJointBuilder, IntegrationParameters, JointAxesMask, MultibodyDofCoupling, SpringCoefficients,
};

use crate::{convert, joint};

/// PGS iterations of rapier's biased pass per substep
/// (`IntegrationParameters::num_internal_pgs_iterations`) when the model has loop
/// closures or couplings (rapier's default is 1).
pub const LOOP_PGS_ITERATIONS: usize = 50;

/// PGS iterations of rapier's unbiased (relax) pass per substep
/// (`IntegrationParameters::num_internal_stabilization_iterations`): the pass that
/// leaves the velocities on J q̇ = 0, from which Δq̇/dt is read (rapier's default is 1).
pub const LOOP_RELAX_ITERATIONS: usize = 50;

/// \[Hz\] natural frequency of the closures' softness (rapier's joint default is 1e6 Hz,
/// damping ratio 1).
pub const LOOP_NATURAL_FREQUENCY: f64 = 1.0e6;

/// The damping ratio of the closures' softness.
pub const LOOP_DAMPING_RATIO: f64 = 1.0;

/// Sets rapier's solver up for closed loops: [`LOOP_PGS_ITERATIONS`] and
/// [`LOOP_RELAX_ITERATIONS`] per substep; joints are not warm-started (rapier's
/// default), so a step from rest owes nothing to the last.
pub(crate) fn configure_solver(parameters: &mut IntegrationParameters) {
    parameters.num_internal_pgs_iterations = LOOP_PGS_ITERATIONS;
    parameters.num_internal_stabilization_iterations = LOOP_RELAX_ITERATIONS;
}

/// The locked axes of a closure of kind `kind` in anchor frames whose x axis is the
/// closure's axis (a planar closure's normal).
pub fn locked_axes(kind: LoopKind) -> JointAxesMask {
    match kind {
        LoopKind::Revolute => JointAxesMask::LOCKED_REVOLUTE_AXES,
        LoopKind::Prismatic => JointAxesMask::LOCKED_PRISMATIC_AXES,
        LoopKind::Spherical => JointAxesMask::LOCKED_SPHERICAL_AXES,
        LoopKind::Weld => JointAxesMask::LOCKED_FIXED_AXES,
        // Translation along and rotation about the axis free.
        LoopKind::Cylindrical => {
            JointAxesMask::LIN_Y | JointAxesMask::LIN_Z | JointAxesMask::ANG_Y | JointAxesMask::ANG_Z
        }
        // Along the normal locked, and the tilts of the normal.
        LoopKind::Planar => JointAxesMask::LIN_X | JointAxesMask::ANG_Y | JointAxesMask::ANG_Z,
    }
}

/// The impulse joint of closure `l` between the rigid bodies of its bodies A and B,
/// whose frames sit at the bodies' centres of mass `com_a`, `com_b` [m, body frames]
/// with the body frames' axes (the world body at the origin: `com_a` zero). Both anchor
/// frames are the closure's frames with their x axis turned onto the closure's axis:
/// at closure they coincide up to the joint's own motion, which is what rapier's joint
/// keeps.
pub(crate) fn loop_joint(l: &LoopClosure, com_a: &Vector3<f64>, com_b: &Vector3<f64>) -> GenericJoint {
    let anchor = Transform::new(joint::frame_with_x_along(&l.axis), Vector3::zeros());
    let frame1 = Transform::from_translation(-com_a) * l.x_body_a_frame * anchor;
    // Frame B's axis is frame A's at closure (their relative rotation is about it).
    let frame2 = Transform::from_translation(-com_b) * l.x_body_b_frame * anchor;
    let softness =
        SpringCoefficients::new(convert::to_real(LOOP_NATURAL_FREQUENCY), convert::to_real(LOOP_DAMPING_RATIO));
    GenericJointBuilder::new(locked_axes(l.kind()))
        .local_frame1(convert::to_pose(&frame1))
        .local_frame2(convert::to_pose(&frame2))
        .softness(softness)
        .contacts_enabled(false)
        .build()
}

/// Rapier's DoF coupling of `c` (`q_follower = multiplier · q_leader + offset`) in the
/// multibody whose link of joint `k` is `links[k]`: rapier's `q2 = coeff · q1 + offset`
/// with the leader as DoF 1 and the follower as DoF 2, each joint's one DoF read from
/// its coordinate ([`joint::coordinate_index`]).
pub(crate) fn dof_coupling(model: &Model, c: &JointCoupling, links: &[usize]) -> MultibodyDofCoupling {
    let joint_of = |v: usize| (0..model.n_joints()).find(|&k| model.idx_v(k) == v).expect("a coupling's joint");
    let (leader, follower) = (joint_of(c.leader), joint_of(c.follower));
    MultibodyDofCoupling {
        link1: links[leader],
        dof1: 0,
        axis1: joint::coordinate_index(model.joints()[leader].kind),
        link2: links[follower],
        dof2: 0,
        axis2: joint::coordinate_index(model.joints()[follower].kind),
        coeff: convert::to_real(c.spec.multiplier),
        offset: convert::to_real(c.spec.offset),
    }
}
