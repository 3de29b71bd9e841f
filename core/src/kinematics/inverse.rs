//! Numerical inverse kinematics of any frame: Levenberg–Marquardt with Sugihara's
//! damping λ = E + λ₀ (T. Sugihara, "Solvability-unconcerned inverse kinematics by
//! the Levenberg–Marquardt method", IEEE T-RO 27(5), 2011; the Toolbox's `ikine_LM`
//! with `method="sugihara"`), the joints clamped into their limits after every step,
//! from a given start and then from seeded random starts within the limits.
//!
//! The error of a frame at pose `x` from the target `x*` (both in the world) is
//! e = [p* − p; log(R* Rᵀ)] (metres over radians, world axes, the rows of
//! [`crate::frame_jacobian`]), E = ½ eᵀe; the step solves (JᵀJ + λI) Δq = Jᵀe.

use std::f64::consts::PI;

use nalgebra::{DMatrix, DVector, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::rotation_log::rotation_log;
use crate::algorithms::{Expressed, frame_jacobian, frame_placement};
use crate::data::Data;
use crate::model::{FrameKind, Model};
use crate::spatial::Transform;

/// Which part of the pose is asked for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum IkMode {
    /// Position and orientation of the frame.
    #[default]
    Pose,
    /// The position of the frame's origin only (its orientation is free).
    Position,
}

/// Settings of [`inverse_kinematics`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkOptions {
    /// Pose or position only.
    pub mode: IkMode,
    /// [m and rad] a solution's largest position error and orientation error.
    pub tolerance: f64,
    /// Levenberg–Marquardt iterations per start.
    pub max_iterations: usize,
    /// Number of starts: the given configuration, then random ones within the limits.
    pub starts: usize,
    /// Seed of the random starts (ChaCha8): the same seed gives the same solutions.
    pub seed: u64,
}

impl Default for IkOptions {
    /// Full pose, 1e-12 m and rad, 200 iterations from each of 32 starts, seed 0.
    fn default() -> Self {
        Self { mode: IkMode::Pose, tolerance: 1e-12, max_iterations: 200, starts: 32, seed: 0 }
    }
}

/// A configuration reaching the target.
#[derive(Clone, Debug, PartialEq)]
pub struct IkSolution {
    /// [rad or m] the joint positions, within the limits.
    pub q: DVector<f64>,
    /// \[m\] distance of the frame's origin from the target.
    pub position_error: f64,
    /// \[rad\] angle of the rotation from the frame to the target (0 in position mode).
    pub orientation_error: f64,
    /// Which start reached it (0: the configuration given).
    pub start: usize,
}

/// Why inverse kinematics failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum IkError {
    /// No start reached the target within the tolerance and the limits.
    #[error(
        "frame `{frame}` cannot reach the target within its joint limits: after {starts} starts the closest \
         configuration leaves {position_error:.6} m of position error and {orientation_error:.6} rad of orientation error"
    )]
    Unreachable {
        /// The frame's name.
        frame: String,
        /// How many starts were tried.
        starts: usize,
        /// \[m\] the smallest remaining position error found.
        position_error: f64,
        /// \[rad\] the orientation error of that closest configuration.
        orientation_error: f64,
        /// [rad or m] the closest configuration found.
        closest: DVector<f64>,
    },
    /// A joint with more than one coordinate (spherical, free-flyer).
    #[error("inverse kinematics moves joints with one coordinate; joint `{joint}` is a {kind} joint")]
    UnsupportedJoint {
        /// The joint's name.
        joint: String,
        /// Its kind.
        kind: &'static str,
    },
}

/// The frame the Toolbox calls the end effector: the last link frame carried by the
/// last body (for a DH model the frame of its last row, for a URDF the last link
/// merged into the last body, e.g. the UR5's `tool0`).
pub fn default_frame(model: &Model) -> usize {
    let last_body = model.n_bodies() - 1;
    let frames = model.frames();
    (0..frames.len())
        .rev()
        .find(|&f| frames[f].body == last_body && frames[f].kind == FrameKind::Link)
        .unwrap_or(frames.len() - 1)
}

/// The error of pose `actual` from `target` (both in one frame, e.g. the world): the
/// position error `p* − p` \[m\] and the rotation vector of `R* Rᵀ` \[rad\], both in
/// that frame's axes.
pub fn pose_error(target: &Transform, actual: &Transform) -> (Vector3<f64>, Vector3<f64>) {
    (target.translation - actual.translation, rotation_log(&(target.rotation * actual.rotation.transpose())))
}

