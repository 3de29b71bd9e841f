//! The rapier twin of a Lagrange model: one multibody, stepped by rapier's pipeline.

use lagrange::{JointKind, Model, Transform};
use nalgebra::{DVector, Vector3};
use rapier3d::dynamics::{Multibody, MultibodyIndex, MultibodyJoint, RigidBodyBuilder, RigidBodyHandle};
use rapier3d::pipeline::PhysicsWorld;

use crate::error::RapierError;
use crate::mass::{InertiaFloor, mass_properties};
use crate::options::RapierOptions;
use crate::{closure, convert, free_root, joint};

/// A [`Model`] built a second time from rapier3d multibody joints.
///
/// - **Bodies**: one dynamic rigid body per moving body, its frame at the
///   body's centre of mass with the body frame's axes, its mass and principal moments
///   set as mass properties (the principal axes as the mass properties' frame); no
///   colliders unless [`Self::attach_colliders`] adds the robot's. The world (body 0) is
///   a fixed rigid body at the origin, the root of the multibody; what is welded to it
///   plays no part in the dynamics.
/// - **Free root**: a model whose root joint is a free-flyer (a floating base) has the
///   base's dynamic rigid body as the multibody's root instead, which rapier gives six
///   free degrees of freedom (its generalized velocities 0..6); the world's fixed body
///   is then outside the multibody. Our `q`/`v` of the free-flyer map to rapier's root
///   pose and world-frame velocities (module `free_root`).
/// - **Joints**: revolute (and continuous) and prismatic multibody joints with the
///   model's axes and placements (spherical joints are refused); rapier's coordinate of
///   scalar joint `k` is its `q` exactly
///   (same zero and sign: the anchor frames' x axis is the joint axis) and its generalized velocity is
///   its `qd`. Rapier's default joint damping (0.1 on angular DoFs) is set to zero, no
///   limits, no motors, no friction; each joint's armature `r² I_m` is passed as
///   rapier's per-DoF armature.
/// - **Torques**: joint `k`'s torque τ is applied as an equal and opposite pair on
///   the two bodies it joins, so that its only generalized force is τ on `q[k]`: a
///   torque ±τ·axis for a revolute joint, a force ±τ·axis through the child's centre of
///   mass for a prismatic one; a free-flyer's six entries (force, then moment about
///   the base frame's origin, base axes) act on the base. Rapier keeps body forces in world axes for a whole step
///   (all its substeps); they are recomputed from the pose at each step's start.
/// - **Gravity** is the model's.
/// - **Loop closures and couplings**: each closure an impulse joint between its two
///   bodies' rigid bodies with anchor frames at frames A and B, each coupling a
///   multibody DoF coupling; rapier solves them after the tree's
///   `generalized_acceleration`, so read the constrained q̈ as
///   [`Self::velocity_change_rate`]. The solver then runs
///   [`crate::LOOP_PGS_ITERATIONS`] + [`crate::LOOP_RELAX_ITERATIONS`] iterations per
///   substep.
pub struct RapierRobot {
    world: PhysicsWorld,
    model: Model,
    multibody: MultibodyIndex,
    /// The fixed rigid body of the world (body 0), at the origin.
    world_body: RigidBodyHandle,
    /// Rigid body of each moving body, index `k` for body `k + 1`.
    bodies: Vec<RigidBodyHandle>,
    /// Multibody link index of each moving body.
    links: Vec<usize>,
    /// Rapier's first DoF (assembly id) of each joint.
    dofs: Vec<usize>,
    /// Whether joint 0 is a free-flyer, the multibody's free root.
    free_root: bool,
    /// Whether the model has loop closures or couplings (impulse joints, DoF couplings).
    constrained: bool,
    /// [rad/s or m/s] the velocities before the last step.
    qd_before_step: DVector<f64>,
    /// [m] each moving body's centre of mass in its body frame.
    coms: Vec<Vector3<f64>>,
    floors: Vec<InertiaFloor>,
    /// [N m or N] joint torques applied at every step.
    tau: DVector<f64>,
    /// Whether any body carries a force from the torques (to be reset).
    forces_applied: bool,
    options: RapierOptions,
    /// [s] simulated time.
    time: f64,
}

