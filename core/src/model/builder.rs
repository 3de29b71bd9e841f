//! Building a [`Model`] from links and joints given in any order.

use std::collections::HashMap;

use nalgebra::{Unit, Vector3};
use thiserror::Error;

use super::closure::{CouplingSpec, JointCoupling, LoopClosure, LoopSpec};
use super::{Frame, FrameKind, Joint, JointDynamics, JointKind, Model, PositionLimits};
use crate::actuator::Actuator;
use crate::spatial::{FactoredInertia, SpatialInertia, Transform};

/// What a joint given to the builder does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointType {
    /// A moving joint of the given kind.
    Moving(JointKind),
    /// A weld: the child link is merged into its parent's body, its frame kept.
    Fixed,
}

/// A joint as a description file gives it, before the tree is ordered.
#[derive(Clone, Debug, PartialEq)]
pub struct JointSpec {
    /// Unique joint name.
    pub name: String,
    /// Moving (with its kind) or fixed.
    pub joint_type: JointType,
    /// Name of the parent link.
    pub parent: String,
    /// Name of the child link (whose frame is the joint frame).
    pub child: String,
    /// Placement of the joint frame in the parent link's frame at `q = 0`.
    pub x_parent_joint: Transform,
    /// Axis in the joint frame; normalised by the builder; ignored for fixed,
    /// spherical and free-flyer joints.
    pub axis: Vector3<f64>,
    /// Position limits, if any.
    pub limits: Option<PositionLimits>,
    /// [N m] or \[N\] effort limit, if any.
    pub effort_limit: Option<f64>,
    /// [rad/s] or [m/s] velocity limit, if any.
    pub velocity_limit: Option<f64>,
    /// Declared friction.
    pub dynamics: JointDynamics,
    /// The actuator driving the joint.
    pub actuator: Actuator,
}

impl JointSpec {
    /// A joint with no limits and no friction.
    pub fn new(
        name: impl Into<String>,
        joint_type: JointType,
        parent: impl Into<String>,
        child: impl Into<String>,
        x_parent_joint: Transform,
        axis: Vector3<f64>,
    ) -> Self {
        Self {
            name: name.into(),
            joint_type,
            parent: parent.into(),
            child: child.into(),
            x_parent_joint,
            axis,
            limits: None,
            effort_limit: None,
            velocity_limit: None,
            dynamics: JointDynamics::default(),
            actuator: Actuator::default(),
        }
    }
}

/// Why a set of links and joints is not a valid tree.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum BuildError {
    /// Two links share a name.
    #[error("two links are called `{name}`")]
    DuplicateLink {
        /// The repeated name.
        name: String,
    },
    /// Two joints share a name.
    #[error("two joints are called `{name}`")]
    DuplicateJoint {
        /// The repeated name.
        name: String,
    },
    /// A joint names a link that does not exist.
    #[error("joint `{joint}` names {role} link `{link}`, which does not exist")]
    UnknownLink {
        /// The joint.
        joint: String,
        /// `parent` or `child`.
        role: &'static str,
        /// The missing link.
        link: String,
    },
    /// A link is the child of two joints.
    #[error("link `{link}` is the child of both `{first}` and `{second}`; a tree gives each link one parent joint")]
    SeveralParents {
        /// The link.
        link: String,
        /// First joint naming it as child.
        first: String,
        /// Second joint naming it as child.
        second: String,
    },
    /// No link or several links have no parent.
    #[error("expected exactly one root link (a link that is no joint's child), found {}", if roots.is_empty() { "none".to_string() } else { roots.join(", ") })]
    RootCount {
        /// Links without a parent joint.
        roots: Vec<String>,
    },
    /// Joints form a closed loop.
    #[error("the joints form a closed loop through links {}", links.join(" → "))]
    Cycle {
        /// Links on the loop.
        links: Vec<String>,
    },
    /// A moving joint has a zero (or non-finite) axis.
    #[error("joint `{joint}` has axis {axis:?}, which cannot be normalised; give a non-zero axis")]
    ZeroAxis {
        /// The joint.
        joint: String,
        /// The axis given.
        axis: [f64; 3],
    },
    /// A number is NaN or infinite.
    #[error("{what} is {value}, expected a finite number")]
    NonFinite {
        /// Which quantity.
        what: String,
        /// Its value.
        value: f64,
    },
    /// A link has a negative mass.
    #[error("link `{link}` has mass {mass} kg, expected a mass ≥ 0")]
    NegativeMass {
        /// The link.
        link: String,
        /// Its mass \[kg\].
        mass: f64,
    },
    /// A joint's number makes no sense for the simulator: a limit that is not a
    /// positive finite number, a negative or NaN friction, or an actuator parameter
    /// (see [`crate::actuator::Actuator::validate`]).
    #[error("joint `{joint}`: {quantity} is {value}{}{unit}, expected {expected}", if unit.is_empty() { "" } else { " " })]
    BadJointValue {
        /// The joint.
        joint: String,
        /// Which number (`the effort limit`).
        quantity: &'static str,
        /// Its value.
        value: f64,
        /// Its unit (`N m`), empty for a ratio.
        unit: &'static str,
        /// What it must be.
        expected: &'static str,
    },
    /// A spherical or free-flyer joint given something only a one-degree-of-freedom
    /// joint can have.
    #[error(
        "joint `{joint}` is a {kind} joint, which takes no {what}: only joints with one degree of freedom have limits, friction and an actuator"
    )]
    NotScalar {
        /// The joint.
        joint: String,
        /// `spherical` or `floating`.
        kind: &'static str,
        /// What it was given (`position limits`).
        what: &'static str,
    },
    /// Enforced position limits with `lower > upper`: no position satisfies them.
    #[error(
        "joint `{joint}` has enforced position limits with lower {lower} {unit} > upper {upper} {unit}; swap them, or keep them unenforced"
    )]
    InvertedLimits {
        /// The joint.
        joint: String,
        /// Lower limit \[rad or m\].
        lower: f64,
        /// Upper limit \[rad or m\].
        upper: f64,
        /// `rad` or `m`.
        unit: &'static str,
    },
    /// A loop closure names a link that does not exist.
    #[error("loop closure `{closure}` names link `{link}`, which does not exist")]
    UnknownLoopLink {
        /// The closure.
        closure: String,
        /// The missing link.
        link: String,
    },
    /// A loop closure whose two frames are on the same rigid body: nothing moves
    /// between them, so it closes no loop.
    #[error(
        "loop closure `{closure}` joins links `{link_a}` and `{link_b}`, which are one rigid body: it closes no loop"
    )]
    LoopOnOneBody {
        /// The closure.
        closure: String,
        /// Frame A's link.
        link_a: String,
        /// Frame B's link.
        link_b: String,
    },
    /// Two loop closures share a name.
    #[error("two loop closures are called `{name}`")]
    DuplicateLoop {
        /// The repeated name.
        name: String,
    },
    /// A coupling names a joint that does not exist or is fixed.
    #[error("the coupling of `{follower}` names {role} joint `{joint}`, which is not a moving joint of the model")]
    UnknownCoupledJoint {
        /// The follower.
        follower: String,
        /// `follower` or `leader`.
        role: &'static str,
        /// The joint named.
        joint: String,
    },
    /// A coupling of a joint with more than one degree of freedom, of a joint with
    /// itself, or of a follower with two leaders.
    #[error("joint `{follower}` cannot follow `{leader}`: {reason}")]
    BadCoupling {
        /// The follower.
        follower: String,
        /// The leader.
        leader: String,
        /// Why.
        reason: &'static str,
    },
}

