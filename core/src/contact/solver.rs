//! The contact solve: projected Gauss–Seidel on the Delassus operator with Coulomb
//! cones, at velocity level, then a position-only correction of the penetration.
//!
//! Why projected Gauss–Seidel: it needs no factorisation of the Delassus matrix (which
//! is singular as soon as a box rests on four corners), it handles the free bodies'
//! blocks exactly as the robot's, and iterated to a 1e-13 m/s tolerance it reaches the
//! hard Coulomb solution a sticking or sliding test can tell apart (a relaxed or soft
//! model cannot). Each contact in turn: its normal impulse reaches the normal-velocity
//! target (never pulling), then its tangential impulse steps against the sliding
//! velocity, projected on the friction disk (|tangential| ≤ μ × normal).

use nalgebra::{DMatrix, DVector, Matrix3, Vector3};

use super::{Contact, ContactSettings, ExternalBody, Touches};
use crate::data::Data;
use crate::model::Model;

/// How a held joint's row bounds its impulse.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Hold {
    /// Against its lower stop: the impulse may only push q̇ up.
    Lower,
    /// Against its upper stop: the impulse may only push q̇ down.
    Upper,
    /// Sticking or locked: any impulse holds q̇ at zero.
    Both,
}

/// A contact with what the solve gave it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactImpulse {
    /// The contact as detected.
    pub contact: Contact,
    /// [N s] impulse on the robot body over the step, world frame (the other side
    /// receives its opposite).
    pub impulse: Vector3<f64>,
    /// \[N\] the mean contact force over the step: `impulse / dt`.
    pub force: Vector3<f64>,
}

/// How many contacts per moving body the buffers are sized for at construction (a box
/// on a plane touches by 4 corners, 8 within the margin): steps with at most that many
/// allocate nothing.
pub(crate) const RESERVED_CONTACTS_PER_BODY: usize = 8;

/// The solver's buffers, sized for the robot and for [`RESERVED_CONTACTS_PER_BODY`]
/// contacts per moving body at construction; a step with more contacts grows them to
/// that number (once: the capacity is kept), so steps allocate nothing.
#[derive(Clone, Debug)]
pub(crate) struct ContactSolver {
    nv: usize,
    /// Per contact: the 3 × nv Jacobian of the relative velocity in the contact frame
    /// (rows normal, tangent 1, tangent 2), row-major.
    jacobian: Vec<f64>,
    /// Per contact: D⁻¹ Jᵀ, nv × 3, column-major (the robot's velocity change per unit
    /// impulse of each row).
    response: Vec<f64>,
    /// Per contact: contact frame (columns normal, tangent 1, tangent 2).
    frames: Vec<Matrix3<f64>>,
    /// Per contact: its 3 × 3 Delassus block (velocity change per unit impulse).
    blocks: Vec<Matrix3<f64>>,
    /// Per contact: the accumulated impulse in the contact frame.
    lambda: Vec<Vector3<f64>>,
    /// Per contact: the normal velocity it must reach (≥), from restitution and gaps.
    target: Vec<f64>,
    /// The contacts of the last solve, with their impulses.
    pub(crate) results: Vec<ContactImpulse>,
    /// The solve before: its impulses start this one where contacts persist.
    previous: Vec<ContactImpulse>,
    factor: DMatrix<f64>,
    column: DVector<f64>,
    /// \[m/s\] a robot velocity change (the position correction's).
    pub(crate) pseudo_velocity: DVector<f64>,
    /// The held joints' rows: velocity index and bounds.
    holds: Vec<(usize, Hold)>,
    /// Per held joint: column of D⁻¹ (nv entries), its diagonal entry, its impulse.
    hold_response: Vec<f64>,
    hold_diagonal: Vec<f64>,
    hold_lambda: Vec<f64>,
}

impl ContactSolver {
    /// Buffers for `model`.
    pub(crate) fn new(model: &Model) -> Self {
        let nv = model.nv();
        let m = reserved_contacts(model);
        Self {
            nv,
            jacobian: Vec::with_capacity(3 * nv * m),
            response: Vec::with_capacity(3 * nv * m),
            frames: Vec::with_capacity(m),
            blocks: Vec::with_capacity(m),
            lambda: Vec::with_capacity(m),
            target: Vec::with_capacity(m),
            results: Vec::with_capacity(m),
            previous: Vec::with_capacity(m),
            factor: DMatrix::zeros(nv, nv),
            column: DVector::zeros(nv),
            pseudo_velocity: DVector::zeros(nv),
            // At most one held row per velocity coordinate.
            holds: Vec::with_capacity(nv),
            hold_response: Vec::with_capacity(nv * nv),
            hold_diagonal: Vec::with_capacity(nv),
            hold_lambda: Vec::with_capacity(nv),
        }
    }