impl RapierRobot {
    /// Builds `model` in a new rapier world stepping with `options`, at rest at `q = 0`.
    pub fn new(model: &Model, options: RapierOptions) -> Result<Self, RapierError> {
        if !(options.dt.is_finite() && options.dt > 0.0) {
            return Err(RapierError::BadStep { dt: options.dt });
        }
        if options.substeps == 0 {
            return Err(RapierError::NoSubsteps);
        }
        let (nv, nb) = (model.nv(), model.n_joints());
        let free_root = model.has_floating_base();
        let refused = model.joints().iter().enumerate().find(|(k, j)| {
            j.kind == JointKind::Spherical || (j.kind == JointKind::FreeFlyer && (*k > 0 || !free_root))
        });
        if let Some((_, joint)) = refused {
            let (robot, joint, kind) = (model.name().to_string(), joint.name.clone(), joint.kind.name());
            return Err(RapierError::NotScalar { robot, joint, kind });
        }
        if model.n_joints() == usize::from(free_root) {
            // A lone free body makes no multibody.
            return Err(RapierError::NoJoints { robot: model.name().to_string() });
        }
        let mut world = PhysicsWorld::new();
        world.gravity = convert::to_vector(&model.gravity());
        world.integration_parameters.dt = convert::to_real(options.dt);
        world.integration_parameters.num_solver_iterations = options.substeps;
        let root = world.insert_body(RigidBodyBuilder::fixed());
        // Placements of the body frames at q = 0, world first.
        let mut x_world_body = vec![Transform::identity(); nb + 1];
        let mut handles = vec![root];
        let mut coms = vec![Vector3::zeros()];
        let mut floors = Vec::new();
        for i in 1..=nb {
            let joint = model.joint(i);
            let parent = model.parent(i);
            x_world_body[i] = x_world_body[parent] * joint.x_parent_joint;
            let inertia = model.inertia(i);
            let com = inertia.com();
            let (mass, floor) = mass_properties(i, inertia).ok_or_else(|| RapierError::Inertia {
                robot: model.name().to_string(),
                body: model.body_name(i).to_string(),
            })?;
            floors.extend(floor);
            let x_world_rigid = x_world_body[i] * Transform::from_translation(com);
            let body = world.insert_body(
                RigidBodyBuilder::dynamic()
                    .pose(convert::to_pose(&x_world_rigid))
                    .additional_mass_properties(mass)
                    .linear_damping(0.0)
                    .angular_damping(0.0)
                    .can_sleep(false),
            );
            // The free root joins the world through no multibody joint.
            if joint.kind != JointKind::FreeFlyer {
                let data = joint::multibody_joint(joint, &coms[parent], &com);
                world
                    .insert_multibody_joint(handles[parent], body, data)
                    .ok_or_else(|| RapierError::JointRefused { joint: joint.name.clone() })?;
            }
            // Rapier computes the mass properties at its first step; now, so that they
            // can be read before it.
            world.bodies[body].recompute_mass_properties_from_colliders(&world.colliders);
            handles.push(body);
            coms.push(com);
        }
        let bodies = handles[1..].to_vec();
        let link_ids: Vec<_> =
            bodies.iter().map(|h| world.multibody_joints.rigid_body_link(*h).copied().expect("inserted")).collect();
        let multibody = link_ids[0].multibody;
        let links: Vec<usize> = link_ids.iter().map(|l| l.id).collect();
        let mb = world.multibody_joints.get_multibody_mut(multibody).expect("inserted");
        // Fixes the root (drops its free DoFs), or frees the base, so that the assembly
        // ids are final.
        mb.forward_kinematics(&world.bodies, true);
        let dofs: Vec<usize> = links.iter().map(|l| mb.link(*l).expect("link").assembly_id()).collect();
        mb.damping_mut().fill(0.0);
        for (k, dof) in dofs.iter().enumerate().skip(usize::from(free_root)) {
            mb.armature_mut()[*dof] = convert::to_real(model.joints()[k].actuator.armature());
        }
        for c in model.couplings() {
            mb.add_dof_coupling(closure::dof_coupling(model, c, &links));
        }
        for l in model.loops() {
            let data = closure::loop_joint(l, &coms[l.body_a], &coms[l.body_b]);
            world.insert_impulse_joint(handles[l.body_a], handles[l.body_b], data);
        }
        let constrained = model.has_constraints();
        if constrained {
            closure::configure_solver(&mut world.integration_parameters);
        }
        let mut robot = Self {
            world,
            model: model.clone(),
            multibody,
            world_body: root,
            bodies,
            links,
            dofs,
            free_root,
            constrained,
            qd_before_step: DVector::zeros(nv),
            coms: coms[1..].to_vec(),
            floors,
            tau: DVector::zeros(nv),
            forces_applied: false,
            options,
            time: 0.0,
        };
        robot.set_state(&lagrange::configuration::neutral(model), &DVector::zeros(nv))?;
        Ok(robot)
    }