impl BuildError {
    /// The link the error names, if it names one and no joint (so that a reader can
    /// point at it): the duplicate, the second root, the first link of a loop, the link
    /// with a negative mass.
    pub fn link(&self) -> Option<&str> {
        match self {
            BuildError::DuplicateLink { name } | BuildError::NegativeMass { link: name, .. } => Some(name),
            BuildError::RootCount { roots } => roots.get(1).map(String::as_str),
            BuildError::Cycle { links } => links.first().map(String::as_str),
            _ => None,
        }
    }

    /// The joint the error names, if it names one (so that a reader can point at it).
    pub fn joint(&self) -> Option<&str> {
        match self {
            BuildError::DuplicateJoint { name } => Some(name),
            BuildError::UnknownLink { joint, .. }
            | BuildError::ZeroAxis { joint, .. }
            | BuildError::BadJointValue { joint, .. }
            | BuildError::NotScalar { joint, .. }
            | BuildError::InvertedLimits { joint, .. } => Some(joint),
            BuildError::SeveralParents { second, .. } => Some(second),
            _ => None,
        }
    }
}

/// The name of the free-flyer that [`ModelBuilder::floating_base`] puts under the
/// root link (Pinocchio's).
pub const ROOT_JOINT: &str = "root_joint";

/// The name of body 0 of a floating-base model, the world the free-flyer moves in
/// (Pinocchio's).
pub const UNIVERSE: &str = "universe";

/// Collects links and joints in any order and builds a [`Model`]: checks the tree,
/// orders bodies depth-first from the root (children in the order their joints were
/// added), merges fixed joints into their parent bodies and keeps every frame.
#[derive(Clone, Debug, Default)]
pub struct ModelBuilder {
    name: String,
    gravity: Vector3<f64>,
    links: Vec<(String, SpatialInertia)>,
    joints: Vec<JointSpec>,
    loops: Vec<LoopSpec>,
    couplings: Vec<CouplingSpec>,
    floating_base: bool,
}