/// Whether `q` is within every joint's limits (`lower < upper`; others are unlimited),
/// to `slack` [rad or m].
pub fn within_limits(model: &Model, q: &DVector<f64>, slack: f64) -> bool {
    model.joints().iter().enumerate().all(|(k, joint)| match joint.limits {
        Some(l) if l.lower < l.upper => q[k] >= l.lower - slack && q[k] <= l.upper + slack,
        _ => true,
    })
}

/// The configuration reaching pose `target` (world) with frame `frame`, from `q_start`
/// and then from `options.starts − 1` random starts within the limits; the first
/// start that converges wins. Joint limits (`lower < upper`, enforced or not) are
/// always kept.
pub fn inverse_kinematics(
    model: &Model,
    data: &mut Data,
    frame: usize,
    target: &Transform,
    q_start: &DVector<f64>,
    options: &IkOptions,
) -> Result<IkSolution, IkError> {
    let mut solver = Solver::new(model, frame, target, options)?;
    let mut found = None;
    solver.run(data, q_start, |solution| {
        found = Some(solution);
        false
    });
    found.ok_or_else(|| solver.unreachable())
}

/// Every distinct configuration (no two within `1e-6` rad or m in every joint) found
/// from the starts of [`inverse_kinematics`], in the order found; an error when none
/// converged.
pub fn inverse_kinematics_all(
    model: &Model,
    data: &mut Data,
    frame: usize,
    target: &Transform,
    q_start: &DVector<f64>,
    options: &IkOptions,
) -> Result<Vec<IkSolution>, IkError> {
    let mut solver = Solver::new(model, frame, target, options)?;
    let mut found: Vec<IkSolution> = Vec::new();
    solver.run(data, q_start, |solution| {
        if !found.iter().any(|f| (&f.q - &solution.q).amax() < 1e-6) {
            found.push(solution);
        }
        true
    });
    if found.is_empty() { Err(solver.unreachable()) } else { Ok(found) }
}

/// One inverse-kinematics problem and the closest configuration seen so far.
struct Solver<'a> {
    model: &'a Model,
    frame: usize,
    target: &'a Transform,
    options: &'a IkOptions,
    /// Per joint the interval q is kept in.
    bounds: Vec<(f64, f64)>,
    /// (E, q, position error, orientation error) of the best configuration seen.
    closest: (f64, DVector<f64>, f64, f64),
}

impl<'a> Solver<'a> {
    fn new(model: &'a Model, frame: usize, target: &'a Transform, options: &'a IkOptions) -> Result<Self, IkError> {
        if let Some(joint) = model.joints().iter().find(|j| !j.kind.is_scalar()) {
            return Err(IkError::UnsupportedJoint { joint: joint.name.clone(), kind: joint.kind.name() });
        }
        let bounds = model
            .joints()
            .iter()
            .map(|j| match j.limits {
                Some(l) if l.lower < l.upper => (l.lower, l.upper),
                _ => (f64::NEG_INFINITY, f64::INFINITY),
            })
            .collect();
        let closest = (f64::INFINITY, DVector::zeros(model.nv()), f64::INFINITY, f64::INFINITY);
        Ok(Self { model, frame, target, options, bounds, closest })
    }

    /// Runs every start; `accept` gets each converged solution and returns whether to go on.
    fn run(&mut self, data: &mut Data, q_start: &DVector<f64>, mut accept: impl FnMut(IkSolution) -> bool) {
        let mut rng = ChaCha8Rng::seed_from_u64(self.options.seed);
        for start in 0..self.options.starts.max(1) {
            let q0 = if start == 0 { q_start.clone() } else { self.random_start(&mut rng) };
            if let Some(q) = self.descend(data, q0) {
                let (position_error, orientation_error) = self.errors(data, &q);
                if !accept(IkSolution { q, position_error, orientation_error, start }) {
                    return;
                }
            }
        }
    }

    /// A configuration drawn uniformly within the limits (unlimited joints: [−π, π]).
    fn random_start(&self, rng: &mut ChaCha8Rng) -> DVector<f64> {
        DVector::from_iterator(
            self.bounds.len(),
            self.bounds.iter().map(|&(lo, hi)| {
                if lo.is_finite() && hi.is_finite() { rng.random_range(lo..=hi) } else { rng.random_range(-PI..=PI) }
            }),
        )
    }