    /// The model this robot was built from.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The stepping parameters.
    pub fn options(&self) -> RapierOptions {
        self.options
    }

    /// The principal moments that were raised to rapier's floor
    /// ([`crate::PRINCIPAL_MOMENT_FLOOR`]), one entry per body concerned.
    pub fn inertia_floors(&self) -> &[InertiaFloor] {
        &self.floors
    }

    /// \[s\] simulated time since the last [`Self::set_state`].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The rapier world (bodies, multibody joints, parameters).
    pub fn world(&self) -> &PhysicsWorld {
        &self.world
    }

    /// The rapier world, for adding what the twin leaves out: colliders on the links
    /// (see [`Self::rigid_body`]; give them zero density, or rapier adds their mass to
    /// the link's), other bodies, parameters. Changing the robot's own bodies or joints
    /// breaks the correspondence with the model.
    pub fn world_mut(&mut self) -> &mut PhysicsWorld {
        &mut self.world
    }

    /// The rigid body of body `i` (1 ≤ i ≤ number of joints), whose frame sits at the body's centre of
    /// mass with the body frame's axes.
    ///
    /// # Panics
    /// When `i` is 0 or larger than the number of joints.
    pub fn rigid_body(&self, i: usize) -> RigidBodyHandle {
        self.bodies[i - 1]
    }

    /// The rapier multibody.
    pub fn multibody(&self) -> &Multibody {
        &self.world.multibody_joints[self.multibody]
    }

    /// The fixed rigid body of the world (body 0) at the origin, which carries what is
    /// welded to the world.
    pub fn world_body(&self) -> RigidBodyHandle {
        self.world_body
    }

    /// \[m\] body `i`'s centre of mass in its body frame: the offset of its rigid
    /// body's frame (1 ≤ i ≤ number of joints).
    ///
    /// # Panics
    /// When `i` is 0 or larger than the number of joints.
    pub fn center_of_mass(&self, i: usize) -> Vector3<f64> {
        self.coms[i - 1]
    }

    fn check_size(&self, what: &'static str, v: &DVector<f64>, expected: usize) -> Result<(), RapierError> {
        if v.len() == expected { Ok(()) } else { Err(RapierError::Size { what, got: v.len(), expected }) }
    }