impl ModelBuilder {
    /// An empty robot called `name`, with gravity −9.81 m/s² along z.
    pub fn new(name: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            gravity: Vector3::new(0.0, 0.0, -9.81),
            links: Vec::new(),
            joints: Vec::new(),
            loops: Vec::new(),
            couplings: Vec::new(),
            floating_base: false,
        }
    }

    /// Sets gravity [m/s², world frame].
    pub fn gravity(&mut self, gravity: Vector3<f64>) -> &mut Self {
        self.gravity = gravity;
        self
    }

    /// Adds a link with its spatial inertia in the link's own frame.
    pub fn add_link(&mut self, name: impl Into<String>, inertia: SpatialInertia) -> &mut Self {
        self.links.push((name.into(), inertia));
        self
    }

    /// Adds a joint.
    pub fn add_joint(&mut self, joint: JointSpec) -> &mut Self {
        self.joints.push(joint);
        self
    }

    /// Adds a loop closure: the joint of a closed kinematic loop that the tree leaves
    /// out, kept as an equality constraint between its two frames.
    pub fn add_loop(&mut self, closure: LoopSpec) -> &mut Self {
        self.loops.push(closure);
        self
    }

    /// Adds a joint coupling (URDF `<mimic>`), kept as an equality constraint.
    pub fn add_coupling(&mut self, coupling: CouplingSpec) -> &mut Self {
        self.couplings.push(coupling);
        self
    }

    /// Whether the root link floats: a free-flyer called [`ROOT_JOINT`] joins it to
    /// the world (body 0, called [`UNIVERSE`]), as Pinocchio's
    /// `buildModel(urdf, JointModelFreeFlyer())` does.
    pub fn floating_base(&mut self, floating: bool) -> &mut Self {
        self.floating_base = floating;
        self
    }

    /// Checks the tree and builds the model.
    pub fn build(&self) -> Result<Model, BuildError> {
        if self.floating_base {
            return self.with_root_joint()?.build();
        }
        let link_index = self.index_links()?;
        self.check_numbers()?;
        let parent_joint = self.parent_joints(&link_index)?;
        let root = self.find_root(&parent_joint, &link_index)?;
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); self.links.len()];
        for (j, spec) in self.joints.iter().enumerate() {
            children[link_index[spec.parent.as_str()]].push(j);
        }

        let mut model = Model {
            name: self.name.clone(),
            gravity: self.gravity,
            parents: vec![0],
            subtree_end: Vec::new(),
            joints: Vec::new(),
            idx_q: Vec::new(),
            idx_v: Vec::new(),
            dof_body: Vec::new(),
            nq: 0,
            body_names: vec![self.links[root].0.clone()],
            inertias: vec![FactoredInertia::new(SpatialInertia::zero())],
            frames: Vec::new(),
            loops: Vec::new(),
            couplings: Vec::new(),
        };
        let mut visited = vec![false; self.links.len()];
        // Depth-first, pre-order: a body is numbered when the walk reaches it, so the
        // subtree of the first child is numbered before its next sibling.
        let mut stack = vec![WalkItem {
            link: root,
            parent_body: 0,
            x_body_parent_link: Transform::identity(),
            parent_frame: None,
            via: None,
        }];
        while let Some(WalkItem { link, parent_body, x_body_parent_link, parent_frame, via }) = stack.pop() {
            let (body, x_body_link) = match via {
                None => (0, Transform::identity()),
                Some(j) => self.attach(&mut model, j, parent_body, &x_body_parent_link, parent_frame)?,
            };
            let joint_frame = via.map(|_| model.frames.len() - 1);
            visited[link] = true;
            let (name, inertia) = &self.links[link];
            model.inertias[body].add(inertia.transformed(&x_body_link));
            let link_frame = model.frames.len();
            model.frames.push(Frame {
                name: name.clone(),
                kind: FrameKind::Link,
                body,
                x_body_frame: x_body_link,
                parent: joint_frame,
                inertia: *inertia,
            });
            for &j in children[link].iter().rev() {
                let child = link_index[self.joints[j].child.as_str()];
                stack.push(WalkItem {
                    link: child,
                    parent_body: body,
                    x_body_parent_link: x_body_link,
                    parent_frame: Some(link_frame),
                    via: Some(j),
                });
            }
        }
        if let Some(unvisited) = visited.iter().position(|v| !v) {
            return Err(self.cycle_through(unvisited, &parent_joint, &link_index));
        }
        let n = model.parents.len();
        model.subtree_end = (0..n).map(|i| i + 1).collect();
        for i in (1..n).rev() {
            let p = model.parents[i];
            model.subtree_end[p] = model.subtree_end[p].max(model.subtree_end[i]);
        }
        for (k, joint) in model.joints.iter().enumerate() {
            model.idx_q.push(model.nq);
            model.idx_v.push(model.dof_body.len());
            model.nq += joint.kind.nq();
            model.dof_body.extend(std::iter::repeat_n(k + 1, joint.kind.nv()));
        }
        model.loops = self.loops.iter().map(|spec| resolve_loop(&model, spec)).collect::<Result<_, _>>()?;
        if let Some(name) = duplicate(self.loops.iter().map(|l| l.name.as_str())) {
            return Err(BuildError::DuplicateLoop { name: name.to_string() });
        }
        model.couplings = self.couplings.iter().map(|spec| resolve_coupling(&model, spec)).collect::<Result<_, _>>()?;
        if let Some(name) = duplicate(self.couplings.iter().map(|c| c.follower.as_str())) {
            let leader = self.couplings.iter().rev().find(|c| c.follower == name).map(|c| c.leader.clone());
            let reason = "it already follows another joint";
            return Err(BuildError::BadCoupling {
                follower: name.to_string(),
                leader: leader.unwrap_or_default(),
                reason,
            });
        }
        if let Some(c) = self.couplings.iter().find(|c| self.couplings.iter().any(|f| f.follower == c.leader)) {
            let reason = "the leader follows a joint itself; couple both to that joint";
            return Err(BuildError::BadCoupling { follower: c.follower.clone(), leader: c.leader.clone(), reason });
        }
        Ok(model)
    }

    /// This builder without [`Self::floating_base`], with the world as a massless link
    /// [`UNIVERSE`] and the free-flyer [`ROOT_JOINT`] from it to the root link.
    fn with_root_joint(&self) -> Result<ModelBuilder, BuildError> {
        let link_index = self.index_links()?;
        let parent_joint = self.parent_joints(&link_index)?;
        let root = self.find_root(&parent_joint, &link_index)?;
        let mut fixed = self.clone();
        fixed.floating_base = false;
        fixed.links.insert(0, (UNIVERSE.to_string(), SpatialInertia::zero()));
        fixed.joints.insert(
            0,
            JointSpec::new(
                ROOT_JOINT,
                JointType::Moving(JointKind::FreeFlyer),
                UNIVERSE,
                self.links[root].0.clone(),
                Transform::identity(),
                Vector3::z(),
            ),
        );
        Ok(fixed)
    }

    /// Attaches the child of joint `j` below `parent_body`: a new body for a moving
    /// joint, the parent's body for a fixed one, and the joint's frame (whose parent
    /// is `parent_frame`). Returns the body and the child link's placement in it.
    fn attach(
        &self,
        model: &mut Model,
        j: usize,
        parent_body: usize,
        x_body_parent_link: &Transform,
        parent_frame: Option<usize>,
    ) -> Result<(usize, Transform), BuildError> {
        let spec = &self.joints[j];
        let x_body_joint = *x_body_parent_link * spec.x_parent_joint;
        let kind = match spec.joint_type {
            JointType::Fixed => {
                model.frames.push(Frame {
                    name: spec.name.clone(),
                    kind: FrameKind::FixedJoint,
                    body: parent_body,
                    x_body_frame: x_body_joint,
                    parent: parent_frame,
                    inertia: SpatialInertia::zero(),
                });
                return Ok((parent_body, x_body_joint));
            }
            JointType::Moving(kind) => kind,
        };
        let joint = Joint {
            name: spec.name.clone(),
            kind,
            axis: if kind.is_scalar() { normalised_axis(spec)? } else { Vector3::z_axis() },
            x_parent_joint: x_body_joint,
            limits: spec.limits,
            effort_limit: spec.effort_limit,
            velocity_limit: spec.velocity_limit,
            dynamics: spec.dynamics,
            actuator: spec.actuator,
        };
        validate_joint(&joint)?;
        let body = model.parents.len();
        model.parents.push(parent_body);
        model.body_names.push(spec.child.clone());
        model.inertias.push(FactoredInertia::new(SpatialInertia::zero()));
        model.joints.push(joint);
        model.frames.push(Frame {
            name: spec.name.clone(),
            kind: FrameKind::Joint,
            body,
            x_body_frame: Transform::identity(),
            parent: parent_frame,
            inertia: SpatialInertia::zero(),
        });
        Ok((body, Transform::identity()))
    }

    fn index_links(&self) -> Result<HashMap<&str, usize>, BuildError> {
        let mut index = HashMap::new();
        for (i, (name, _)) in self.links.iter().enumerate() {
            if index.insert(name.as_str(), i).is_some() {
                return Err(BuildError::DuplicateLink { name: name.clone() });
            }
        }
        let mut joint_names = HashMap::new();
        for spec in &self.joints {
            if joint_names.insert(spec.name.as_str(), ()).is_some() {
                return Err(BuildError::DuplicateJoint { name: spec.name.clone() });
            }
            for (role, link) in [("parent", &spec.parent), ("child", &spec.child)] {
                if !index.contains_key(link.as_str()) {
                    return Err(BuildError::UnknownLink { joint: spec.name.clone(), role, link: link.clone() });
                }
            }
        }
        Ok(index)
    }

    fn check_numbers(&self) -> Result<(), BuildError> {
        finite("the gravity".into(), self.gravity.as_slice())?;
        for (name, inertia) in &self.links {
            check_inertia(name, inertia)?;
        }
        for spec in &self.joints {
            let x = &spec.x_parent_joint;
            finite(format!("the origin of joint `{}`", spec.name), x.translation.as_slice())?;
            finite(format!("the origin rotation of joint `{}`", spec.name), x.rotation.as_slice())?;
            if let Some(l) = spec.limits {
                finite(format!("the limits of joint `{}`", spec.name), &[l.lower, l.upper])?;
            }
        }
        Ok(())
    }

    fn parent_joints(&self, link_index: &HashMap<&str, usize>) -> Result<Vec<Option<usize>>, BuildError> {
        let mut parent_joint: Vec<Option<usize>> = vec![None; self.links.len()];
        for (j, spec) in self.joints.iter().enumerate() {
            let child = link_index[spec.child.as_str()];
            if let Some(first) = parent_joint[child] {
                return Err(BuildError::SeveralParents {
                    link: spec.child.clone(),
                    first: self.joints[first].name.clone(),
                    second: spec.name.clone(),
                });
            }
            parent_joint[child] = Some(j);
        }
        Ok(parent_joint)
    }

    fn find_root(
        &self,
        parent_joint: &[Option<usize>],
        link_index: &HashMap<&str, usize>,
    ) -> Result<usize, BuildError> {
        let roots: Vec<usize> = (0..self.links.len()).filter(|&l| parent_joint[l].is_none()).collect();
        if roots.len() == 1 {
            return Ok(roots[0]);
        }
        if roots.is_empty() && !self.links.is_empty() {
            return Err(self.cycle_through(0, parent_joint, link_index));
        }
        Err(BuildError::RootCount { roots: roots.iter().map(|&l| self.links[l].0.clone()).collect() })
    }

    /// The loop reached by climbing parent joints from `start` (which has no path to the root).
    fn cycle_through(&self, start: usize, parent_joint: &[Option<usize>], index: &HashMap<&str, usize>) -> BuildError {
        let mut seen = vec![false; self.links.len()];
        let mut link = start;
        while !seen[link] {
            seen[link] = true;
            match parent_joint[link] {
                Some(j) => link = index[self.joints[j].parent.as_str()],
                None => break,
            }
        }
        // `link` is on the loop: walk it once more to list it.
        let mut links = vec![self.links[link].0.clone()];
        let mut next = link;
        while let Some(j) = parent_joint[next] {
            next = index[self.joints[j].parent.as_str()];
            links.push(self.links[next].0.clone());
            if next == link {
                break;
            }
        }
        links.reverse();
        BuildError::Cycle { links }
    }
}