    fn clamp(&self, q: &mut DVector<f64>) {
        for (v, &(lo, hi)) in q.iter_mut().zip(&self.bounds) {
            *v = v.clamp(lo, hi);
        }
    }

    /// The error vector at `q` (6 rows, or 3 in position mode); fills `data`'s poses.
    fn error(&self, data: &mut Data, q: &DVector<f64>) -> DVector<f64> {
        crate::forward_kinematics(self.model, data, q);
        let (dp, dr) = pose_error(self.target, &frame_placement(self.model, data, self.frame));
        match self.options.mode {
            IkMode::Pose => DVector::from_iterator(6, dp.iter().chain(dr.iter()).copied()),
            IkMode::Position => DVector::from_column_slice(dp.as_slice()),
        }
    }

    /// (position error \[m\], orientation error \[rad\]) at `q`.
    fn errors(&self, data: &mut Data, q: &DVector<f64>) -> (f64, f64) {
        let e = self.error(data, q);
        let orientation = if e.len() == 6 { e.fixed_rows::<3>(3).norm() } else { 0.0 };
        (e.fixed_rows::<3>(0).norm(), orientation)
    }

    /// Levenberg–Marquardt from `q`: the converged configuration, or `None` when the
    /// iterations run out or no step lowers E (a minimum short of the target, or a
    /// limit in the way).
    fn descend(&mut self, data: &mut Data, mut q: DVector<f64>) -> Option<DVector<f64>> {
        /// λ₀ of Sugihara's damping: keeps JᵀJ + λI invertible at singularities and for
        /// redundant arms, small enough for quadratic convergence.
        const LAMBDA_FLOOR: f64 = 1e-12;
        /// Extra damping past which no step lowers E.
        const LAMBDA_GIVE_UP: f64 = 1e8;
        self.clamp(&mut q);
        let rows = if self.options.mode == IkMode::Pose { 6 } else { 3 };
        let mut e = self.error(data, &q);
        let mut energy = 0.5 * e.norm_squared();
        // Grows while steps are rejected (clamped by a limit, or too long).
        let mut extra = 0.0;
        for _ in 0..self.options.max_iterations {
            self.remember(energy, &q, &e);
            if self.converged(&e) {
                return Some(q);
            }
            frame_jacobian(self.model, data, &q, self.frame, Expressed::World);
            let j: DMatrix<f64> = data.jacobian.rows(0, rows).into_owned();
            let mut normal = j.tr_mul(&j);
            for d in 0..normal.nrows() {
                normal[(d, d)] += energy + LAMBDA_FLOOR + extra;
            }
            let mut q_next = &q + normal.cholesky()?.solve(&j.tr_mul(&e));
            self.clamp(&mut q_next);
            let e_next = self.error(data, &q_next);
            let energy_next = 0.5 * e_next.norm_squared();
            if energy_next < energy {
                (q, e, energy, extra) = (q_next, e_next, energy_next, 0.0);
            } else {
                extra = (extra * 10.0).max(energy.max(LAMBDA_FLOOR));
                if extra > LAMBDA_GIVE_UP {
                    return None;
                }
            }
        }
        self.remember(energy, &q, &e);
        self.converged(&e).then_some(q)
    }

    fn converged(&self, e: &DVector<f64>) -> bool {
        let tolerance = self.options.tolerance;
        e.fixed_rows::<3>(0).norm() < tolerance && (e.len() == 3 || e.fixed_rows::<3>(3).norm() < tolerance)
    }

    fn remember(&mut self, energy: f64, q: &DVector<f64>, e: &DVector<f64>) {
        if energy < self.closest.0 {
            let orientation = if e.len() == 6 { e.fixed_rows::<3>(3).norm() } else { 0.0 };
            self.closest = (energy, q.clone(), e.fixed_rows::<3>(0).norm(), orientation);
        }
    }

    fn unreachable(&self) -> IkError {
        let (_, closest, position_error, orientation_error) = self.closest.clone();
        IkError::Unreachable {
            frame: self.model.frames()[self.frame].name.clone(),
            starts: self.options.starts.max(1),
            position_error,
            orientation_error,
            closest,
        }
    }
}
