//! A Lagrange joint as a rapier multibody joint.
//!
//! Rapier's revolute joint turns about the x axis of its two anchor frames and its
//! prismatic joint slides along it; the link's pose relative to its parent is
//! `local_frame1 · motion(x, q) · local_frame2⁻¹`, each anchor frame expressed in its
//! rigid body's frame (which sits at that body's centre of mass, with the body frame's
//! axes). With the anchor frames' x axis along the joint axis, rapier's coordinate is
//! the model's `q` itself: same zero, same sign, radians or metres.

use lagrange::{Joint, JointKind, Transform};
use nalgebra::{Matrix3, Vector3};
use rapier3d::dynamics::{GenericJoint, GenericJointBuilder, JointAxesMask};

use crate::convert;

/// The multibody joint for `joint`, between a parent body whose rigid-body frame is the
/// body frame shifted to `com_parent` [m, parent body frame] and a child whose
/// rigid-body frame is its body frame shifted to `com_child` [m, child body frame].
pub(crate) fn multibody_joint(joint: &Joint, com_parent: &Vector3<f64>, com_child: &Vector3<f64>) -> GenericJoint {
    let x_joint_anchor = Transform::new(frame_with_x_along(&joint.axis), Vector3::zeros());
    // Anchor on the parent: the joint frame at q = 0, seen from the parent's centre of mass.
    let frame1 = Transform::from_translation(-com_parent) * joint.x_parent_joint * x_joint_anchor;
    // Anchor on the child: the child's body frame (= the joint frame), from its centre of mass.
    let frame2 = Transform::from_translation(-com_child) * x_joint_anchor;
    let locked = match joint.kind {
        JointKind::Revolute | JointKind::Continuous => JointAxesMask::LOCKED_REVOLUTE_AXES,
        JointKind::Prismatic => JointAxesMask::LOCKED_PRISMATIC_AXES,
        // `RapierRobot::new` refuses models with these.
        JointKind::Spherical => JointAxesMask::LOCKED_SPHERICAL_AXES,
        JointKind::FreeFlyer => JointAxesMask::empty(),
    };
    GenericJointBuilder::new(locked)
        .local_frame1(convert::to_pose(&frame1))
        .local_frame2(convert::to_pose(&frame2))
        .contacts_enabled(false)
        .build()
}

/// The index of rapier's joint coordinate in [`rapier3d::dynamics::MultibodyJoint::coords`]:
/// `LIN_X` (0) for a prismatic joint, `ANG_X` (3) for a revolute one.
pub(crate) fn coordinate_index(kind: JointKind) -> usize {
    if kind.is_rotational() { 3 } else { 0 }
}

/// A rotation whose first column is the unit `axis` (the other two complete a
/// right-handed frame).
pub(crate) fn frame_with_x_along(axis: &Vector3<f64>) -> Matrix3<f64> {
    let x = axis.normalize();
    // The world axis least aligned with x gives a well-conditioned perpendicular.
    let helper = if x.x.abs() < 0.9 { Vector3::x() } else { Vector3::y() };
    let y = x.cross(&helper).normalize();
    let z = x.cross(&y);
    Matrix3::from_columns(&[x, y, z])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn anchor_frames_are_rotations_with_x_on_the_axis() {
        for axis in [Vector3::x(), -Vector3::x(), Vector3::y(), Vector3::new(0.3, -0.5, 0.8)] {
            let r = frame_with_x_along(&axis);
            assert!((r * r.transpose() - Matrix3::identity()).norm() < 1e-12);
            assert!((r.determinant() - 1.0).abs() < 1e-12);
            assert!((r.column(0) - axis.normalize()).norm() < 1e-12);
        }
    }
}
