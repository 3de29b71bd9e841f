//! Joints: the kinds the model supports, their limits and their motion.

use nalgebra::{Quaternion, Unit, UnitQuaternion, Vector3};

use crate::actuator::Actuator;
use crate::spatial::{Force, Motion, Transform, sin_cos};

/// The kind of a moving joint.
///
/// Fixed joints never reach a [`crate::Model`]: the builder merges the child link
/// into its parent body and keeps its frame. Configuration and velocity layouts are
/// Pinocchio's (see [`JointKind::nq`], [`JointKind::nv`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation about the axis, within limits.
    Revolute,
    /// Rotation about the axis without limits. `q` is the angle \[rad\]
    /// (one coordinate; Pinocchio uses `(cos q, sin q)` for these).
    Continuous,
    /// Translation along the axis \[m\].
    Prismatic,
    /// A ball joint: `q = [qx, qy, qz, qw]`, the unit quaternion of the child's axes in
    /// the joint's placement; velocity `[ωx, ωy, ωz]` [rad/s], child axes.
    Spherical,
    /// A free body (Pinocchio's `JointModelFreeFlyer`): `q = [x, y, z, qx, qy, qz, qw]`,
    /// the child's origin \[m\] and axes in the joint's placement; velocity
    /// `[vx, vy, vz, ωx, ωy, ωz]`, the linear velocity of the child's origin [m/s] and
    /// its angular velocity [rad/s], both in the child's axes.
    FreeFlyer,
}

impl JointKind {
    /// The URDF spelling of the kind (`spherical` is not URDF's; `floating` is).
    pub fn name(&self) -> &'static str {
        match self {
            JointKind::Revolute => "revolute",
            JointKind::Continuous => "continuous",
            JointKind::Prismatic => "prismatic",
            JointKind::Spherical => "spherical",
            JointKind::FreeFlyer => "floating",
        }
    }

    /// Whether the joint rotates about one axis (revolute or continuous).
    #[inline]
    pub fn is_rotational(&self) -> bool {
        matches!(self, JointKind::Revolute | JointKind::Continuous)
    }

    /// Number of configuration coordinates: 1, 4 (spherical) or 7 (free-flyer).
    pub fn nq(&self) -> usize {
        match self {
            JointKind::Revolute | JointKind::Continuous | JointKind::Prismatic => 1,
            JointKind::Spherical => 4,
            JointKind::FreeFlyer => 7,
        }
    }

    /// Number of velocity coordinates (degrees of freedom): 1, 3 or 6.
    pub fn nv(&self) -> usize {
        match self {
            JointKind::Revolute | JointKind::Continuous | JointKind::Prismatic => 1,
            JointKind::Spherical => 3,
            JointKind::FreeFlyer => 6,
        }
    }

    /// Whether the joint has one degree of freedom (an axis, limits and an actuator).
    pub fn is_scalar(&self) -> bool {
        self.nv() == 1
    }
}

/// Position limits of a joint: \[rad\] for rotation, \[m\] for translation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PositionLimits {
    /// Lowest position.
    pub lower: f64,
    /// Highest position.
    pub upper: f64,
    /// `false` when the limits are kept for reference only (for example a
    /// published file with `lower = upper`, which would lock the joint).
    pub enforced: bool,
}

/// Joint-level friction declared by the source file (URDF `<dynamics>`),
/// kept for the simulator; the rigid-body algorithms do not use it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct JointDynamics {
    /// [N m s/rad] or [N s/m] viscous damping.
    pub damping: f64,
    /// [N m] or \[N\] Coulomb friction.
    pub friction: f64,
}