    /// Puts the robot at `q` [rad or m; a free-flyer's as `[x y z qx qy qz qw]`, `nq`
    /// entries] moving at `qd` [rad/s or m/s; a free-flyer's `[v ω]` in base axes, `nv`
    /// entries], updates the link poses and resets the time to 0.
    pub fn set_state(&mut self, q: &DVector<f64>, qd: &DVector<f64>) -> Result<(), RapierError> {
        self.check_size("q", q, self.model.nq())?;
        self.check_size("qd", qd, self.model.nv())?;
        let root_velocity = if self.free_root {
            let x_world_base = free_root::base_pose(&q.as_slice()[..7]);
            let com = self.coms[0];
            let x_world_rigid = x_world_base * Transform::from_translation(com);
            self.world.bodies[self.bodies[0]].set_position(convert::to_pose(&x_world_rigid), true);
            let (v, w) = (qd.fixed_rows::<3>(0).into_owned(), qd.fixed_rows::<3>(3).into_owned());
            Some(free_root::to_rapier_velocity(&x_world_base, &com, &v, &w))
        } else {
            None
        };
        let mb = self.world.multibody_joints.get_multibody_mut(self.multibody).expect("built");
        let scalar = usize::from(self.free_root);
        for (k, &link) in self.links.iter().enumerate().skip(scalar) {
            let link = mb.link_mut(link).expect("built");
            // A fresh joint has coordinate 0; the displacement makes it exactly f32(q).
            link.joint = MultibodyJoint::new(link.joint.data, false);
            link.joint.apply_displacement(&[convert::to_real(q[self.model.idx_q(k)])]);
        }
        let mut velocities = mb.generalized_velocity_mut();
        for (k, &dof) in self.dofs.iter().enumerate().skip(scalar) {
            velocities[dof] = convert::to_real(qd[self.model.idx_v(k)]);
        }
        if let Some((linvel, angvel)) = root_velocity {
            for (r, x) in linvel.iter().chain(angvel.iter()).enumerate() {
                velocities[r] = convert::to_real(*x);
            }
        }
        // A free root takes its pose from its rigid body.
        mb.forward_kinematics(&self.world.bodies, self.free_root);
        mb.update_rigid_bodies(&mut self.world.bodies, true);
        self.qd_before_step = self.qd();
        self.time = 0.0;
        Ok(())
    }

    /// Sets the generalized forces [N m or N, `nv` entries; a free-flyer's: force \[N\]
    /// then moment [N m] about the base frame's origin, base axes], applied at every
    /// step until changed.
    pub fn set_torques(&mut self, tau: &DVector<f64>) -> Result<(), RapierError> {
        self.check_size("tau", tau, self.model.nv())?;
        self.tau.copy_from(tau);
        Ok(())
    }

    /// Advances one rapier step of `dt` (its substeps included).
    pub fn step(&mut self) -> Result<(), RapierError> {
        self.apply_torques();
        self.qd_before_step = self.qd();
        self.world.step();
        self.time += self.options.dt;
        let (q, qd) = (self.q(), self.qd());
        for (k, joint) in self.model.joints().iter().enumerate() {
            let positions = q.rows(self.model.idx_q(k), joint.kind.nq());
            let velocities = qd.rows(self.model.idx_v(k), joint.kind.nv());
            for (what, values) in [("position", positions), ("velocity", velocities)] {
                if let Some(value) = values.iter().find(|x| !x.is_finite()) {
                    return Err(RapierError::NotFinite {
                        robot: self.model.name().to_string(),
                        joint: joint.name.clone(),
                        what,
                        value: *value,
                        time: self.time,
                    });
                }
            }
        }
        Ok(())
    }

