//! The rapier twin of a Lagrange model: one multibody, stepped by rapier's pipeline.

use lagrange::{JointKind, Model, Transform};
use nalgebra::{DVector, Vector3};
use rapier3d::dynamics::{Multibody, MultibodyIndex, MultibodyJoint, RigidBodyBuilder, RigidBodyHandle};
use rapier3d::pipeline::PhysicsWorld;

use crate::error::RapierError;
use crate::mass::{InertiaFloor, mass_properties};
use crate::options::RapierOptions;
use crate::{convert, joint};

/// A [`Model`] built a second time from rapier3d multibody joints.
///
/// - **Bodies**: one dynamic rigid body per moving body `1..=nv`, its frame at the
///   body's centre of mass with the body frame's axes, its mass and principal moments
///   set as mass properties (the principal axes as the mass properties' frame); no
///   colliders. The world (body 0) is a fixed rigid body at the origin, the root of the
///   multibody; what is welded to it plays no part in the dynamics.
/// - **Joints**: revolute (and continuous) and prismatic multibody joints with the
///   model's axes and placements; rapier's coordinate of joint `k` is `q[k]` exactly
///   (same zero and sign: the anchor frames' x axis is the joint axis) and its generalized velocity is
///   `qd[k]`. Rapier's default joint damping (0.1 on angular DoFs) is set to zero, no
///   limits, no motors, no friction; each joint's armature `r² I_m` is passed as
///   rapier's per-DoF armature.
/// - **Torques**: joint `k`'s torque τ is applied as an equal and opposite pair on
///   the two bodies it joins, so that its only generalized force is τ on `q[k]`: a
///   torque ±τ·axis for a revolute joint, a force ±τ·axis through the child's centre of
///   mass for a prismatic one. Rapier keeps body forces in world axes for a whole step
///   (all its substeps); they are recomputed from the pose at each step's start.
/// - **Gravity** is the model's.
pub struct RapierRobot {
    world: PhysicsWorld,
    model: Model,
    multibody: MultibodyIndex,
    /// Rigid body of each moving body, index `k` for body `k + 1`.
    bodies: Vec<RigidBodyHandle>,
    /// Multibody link index of each moving body.
    links: Vec<usize>,
    /// Rapier DoF (assembly id) of each joint.
    dofs: Vec<usize>,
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
        let nv = model.nv();
        if nv == 0 {
            return Err(RapierError::NoJoints { robot: model.name().to_string() });
        }
        if let Some(joint) = model.joints().iter().find(|j| !j.kind.is_scalar()) {
            let (robot, joint, kind) = (model.name().to_string(), joint.name.clone(), joint.kind.name());
            return Err(RapierError::NotScalar { robot, joint, kind });
        }
        let mut world = PhysicsWorld::new();
        world.gravity = convert::to_vector(&model.gravity());
        world.integration_parameters.dt = convert::to_real(options.dt);
        world.integration_parameters.num_solver_iterations = options.substeps;
        let root = world.insert_body(RigidBodyBuilder::fixed());
        // Placements of the body frames at q = 0, world first.
        let mut x_world_body = vec![Transform::identity(); nv + 1];
        let mut handles = vec![root];
        let mut coms = vec![Vector3::zeros()];
        let mut floors = Vec::new();
        for i in 1..=nv {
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
            let data = joint::multibody_joint(joint, &coms[parent], &com);
            world
                .insert_multibody_joint(handles[parent], body, data)
                .ok_or_else(|| RapierError::JointRefused { joint: joint.name.clone() })?;
            handles.push(body);
            coms.push(com);
        }
        let bodies = handles[1..].to_vec();
        let link_ids: Vec<_> =
            bodies.iter().map(|h| world.multibody_joints.rigid_body_link(*h).copied().expect("inserted")).collect();
        let multibody = link_ids[0].multibody;
        let links: Vec<usize> = link_ids.iter().map(|l| l.id).collect();
        let mb = world.multibody_joints.get_multibody_mut(multibody).expect("inserted");
        // Fixes the root (drops its free DoFs) so that the assembly ids are final.
        mb.forward_kinematics(&world.bodies, true);
        let dofs: Vec<usize> = links.iter().map(|l| mb.link(*l).expect("link").assembly_id()).collect();
        mb.damping_mut().fill(0.0);
        for (k, dof) in dofs.iter().enumerate() {
            mb.armature_mut()[*dof] = convert::to_real(model.joints()[k].actuator.armature());
        }
        let mut robot = Self {
            world,
            model: model.clone(),
            multibody,
            bodies,
            links,
            dofs,
            coms: coms[1..].to_vec(),
            floors,
            tau: DVector::zeros(nv),
            forces_applied: false,
            options,
            time: 0.0,
        };
        robot.set_state(&DVector::zeros(nv), &DVector::zeros(nv))?;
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

    /// The rigid body of body `i` (1 ≤ i ≤ nv), whose frame sits at the body's centre of
    /// mass with the body frame's axes.
    ///
    /// # Panics
    /// When `i` is 0 or larger than `nv`.
    pub fn rigid_body(&self, i: usize) -> RigidBodyHandle {
        self.bodies[i - 1]
    }

    /// The rapier multibody.
    pub fn multibody(&self) -> &Multibody {
        &self.world.multibody_joints[self.multibody]
    }