    /// The contacts of the last solve with their impulses and forces.
    pub(crate) fn results(&self) -> &[ContactImpulse] {
        &self.results
    }

    /// Keeps the last solve's results for warm starting and empties them (no
    /// allocation: the two buffers are swapped).
    pub(crate) fn begin(&mut self) {
        std::mem::swap(&mut self.results, &mut self.previous);
        self.results.clear();
    }

    /// Applies, as a first guess, the impulse each contact had in the previous solve
    /// when it persists (same bodies, point within 2 mm, normal within 8°), projected
    /// on its friction disk: resting contacts then converge in a few sweeps instead of
    /// hundreds. Call after the targets are set (they read the velocities before any
    /// impulse).
    pub(crate) fn warm_start(&mut self, contacts: &[Contact], qd: &mut DVector<f64>, bodies: &mut [ExternalBody]) {
        for (c, contact) in contacts.iter().enumerate() {
            let Some(previous) = self.previous.iter().find(|p| {
                p.contact.body == contact.body
                    && p.contact.touches == contact.touches
                    && (p.contact.point - contact.point).norm() < 2e-3
                    && p.contact.normal.dot(&contact.normal) > 0.99
            }) else {
                continue;
            };
            let local = self.frames[c].tr_mul(&previous.impulse);
            let normal = local.x.max(0.0);
            let tangent = nalgebra::Vector2::new(local.y, local.z);
            let limit = contact.friction * normal;
            let tangent = if tangent.norm() > limit { tangent * (limit / tangent.norm()) } else { tangent };
            let guess = Vector3::new(normal, tangent.x, tangent.y);
            if guess != Vector3::zeros() {
                self.step_impulse(c, contact, &guess, qd, bodies);
            }
        }
    }

    /// Prepares `contacts` at the configuration whose poses and mass matrix are in
    /// `data` (after [`crate::crba`]): contact frames, Jacobians, the robot's responses
    /// and the Delassus blocks, and the rows of the held joints `holds`. `bodies` are
    /// the free bodies contacts may touch.
    pub(crate) fn prepare(
        &mut self,
        model: &Model,
        data: &mut Data,
        contacts: &[Contact],
        holds: &[(usize, Hold)],
        bodies: &[ExternalBody],
    ) {
        let (m, nv) = (contacts.len(), self.nv);
        self.jacobian.resize(3 * nv * m, 0.0);
        self.response.resize(3 * nv * m, 0.0);
        self.frames.resize(m, Matrix3::identity());
        self.blocks.resize(m, Matrix3::identity());
        self.lambda.clear();
        self.lambda.resize(m, Vector3::zeros());
        self.target.resize(m, 0.0);
        self.results.clear();
        self.factor.copy_from(&data.mass_matrix);
        let factor = std::mem::take(&mut self.factor);
        let cholesky = nalgebra::Cholesky::new(factor);
        for (c, contact) in contacts.iter().enumerate() {
            let frame = contact_frame(&contact.normal);
            self.frames[c] = frame;
            // Relative velocity of the robot's point with respect to the other side.
            let rows = &mut self.jacobian[3 * nv * c..3 * nv * (c + 1)];
            rows.fill(0.0);
            for (body, sign) in [(contact.body, 1.0), (other_robot_body(contact), -1.0)] {
                if body == 0 {
                    continue;
                }
                crate::point_jacobian(model, data, body, &contact.point);
                for k in 0..nv {
                    let linear: Vector3<f64> = data.jacobian.fixed_view::<3, 1>(0, k).into_owned();
                    let local = frame.tr_mul(&linear) * sign;
                    for r in 0..3 {
                        rows[r * nv + k] += local[r];
                    }
                }
            }
            for r in 0..3 {
                for k in 0..nv {
                    self.column[k] = rows[r * nv + k];
                }
                match &cholesky {
                    Some(ch) => ch.solve_mut(&mut self.column),
                    None => self.column.fill(f64::NAN),
                }
                self.response[3 * nv * c + r * nv..3 * nv * c + (r + 1) * nv].copy_from_slice(self.column.as_slice());
            }
        }
        self.holds.clear();
        self.holds.extend_from_slice(holds);
        self.hold_response.resize(nv * holds.len(), 0.0);
        self.hold_diagonal.resize(holds.len(), 0.0);
        self.hold_lambda.clear();
        self.hold_lambda.resize(holds.len(), 0.0);
        for (h, &(v, _)) in holds.iter().enumerate() {
            self.column.fill(0.0);
            self.column[v] = 1.0;
            match &cholesky {
                Some(ch) => ch.solve_mut(&mut self.column),
                None => self.column.fill(f64::NAN),
            }
            self.hold_diagonal[h] = self.column[v];
            self.hold_response[nv * h..nv * (h + 1)].copy_from_slice(self.column.as_slice());
        }
        self.factor = cholesky.map_or_else(|| DMatrix::zeros(nv, nv), |ch| ch.unpack());
        for (c, contact) in contacts.iter().enumerate() {
            let mut block = Matrix3::zeros();
            for r in 0..3 {
                for s in 0..3 {
                    block[(r, s)] = self.row(c, r).iter().zip(self.response_column(c, s)).map(|(a, b)| a * b).sum();
                }
            }
            if let Touches::External(e) = contact.touches {
                block += self.frames[c].transpose() * body_block(&bodies[e], &contact.point) * self.frames[c];
            }
            self.blocks[c] = block;
        }
    }