/// A link waiting in the depth-first walk of [`ModelBuilder::build`].
struct WalkItem {
    link: usize,
    /// Body that carries the parent link.
    parent_body: usize,
    /// Placement of the parent link in that body.
    x_body_parent_link: Transform,
    /// Frame of the parent link.
    parent_frame: Option<usize>,
    /// Joint leading here (`None` for the root).
    via: Option<usize>,
}

/// Checks what the simulator relies on for one moving joint: effort and velocity
/// limits positive and finite (clamps on ±limit), enforced position limits with
/// `lower ≤ upper` (the stops clamp q into them), declared damping and friction
/// finite and ≥ 0, and the actuator ([`crate::actuator::Actuator::validate`]).
/// Position limits are finite already ([`ModelBuilder::build`] checks every number).
pub(crate) fn validate_joint(joint: &Joint) -> Result<(), BuildError> {
    if !joint.kind.is_scalar() {
        return validate_multi_dof(joint);
    }
    let rotational = joint.kind.is_rotational();
    let bad = |quantity, value, unit, expected| BuildError::BadJointValue {
        joint: joint.name.clone(),
        quantity,
        value,
        unit,
        expected,
    };
    const LIMIT: &str = "a finite number > 0 (leave the limit out for none)";
    const FRICTION: &str = "a finite number ≥ 0";
    if let Some(effort) = joint.effort_limit.filter(|e| !(e.is_finite() && *e > 0.0)) {
        return Err(bad("the effort limit", effort, if rotational { "N m" } else { "N" }, LIMIT));
    }
    if let Some(speed) = joint.velocity_limit.filter(|v| !(v.is_finite() && *v > 0.0)) {
        return Err(bad("the velocity limit", speed, if rotational { "rad/s" } else { "m/s" }, LIMIT));
    }
    let damping = joint.dynamics.damping;
    if !(damping.is_finite() && damping >= 0.0) {
        return Err(bad("the damping", damping, if rotational { "N m s/rad" } else { "N s/m" }, FRICTION));
    }
    let friction = joint.dynamics.friction;
    if !(friction.is_finite() && friction >= 0.0) {
        return Err(bad("the friction", friction, if rotational { "N m" } else { "N" }, FRICTION));
    }
    if let Some(l) = joint.limits.filter(|l| l.enforced && l.lower > l.upper) {
        let unit = if rotational { "rad" } else { "m" };
        return Err(BuildError::InvertedLimits { joint: joint.name.clone(), lower: l.lower, upper: l.upper, unit });
    }
    joint.actuator.validate().map_err(|e| bad(e.quantity, e.value, e.unit, e.expected))
}

