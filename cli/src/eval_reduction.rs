//! `eval --mimic coupled`: the model reduced by its joint couplings. Each follower f
//! of leader l moves as q_f = m q_l + o, so q̇ = G q̇_r with G the identity on the
//! other coordinates and m in row f, column l; the reduced model's quantities are
//! Gᵀ D G, Gᵀ b, Gᵀ φ, Gᵀ C G (G is constant) and q̈_r solves
//! Gᵀ D G q̈_r = τ_r − Gᵀ (b + friction).

use lagrange::Model;
use nalgebra::{DMatrix, DVector};

/// The couplings of a model as a reduction of its coordinates.
pub(crate) struct Reduction {
    /// Per velocity coordinate: `(leader, multiplier)` for a follower.
    leader: Vec<Option<(usize, f64)>>,
    /// (follower's q index, leader's q index, multiplier, offset) per coupling.
    positions: Vec<(usize, usize, f64, f64)>,
}

impl Reduction {
    /// The reduction of `model`'s couplings; `None` without couplings.
    pub(crate) fn new(model: &Model) -> Option<Self> {
        if model.couplings().is_empty() {
            return None;
        }
        let mut leader = vec![None; model.nv()];
        let mut positions = Vec::new();
        for c in model.couplings() {
            leader[c.follower] = Some((c.leader, c.spec.multiplier));
            positions.push((c.follower_q, c.leader_q, c.spec.multiplier, c.spec.offset));
        }
        Some(Self { leader, positions })
    }

    /// Whether velocity coordinate `v` follows another.
    pub(crate) fn is_follower(&self, v: usize) -> bool {
        self.leader[v].is_some()
    }

    /// Sets the followers' positions from their leaders' (q_f = m q_l + o).
    pub(crate) fn expand_configuration(&self, q: &mut DVector<f64>) {
        for &(f, l, m, o) in &self.positions {
            q[f] = m * q[l] + o;
        }
    }

    /// Sets the followers' velocities (or accelerations) from their leaders'.
    pub(crate) fn expand_velocity(&self, v: &mut DVector<f64>) {
        for (f, leader) in self.leader.iter().enumerate() {
            if let Some((l, m)) = leader {
                v[f] = m * v[*l];
            }
        }
    }

    /// Gᵀ x, laid out over the full coordinates (followers' entries 0).
    pub(crate) fn reduce_vector(&self, x: &DVector<f64>) -> DVector<f64> {
        let mut out = x.clone();
        for (f, leader) in self.leader.iter().enumerate() {
            if let Some((l, m)) = leader {
                out[*l] += m * x[f];
                out[f] = 0.0;
            }
        }
        out
    }

    /// Gᵀ M G, laid out over the full coordinates (followers' rows and columns 0).
    pub(crate) fn reduce_matrix(&self, matrix: &DMatrix<f64>) -> DMatrix<f64> {
        let mut rows = matrix.clone();
        // Gᵀ M: fold the followers' rows into their leaders'.
        for (f, leader) in self.leader.iter().enumerate() {
            if let Some((l, m)) = leader {
                let row = rows.row(f).clone_owned();
                let mut target = rows.row_mut(*l);
                target += row * *m;
                rows.row_mut(f).fill(0.0);
            }
        }
        // (Gᵀ M) G: the same with the columns.
        for (f, leader) in self.leader.iter().enumerate() {
            if let Some((l, m)) = leader {
                let column = rows.column(f).clone_owned();
                rows.column_mut(*l).axpy(*m, &column, 1.0);
                rows.column_mut(f).fill(0.0);
            }
        }
        rows
    }

    /// q̈_r: the solution of `reduced_mass` q̈ = `rhs` on the independent coordinates
    /// (both from [`Self::reduce_matrix`], [`Self::reduce_vector`]), followers 0.
    pub(crate) fn solve(&self, reduced_mass: &DMatrix<f64>, rhs: &DVector<f64>) -> DVector<f64> {
        let kept: Vec<usize> = (0..rhs.len()).filter(|&v| !self.is_follower(v)).collect();
        let sub = DMatrix::from_fn(kept.len(), kept.len(), |i, j| reduced_mass[(kept[i], kept[j])]);
        let sub_rhs = DVector::from_fn(kept.len(), |i, _| rhs[kept[i]]);
        let x = sub.cholesky().map_or_else(|| DVector::from_element(kept.len(), f64::NAN), |c| c.solve(&sub_rhs));
        let mut out = DVector::zeros(rhs.len());
        for (i, &v) in kept.iter().enumerate() {
            out[v] = x[i];
        }
        out
    }
}
