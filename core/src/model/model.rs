//! The constant description of a robot: bodies, joints, inertias, frames, gravity.

use nalgebra::Vector3;

use super::{Frame, FrameKind, Joint, JointCoupling, LoopClosure};
use crate::spatial::{FactoredInertia, SpatialInertia, Transform};

/// A robot as a tree of rigid bodies, constant after [`crate::ModelBuilder::build`].
///
/// Body 0 is the world (with every link welded to it); bodies `1..=n_joints` are
/// ordered parents first (`parent(i) < i`), depth-first from the root. Body `i` is
/// moved by joint `i - 1` of [`Self::joints`], whose coordinates are
/// `q[idx_q(i - 1) ..][.. nq]` and `qd[idx_v(i - 1) ..][.. nv]`. A floating-base robot's
/// root joint is a [`crate::JointKind::FreeFlyer`], so `q` holds `nq()` coordinates and
/// `qd` `nv()` (quaternions make `nq > nv`); every joint vector (`qd`, `qdd`, `tau`)
/// has `nv()` entries, root block first.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    pub(crate) name: String,
    pub(crate) gravity: Vector3<f64>,
    pub(crate) parents: Vec<usize>,
    pub(crate) subtree_end: Vec<usize>,
    pub(crate) joints: Vec<Joint>,
    /// Per joint: index of its first configuration coordinate.
    pub(crate) idx_q: Vec<usize>,
    /// Per joint: index of its first velocity coordinate.
    pub(crate) idx_v: Vec<usize>,
    /// Per velocity coordinate: the body its joint moves.
    pub(crate) dof_body: Vec<usize>,
    pub(crate) nq: usize,
    pub(crate) body_names: Vec<String>,
    pub(crate) inertias: Vec<FactoredInertia>,
    pub(crate) frames: Vec<Frame>,
    pub(crate) loops: Vec<LoopClosure>,
    pub(crate) couplings: Vec<JointCoupling>,
}

impl Model {
    /// The robot's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Number of degrees of freedom: the length of `qd`, `qdd` and `tau` (the number
    /// of moving joints when each has one).
    pub fn nv(&self) -> usize {
        self.dof_body.len()
    }

    /// Number of configuration coordinates: the length of `q` (`nv()` unless a joint
    /// is spherical or a free-flyer).
    pub fn nq(&self) -> usize {
        self.nq
    }

    /// Number of moving joints.
    pub fn n_joints(&self) -> usize {
        self.joints.len()
    }

    /// Whether every joint has one degree of freedom (so `q`, `qd` and the joints
    /// share one index: joint `k` is `q[k]` and `qd[k]`).
    pub fn is_scalar(&self) -> bool {
        self.joints.len() == self.dof_body.len()
    }

    /// Whether the root joint is a free-flyer.
    pub fn has_floating_base(&self) -> bool {
        self.joints.first().is_some_and(|j| j.kind == super::JointKind::FreeFlyer)
    }

    /// Index in `q` of joint `k`'s first configuration coordinate.
    #[inline]
    pub fn idx_q(&self, k: usize) -> usize {
        self.idx_q[k]
    }

    /// Index in `qd` of joint `k`'s first velocity coordinate.
    #[inline]
    pub fn idx_v(&self, k: usize) -> usize {
        self.idx_v[k]
    }

    /// The body whose joint owns velocity coordinate `v` (its joint is `dof_body(v) - 1`).
    #[inline]
    pub fn dof_body(&self, v: usize) -> usize {
        self.dof_body[v]
    }

    /// Index in `q` of velocity coordinate `v`'s position when its joint has one
    /// degree of freedom (`None` for a spherical or free-flyer joint's coordinates).
    #[inline]
    pub fn scalar_q_index(&self, v: usize) -> Option<usize> {
        let k = self.dof_body[v] - 1;
        self.joints[k].kind.is_scalar().then(|| self.idx_q[k])
    }

    /// The joint that owns velocity coordinate `v`.
    #[inline]
    pub fn dof_joint(&self, v: usize) -> &Joint {
        &self.joints[self.dof_body[v] - 1]
    }

    /// Number of bodies including the world (`n_joints() + 1`).
    pub fn n_bodies(&self) -> usize {
        self.parents.len()
    }

    /// [m/s²] gravitational acceleration, world frame.
    pub fn gravity(&self) -> Vector3<f64> {
        self.gravity
    }