/// A spherical or free-flyer joint has no limits, no declared friction and the ideal
/// actuator: the simulator's stops, friction and motors act on one coordinate.
fn validate_multi_dof(joint: &Joint) -> Result<(), BuildError> {
    let given = [
        (joint.limits.is_some(), "position limits"),
        (joint.effort_limit.is_some(), "effort limit"),
        (joint.velocity_limit.is_some(), "velocity limit"),
        (joint.dynamics != JointDynamics::default(), "damping or friction"),
        (joint.actuator != Actuator::default(), "actuator"),
    ];
    match given.iter().find(|(set, _)| *set) {
        Some((_, what)) => Err(BuildError::NotScalar { joint: joint.name.clone(), kind: joint.kind.name(), what }),
        None => Ok(()),
    }
}

/// Checks a model made elsewhere than by [`ModelBuilder::build`] (a copy with other
/// actuators, gravity or a carried motor's mass) as the builder would: finite gravity,
/// finite inertias with masses ≥ 0, and every joint ([`validate_joint`]).
pub(crate) fn validate_model(model: &Model) -> Result<(), BuildError> {
    finite("the gravity".into(), model.gravity.as_slice())?;
    for (name, inertia) in model.body_names.iter().zip(&model.inertias) {
        check_inertia(name, inertia.inertia())?;
    }
    model.joints.iter().try_for_each(validate_joint)
}

/// `Err(NonFinite)` naming `what` if one of `values` is NaN or infinite.
fn finite(what: String, values: &[f64]) -> Result<(), BuildError> {
    match values.iter().find(|v| !v.is_finite()) {
        Some(&value) => Err(BuildError::NonFinite { what, value }),
        None => Ok(()),
    }
}

/// A link's (or a body's, named by its link) inertia: finite, with a mass ≥ 0.
fn check_inertia(link: &str, inertia: &SpatialInertia) -> Result<(), BuildError> {
    finite(format!("the mass of link `{link}`"), &[inertia.mass])?;
    finite(format!("the centre of mass of link `{link}`"), inertia.first_moment.as_slice())?;
    finite(format!("the inertia of link `{link}`"), inertia.inertia_origin.as_slice())?;
    if inertia.mass < 0.0 {
        return Err(BuildError::NegativeMass { link: link.to_string(), mass: inertia.mass });
    }
    Ok(())
}

fn normalised_axis(spec: &JointSpec) -> Result<Unit<Vector3<f64>>, BuildError> {
    let norm = spec.axis.norm();
    if !norm.is_finite() || norm < 1e-12 {
        return Err(BuildError::ZeroAxis { joint: spec.name.clone(), axis: [spec.axis.x, spec.axis.y, spec.axis.z] });
    }
    Ok(Unit::new_normalize(spec.axis))
}