    /// Solves the velocity-level problem: each contact's normal velocity reaches at
    /// least its target (`targets`, [m/s]), within its friction cone, by impulses that
    /// change `qd` and the bodies' velocities. Returns the number of sweeps.
    pub(crate) fn solve_velocities(
        &mut self,
        contacts: &[Contact],
        qd: &mut DVector<f64>,
        bodies: &mut [ExternalBody],
        settings: &ContactSettings,
        friction: bool,
    ) -> usize {
        for sweep in 1..=settings.max_iterations {
            let mut largest = 0.0_f64;
            for (c, contact) in contacts.iter().enumerate() {
                let start = self.relative_velocity(c, contact, qd, bodies);
                let w = self.blocks[c];
                // Normal: reach the target, never pull.
                let old = self.lambda[c];
                let normal =
                    if w[(0, 0)] > 0.0 { (old.x + (self.target[c] - start.x) / w[(0, 0)]).max(0.0) } else { 0.0 };
                self.step_impulse(c, contact, &Vector3::new(normal - old.x, 0.0, 0.0), qd, bodies);
                // Tangents: stop sliding within the friction disk μ λ_n.
                let mu = if friction { contact.friction } else { 0.0 };
                let u = self.relative_velocity(c, contact, qd, bodies);
                // An isotropic step (the block's largest eigenvalue): its fixed point on the
                // disk's rim has the friction opposite the sliding velocity (maximal
                // dissipation), which the full 2 × 2 block's metric would tilt.
                let (a, b, d) = (w[(1, 1)], w[(1, 2)], w[(2, 2)]);
                let w_t = 0.5 * (a + d) + (0.25 * (a - d).powi(2) + b * b).sqrt();
                let tangent = nalgebra::Vector2::new(self.lambda[c].y, self.lambda[c].z);
                let wanted = if w_t > 0.0 { tangent - nalgebra::Vector2::new(u.y, u.z) / w_t } else { tangent };
                let limit = mu * normal;
                let norm = wanted.norm();
                let projected = if norm > limit { wanted * (limit / norm) } else { wanted };
                let delta = projected - tangent;
                self.step_impulse(c, contact, &Vector3::new(0.0, delta.x, delta.y), qd, bodies);
                largest = largest.max((self.relative_velocity(c, contact, qd, bodies) - start).amax());
            }
            largest = largest.max(self.sweep_holds(qd));
            if largest < settings.tolerance {
                return sweep;
            }
        }
        settings.max_iterations
    }

    /// One Gauss–Seidel pass over the held joints' rows; the largest velocity change.
    fn sweep_holds(&mut self, qd: &mut DVector<f64>) -> f64 {
        let nv = self.nv;
        let mut largest = 0.0_f64;
        for (h, &(v, hold)) in self.holds.iter().enumerate() {
            let w = self.hold_diagonal[h];
            // A singular mass matrix leaves NaN here; such a row cannot be held.
            if w.is_nan() || w <= 0.0 {
                continue;
            }
            let old = self.hold_lambda[h];
            let wanted = old - qd[v] / w;
            let new = match hold {
                Hold::Lower => wanted.max(0.0),
                Hold::Upper => wanted.min(0.0),
                Hold::Both => wanted,
            };
            let delta = new - old;
            self.hold_lambda[h] = new;
            for (x, r) in qd.iter_mut().zip(&self.hold_response[nv * h..nv * (h + 1)]) {
                *x += r * delta;
            }
            largest = largest.max((delta * w).abs());
        }
        largest
    }

