//! Minimum-norm least-squares solutions of `A x = r` for a symmetric positive
//! semi-definite `A` (the Delassus matrix J D⁻¹ Jᵀ), by the cyclic Jacobi eigenvalue
//! method (Golub & Van Loan, *Matrix Computations*, §8.5) in preallocated buffers:
//! nalgebra's `SymmetricEigen` and `SVD` allocate their results, and this runs inside
//! every evaluation of the dynamics.

use nalgebra::{DMatrix, DVector};

/// Eigenvalues of the Delassus matrix below this fraction of the largest are taken as
/// zero: the rows they belong to are dependent (a planar loop's out-of-plane rows; a
/// spherical linkage's point rows, which its axis rows imply). Measured at the export
/// poses: the iCub wrist's two closures have 4 eigenvalues ≥ 0.10 of the largest and
/// the other 6 ≤ 1.1e-13 (its axes miss a common point, so these are not exactly
/// zero); the iCub legs' knee 3 ≥ 3.5e-3, then ≤ 4e-17; the four-bar 2, then
/// round-off. 1e-8 sits in the middle of those gaps. A dependent direction left in
/// would take a multiplier of its round-off divided by ~1e-13.
pub const RANK_TOLERANCE: f64 = 1e-8;

/// The buffers of a decomposition `A = V Λ Vᵀ`.
#[derive(Clone, Debug)]
pub struct Decomposition {
    /// A while it is diagonalised; Λ on its diagonal afterwards.
    work: DMatrix<f64>,
    /// The eigenvectors, by column.
    eigenvectors: DMatrix<f64>,
    /// Vᵀ r.
    projection: DVector<f64>,
}

impl Decomposition {
    /// Buffers for `m × m` matrices.
    pub fn new(m: usize) -> Self {
        Self { work: DMatrix::zeros(m, m), eigenvectors: DMatrix::zeros(m, m), projection: DVector::zeros(m) }
    }

    /// Decomposes the symmetric `a` (its upper triangle is read).
    pub fn decompose(&mut self, a: &DMatrix<f64>) {
        let m = a.nrows();
        let (w, v) = (&mut self.work, &mut self.eigenvectors);
        for i in 0..m {
            for j in 0..m {
                w[(i, j)] = if i <= j { a[(i, j)] } else { a[(j, i)] };
            }
        }
        v.fill_with_identity();
        let scale: f64 = (0..m).map(|i| w[(i, i)].abs()).fold(0.0, f64::max);
        for _sweep in 0..64 {
            let off: f64 = (0..m).flat_map(|i| (i + 1..m).map(move |j| (i, j))).map(|(i, j)| w[(i, j)].powi(2)).sum();
            if off <= (f64::EPSILON * scale).powi(2) * 1e-4 || scale == 0.0 {
                break;
            }
            for p in 0..m {
                for q in p + 1..m {
                    let apq = w[(p, q)];
                    if apq == 0.0 {
                        continue;
                    }
                    // The rotation that zeroes w[p, q] (the smaller angle).
                    let tau = (w[(q, q)] - w[(p, p)]) / (2.0 * apq);
                    let t = tau.signum() / (tau.abs() + (1.0 + tau * tau).sqrt());
                    let c = 1.0 / (1.0 + t * t).sqrt();
                    let s = t * c;
                    for k in 0..m {
                        let (kp, kq) = (w[(k, p)], w[(k, q)]);
                        w[(k, p)] = c * kp - s * kq;
                        w[(k, q)] = s * kp + c * kq;
                    }
                    for k in 0..m {
                        let (pk, qk) = (w[(p, k)], w[(q, k)]);
                        w[(p, k)] = c * pk - s * qk;
                        w[(q, k)] = s * pk + c * qk;
                    }
                    for k in 0..m {
                        let (kp, kq) = (v[(k, p)], v[(k, q)]);
                        v[(k, p)] = c * kp - s * kq;
                        v[(k, q)] = s * kp + c * kq;
                    }
                }
            }
        }
    }

    /// The eigenvalue below which directions count as dependent.
    fn cutoff(&self) -> f64 {
        let largest = (0..self.work.nrows()).map(|i| self.work[(i, i)]).fold(0.0, f64::max);
        RANK_TOLERANCE * largest
    }

    /// The rank: eigenvalues above [`RANK_TOLERANCE`] times the largest.
    pub fn rank(&self) -> usize {
        let cutoff = self.cutoff();
        (0..self.work.nrows()).filter(|&i| self.work[(i, i)] > cutoff && self.work[(i, i)] > 0.0).count()
    }

    /// The minimum-norm least-squares solution `x = A⁺ r` of the last decomposed `A`
    /// (dependent directions dropped), written to `x`.
    pub fn solve(&mut self, r: &DVector<f64>, x: &mut DVector<f64>) {
        let cutoff = self.cutoff();
        self.projection.gemv_tr(1.0, &self.eigenvectors, r, 0.0);
        for i in 0..self.work.nrows() {
            let lambda = self.work[(i, i)];
            self.projection[i] = if lambda > cutoff && lambda > 0.0 { self.projection[i] / lambda } else { 0.0 };
        }
        x.gemv(1.0, &self.eigenvectors, &self.projection, 0.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A pseudo-random symmetric PSD matrix of rank `rank` (m × m), its nonzero
    /// eigenvalues well above the rank tolerance (B's diagonal dominates).
    fn psd(m: usize, rank: usize, seed: f64) -> DMatrix<f64> {
        let b = DMatrix::from_fn(m, rank, |i, j| {
            ((i * 13 + j * 7) as f64 * 0.37 + seed).sin() + 3.0 * (i == j) as u8 as f64
        });
        &b * b.transpose()
    }

    #[test]
    fn solution_is_the_pseudo_inverse_solution() {
        for (m, rank) in [(1, 1), (3, 3), (5, 2), (6, 5), (12, 7)] {
            let a = psd(m, rank, m as f64);
            let r = DVector::from_fn(m, |i, _| (i as f64 * 1.3).cos());
            let mut d = Decomposition::new(m);
            d.decompose(&a);
            assert_eq!(d.rank(), rank, "m {m}");
            let mut x = DVector::zeros(m);
            d.solve(&r, &mut x);
            let expected = a.clone().pseudo_inverse(1e-10).unwrap() * &r;
            assert!((&x - &expected).amax() < 1e-9 * expected.amax().max(1.0), "m {m} rank {rank}");
            // Reconstruction: V Λ Vᵀ = A.
            let lambda = DMatrix::from_diagonal(&d.work.diagonal());
            let back = &d.eigenvectors * lambda * d.eigenvectors.transpose();
            assert!((back - &a).amax() < 1e-12 * a.amax(), "m {m}");
        }
    }

    #[test]
    fn zero_matrix_has_rank_zero_and_solution_zero() {
        let mut d = Decomposition::new(3);
        d.decompose(&DMatrix::zeros(3, 3));
        assert_eq!(d.rank(), 0);
        let mut x = DVector::from_element(3, 7.0);
        d.solve(&DVector::from_element(3, 1.0), &mut x);
        assert_eq!(x, DVector::zeros(3));
    }
}