    fn check_size(&self, what: &'static str, v: &DVector<f64>) -> Result<(), RapierError> {
        let expected = self.model.nv();
        if v.len() == expected { Ok(()) } else { Err(RapierError::Size { what, got: v.len(), expected }) }
    }

    /// Puts the robot at `q` [rad or m] moving at `qd` [rad/s or m/s] (model joint
    /// order), updates the link poses and resets the time to 0.
    pub fn set_state(&mut self, q: &DVector<f64>, qd: &DVector<f64>) -> Result<(), RapierError> {
        self.check_size("q", q)?;
        self.check_size("qd", qd)?;
        let mb = self.world.multibody_joints.get_multibody_mut(self.multibody).expect("built");
        for (k, &link) in self.links.iter().enumerate() {
            let link = mb.link_mut(link).expect("built");
            // A fresh joint has coordinate 0; the displacement makes it exactly f32(q).
            link.joint = MultibodyJoint::new(link.joint.data, false);
            link.joint.apply_displacement(&[convert::to_real(q[k])]);
        }
        let mut velocities = mb.generalized_velocity_mut();
        for (k, &dof) in self.dofs.iter().enumerate() {
            velocities[dof] = convert::to_real(qd[k]);
        }
        mb.forward_kinematics(&self.world.bodies, false);
        mb.update_rigid_bodies(&mut self.world.bodies, true);
        self.time = 0.0;
        Ok(())
    }

    /// Sets the joint torques [N m or N, model joint order], applied at every step
    /// until changed.
    pub fn set_torques(&mut self, tau: &DVector<f64>) -> Result<(), RapierError> {
        self.check_size("tau", tau)?;
        self.tau.copy_from(tau);
        Ok(())
    }

    /// Advances one rapier step of `dt` (its substeps included).
    pub fn step(&mut self) -> Result<(), RapierError> {
        self.apply_torques();
        self.world.step();
        self.time += self.options.dt;
        let mb = &self.world.multibody_joints[self.multibody];
        let velocities = mb.generalized_velocity();
        for (k, joint) in self.model.joints().iter().enumerate() {
            let coords = mb.link(self.links[k]).expect("built").joint().coords();
            let position = coords[joint::coordinate_index(joint.kind)];
            for (what, value) in [("position", position), ("velocity", velocities[self.dofs[k]])] {
                if !value.is_finite() {
                    return Err(RapierError::NotFinite {
                        robot: self.model.name().to_string(),
                        joint: joint.name.clone(),
                        what,
                        value: convert::from_real(value),
                        time: self.time,
                    });
                }
            }
        }
        Ok(())
    }

    /// Replaces every body's applied force and torque by the equal and opposite pairs
    /// of the joint torques, at the current pose.
    fn apply_torques(&mut self) {
        let any = self.tau.iter().any(|t| *t != 0.0);
        if !any && !self.forces_applied {
            return;
        }
        let poses: Vec<Transform> = (1..=self.model.nv()).map(|i| self.rigid_body_pose(i)).collect();
        let bodies = &mut self.world.bodies;
        for h in &self.bodies {
            bodies[*h].reset_forces(false);
            bodies[*h].reset_torques(false);
        }
        self.forces_applied = any;
        for (k, joint) in self.model.joints().iter().enumerate() {
            let tau = self.tau[k];
            if tau == 0.0 {
                continue;
            }
            let child = &poses[k];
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
                    // Spherical and free-flyer joints are refused by `RapierRobot::new`.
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

    /// [rad or m] rapier's joint coordinates, model joint order.
    pub fn q(&self) -> DVector<f64> {
        let mb = self.multibody();
        DVector::from_iterator(
            self.links.len(),
            self.links.iter().zip(self.model.joints()).map(|(&l, j)| {
                let coords = mb.link(l).expect("built").joint().coords();
                convert::from_real(coords[joint::coordinate_index(j.kind)])
            }),
        )
    }

    /// [rad/s or m/s] rapier's generalized velocities, model joint order.
    pub fn qd(&self) -> DVector<f64> {
        let v = convert::from_generalized(self.multibody().generalized_velocity());
        DVector::from_iterator(self.dofs.len(), self.dofs.iter().map(|&d| v[d]))
    }

    /// [rad/s² or m/s²] rapier's `generalized_acceleration`, model joint order: the
    /// acceleration its last substep integrated, evaluated at the state that substep
    /// started from (with one substep per step: the state before the last
    /// [`Self::step`]). Rapier computes it semi-implicitly: its mass matrix carries
    /// `dt` times the derivative of the gyroscopic and Coriolis forces, which vanishes
    /// at rest.
    pub fn generalized_acceleration(&self) -> DVector<f64> {
        let a = convert::from_generalized(self.multibody().generalized_acceleration());
        DVector::from_iterator(self.dofs.len(), self.dofs.iter().map(|&d| a[d]))
    }

    /// The pose `x_world_body` of body `i`'s frame (1 ≤ i ≤ nv; the model's body frame,
    /// not rapier's centre-of-mass frame) as rapier has it.
    ///
    /// # Panics
    /// When `i` is 0 or larger than `nv`.
    pub fn link_pose(&self, i: usize) -> Transform {
        self.rigid_body_pose(i) * Transform::from_translation(-self.coms[i - 1])
    }

    /// The pose of body `i`'s rigid body (at its centre of mass) in the world.
    fn rigid_body_pose(&self, i: usize) -> Transform {
        let link = self.multibody().link(self.links[i - 1]).expect("built");
        convert::from_pose(link.local_to_world())
    }
}