/// The first name that appears twice.
fn duplicate<'a>(names: impl Iterator<Item = &'a str>) -> Option<&'a str> {
    let mut seen = std::collections::HashSet::new();
    names.into_iter().find(|n| !seen.insert(*n))
}

/// The body carrying link `link` and the link's placement in it.
fn link_placement(model: &Model, link: &str) -> Option<(usize, Transform)> {
    model.frames.iter().find(|f| f.kind == FrameKind::Link && f.name == link).map(|f| (f.body, f.x_body_frame))
}

/// `spec` on the bodies of `model`.
fn resolve_loop(model: &Model, spec: &LoopSpec) -> Result<LoopClosure, BuildError> {
    let place = |link: &str| {
        link_placement(model, link)
            .ok_or_else(|| BuildError::UnknownLoopLink { closure: spec.name.clone(), link: link.to_string() })
    };
    let (body_a, x_body_link_a) = place(&spec.link_a)?;
    let (body_b, x_body_link_b) = place(&spec.link_b)?;
    if body_a == body_b {
        return Err(BuildError::LoopOnOneBody {
            closure: spec.name.clone(),
            link_a: spec.link_a.clone(),
            link_b: spec.link_b.clone(),
        });
    }
    for (what, x) in [("A", &spec.x_link_a_frame), ("B", &spec.x_link_b_frame)] {
        finite(format!("the frame {what} origin of loop closure `{}`", spec.name), x.translation.as_slice())?;
        finite(format!("the frame {what} rotation of loop closure `{}`", spec.name), x.rotation.as_slice())?;
    }
    let uses_axis = !matches!(spec.kind, super::LoopKind::Spherical | super::LoopKind::Weld);
    let axis = if uses_axis {
        Unit::try_new(spec.axis, 1e-12)
            .filter(|a| a.iter().all(|c| c.is_finite()))
            .ok_or(BuildError::ZeroAxis { joint: spec.name.clone(), axis: [spec.axis.x, spec.axis.y, spec.axis.z] })?
    } else {
        Vector3::z_axis()
    };
    // Any right-handed completion: the rows they give span the same space.
    let helper = if axis.x.abs() < 0.9 { Vector3::x() } else { Vector3::y() };
    let u1 = axis.cross(&helper).normalize();
    let u2 = axis.cross(&u1);
    Ok(LoopClosure {
        spec: spec.clone(),
        body_a,
        x_body_a_frame: x_body_link_a * spec.x_link_a_frame,
        body_b,
        x_body_b_frame: x_body_link_b * spec.x_link_b_frame,
        axis,
        perpendicular: [u1, u2],
    })
}

