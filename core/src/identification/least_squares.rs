//! The least squares of (5.43), weighted per joint: Θ = (ȲᵀȲ)⁻¹Ȳᵀτ̄ for the base
//! parameters, with each joint's rows divided by the standard deviation of its error
//! (estimated from an unweighted first pass; Gautier and Poignet 2001), and the
//! covariance of the estimate.

use nalgebra::{DMatrix, DVector};

/// What the weighted least squares found.
#[derive(Clone, Debug)]
pub struct Estimate {
    /// The estimated parameters (units of each parameter).
    pub values: DVector<f64>,
    /// Their standard deviations, √diag of σ̂² (ȲᵀWȲ)⁻¹ (same units).
    pub std_dev: DVector<f64>,
    /// [N m or N] per joint, the estimated standard deviation of the torque error.
    pub joint_sigma: DVector<f64>,
    /// The 2-norm condition number σ_max / σ_min of the stacked (unweighted) regressor.
    pub condition_number: f64,
    /// ‖τ̄ − Ȳ Θ‖ / ‖τ̄‖, the relative fit residual (unweighted).
    pub relative_residual: f64,
}

/// Why the least squares could not be solved.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LeastSquaresError {
    /// Fewer rows than unknowns.
    #[error("{rows} equations for {unknowns} parameters; the log needs more samples")]
    TooFewRows {
        /// Rows of Ȳ.
        rows: usize,
        /// Its columns.
        unknowns: usize,
    },
    /// The stacked regressor is rank deficient: the motion does not excite every
    /// base parameter.
    #[error(
        "the stacked regressor is rank deficient (condition number {condition_number:.3e}): the motion does not excite every base parameter; use a richer trajectory (`lagrange excite`)"
    )]
    RankDeficient {
        /// σ_max / σ_min.
        condition_number: f64,
    },
}

/// Solves Ȳ Θ ≈ τ̄ where the rows of `y` and `tau` come in groups of `nv` (one sample
/// of every joint per group), weighting each joint by the inverse of its estimated
/// error standard deviation.
///
/// # Panics
/// When the row counts disagree or are not a multiple of `nv`.
pub fn weighted_least_squares(y: &DMatrix<f64>, tau: &DVector<f64>, nv: usize) -> Result<Estimate, LeastSquaresError> {
    assert!(nv > 0 && y.nrows() == tau.len() && y.nrows().is_multiple_of(nv), "rows come in groups of nv");
    let (rows, unknowns) = y.shape();
    if rows <= unknowns {
        return Err(LeastSquaresError::TooFewRows { rows, unknowns });
    }
    let svd = y.clone().svd(false, false);
    let (max, min) = (svd.singular_values.max(), svd.singular_values.min());
    let condition_number = max / min;
    if !(condition_number.is_finite() && condition_number < 1e12) {
        return Err(LeastSquaresError::RankDeficient { condition_number });
    }
    // First pass, unweighted: each joint's error variance.
    let first = solve(y, tau);
    let residual = tau - y * &first;
    let samples = rows / nv;
    let dof_per_joint = unknowns as f64 / nv as f64;
    let scale = (0..nv).map(|j| rms(tau, j, nv)).fold(0.0, f64::max);
    let floor = 1e-15 * scale + f64::MIN_POSITIVE;
    let joint_sigma = DVector::from_iterator(
        nv,
        (0..nv).map(|j| {
            let sum: f64 = (0..samples).map(|s| residual[s * nv + j].powi(2)).sum();
            (sum / (samples as f64 - dof_per_joint).max(1.0)).sqrt().max(floor)
        }),
    );
    let mut yw = y.clone();
    let mut tw = tau.clone();
    for r in 0..rows {
        let w = 1.0 / joint_sigma[r % nv];
        yw.row_mut(r).scale_mut(w);
        tw[r] *= w;
    }
    let values = solve(&yw, &tw);
    let weighted_residual = &tw - &yw * &values;
    let sigma2 = weighted_residual.norm_squared() / (rows - unknowns) as f64;
    // (ȲᵀWȲ)⁻¹ from the SVD of the weighted regressor: V Σ⁻² Vᵀ.
    let svd_w = yw.svd(false, true);
    let v_t = svd_w.v_t.as_ref().map_or_else(|| DMatrix::identity(unknowns, unknowns), Clone::clone);
    let std_dev = DVector::from_iterator(
        unknowns,
        (0..unknowns).map(|i| {
            let var: f64 =
                (0..svd_w.singular_values.len()).map(|k| (v_t[(k, i)] / svd_w.singular_values[k]).powi(2)).sum();
            (sigma2 * var).sqrt()
        }),
    );
    let relative_residual = (tau - y * &values).norm() / tau.norm().max(f64::MIN_POSITIVE);
    Ok(Estimate { values, std_dev, joint_sigma, condition_number, relative_residual })
}

/// The least-squares solution of a full-column-rank system, by QR.
fn solve(a: &DMatrix<f64>, b: &DVector<f64>) -> DVector<f64> {
    let qr = a.clone().qr();
    let qtb = qr.q().transpose() * b;
    qr.r().solve_upper_triangular(&qtb).unwrap_or_else(|| DVector::zeros(a.ncols()))
}

/// The root mean square of joint `j`'s entries of a stacked vector.
fn rms(v: &DVector<f64>, j: usize, nv: usize) -> f64 {
    let samples = v.len() / nv;
    ((0..samples).map(|s| v[s * nv + j].powi(2)).sum::<f64>() / samples.max(1) as f64).sqrt()
}
