//! The world: robots stepped by Lagrange, free bodies by rapier, coupled by contacts.

use lagrange::Transform;
use lagrange::contact::ExternalBody;
use lagrange::simulate::{SimState, Simulator};
use nalgebra::{Matrix3, Rotation3, Vector3};
use parry3d::shape::SharedShape;
use rapier3d::dynamics::RigidBodyHandle;
use rapier3d::pipeline::PhysicsWorld;

use super::{FreeBody, WorldError, WorldRobot};
use crate::contact::{FreeShape, Ground, RobotDetector, WorldShape};
use crate::convert::{from_matrix, from_pose, from_real, from_vector, to_real, to_vector};

/// Robots and rapier rigid bodies stepped together ([module docs](super)).
pub struct World {
    physics: PhysicsWorld,
    robots: Vec<WorldRobot>,
    /// Dynamic bodies, in the order of [`World::add_body`] (their `ExternalBody` index).
    bodies: Vec<BodyRecord>,
    /// The bodies as the robots' contact solve sees them (reused every step).
    external: Vec<ExternalBody>,
    ground: Option<Ground>,
    /// The rapier body of the ground.
    ground_body: Option<RigidBodyHandle>,
    statics: Vec<WorldShape>,
    /// \[m/s²\] gravity, world frame.
    gravity: Vector3<f64>,
    /// \[s\]
    dt: f64,
    /// \[s\] simulated time.
    time: f64,
}

/// A dynamic body: its rapier handle, shape and mass properties (`f64`, from parry).
struct BodyRecord {
    handle: RigidBodyHandle,
    shape: SharedShape,
    surface: lagrange_cad::Surface,
    /// \[kg\]
    mass: f64,
    /// [kg m²] inertia about the centre of mass, body axes.
    inertia: Matrix3<f64>,
    /// \[m\] centre of mass, body frame.
    com: Vector3<f64>,
    /// The velocities predicted to the end of the step: \[m/s\] of the centre of mass,
    /// \[rad/s\].
    predicted: (Vector3<f64>, Vector3<f64>),
    /// Pose of the body's frame at the end of the step without contacts (where the
    /// robots' detectors see it).
    x_world_end: Transform,
}

