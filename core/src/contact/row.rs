//! One contact, the free bodies a robot can touch, and the solver's settings.

use nalgebra::{Matrix3, Vector3};

/// What the robot body of a [`Contact`] touches.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Touches {
    /// Something that does not move: the ground, a static world shape.
    Static,
    /// Another body of the same robot (self-collision), by body index.
    Robot(usize),
    /// A free rigid body, by index in the slice of [`ExternalBody`] given to the step.
    External(usize),
}

/// A contact between body `body` of the robot and what it [`Touches`].
///
/// World frame throughout. The normal points from the other side into the robot body:
/// the direction in which a contact force pushes the robot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contact {
    /// The robot's body (`1..model.n_bodies()`).
    pub body: usize,
    /// The other side.
    pub touches: Touches,
    /// \[m\] the contact point, world frame (halfway between the two surfaces).
    pub point: Vector3<f64>,
    /// Unit normal, world frame, from the other side into the robot body.
    pub normal: Vector3<f64>,
    /// \[m\] signed distance between the surfaces along the normal (negative: they
    /// interpenetrate by that much).
    pub distance: f64,
    /// Coulomb friction coefficient μ (dimensionless, ≥ 0).
    pub friction: f64,
    /// Restitution coefficient e in [0, 1]: the normal velocity after an impact is
    /// −e times the one before.
    pub restitution: f64,
}

/// A free rigid body the robot can touch (a rapier body), as the contact solver sees
/// it: its mass properties and velocity, world frame. The solver changes the velocity
/// by the impulses of its contacts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExternalBody {
    /// \[kg\] mass; `f64::INFINITY` for a body that cannot be pushed (kinematic).
    pub mass: f64,
    /// [kg m²] inertia tensor about the centre of mass, world axes.
    pub inertia: Matrix3<f64>,
    /// \[m\] centre of mass, world frame.
    pub center_of_mass: Vector3<f64>,
    /// \[m/s\] velocity of the centre of mass.
    pub linear_velocity: Vector3<f64>,
    /// \[rad/s\] angular velocity.
    pub angular_velocity: Vector3<f64>,
}

impl ExternalBody {
    /// \[m/s\] velocity of the body's point `p` [m, world].
    pub fn point_velocity(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.linear_velocity + self.angular_velocity.cross(&(p - self.center_of_mass))
    }

    /// Applies the impulse `impulse` [N s, world] at `p` [m, world].
    pub fn apply_impulse(&mut self, impulse: &Vector3<f64>, p: &Vector3<f64>) {
        if !self.mass.is_finite() {
            return;
        }
        self.linear_velocity += impulse / self.mass;
        let moment = (p - self.center_of_mass).cross(impulse);
        self.angular_velocity += self.inverse_inertia() * moment;
    }

    /// [1/(kg m²)] the inverse inertia, world axes (zero for an immovable body or a
    /// singular tensor's missing directions are left rigid).
    pub fn inverse_inertia(&self) -> Matrix3<f64> {
        if !self.mass.is_finite() {
            return Matrix3::zeros();
        }
        self.inertia.try_inverse().unwrap_or_else(Matrix3::zeros)
    }
}

/// How contacts are solved, with documented defaults ([`ContactSettings::default`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactSettings {
    /// \[m\] contacts are sought this far apart (parry3d's prediction distance): a
    /// contact closing faster than `margin / dt` can be missed. Default 5 mm.
    pub margin: f64,
    /// \[m\] penetration left alone, so resting contacts do not chatter. Default 0.1 mm.
    pub slop: f64,
    /// Fraction of the penetration beyond `slop` removed per step by moving positions
    /// only (velocities untouched, so no energy is added). Default 0.2.
    pub correction: f64,
    /// [m/s] the solve stops when no contact's velocity changes by more than this in an
    /// iteration. Default 1e-13.
    pub tolerance: f64,
    /// Largest number of projected Gauss–Seidel sweeps. Default 500.
    pub max_iterations: usize,
    /// [m/s] impacts slower than this are plastic whatever the restitution, so resting
    /// contacts do not bounce. Default 0.05 m/s.
    pub restitution_threshold: f64,
}

impl Default for ContactSettings {
    fn default() -> Self {
        Self {
            margin: 5e-3,
            slop: 1e-4,
            correction: 0.2,
            tolerance: 1e-13,
            max_iterations: 500,
            restitution_threshold: 0.05,
        }
    }
}