    /// A copy of this model with the actuators `actuators` (one per joint, in joint order).
    ///
    /// # Panics
    /// When `actuators` does not have one entry per joint (spherical and free-flyer
    /// joints take theirs too, and [`crate::simulate::Simulator::new`] refuses one that is not ideal).
    pub fn with_actuators(&self, actuators: &[crate::actuator::Actuator]) -> Model {
        assert_eq!(actuators.len(), self.n_joints(), "one actuator per joint");
        let mut model = self.clone();
        for (joint, actuator) in model.joints.iter_mut().zip(actuators) {
            joint.actuator = *actuator;
        }
        model
    }

    /// A copy of this model with every actuator changed by `f` (for example
    /// [`crate::actuator::Actuator::without_coulomb`], the Toolbox's `nofriction()`).
    pub fn map_actuators(&self, f: impl Fn(&crate::actuator::Actuator) -> crate::actuator::Actuator) -> Model {
        let mut model = self.clone();
        for joint in &mut model.joints {
            joint.actuator = f(&joint.actuator);
        }
        model
    }

    /// A copy of this model whose position limits are kept for reference but not
    /// enforced as stops by the simulator (`false`), or enforced wherever they are a
    /// proper interval (`true`).
    pub fn with_limits_enforced(&self, enforced: bool) -> Model {
        let mut model = self.clone();
        for joint in &mut model.joints {
            if let Some(l) = &mut joint.limits {
                l.enforced = enforced && l.lower < l.upper;
            }
        }
        model
    }

    /// A copy of this model in which the motor driving joint `joint` (joint index)
    /// rides on the joint's parent body, as in 5.2.2: a point mass `mass` \[kg\] at
    /// `position` \[m\], given in the joint's frame at q = 0 (so `[0, 0, 0]` puts it on
    /// the joint). A motor on the world adds nothing that moves. The rotor's spin
    /// energy is the actuator's armature.
    ///
    /// # Panics
    /// When `joint` is not a joint index.
    pub fn with_carried_motor(&self, joint: usize, mass: f64, position: nalgebra::Vector3<f64>) -> Model {
        let body = joint + 1;
        let parent = self.parent(body);
        let p_parent = self.joint(body).x_parent_joint.transform_point(&position);
        let mut model = self.clone();
        if parent != 0 {
            model.inertias[parent].add(SpatialInertia::from_mass_com_inertia(
                mass,
                p_parent,
                nalgebra::Matrix3::zeros(),
            ));
        }
        model
    }

    /// A copy of this model called `name`.
    pub fn with_name(&self, name: impl Into<String>) -> Model {
        Model { name: name.into(), ..self.clone() }
    }

    /// A copy of this model with another gravity [m/s², world frame].
    pub fn with_gravity(&self, gravity: Vector3<f64>) -> Model {
        Model { gravity, ..self.clone() }
    }

    /// The loop closures: joints of closed kinematic loops that the tree leaves out,
    /// kept as equality constraints ([`crate::constrained_aba`]).
    pub fn loops(&self) -> &[LoopClosure] {
        &self.loops
    }

    /// The joint couplings (URDF `<mimic>`), kept as equality constraints.
    pub fn couplings(&self) -> &[JointCoupling] {
        &self.couplings
    }

    /// Whether the model has loop closures or couplings: its motion is the tree's
    /// constrained by them.
    pub fn has_constraints(&self) -> bool {
        !self.loops.is_empty() || !self.couplings.is_empty()
    }

    /// Number of equality-constraint rows: each loop's [`crate::LoopKind::rows`], one
    /// per coupling (loops first, in order).
    pub fn n_constraint_rows(&self) -> usize {
        self.loops.iter().map(|l| l.kind().rows()).sum::<usize>() + self.couplings.len()
    }

    /// A copy of this model whose coupled joints move independently (`--mimic
    /// independent`: Pinocchio's default reading of a URDF `<mimic>`).
    pub fn without_couplings(&self) -> Model {
        Model { couplings: Vec::new(), ..self.clone() }
    }

    /// A copy of this model with its loops left open: the spanning tree alone.
    pub fn without_loops(&self) -> Model {
        Model { loops: Vec::new(), ..self.clone() }
    }

    /// Parent of body `i` (`i ≥ 1`); the world's parent is itself.
    #[inline]
    pub fn parent(&self, i: usize) -> usize {
        self.parents[i]
    }

    /// Whether body `a` is body `b` or one of its ancestors (the world is everyone's).
    #[inline]
    pub fn supports(&self, a: usize, b: usize) -> bool {
        a <= b && b < self.subtree_end[a]
    }

