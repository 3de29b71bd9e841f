//! Equality constraints beside the tree: loop closures (a cut joint of a closed
//! kinematic loop) and joint couplings (URDF `<mimic>`), as given to the builder and
//! as the model holds them.

use nalgebra::{Unit, Vector3};

use crate::spatial::Transform;

/// What a loop closure keeps between its two frames: the constraint of the joint it
/// replaces. At closure the two frames coincide, up to the joint's own motion.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LoopKind {
    /// Same point, same axis (rotation about the axis free): 3 + 2 rows.
    Revolute,
    /// Same orientation, origins on the axis (translation along it free): 2 + 3 rows.
    Prismatic,
    /// Same axis line (rotation about and translation along it free): 2 + 2 rows.
    Cylindrical,
    /// Same point (rotation free): 3 rows.
    Spherical,
    /// Same plane (normal the axis; in-plane translation and rotation about the
    /// normal free): 1 + 2 rows.
    Planar,
    /// Everything: 3 + 3 rows.
    Weld,
}

/// Which components of a relative motion a [`LoopKind`] constrains, in the loop
/// frame's axes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Components {
    /// None.
    None,
    /// The one along the axis.
    Axis,
    /// The two perpendicular to the axis.
    Perpendicular,
    /// All three.
    All,
}

impl Components {
    /// How many rows they are.
    pub fn count(self) -> usize {
        match self {
            Components::None => 0,
            Components::Axis => 1,
            Components::Perpendicular => 2,
            Components::All => 3,
        }
    }
}

impl LoopKind {
    /// Every kind, for parsers and messages.
    pub const ALL: [LoopKind; 6] = [
        LoopKind::Revolute,
        LoopKind::Prismatic,
        LoopKind::Cylindrical,
        LoopKind::Spherical,
        LoopKind::Planar,
        LoopKind::Weld,
    ];

    /// The lower-case name (`revolute`, …), as robot.toml spells it.
    pub fn name(self) -> &'static str {
        match self {
            LoopKind::Revolute => "revolute",
            LoopKind::Prismatic => "prismatic",
            LoopKind::Cylindrical => "cylindrical",
            LoopKind::Spherical => "spherical",
            LoopKind::Planar => "planar",
            LoopKind::Weld => "weld",
        }
    }

    /// The kind called `name` ([`Self::name`]).
    pub fn from_name(name: &str) -> Option<LoopKind> {
        Self::ALL.into_iter().find(|k| k.name() == name)
    }

    /// The constrained components of the relative translation.
    pub fn linear(self) -> Components {
        match self {
            LoopKind::Revolute | LoopKind::Spherical | LoopKind::Weld => Components::All,
            LoopKind::Prismatic | LoopKind::Cylindrical => Components::Perpendicular,
            LoopKind::Planar => Components::Axis,
        }
    }

    /// The constrained components of the relative rotation.
    pub fn angular(self) -> Components {
        match self {
            LoopKind::Prismatic | LoopKind::Weld => Components::All,
            LoopKind::Revolute | LoopKind::Cylindrical | LoopKind::Planar => Components::Perpendicular,
            LoopKind::Spherical => Components::None,
        }
    }

    /// Number of constraint rows (some may be dependent: a planar four-bar's
    /// revolute closure keeps 2 independent of its 5).
    pub fn rows(self) -> usize {
        self.linear().count() + self.angular().count()
    }
}

/// A loop closure as a source gives it: frame A fixed to link `link_a`, frame B fixed
/// to link `link_b`, kept together as a joint of kind `kind` would keep them.
#[derive(Clone, Debug, PartialEq)]
pub struct LoopSpec {
    /// Unique name (the cut joint's).
    pub name: String,
    /// The link carrying frame A (the cut joint's parent side).
    pub link_a: String,
    /// Placement of frame A in `link_a`'s frame.
    pub x_link_a_frame: Transform,
    /// The link carrying frame B (the cut joint's child side).
    pub link_b: String,
    /// Placement of frame B in `link_b`'s frame.
    pub x_link_b_frame: Transform,
    /// What the closure keeps.
    pub kind: LoopKind,
    /// The joint axis (or a planar closure's normal) in frame A's axes; normalised by
    /// the builder, ignored for spherical and weld closures.
    pub axis: Vector3<f64>,
}

/// A joint coupling as a source gives it (URDF `<mimic>`): joint `follower` moves as
/// `q_follower = multiplier · q_leader + offset`.
#[derive(Clone, Debug, PartialEq)]
pub struct CouplingSpec {
    /// The joint that follows (one degree of freedom).
    pub follower: String,
    /// The joint it follows (one degree of freedom).
    pub leader: String,
    /// Dimensionless (or m/rad between a prismatic and a revolute joint).
    pub multiplier: f64,
    /// \[rad or m\] the follower's position when the leader is at 0.
    pub offset: f64,
}

/// A loop closure of a [`crate::Model`]: its [`LoopSpec`] resolved to bodies.
#[derive(Clone, Debug, PartialEq)]
pub struct LoopClosure {
    /// As given to the builder (link names, so that a rebuilt model keeps it).
    pub spec: LoopSpec,
    /// The body carrying frame A (0: the world).
    pub body_a: usize,
    /// Placement of frame A in body A's frame.
    pub x_body_a_frame: Transform,
    /// The body carrying frame B.
    pub body_b: usize,
    /// Placement of frame B in body B's frame.
    pub x_body_b_frame: Transform,
    /// Unit axis in frame A's axes (z for spherical and weld closures).
    pub axis: Unit<Vector3<f64>>,
    /// Two unit vectors completing `axis` to a right-handed orthonormal basis.
    pub perpendicular: [Vector3<f64>; 2],
}

impl LoopClosure {
    /// The closure's kind.
    pub fn kind(&self) -> LoopKind {
        self.spec.kind
    }

    /// Its name.
    pub fn name(&self) -> &str {
        &self.spec.name
    }
}

/// A joint coupling of a [`crate::Model`]: its [`CouplingSpec`] resolved to
/// coordinates (both joints have one).
#[derive(Clone, Debug, PartialEq)]
pub struct JointCoupling {
    /// As given to the builder.
    pub spec: CouplingSpec,
    /// The follower's velocity index (its position index is [`Self::follower_q`]).
    pub follower: usize,
    /// The follower's position index.
    pub follower_q: usize,
    /// The leader's velocity index.
    pub leader: usize,
    /// The leader's position index.
    pub leader_q: usize,
}