/// A moving joint of the model, between its parent body and the body it moves.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// The joint's name (unique in the model).
    pub name: String,
    /// Revolute, continuous, prismatic, spherical or free-flyer.
    pub kind: JointKind,
    /// Unit axis in the joint frame (which is also the moved body's frame); unused by
    /// spherical and free-flyer joints.
    pub axis: Unit<Vector3<f64>>,
    /// Placement of the joint frame in the parent body's frame at the neutral
    /// configuration.
    pub x_parent_joint: Transform,
    /// Position limits, if the source declares them (one-degree-of-freedom joints).
    pub limits: Option<PositionLimits>,
    /// [N m] or \[N\] largest effort, if declared.
    pub effort_limit: Option<f64>,
    /// [rad/s] or [m/s] largest speed, if declared.
    pub velocity_limit: Option<f64>,
    /// Friction declared by the source file (URDF `<dynamics>`).
    pub dynamics: JointDynamics,
    /// The gearbox, motor and friction driving the joint (ideal by default). Its
    /// armature r² I_m enters D(q) in every algorithm. Spherical and free-flyer
    /// joints are unactuated: theirs is always the ideal default.
    pub actuator: Actuator,
}

impl Joint {
    /// The motion of a one-degree-of-freedom joint's frame relative to its placement:
    /// `x_placement_joint(q)`. Multi-degree-of-freedom joints use
    /// [`Self::joint_transform_of`].
    #[inline]
    pub fn joint_transform(&self, q: f64) -> Transform {
        match self.kind {
            JointKind::Prismatic => Transform::from_translation(self.axis.into_inner() * q),
            _ => Transform::from_axis_angle(&self.axis, q),
        }
    }

    /// `x_placement_joint(q)` for any kind, from the joint's own `nq` coordinates.
    /// Quaternions are normalised here, so a slightly drifted one still gives a rotation.
    #[inline]
    pub fn joint_transform_of(&self, q: &[f64]) -> Transform {
        match self.kind {
            JointKind::Revolute | JointKind::Continuous | JointKind::Prismatic => self.joint_transform(q[0]),
            JointKind::Spherical => Transform::new(rotation_of(&q[0..4]), Vector3::zeros()),
            JointKind::FreeFlyer => Transform::new(rotation_of(&q[3..7]), Vector3::new(q[0], q[1], q[2])),
        }
    }

    /// The pose of the moved body in the parent body at the joint's own `nq`
    /// coordinates `q`: `x_parent_joint · x_placement_joint(q)`. One sine and cosine per
    /// revolute joint; axis-aligned axes take [`Transform::rotated_about`]'s fast path.
    #[inline(always)]
    pub fn x_parent_body(&self, q: &[f64]) -> Transform {
        match self.kind {
            JointKind::Revolute | JointKind::Continuous => {
                let (s, c) = sin_cos(q[0]);
                self.x_parent_body_rotated(s, c)
            }
            JointKind::Prismatic => {
                let x = &self.x_parent_joint;
                Transform::new(x.rotation, x.translation + x.rotation * (self.axis.into_inner() * q[0]))
            }
            JointKind::Spherical | JointKind::FreeFlyer => self.x_parent_joint * self.joint_transform_of(q),
        }
    }

    /// [`Self::x_parent_body`] of a revolute joint from the sine and cosine of its angle
    /// ([`crate::spatial::sin_cos`], or [`crate::spatial::sin_cos_pair`] for two joints).
    #[inline(always)]
    pub fn x_parent_body_rotated(&self, sin: f64, cos: f64) -> Transform {
        self.x_parent_joint.rotated_about(&self.axis, sin, cos)
    }

    /// Column `c` of the motion subspace `S` (6 × nv) in the joint frame: the spatial
    /// velocity of the moved body per unit of velocity coordinate `c`. Constant in the
    /// body frame for every kind, so the joints' bias accelerations `Ṡ q̇` vanish.
    #[inline]
    pub fn subspace_column(&self, c: usize) -> Motion {
        let unit = |i: usize| Vector3::from_fn(|r, _| if r == i { 1.0 } else { 0.0 });
        match self.kind {
            JointKind::Revolute | JointKind::Continuous => Motion::new(self.axis.into_inner(), Vector3::zeros()),
            JointKind::Prismatic => Motion::new(Vector3::zeros(), self.axis.into_inner()),
            JointKind::Spherical => Motion::new(unit(c), Vector3::zeros()),
            JointKind::FreeFlyer if c < 3 => Motion::new(Vector3::zeros(), unit(c)),
            JointKind::FreeFlyer => Motion::new(unit(c - 3), Vector3::zeros()),
        }
    }