    /// Sets exactly to zero the velocity of every held joint the solve holds (two-sided,
    /// or one-sided with an impulse), as the sticking logic of the next step expects.
    pub(crate) fn zero_held(&self, qd: &mut DVector<f64>) {
        for (h, &(v, hold)) in self.holds.iter().enumerate() {
            if hold == Hold::Both || self.hold_lambda[h] != 0.0 {
                qd[v] = 0.0;
            }
        }
    }

    /// Adds `delta` (contact frame) to contact `c`'s impulse and applies it.
    fn step_impulse(
        &mut self,
        c: usize,
        contact: &Contact,
        delta: &Vector3<f64>,
        qd: &mut DVector<f64>,
        bodies: &mut [ExternalBody],
    ) {
        self.lambda[c] += delta;
        self.apply(c, contact, delta, qd, bodies);
    }

    /// The accumulated impulse of contact `c` in world axes [N s].
    pub(crate) fn world_impulse(&self, c: usize) -> Vector3<f64> {
        self.frames[c] * self.lambda[c]
    }

    /// Sets contact `c`'s normal-velocity target [m/s].
    pub(crate) fn set_target(&mut self, c: usize, target: f64) {
        self.target[c] = target;
    }

    /// Forgets the accumulated impulses (before a second solve on the same contacts).
    pub(crate) fn reset_impulses(&mut self) {
        self.lambda.iter_mut().for_each(|l| *l = Vector3::zeros());
        self.hold_lambda.iter_mut().for_each(|l| *l = 0.0);
    }

    /// [m/s] relative velocity of contact `c` in its frame (normal, tangents).
    pub(crate) fn relative_velocity(
        &self,
        c: usize,
        contact: &Contact,
        qd: &DVector<f64>,
        bodies: &[ExternalBody],
    ) -> Vector3<f64> {
        let mut u = Vector3::from_fn(|r, _| self.row(c, r).iter().zip(qd.iter()).map(|(a, b)| a * b).sum());
        if let Touches::External(e) = contact.touches {
            u -= self.frames[c].tr_mul(&bodies[e].point_velocity(&contact.point));
        }
        u
    }

    fn apply(
        &self,
        c: usize,
        contact: &Contact,
        delta: &Vector3<f64>,
        qd: &mut DVector<f64>,
        bodies: &mut [ExternalBody],
    ) {
        for s in 0..3 {
            if delta[s] != 0.0 {
                for (v, r) in qd.iter_mut().zip(self.response_column(c, s)) {
                    *v += r * delta[s];
                }
            }
        }
        if let Touches::External(e) = contact.touches {
            bodies[e].apply_impulse(&-(self.frames[c] * delta), &contact.point);
        }
    }

    fn row(&self, c: usize, r: usize) -> &[f64] {
        let start = 3 * self.nv * c + r * self.nv;
        &self.jacobian[start..start + self.nv]
    }

    fn response_column(&self, c: usize, s: usize) -> &[f64] {
        let start = 3 * self.nv * c + s * self.nv;
        &self.response[start..start + self.nv]
    }
}

/// The number of contacts the buffers of `model`'s contact solve are sized for.
pub(crate) fn reserved_contacts(model: &Model) -> usize {
    RESERVED_CONTACTS_PER_BODY * (model.n_bodies() - 1).max(1)
}

/// The robot body on the other side of a self-contact (0 when there is none).
fn other_robot_body(contact: &Contact) -> usize {
    match contact.touches {
        Touches::Robot(b) => b,
        _ => 0,
    }
}

/// [m/(N s)] a free body's point-velocity change per unit impulse at `p`, world axes:
/// `I/m − [r]× I⁻¹ [r]×`.
fn body_block(body: &ExternalBody, p: &Vector3<f64>) -> Matrix3<f64> {
    if !body.mass.is_finite() {
        return Matrix3::zeros();
    }
    let r = crate::spatial::skew(&(p - body.center_of_mass));
    Matrix3::identity() / body.mass - r * body.inverse_inertia() * r
}

/// A right-handed frame whose first column is the unit normal `n`.
fn contact_frame(n: &Vector3<f64>) -> Matrix3<f64> {
    let helper = if n.x.abs() < 0.6 { Vector3::x() } else { Vector3::y() };
    let t1 = n.cross(&helper).normalize();
    let t2 = n.cross(&t1);
    Matrix3::from_columns(&[*n, t1, t2])
}