    /// Replaces every body's applied force and torque by the equal and opposite pairs
    /// of the joint torques (and the wrench of a free-flyer's entries), at the current
    /// pose.
    fn apply_torques(&mut self) {
        let any = self.tau.iter().any(|t| *t != 0.0);
        if !any && !self.forces_applied {
            return;
        }
        let poses: Vec<Transform> = (1..=self.model.n_joints()).map(|i| self.rigid_body_pose(i)).collect();
        let bodies = &mut self.world.bodies;
        for h in &self.bodies {
            bodies[*h].reset_forces(false);
            bodies[*h].reset_torques(false);
        }
        self.forces_applied = any;
        for (k, joint) in self.model.joints().iter().enumerate() {
            let iv = self.model.idx_v(k);
            let child = &poses[k];
            if joint.kind == JointKind::FreeFlyer {
                // Force and moment about the base frame's origin, in base axes.
                let rotation = child.rotation;
                let force = rotation * self.tau.fixed_rows::<3>(iv);
                let origin = child.transform_point(&-self.coms[k]);
                bodies[self.bodies[k]].add_force_at_point(
                    convert::to_vector(&force),
                    convert::to_vector(&origin),
                    false,
                );
                bodies[self.bodies[k]]
                    .add_torque(convert::to_vector(&(rotation * self.tau.fixed_rows::<3>(iv + 3))), false);
                continue;
            }
            let tau = self.tau[iv];
            if tau == 0.0 {
                continue;
            }
            let axis = child.rotation * joint.axis.into_inner() * tau;
            let parent = self.model.parent(k + 1);
            match joint.kind {
                JointKind::Revolute | JointKind::Continuous => {
                    bodies[self.bodies[k]].add_torque(convert::to_vector(&axis), false);
                    if parent > 0 {
                        bodies[self.bodies[parent - 1]].add_torque(convert::to_vector(&-axis), false);
                    }
                }
                JointKind::Prismatic | JointKind::Spherical | JointKind::FreeFlyer => {
                    // Spherical joints are refused by `RapierRobot::new`, free-flyers
                    // handled above.
                    bodies[self.bodies[k]].add_force(convert::to_vector(&axis), false);
                    if parent > 0 {
                        // The reaction acts through the same point, the child's centre of mass.
                        bodies[self.bodies[parent - 1]].add_force_at_point(
                            convert::to_vector(&-axis),
                            convert::to_vector(&child.translation),
                            false,
                        );
                    }
                }
            }
        }
    }

    /// The base pose `x_world_base` and its velocity `(v, ω)` in base axes of a free
    /// root, as rapier has them.
    fn root_state(&self) -> (Transform, (Vector3<f64>, Vector3<f64>)) {
        let x_world_base = self.link_pose(1);
        let v = convert::from_generalized(self.multibody().generalized_velocity());
        let (linvel, angvel) = (v.fixed_rows::<3>(0).into_owned(), v.fixed_rows::<3>(3).into_owned());
        let velocity = free_root::from_rapier_velocity(&x_world_base, &self.coms[0], &linvel, &angvel);
        (x_world_base, velocity)
    }

    /// Rapier's configuration, `nq` entries in the model's layout: joint coordinates
    /// [rad or m] and, for a free root, the base's `[x y z qx qy qz qw]` (`qw ≥ 0`).
    pub fn q(&self) -> DVector<f64> {
        let mb = self.multibody();
        let mut q = DVector::zeros(self.model.nq());
        for (k, (&l, j)) in self.links.iter().zip(self.model.joints()).enumerate() {
            let iq = self.model.idx_q(k);
            if j.kind == JointKind::FreeFlyer {
                q.rows_mut(iq, 7).copy_from_slice(&free_root::coordinates(&self.link_pose(1)));
            } else {
                let coords = mb.link(l).expect("built").joint().coords();
                q[iq] = convert::from_real(coords[joint::coordinate_index(j.kind)]);
            }
        }
        q
    }

    /// Rapier's generalized velocities, `nv` entries in the model's layout: [rad/s or
    /// m/s] and, for a free root, the base's `[v ω]` in base axes.
    pub fn qd(&self) -> DVector<f64> {
        let v = convert::from_generalized(self.multibody().generalized_velocity());
        let mut qd = self.scalar_entries(&v);
        if self.free_root {
            let (_, (lin, ang)) = self.root_state();
            qd.fixed_rows_mut::<3>(0).copy_from(&lin);
            qd.fixed_rows_mut::<3>(3).copy_from(&ang);
        }
        qd
    }