    /// Column `c` of the motion subspace re-expressed through `x_a_body` (the moved
    /// body's pose in a frame `a`): `x_a_body.act_motion(&self.subspace_column(c))`, without
    /// the products by the column's zero half (a revolute column is `(R k, p × R k)`, a
    /// prismatic one `(0, R k)`).
    #[inline(always)]
    pub fn subspace_column_in(&self, x_a_body: &Transform, c: usize) -> Motion {
        match self.kind {
            JointKind::Revolute | JointKind::Continuous => {
                let angular = rotate_axis(&x_a_body.rotation, &self.axis);
                Motion::new(angular, x_a_body.translation.cross(&angular))
            }
            JointKind::Prismatic => Motion::new(Vector3::zeros(), rotate_axis(&x_a_body.rotation, &self.axis)),
            JointKind::Spherical | JointKind::FreeFlyer => x_a_body.act_motion(&self.subspace_column(c)),
        }
    }

    /// The motion subspace of a one-degree-of-freedom joint (its only column).
    #[inline]
    pub fn motion_subspace(&self) -> Motion {
        self.subspace_column(0)
    }

    /// `S v`: the joint velocity in the joint frame from the joint's `nv` velocity
    /// coordinates (or accelerations).
    #[inline]
    pub fn motion_of(&self, v: &[f64]) -> Motion {
        match self.kind {
            JointKind::Revolute | JointKind::Continuous | JointKind::Prismatic => self.motion_subspace().scale(v[0]),
            JointKind::Spherical => Motion::new(Vector3::new(v[0], v[1], v[2]), Vector3::zeros()),
            JointKind::FreeFlyer => Motion::new(Vector3::new(v[3], v[4], v[5]), Vector3::new(v[0], v[1], v[2])),
        }
    }

    /// `Sᵀ f`: the generalized forces of the joint's `nv` coordinates from a wrench on
    /// the moved body (joint frame), written to `out`.
    #[inline]
    pub fn project_force(&self, f: &Force, out: &mut [f64]) {
        match self.kind {
            JointKind::Revolute | JointKind::Continuous | JointKind::Prismatic => {
                out[0] = self.motion_subspace().dot(f)
            }
            JointKind::Spherical => out[..3].copy_from_slice(f.torque.as_slice()),
            JointKind::FreeFlyer => {
                out[..3].copy_from_slice(f.force.as_slice());
                out[3..6].copy_from_slice(f.torque.as_slice());
            }
        }
    }
}

/// `r k` for a unit axis `k`: a column of `r` (scaled by ±1) when `k` is along x, y or z.
#[inline(always)]
fn rotate_axis(r: &nalgebra::Matrix3<f64>, k: &Unit<Vector3<f64>>) -> Vector3<f64> {
    match (k.x, k.y, k.z) {
        (0.0, 0.0, z) => r.column(2) * z,
        (x, 0.0, 0.0) => r.column(0) * x,
        (0.0, y, 0.0) => r.column(1) * y,
        _ => r * k.as_ref(),
    }
}

/// The rotation of a quaternion stored `[x, y, z, w]`, normalised.
#[inline]
pub(crate) fn rotation_of(q: &[f64]) -> nalgebra::Matrix3<f64> {
    quaternion_of(q).to_rotation_matrix().into_inner()
}

/// The unit quaternion stored `[x, y, z, w]` (Pinocchio's and Eigen's coefficient order).
#[inline]
pub(crate) fn quaternion_of(q: &[f64]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(q[3], q[0], q[1], q[2]))
}