/// `spec` on the coordinates of `model`.
fn resolve_coupling(model: &Model, spec: &CouplingSpec) -> Result<JointCoupling, BuildError> {
    let joint = |role: &'static str, name: &str| {
        let unknown =
            || BuildError::UnknownCoupledJoint { follower: spec.follower.clone(), role, joint: name.to_string() };
        let k = model.joints.iter().position(|j| j.name == name).ok_or_else(unknown)?;
        if !model.joints[k].kind.is_scalar() {
            let reason = "only joints with one degree of freedom can be coupled";
            return Err(BuildError::BadCoupling {
                follower: spec.follower.clone(),
                leader: spec.leader.clone(),
                reason,
            });
        }
        Ok(k)
    };
    let follower = joint("follower", &spec.follower)?;
    let leader = joint("leader", &spec.leader)?;
    if follower == leader {
        let reason = "a joint cannot follow itself";
        return Err(BuildError::BadCoupling { follower: spec.follower.clone(), leader: spec.leader.clone(), reason });
    }
    finite(format!("the multiplier of the coupling of `{}`", spec.follower), &[spec.multiplier])?;
    finite(format!("the offset of the coupling of `{}`", spec.follower), &[spec.offset])?;
    Ok(JointCoupling {
        spec: spec.clone(),
        follower: model.idx_v[follower],
        follower_q: model.idx_q[follower],
        leader: model.idx_v[leader],
        leader_q: model.idx_q[leader],
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix3;

    fn unit_mass(com: Vector3<f64>) -> SpatialInertia {
        SpatialInertia::from_mass_com_inertia(1.0, com, Matrix3::identity() * 0.01)
    }

    fn joint(name: &str, t: JointType, parent: &str, child: &str) -> JointSpec {
        JointSpec::new(name, t, parent, child, Transform::from_translation(Vector3::x()), Vector3::z())
    }

    const REV: JointType = JointType::Moving(JointKind::Revolute);

    #[test]
    fn tree_is_ordered_depth_first_siblings_in_insertion_order() {
        let mut b = ModelBuilder::new("tree");
        for l in ["base", "a", "a1", "b", "b1", "tool"] {
            b.add_link(l, unit_mass(Vector3::zeros()));
        }
        // Added out of order: the child of `a` comes before `b`, which comes first.
        b.add_joint(joint("jb", REV, "base", "b"))
            .add_joint(joint("ja1", REV, "a", "a1"))
            .add_joint(joint("ja", REV, "base", "a"))
            .add_joint(joint("jb1", REV, "b", "b1"))
            .add_joint(joint("jtool", JointType::Fixed, "b1", "tool"));
        let m = b.build().unwrap();
        let names: Vec<&str> = m.joints().iter().map(|j| j.name.as_str()).collect();
        assert_eq!(names, ["jb", "jb1", "ja", "ja1"]);
        assert_eq!(m.parents, [0, 0, 1, 0, 3]);
        assert_eq!(m.subtree_end, [5, 3, 3, 5, 5]);
        // The tool is merged into b1's body with its mass, 1 m further out.
        assert!((m.inertia(2).mass - 2.0).abs() < 1e-15);
        assert!((m.inertia(2).com() - Vector3::new(0.5, 0.0, 0.0)).norm() < 1e-15);
        let tool = m.frame_id("tool").unwrap();
        assert_eq!(m.frames()[tool].body, 2);
        assert_eq!(m.frames()[tool].x_body_frame.translation, Vector3::x());
        let jtool = m.frames()[tool].parent.unwrap();
        assert_eq!(m.frames()[jtool].name, "jtool");
        assert_eq!(m.frames()[m.frames()[jtool].parent.unwrap()].name, "b1");
    }

    /// base → a, base → b, b → c (three revolutes about z).
    fn three_arms() -> ModelBuilder {
        let mut b = ModelBuilder::new("arms");
        for l in ["base", "a", "b", "c", "tool"] {
            b.add_link(l, unit_mass(Vector3::zeros()));
        }
        b.add_joint(joint("ja", REV, "base", "a"))
            .add_joint(joint("jb", REV, "base", "b"))
            .add_joint(joint("jc", REV, "b", "c"))
            .add_joint(joint("jtool", JointType::Fixed, "c", "tool"));
        b
    }

    fn closure(name: &str, a: &str, b: &str, kind: super::super::LoopKind) -> LoopSpec {
        let x = Transform::from_translation(Vector3::new(0.2, 0.0, 0.0));
        LoopSpec {
            name: name.into(),
            link_a: a.into(),
            x_link_a_frame: x,
            link_b: b.into(),
            x_link_b_frame: x,
            kind,
            axis: Vector3::z(),
        }
    }

    fn coupling(follower: &str, leader: &str) -> CouplingSpec {
        CouplingSpec { follower: follower.into(), leader: leader.into(), multiplier: -2.0, offset: 0.1 }
    }

    #[test]
    fn loops_and_couplings_resolve_to_bodies_and_coordinates() {
        use super::super::LoopKind;
        let mut b = three_arms();
        // Frame B on the fixed `tool`, merged into c's body 1 m out.
        b.add_loop(closure("close", "a", "tool", LoopKind::Revolute)).add_coupling(coupling("jc", "ja"));
        let m = b.build().unwrap();
        let l = &m.loops()[0];
        assert_eq!((l.body_a, l.body_b), (1, 3));
        assert_eq!(l.x_body_b_frame.translation, Vector3::new(1.2, 0.0, 0.0));
        assert_eq!(l.axis.into_inner(), Vector3::z());
        assert!(l.perpendicular.iter().all(|u| u.dot(&l.axis).abs() < 1e-15 && (u.norm() - 1.0).abs() < 1e-15));
        assert!((l.perpendicular[0].cross(&l.perpendicular[1]) - l.axis.into_inner()).norm() < 1e-15);
        let c = &m.couplings()[0];
        assert_eq!((c.follower, c.leader, c.follower_q, c.leader_q), (2, 0, 2, 0));
        assert_eq!(m.n_constraint_rows(), 5 + 1);
        assert!(m.has_constraints() && m.without_loops().without_couplings().n_constraint_rows() == 0);
    }

    #[test]
    fn bad_loops_and_couplings_are_rejected_with_names() {
        use super::super::LoopKind;
        let cases: Vec<(ModelBuilder, &str)> = vec![
            (
                {
                    let mut b = three_arms();
                    b.add_loop(closure("l", "a", "nowhere", LoopKind::Weld));
                    b
                },
                "link `nowhere`",
            ),
            (
                {
                    let mut b = three_arms();
                    b.add_loop(closure("l", "c", "tool", LoopKind::Weld));
                    b
                },
                "one rigid body",
            ),
            (
                {
                    let mut b = three_arms();
                    b.add_loop(closure("l", "a", "c", LoopKind::Spherical)).add_loop(closure(
                        "l",
                        "a",
                        "b",
                        LoopKind::Weld,
                    ));
                    b
                },
                "two loop closures are called `l`",
            ),
            (
                {
                    let mut b = three_arms();
                    b.add_loop(LoopSpec { axis: Vector3::zeros(), ..closure("l", "a", "c", LoopKind::Revolute) });
                    b
                },
                "cannot be normalised",
            ),
            (
                {
                    let mut b = three_arms();
                    b.add_coupling(coupling("jc", "nope"));
                    b
                },
                "leader joint `nope`",
            ),
            (
                {
                    let mut b = three_arms();
                    b.add_coupling(coupling("jtool", "ja"));
                    b
                },
                "follower joint `jtool`",
            ),
            (
                {
                    let mut b = three_arms();
                    b.add_coupling(coupling("ja", "ja"));
                    b
                },
                "cannot follow itself",
            ),
            (
                {
                    let mut b = three_arms();
                    b.add_coupling(coupling("jc", "ja")).add_coupling(coupling("jc", "jb"));
                    b
                },
                "already follows",
            ),
            (
                {
                    let mut b = three_arms();
                    b.add_coupling(coupling("jc", "jb")).add_coupling(coupling("jb", "ja"));
                    b
                },
                "the leader follows",
            ),
        ];
        for (b, expected) in cases {
            let message = b.build().map(|_| ()).expect_err(expected).to_string();
            assert!(message.contains(expected), "{message:?} should say {expected:?}");
        }
    }

    fn two_links() -> ModelBuilder {
        let mut b = ModelBuilder::new("bad");
        b.add_link("base", SpatialInertia::zero()).add_link("arm", unit_mass(Vector3::zeros()));
        b
    }

    #[test]
    fn invalid_trees_are_rejected_with_names() {
        let mut b = two_links();
        b.add_link("arm", SpatialInertia::zero());
        assert_eq!(b.build().unwrap_err(), BuildError::DuplicateLink { name: "arm".into() });

        let mut b = two_links();
        b.add_joint(joint("j", REV, "base", "arm")).add_joint(joint("j", REV, "base", "arm"));
        assert_eq!(b.build().unwrap_err(), BuildError::DuplicateJoint { name: "j".into() });

        let mut b = two_links();
        b.add_joint(joint("j", REV, "base", "hand"));
        assert_eq!(b.build().unwrap_err().to_string(), "joint `j` names child link `hand`, which does not exist");

        let mut b = two_links();
        b.add_joint(joint("j1", REV, "base", "arm")).add_joint(joint("j2", REV, "base", "arm"));
        assert!(matches!(b.build().unwrap_err(), BuildError::SeveralParents { .. }));

        let b = two_links();
        assert_eq!(
            b.build().unwrap_err().to_string(),
            "expected exactly one root link (a link that is no joint's child), found base, arm"
        );

        let mut b = two_links();
        b.add_link("root", SpatialInertia::zero());
        b.add_joint(joint("j1", REV, "base", "arm")).add_joint(joint("j2", REV, "arm", "base"));
        assert_eq!(
            b.build().unwrap_err(),
            BuildError::Cycle { links: vec!["base".into(), "arm".into(), "base".into()] }
        );

        let mut b = two_links();
        let mut j = joint("j", REV, "base", "arm");
        j.axis = Vector3::zeros();
        b.add_joint(j);
        assert!(matches!(b.build().unwrap_err(), BuildError::ZeroAxis { .. }));

        let mut b = two_links();
        let mut j = joint("j", REV, "base", "arm");
        j.x_parent_joint.translation.y = f64::NAN;
        b.add_joint(j);
        assert!(b.build().unwrap_err().to_string().starts_with("the origin of joint `j` is NaN"));

        let mut b = ModelBuilder::new("neg");
        b.add_link("base", SpatialInertia::from_mass_com_inertia(-1.0, Vector3::zeros(), Matrix3::zeros()));
        assert!(matches!(b.build().unwrap_err(), BuildError::NegativeMass { .. }));
    }

    /// The error of `two_links` with the joint `j` changed by `change`.
    fn joint_error(change: impl Fn(&mut JointSpec)) -> String {
        let mut b = two_links();
        let mut j = joint("j", REV, "base", "arm");
        change(&mut j);
        b.add_joint(j);
        b.build().map(|_| ()).unwrap_err().to_string()
    }

    #[test]
    fn numbers_the_simulator_cannot_use_are_refused_with_the_joint_and_the_value() {
        assert_eq!(
            joint_error(|j| j.effort_limit = Some(-1.0)),
            "joint `j`: the effort limit is -1 N m, expected a finite number > 0 (leave the limit out for none)"
        );
        assert!(joint_error(|j| j.effort_limit = Some(f64::NAN)).starts_with("joint `j`: the effort limit is NaN N m"));
        assert!(joint_error(|j| j.effort_limit = Some(0.0)).starts_with("joint `j`: the effort limit is 0 N m"));
        assert!(
            joint_error(|j| j.effort_limit = Some(f64::INFINITY)).starts_with("joint `j`: the effort limit is inf")
        );
        assert!(joint_error(|j| j.velocity_limit = Some(0.0)).starts_with("joint `j`: the velocity limit is 0 rad/s"));
        assert_eq!(
            joint_error(|j| j.dynamics.damping = -0.5),
            "joint `j`: the damping is -0.5 N m s/rad, expected a finite number ≥ 0"
        );
        assert!(joint_error(|j| j.dynamics.friction = f64::NAN).starts_with("joint `j`: the friction is NaN N m"));
        assert_eq!(
            joint_error(|j| j.limits = Some(PositionLimits { lower: 0.5, upper: -0.5, enforced: true })),
            "joint `j` has enforced position limits with lower 0.5 rad > upper -0.5 rad; swap them, or keep them unenforced"
        );
        assert_eq!(
            joint_error(|j| j.actuator.rotor_inertia = -1.0),
            "joint `j`: the rotor inertia is -1 kg m², expected a finite number ≥ 0"
        );
        assert_eq!(
            joint_error(|j| j.axis = Vector3::new(f64::NAN, 0.0, 1.0)),
            "joint `j` has axis [NaN, 0.0, 1.0], which cannot be normalised; give a non-zero axis"
        );
        // Kept for reference only, inverted limits build (the importers warn).
        let mut b = two_links();
        let mut j = joint("j", REV, "base", "arm");
        j.limits = Some(PositionLimits { lower: 0.5, upper: -0.5, enforced: false });
        b.add_joint(j);
        assert!(b.build().is_ok());
        // A fixed joint's numbers are not the simulator's business.
        let mut b = two_links();
        let mut j = joint("j", JointType::Fixed, "base", "arm");
        j.effort_limit = Some(-1.0);
        b.add_joint(j);
        assert!(b.build().is_ok());
        let mut b = two_links();
        b.gravity(Vector3::new(0.0, f64::NAN, 0.0));
        assert_eq!(b.build().unwrap_err().to_string(), "the gravity is NaN, expected a finite number");
    }
}