    /// One past the last body of the subtree rooted at body `i` (its descendants are
    /// `i + 1 .. subtree_end(i)`).
    #[inline]
    pub fn subtree_end(&self, i: usize) -> usize {
        self.subtree_end[i]
    }

    /// One past the last velocity coordinate of the subtree rooted at body `i` (`i ≥ 1`):
    /// depth-first numbering makes the subtree's coordinates `idx_v(i - 1) ..
    /// subtree_end_v(i)`.
    #[inline]
    pub fn subtree_end_v(&self, i: usize) -> usize {
        let end = self.subtree_end[i];
        if end < self.parents.len() { self.idx_v[end - 1] } else { self.nv() }
    }

    /// The joint that moves body `i` (`1 ≤ i ≤ nv`).
    #[inline]
    pub fn joint(&self, i: usize) -> &Joint {
        &self.joints[i - 1]
    }

    /// The moving joints in tree order (body `k + 1`'s joint is `joints()[k]`; its
    /// coordinates start at [`Self::idx_q`]`(k)` and [`Self::idx_v`]`(k)`).
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }

    /// A name for each configuration coordinate (`nq`): the joint's name for a joint
    /// with one degree of freedom, `J.qx … J.qw` for a spherical joint `J`, and
    /// `J.x J.y J.z J.qx … J.qw` for a free-flyer.
    pub fn configuration_names(&self) -> Vec<String> {
        self.coordinate_names(|kind| match kind {
            super::JointKind::Spherical => &["qx", "qy", "qz", "qw"],
            super::JointKind::FreeFlyer => &["x", "y", "z", "qx", "qy", "qz", "qw"],
            _ => &[],
        })
    }

    /// A name for each velocity coordinate (`nv`): the joint's name, `J.wx J.wy J.wz`
    /// for a spherical joint, `J.vx J.vy J.vz J.wx J.wy J.wz` for a free-flyer.
    pub fn velocity_names(&self) -> Vec<String> {
        self.coordinate_names(|kind| match kind {
            super::JointKind::Spherical => &["wx", "wy", "wz"],
            super::JointKind::FreeFlyer => &["vx", "vy", "vz", "wx", "wy", "wz"],
            _ => &[],
        })
    }

    fn coordinate_names(&self, suffixes: impl Fn(super::JointKind) -> &'static [&'static str]) -> Vec<String> {
        let mut names = Vec::new();
        for joint in &self.joints {
            match suffixes(joint.kind) {
                [] => names.push(joint.name.clone()),
                parts => names.extend(parts.iter().map(|p| format!("{}.{p}", joint.name))),
            }
        }
        names
    }

    /// Index in [`Self::joints`] of the joint called `name` (for a scalar model also
    /// its index in `q` and `qd`).
    pub fn joint_index(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j.name == name)
    }

    /// Name of the link whose frame is body `i`'s frame (body 0: the root link).
    pub fn body_name(&self, i: usize) -> &str {
        &self.body_names[i]
    }

    /// Spatial inertia of body `i` in its own frame, links merged through fixed
    /// joints included. Body 0 holds what is welded to the world.
    #[inline]
    pub fn inertia(&self, i: usize) -> &SpatialInertia {
        self.inertias[i].inertia()
    }

    /// Body `i`'s inertia re-expressed through `x_a_body` (its world pose, say): equal to
    /// `inertia(i).transformed(x_a_body)` up to rounding, with the rotation factored
    /// when the model was built ([`FactoredInertia`]).
    #[inline(always)]
    pub(crate) fn inertia_in(&self, i: usize, x_a_body: &Transform) -> SpatialInertia {
        self.inertias[i].transformed(x_a_body)
    }

    /// Every frame: links, moving joints and fixed joints.
    pub fn frames(&self) -> &[Frame] {
        &self.frames
    }

    /// Index of the frame called `name`: a link's frame if a link has that name,
    /// otherwise a joint's.
    pub fn frame_id(&self, name: &str) -> Option<usize> {
        self.frames
            .iter()
            .position(|f| f.kind == FrameKind::Link && f.name == name)
            .or_else(|| self.frames.iter().position(|f| f.name == name))
    }

    /// \[kg\] mass of the moving bodies.
    pub fn moving_mass(&self) -> f64 {
        self.inertias[1..].iter().map(|i| i.inertia().mass).sum()
    }

    /// \[kg\] mass of everything, including links welded to the world.
    pub fn total_mass(&self) -> f64 {
        self.inertias.iter().map(|i| i.inertia().mass).sum()
    }
}