    /// [rad/s² or m/s²] rapier's `generalized_acceleration` in the model's layout: the
    /// acceleration its last substep integrated, evaluated at the state that substep
    /// started from (with one substep per step: the state before the last
    /// [`Self::step`]). Rapier computes it semi-implicitly: its mass matrix carries
    /// `dt` times the derivative of the gyroscopic and Coriolis forces, which vanishes
    /// at rest. A free root's `[v̇ ω̇]` (base axes) is converted from rapier's world-frame
    /// accelerations of the base's centre of mass with the current pose and velocity
    /// (the state after the step: exact at rest, O(dt) otherwise).
    pub fn generalized_acceleration(&self) -> DVector<f64> {
        let a = convert::from_generalized(self.multibody().generalized_acceleration());
        let mut qdd = self.scalar_entries(&a);
        if self.free_root {
            let (x_world_base, (v, w)) = self.root_state();
            let (lin, ang) = (a.fixed_rows::<3>(0).into_owned(), a.fixed_rows::<3>(3).into_owned());
            let (v_dot, w_dot) =
                free_root::from_rapier_acceleration(&x_world_base, &self.coms[0], (&v, &w), &lin, &ang);
            qdd.fixed_rows_mut::<3>(0).copy_from(&v_dot);
            qdd.fixed_rows_mut::<3>(3).copy_from(&w_dot);
        }
        qdd
    }

    /// [rad/s² or m/s²] (q̇ after the last [`Self::step`] − q̇ before it) / dt: the
    /// acceleration rapier integrated over the step, its loop closures (impulse joints)
    /// and couplings included, which [`Self::generalized_acceleration`] (the tree's,
    /// computed before rapier's velocity solver) leaves out. Zero right after [`Self::set_state`].
    pub fn velocity_change_rate(&self) -> DVector<f64> {
        (self.qd() - &self.qd_before_step) / self.options.dt
    }

    /// Whether the model has loop closures or joint couplings, closed on rapier's side
    /// by impulse joints and multibody DoF couplings (see the crate's docs).
    pub fn has_constraints(&self) -> bool {
        self.constrained
    }

    /// The scalar joints' entries of rapier's generalized vector `x` in the model's
    /// velocity layout (a free root's six left at zero).
    fn scalar_entries(&self, x: &DVector<f64>) -> DVector<f64> {
        let mut out = DVector::zeros(self.model.nv());
        for (k, &dof) in self.dofs.iter().enumerate().skip(usize::from(self.free_root)) {
            out[self.model.idx_v(k)] = x[dof];
        }
        out
    }

    /// The pose `x_world_body` of body `i`'s frame (the model's body frame, not
    /// rapier's centre-of-mass frame) as rapier has it (1 ≤ i ≤ number of joints).
    ///
    /// # Panics
    /// When `i` is 0 or larger than the number of joints.
    pub fn link_pose(&self, i: usize) -> Transform {
        self.rigid_body_pose(i) * Transform::from_translation(-self.coms[i - 1])
    }

    /// Body `i`'s velocity as rapier's multibody has it (its body Jacobian times the
    /// generalized velocities; the rigid body's own `linvel` lags by a substep):
    /// \[m/s\] of its centre of mass and \[rad/s\], world axes (1 ≤ i ≤ number of joints).
    ///
    /// # Panics
    /// When `i` is 0 or larger than the number of joints.
    pub fn body_velocity(&self, i: usize) -> (Vector3<f64>, Vector3<f64>) {
        let mb = self.multibody();
        let twist = mb.body_jacobian(self.links[i - 1]) * mb.generalized_velocity();
        let twist = twist.map(convert::from_real);
        (Vector3::new(twist[0], twist[1], twist[2]), Vector3::new(twist[3], twist[4], twist[5]))
    }

    /// The pose of body `i`'s rigid body (at its centre of mass) in the world.
    fn rigid_body_pose(&self, i: usize) -> Transform {
        let link = self.multibody().link(self.links[i - 1]).expect("built");
        convert::from_pose(link.local_to_world())
    }
}
