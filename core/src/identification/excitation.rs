//! An exciting trajectory for identification: a Fourier series within the joints'
//! position (and velocity) limits whose stacked base regressor has a small condition
//! number (Swevers et al. 1997; Gautier and Khalil 1992).
//!
//! Any coefficients are made feasible by scaling each joint's series (offset at the
//! middle of its range) to use `range_fraction` of its half range and of its velocity
//! limit, whichever binds; a deterministic (1+1) evolution strategy then searches the
//! coefficients for the smallest condition number of the base regressor stacked over
//! the samples of one period.

use nalgebra::{DMatrix, DVector};

use super::base::BaseParameters;
use super::fourier::FourierTrajectory;
use super::parameters::StandardParameters;
use super::regressor::regressor;
use super::sampling::{Kronecker, position_range};
use crate::data::Data;
use crate::model::Model;

/// How to search for an excitation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExcitationOptions {
    /// \[s\] period of the series.
    pub period: f64,
    /// Harmonics per joint.
    pub harmonics: usize,
    /// Samples per period at which the condition number (and the limits) are evaluated.
    pub samples: usize,
    /// Evaluations of the condition number the search may spend.
    pub evaluations: usize,
    /// The share (0, 1] of each joint's half range and velocity limit the motion may use.
    pub range_fraction: f64,
}

impl Default for ExcitationOptions {
    fn default() -> Self {
        Self { period: 10.0, harmonics: 5, samples: 200, evaluations: 200, range_fraction: 0.9 }
    }
}

/// The trajectory found and its condition number.
#[derive(Clone, Debug)]
pub struct Excitation {
    /// The series, within the limits.
    pub trajectory: FourierTrajectory,
    /// cond of the base regressor stacked over `samples` times of one period.
    pub condition_number: f64,
}

/// Searches an exciting trajectory for `model`'s base parameters `base` of `parameters`.
/// Deterministic. Only joints with one degree of freedom (the caller checks).
pub fn excite(
    model: &Model,
    parameters: &StandardParameters,
    base: &BaseParameters,
    options: &ExcitationOptions,
) -> Excitation {
    let (n, h) = (model.nv(), options.harmonics.max(1));
    let dim = 2 * n * h;
    let mut sequence = Kronecker::new(dim, 7);
    let mut data = Data::new(model);
    let mut evaluate = |x: &[f64]| {
        let trajectory = feasible(model, x, options);
        let condition = condition_number(model, &mut data, parameters, base, &trajectory, options.samples);
        (condition, trajectory)
    };
    // Start from the best of a few spread points, then mutate with a step adapted by
    // the 1/5 success rule.
    let starts = (options.evaluations / 5).clamp(1, 20);
    let mut best_x = vec![0.0; dim];
    let mut best = (f64::INFINITY, None);
    for _ in 0..starts {
        let x: Vec<f64> = sequence.next_point().iter().map(|u| 2.0 * u - 1.0).collect();
        let (c, t) = evaluate(&x);
        if c < best.0 || best.1.is_none() {
            best = (c, Some(t));
            best_x = x;
        }
    }
    let mut step = 0.3;
    for _ in starts..options.evaluations {
        let u = sequence.next_point();
        // A symmetric perturbation, heavier on a few coordinates.
        let x: Vec<f64> = best_x.iter().zip(u).map(|(x, u)| x + step * (2.0 * u - 1.0).powi(3) * 3.0).collect();
        let (c, t) = evaluate(&x);
        if c < best.0 {
            best = (c, Some(t));
            best_x = x;
            step *= 1.5;
        } else {
            step *= 0.9;
        }
        step = step.clamp(1e-3, 2.0);
    }
    let trajectory = best.1.unwrap_or_else(|| feasible(model, &best_x, options));
    Excitation { trajectory, condition_number: best.0 }
}

/// The series of coefficients `x` (a, then b, joint-major), offset at each joint's
/// mid-range and scaled into its limits.
pub fn feasible(model: &Model, x: &[f64], options: &ExcitationOptions) -> FourierTrajectory {
    let (n, h) = (model.nv(), options.harmonics.max(1));
    let a = DMatrix::from_fn(n, h, |j, l| x[j * h + l] / (l + 1) as f64);
    let b = DMatrix::from_fn(n, h, |j, l| x[n * h + j * h + l] / (l + 1) as f64);
    let offset = DVector::from_iterator(
        n,
        (0..n).map(|j| {
            let (lo, hi) = position_range(model, j);
            0.5 * (lo + hi)
        }),
    );
    let mut trajectory = FourierTrajectory { base_frequency: std::f64::consts::TAU / options.period, offset, a, b };
    // Check on a grid four times finer than the objective's, so the motion between
    // its samples stays inside too.
    let grid = 4 * options.samples.max(8);
    for j in 0..n {
        let (lo, hi) = position_range(model, j);
        let (dq, dv) = trajectory.extent(j, grid);
        let mut scale = options.range_fraction * 0.5 * (hi - lo) / dq.max(f64::MIN_POSITIVE);
        if let Some(v) = model.dof_joint(j).velocity_limit.filter(|v| *v > 0.0 && v.is_finite()) {
            scale = scale.min(options.range_fraction * v / dv.max(f64::MIN_POSITIVE));
        }
        if !scale.is_finite() {
            scale = 0.0;
        }
        trajectory.a.row_mut(j).scale_mut(scale);
        trajectory.b.row_mut(j).scale_mut(scale);
    }
    trajectory
}

/// cond of the base regressor stacked over `samples` times of one period of `trajectory`.
pub fn condition_number(
    model: &Model,
    data: &mut Data,
    parameters: &StandardParameters,
    base: &BaseParameters,
    trajectory: &FourierTrajectory,
    samples: usize,
) -> f64 {
    let nv = model.nv();
    let mut w = DMatrix::zeros(samples * nv, base.rank());
    let mut y = DMatrix::zeros(nv, parameters.len());
    for s in 0..samples {
        let (q, qd, qdd) = trajectory.sample(trajectory.period() * s as f64 / samples as f64);
        regressor(model, data, parameters, &q, &qd, &qdd, &mut y);
        w.rows_mut(s * nv, nv).copy_from(&base.reduce(&y));
    }
    let sv = w.svd(false, false).singular_values;
    let c = sv.max() / sv.min();
    if c.is_finite() { c } else { f64::INFINITY }
}