impl World {
    /// An empty world stepping by `dt` \[s\] under `gravity` \[m/s², world frame\], with
    /// rapier's default solver settings (4 substeps).
    pub fn new(dt: f64, gravity: Vector3<f64>) -> Result<Self, WorldError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(WorldError::BadStep { dt });
        }
        let mut physics = PhysicsWorld::new();
        physics.gravity = to_vector(&gravity);
        physics.integration_parameters.dt = to_real(dt);
        Ok(Self {
            physics,
            robots: Vec::new(),
            bodies: Vec::new(),
            external: Vec::new(),
            ground: None,
            ground_body: None,
            statics: Vec::new(),
            gravity,
            dt,
            time: 0.0,
        })
    }

    /// Sets the ground plane z = `ground.height` (a fixed rapier half-space, and every
    /// robot's ground), replacing any earlier one. Errors: a surface or height out of
    /// range.
    pub fn set_ground(&mut self, ground: Ground) -> Result<(), WorldError> {
        for robot in &mut self.robots {
            robot.detector.set_ground(Some(ground))?;
        }
        if let Some(old) = self.ground_body.take() {
            self.physics.remove_body(old);
        }
        let x_world_ground = Transform::from_translation(Vector3::new(0.0, 0.0, ground.height));
        let halfspace = SharedShape::halfspace(parry3d::math::Vector::Z);
        self.ground_body = Some(self.insert_fixed(halfspace, &x_world_ground, ground.surface));
        self.ground = Some(ground);
        Ok(())
    }

    /// Adds a static shape (a fixed rapier collider, and a static shape of every robot)
    /// and returns its index. Errors as [`RobotDetector::add_static`].
    pub fn add_static(&mut self, shape: WorldShape) -> Result<usize, WorldError> {
        for robot in &mut self.robots {
            robot.detector.add_static(shape.clone())?;
        }
        self.insert_fixed(shape.shape.clone(), &shape.x_world_shape, shape.surface);
        self.statics.push(shape);
        Ok(self.statics.len() - 1)
    }

    /// A fixed rapier body with `shape` as its collider, at `x_world_shape`.
    fn insert_fixed(
        &mut self,
        shape: SharedShape,
        x_world_shape: &Transform,
        surface: lagrange_cad::Surface,
    ) -> RigidBodyHandle {
        crate::fixed_body::insert_fixed(&mut self.physics, shape, x_world_shape, surface)
    }

    /// Adds a dynamic body and returns its index (the one its contacts name,
    /// `Touches::External(index)`). Errors: a density that is not positive and finite,
    /// a shape or surface a robot's detector refuses.
    pub fn add_body(&mut self, body: FreeBody) -> Result<usize, WorldError> {
        if !(body.density.is_finite() && body.density > 0.0) {
            return Err(WorldError::BadDensity { density: body.density });
        }
        let index = self.bodies.len();
        let free = FreeShape {
            body: index,
            shape: body.shape.clone(),
            x_world_shape: body.x_world_body,
            surface: body.surface,
        };
        for robot in &mut self.robots {
            robot.detector.add_free(free.clone())?;
        }
        let properties = body.shape.mass_properties(to_real(body.density));
        let handle = body.insert_into(&mut self.physics);
        let inertia = from_matrix(&properties.reconstruct_inertia_matrix());
        self.bodies.push(BodyRecord {
            handle,
            shape: body.shape,
            surface: body.surface,
            mass: from_real(properties.mass()),
            inertia,
            com: from_vector(properties.local_com),
            predicted: (Vector3::zeros(), Vector3::zeros()),
            x_world_end: body.x_world_body,
        });
        self.external.push(ExternalBody {
            mass: from_real(properties.mass()),
            inertia,
            center_of_mass: Vector3::zeros(),
            linear_velocity: Vector3::zeros(),
            angular_velocity: Vector3::zeros(),
        });
        Ok(index)
    }

    /// Adds a robot: its simulator, its state and its detector, which is given the
    /// world's ground, static shapes and bodies. Returns its index. Errors: a
    /// simulator whose step or gravity differ from the world's; a shape the detector
    /// cannot pair with the world's.
    pub fn add_robot(
        &mut self,
        simulator: Simulator,
        state: SimState,
        mut detector: RobotDetector,
    ) -> Result<usize, WorldError> {
        let robot = simulator.model().name().to_string();
        if simulator.dt() != self.dt {
            return Err(WorldError::StepMismatch { robot, robot_dt: simulator.dt(), world_dt: self.dt });
        }
        let gravity = simulator.model().gravity();
        if (gravity - self.gravity).norm() > 1e-12 * self.gravity.norm().max(1.0) {
            return Err(WorldError::GravityMismatch { robot, gravity: gravity.into(), world: self.gravity.into() });
        }
        self.attach(&mut detector)?;
        self.robots.push(WorldRobot { simulator, state, detector });
        Ok(self.robots.len() - 1)
    }

    /// Gives `detector` the world's ground, static shapes and bodies (at their current
    /// poses), as [`World::add_robot`] does for its robots: for a robot stepped outside
    /// the world ([`World::begin_step`]). Call [`RobotDetector::clear_world`] first on a
    /// detector that has seen a world. Errors: a shape the detector cannot pair with the
    /// world's.
    pub fn attach(&self, detector: &mut RobotDetector) -> Result<(), WorldError> {
        detector.set_ground(self.ground)?;
        for shape in &self.statics {
            detector.add_static(shape.clone())?;
        }
        for (index, body) in self.bodies.iter().enumerate() {
            let x_world_shape = from_pose(self.physics.bodies[body.handle].position());
            detector.add_free(FreeShape {
                body: index,
                shape: body.shape.clone(),
                x_world_shape,
                surface: body.surface,
            })?;
        }
        Ok(())
    }

    /// Steps every robot with its contacts, then rapier ([module docs](super)).
    /// Errors: a robot's simulator refused the step (its state is left where the
    /// error found it; the bodies have not moved).
    pub fn step(&mut self) -> Result<(), WorldError> {
        self.begin_step();
        for robot in &mut self.robots {
            place_free_shapes(&self.bodies, &mut robot.detector);
            robot.simulator.step_with_contacts(&mut robot.state, &mut robot.detector, &mut self.external)?;
        }
        self.end_step();
        Ok(())
    }

    /// The first part of [`World::step`] (step 1 of the [module docs](super)), for
    /// robots stepped outside the world (a game engine's components): predicts each
    /// body to the end of the step. Then, for each such robot, in turn:
    /// [`World::place_free_shapes`] on its detector (given the world by
    /// [`World::attach`]) and
    /// [`Simulator::step_with_contacts`](lagrange::simulate::Simulator::step_with_contacts)
    /// with [`World::external_bodies_mut`]; then [`World::end_step`]. The world's own
    /// robots are stepped by [`World::step`] only.
    pub fn begin_step(&mut self) {
        let dt = self.dt;
        for (k, body) in self.bodies.iter_mut().enumerate() {
            let rigid = &self.physics.bodies[body.handle];
            let x_world_body = from_pose(rigid.position());
            let (v, w) = (from_vector(rigid.linvel()) + self.gravity * dt, from_vector(rigid.angvel()));
            body.predicted = (v, w);
            // The core detects at the robot's poses after its smooth step: the body is
            // placed where it would be then without contact (its centre of mass moved
            // by v dt, turned by ω dt about it).
            let rotation = Rotation3::new(w * dt).into_inner() * x_world_body.rotation;
            let com = x_world_body.transform_point(&body.com) + v * dt;
            body.x_world_end = Transform::new(rotation, com - rotation * body.com);
            self.external[k] = ExternalBody {
                mass: body.mass,
                inertia: rotation * body.inertia * rotation.transpose(),
                center_of_mass: com,
                linear_velocity: v,
                angular_velocity: w,
            };
        }
    }

    /// Moves the free shapes of `detector` (given the world by [`World::attach`]) to
    /// where the bodies are predicted at the end of the step ([`World::begin_step`]).
    pub fn place_free_shapes(&self, detector: &mut RobotDetector) {
        place_free_shapes(&self.bodies, detector);
    }

    /// The bodies as a robot's contact solve sees them, between [`World::begin_step`]
    /// and [`World::end_step`]: the slice to give
    /// [`Simulator::step_with_contacts`](lagrange::simulate::Simulator::step_with_contacts)
    /// (body `k` at index `k`), whose velocities the robots' impulses change.
    pub fn external_bodies_mut(&mut self) -> &mut [ExternalBody] {
        &mut self.external
    }

    /// The last part of [`World::step`] (steps 3 and 4 of the [module docs](super)):
    /// gives each body the velocity change the robots made, steps rapier and the clock.
    pub fn end_step(&mut self) {
        for (body, external) in self.bodies.iter().zip(&self.external) {
            let change = (external.linear_velocity - body.predicted.0, external.angular_velocity - body.predicted.1);
            if change.0 == Vector3::zeros() && change.1 == Vector3::zeros() {
                continue;
            }
            let rigid = &mut self.physics.bodies[body.handle];
            let linvel = from_vector(rigid.linvel()) + change.0;
            let angvel = from_vector(rigid.angvel()) + change.1;
            rigid.set_linvel(to_vector(&linvel), true);
            rigid.set_angvel(to_vector(&angvel), true);
        }
        self.physics.step();
        self.time += self.dt;
    }

    /// \[s\] the world's step.
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// \[s\] simulated time.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The robots, in the order they were added.
    pub fn robots(&self) -> &[WorldRobot] {
        &self.robots
    }

    /// Robot `r`, to change its commands or state between steps.
    pub fn robot_mut(&mut self, r: usize) -> Option<&mut WorldRobot> {
        self.robots.get_mut(r)
    }

    /// The number of dynamic bodies.
    pub fn n_bodies(&self) -> usize {
        self.bodies.len()
    }

    /// Pose of body `k`'s frame in the world (rapier's `f32`, widened), if it exists.
    pub fn body_pose(&self, k: usize) -> Option<Transform> {
        self.bodies.get(k).map(|b| from_pose(self.physics.bodies[b.handle].position()))
    }

    /// Body `k`'s velocities, world frame: \[m/s\] of its centre of mass and \[rad/s\].
    pub fn body_velocity(&self, k: usize) -> Option<(Vector3<f64>, Vector3<f64>)> {
        self.bodies.get(k).map(|b| {
            let rigid = &self.physics.bodies[b.handle];
            (from_vector(rigid.linvel()), from_vector(rigid.angvel()))
        })
    }

    /// \[kg\] body `k`'s mass (parry's, from its shape and density).
    pub fn body_mass(&self, k: usize) -> Option<f64> {
        self.bodies.get(k).map(|b| b.mass)
    }
}

/// Moves each free shape `k` of `detector` to body `k`'s predicted pose.
fn place_free_shapes(bodies: &[BodyRecord], detector: &mut RobotDetector) {
    for (k, body) in bodies.iter().enumerate() {
        if let Some(shape) = detector.free_shape_mut(k) {
            shape.x_world_shape = body.x_world_end;
        }
    }
}
