//! Base parameters: the identifiable combinations of the standard parameters
//! (Gautier 1990, "Numerical calculation of the base inertial parameters of robots").
//!
//! The regressor W stacked over many states has rank r < p: some parameters never
//! act (the first link's mass about a fixed axis) and others act only in fixed
//! combinations. A QR with column pivoting of W, whose columns are scaled to unit
//! length, keeps each column (in parameter order) whose component orthogonal to the
//! kept ones is longer than the rank tolerance and defers the others; with W₁ the kept
//! columns and W₂ the deferred ones, W₂ = W₁ K and τ = W Θ = W₁ (Θ₁ + K Θ₂): the base
//! parameters are β = Θ₁ + K Θ₂ and the base regressor is W₁.

use nalgebra::{DMatrix, DVector};

use super::parameters::StandardParameters;
use super::regressor::regressor;
use super::sampling::sample_states;
use crate::data::Data;
use crate::model::Model;

/// Relative rank tolerance: a column whose part orthogonal to the kept columns is
/// shorter than this times its own length, or than this times the longest column, is a
/// combination of them (the second test catches columns that are round-off, such as a
/// parameter whose effect cancels to 1e-16 at every state). Exact dependencies leave
/// ~1e-15; over fresh random states the kept columns of the built-in robots, scaled to
/// unit length, have a smallest singular value above 0.15 (see the tests).
pub const RANK_TOLERANCE: f64 = 1e-9;

/// The base parameters of a list of standard parameters.
#[derive(Clone, Debug)]
pub struct BaseParameters {
    /// Indices of the standard parameters kept (Θ₁), increasing.
    independent: Vec<usize>,
    /// Indices of the deferred ones (Θ₂), increasing.
    dependent: Vec<usize>,
    /// r × (p − r): W₂ = W₁ K.
    k: DMatrix<f64>,
    /// Each base parameter as the combination it stands for.
    names: Vec<String>,
    /// p.
    n_standard: usize,
}

impl BaseParameters {
    /// The base parameters of `parameters` for `model`, from its regressor stacked over
    /// deterministic states ([`sample_states`]; enough rows for p columns).
    pub fn new(model: &Model, parameters: &StandardParameters) -> Self {
        let p = parameters.len();
        let nv = model.nv().max(1);
        let count = (4 * p).div_ceil(nv).max(20);
        let mut data = Data::new(model);
        let mut w = DMatrix::zeros(count * model.nv(), p);
        let mut y = DMatrix::zeros(model.nv(), p);
        for (s, (q, qd, qdd)) in sample_states(model, count).iter().enumerate() {
            regressor(model, &mut data, parameters, q, qd, qdd, &mut y);
            w.rows_mut(s * model.nv(), model.nv()).copy_from(&y);
        }
        Self::from_stacked(&w, parameters.names())
    }

    /// The base parameters of the stacked regressor `w` (rows: samples × joints,
    /// columns: the standard parameters called `names`).
    ///
    /// # Panics
    /// When `names` does not name every column.
    pub fn from_stacked(w: &DMatrix<f64>, names: &[String]) -> Self {
        assert_eq!(w.ncols(), names.len(), "one name per column");
        let (independent, dependent) = pivot(w);
        let w1 = w.select_columns(&independent);
        let w2 = w.select_columns(&dependent);
        let k = if independent.is_empty() || dependent.is_empty() {
            DMatrix::zeros(independent.len(), dependent.len())
        } else {
            // W₁ has full column rank: its QR solves W₁ K = W₂ in the least-squares sense.
            let qr = w1.clone().qr();
            let qtw2 = qr.q().transpose() * &w2;
            qr.r().solve_upper_triangular(&qtw2).unwrap_or_else(|| DMatrix::zeros(independent.len(), dependent.len()))
        };
        let names = independent
            .iter()
            .enumerate()
            .map(|(row, &i)| {
                let mut text = names[i].clone();
                for (c, &j) in dependent.iter().enumerate() {
                    let coefficient = k[(row, c)];
                    if coefficient.abs() > 1e-10 {
                        text.push_str(&format!(" {} {}", signed(coefficient), names[j]));
                    }
                }
                text
            })
            .collect();
        Self { independent, dependent, k, names, n_standard: w.ncols() }
    }

    /// The number of base parameters r (the rank of the stacked regressor).
    pub fn rank(&self) -> usize {
        self.independent.len()
    }

    /// Indices of the standard parameters whose columns form the base regressor.
    pub fn independent(&self) -> &[usize] {
        &self.independent
    }

    /// Each base parameter as the combination of standard parameters it stands for,
    /// e.g. `link1.Izz + 0.36 link2.m`.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// The r × p map A with β = A Θ.
    pub fn map(&self) -> DMatrix<f64> {
        let mut a = DMatrix::zeros(self.rank(), self.n_standard);
        for (row, &i) in self.independent.iter().enumerate() {
            a[(row, i)] = 1.0;
            for (c, &j) in self.dependent.iter().enumerate() {
                a[(row, j)] = self.k[(row, c)];
            }
        }
        a
    }

    /// β = Θ₁ + K Θ₂ of the standard parameters `theta`.
    pub fn project(&self, theta: &DVector<f64>) -> DVector<f64> {
        self.map() * theta
    }

    /// The base regressor: the kept columns of a (stacked) regressor `y`.
    pub fn reduce(&self, y: &DMatrix<f64>) -> DMatrix<f64> {
        y.select_columns(&self.independent)
    }
}

/// `+ c` or `- c` with c printed briefly (integers without decimals).
fn signed(c: f64) -> String {
    let magnitude = c.abs();
    let text = if (magnitude - magnitude.round()).abs() < 1e-9 * magnitude.max(1.0) {
        format!("{}", magnitude.round())
    } else {
        let text = format!("{magnitude:.6}");
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    };
    format!("{} {text}", if c < 0.0 { "-" } else { "+" })
}

/// Column-pivoted Gram–Schmidt (twice, for orthogonality to round-off) of the unit
/// columns of `w`, in order: (kept, deferred) column indices.
fn pivot(w: &DMatrix<f64>) -> (Vec<usize>, Vec<usize>) {
    let mut basis: Vec<DVector<f64>> = Vec::new();
    let (mut kept, mut deferred) = (Vec::new(), Vec::new());
    let longest = w.column_iter().map(|c| c.norm()).fold(0.0, f64::max);
    for j in 0..w.ncols() {
        let norm = w.column(j).norm();
        if norm == 0.0 || !norm.is_finite() {
            deferred.push(j);
            continue;
        }
        let mut v: DVector<f64> = w.column(j) / norm;
        for _ in 0..2 {
            for b in &basis {
                let along = b.dot(&v);
                v.axpy(-along, b, 1.0);
            }
        }
        let left = v.norm();
        if left > RANK_TOLERANCE && left * norm > RANK_TOLERANCE * longest {
            basis.push(v / left);
            kept.push(j);
        } else {
            deferred.push(j);
        }
    }
    (kept, deferred)
}
