//! How the trajectories' error shrinks with the step: rapier against Lagrange's own
//! semi-implicit Euler and RK4 at the same steps, all measured against one tight
//! Dormand–Prince reference, with the order fitted to the errors.
//!
//! Rapier runs twice at each step: with one substep (one semi-implicit Euler step per
//! step, the same scheme as Lagrange's `euler`: this is the run the order is fitted to
//! and judged by) and with its default [`RAPIER_DEFAULT_SUBSTEPS`] (four semi-implicit
//! Euler substeps of dt/4 each, so about four times more accurate, until `f32`
//! round-off accumulated over many tiny substeps takes over; reported, not judged).

use lagrange::simulate::Integrator;
use serde::Serialize;

use super::trajectory::{Engine, Trajectory, simulate};
use super::{CompareError, Dynamics, Scenario};
use crate::RAPIER_DEFAULT_SUBSTEPS;

/// The reference: Dormand–Prince 5(4) at these tolerances, sampled at the smallest step.
pub const REFERENCE: Integrator = Integrator::DormandPrince { rtol: 1e-10, atol: 1e-12 };

/// The errors and energy drifts of every simulator at one step.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ConvergenceRow {
    /// \[s\] the step.
    pub dt: f64,
    /// [rad or m] rapier's largest position error over the run, one substep per step.
    pub rapier_error: f64,
    /// [rad or m] the same with rapier's default substeps.
    pub rapier_default_error: f64,
    /// [rad or m] Lagrange's semi-implicit Euler at the same step.
    pub euler_error: f64,
    /// [rad or m] Lagrange's RK4 at the same step.
    pub rk4_error: f64,
    /// \[J\] rapier's largest departure from the energy balance, one substep per step.
    pub rapier_energy_drift: f64,
    /// \[J\] the same with rapier's default substeps.
    pub rapier_default_energy_drift: f64,
    /// \[J\] the same for Lagrange's semi-implicit Euler.
    pub euler_energy_drift: f64,
    /// \[J\] the same for Lagrange's RK4.
    pub rk4_energy_drift: f64,
}

/// A convergence study of one scenario.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Convergence {
    /// Whether the reference moves at all (more than 1e-9 rad or m); a robot resting in
    /// an equilibrium has no error to fit, and its orders are NaN.
    pub moved: bool,
    /// One row per step, largest step first.
    pub rows: Vec<ConvergenceRow>,
    /// The order fitted to rapier's errors (slope of log error against log dt), one
    /// substep per step.
    pub rapier_order: f64,
    /// The same with rapier's default substeps (reported, not judged).
    pub rapier_default_order: f64,
    /// The order fitted to Lagrange's semi-implicit Euler errors.
    pub euler_order: f64,
    /// \[J\] the reference's own departure from the energy balance.
    pub reference_energy_drift: f64,
    /// The reference run, at the smallest step (not serialized).
    #[serde(skip)]
    pub reference: Trajectory,
    /// Rapier's run at the smallest step, one substep per step (not serialized).
    #[serde(skip)]
    pub rapier: Trajectory,
    /// Rapier's run at the smallest step with its default substeps (not serialized).
    #[serde(skip)]
    pub rapier_default: Trajectory,
}

/// [rad or m] the least motion that makes a run worth fitting.
const LEAST_MOTION: f64 = 1e-9;

/// Runs `scenario` at each step of `dts` \[s\] (largest first; each a multiple of the
/// last, the smallest) on rapier's twin of `dynamics.model()` (one substep, then its
/// default substeps), on `dynamics` with semi-implicit Euler and RK4, and once with
/// [`REFERENCE`]. `progress` is called after every step of every run.
pub fn study(
    dynamics: &mut dyn Dynamics,
    scenario: &Scenario,
    dts: &[f64],
    progress: &mut dyn FnMut(),
) -> Result<Convergence, CompareError> {
    if dts.len() < 2 {
        return Err(CompareError::Levels { levels: dts.len() });
    }
    let smallest = dts.iter().copied().fold(f64::INFINITY, f64::min);
    let reference = simulate(dynamics, Engine::Lagrange(REFERENCE), scenario, smallest, progress)?;
    let mut rows = Vec::with_capacity(dts.len());
    let mut rapier = Trajectory::default();
    let mut rapier_default = Trajectory::default();
    for &dt in dts {
        let run = simulate(dynamics, Engine::Rapier { substeps: 1 }, scenario, dt, progress)?;
        let default = simulate(dynamics, Engine::Rapier { substeps: RAPIER_DEFAULT_SUBSTEPS }, scenario, dt, progress)?;
        let euler = simulate(dynamics, Engine::Lagrange(Integrator::SemiImplicitEuler), scenario, dt, progress)?;
        let rk4 = simulate(dynamics, Engine::Lagrange(Integrator::Rk4), scenario, dt, progress)?;
        rows.push(ConvergenceRow {
            dt,
            rapier_error: run.max_error(dynamics.model(), &reference),
            rapier_default_error: default.max_error(dynamics.model(), &reference),
            euler_error: euler.max_error(dynamics.model(), &reference),
            rk4_error: rk4.max_error(dynamics.model(), &reference),
            rapier_energy_drift: run.energy_drift(),
            rapier_default_energy_drift: default.energy_drift(),
            euler_energy_drift: euler.energy_drift(),
            rk4_energy_drift: rk4.energy_drift(),
        });
        if dt == smallest {
            rapier = run;
            rapier_default = default;
        }
    }
    let q0 = &reference.q[0];
    let moved = reference.q.iter().any(|q| q.iter().zip(q0).any(|(a, b)| (a - b).abs() > LEAST_MOTION));
    let dt: Vec<f64> = rows.iter().map(|r| r.dt).collect();
    let order = |error: fn(&ConvergenceRow) -> f64| {
        if moved { fit_order(&dt, &rows.iter().map(error).collect::<Vec<_>>()) } else { f64::NAN }
    };
    Ok(Convergence {
        moved,
        rapier_order: order(|r| r.rapier_error),
        rapier_default_order: order(|r| r.rapier_default_error),
        euler_order: order(|r| r.euler_error),
        rows,
        reference_energy_drift: reference.energy_drift(),
        reference,
        rapier,
        rapier_default,
    })
}

/// The least-squares slope of ln(error) against ln(dt): the order p of error ≈ C dtᵖ.
/// NaN when fewer than two steps are given or an error is zero or not finite.
pub fn fit_order(dt: &[f64], error: &[f64]) -> f64 {
    let points: Vec<(f64, f64)> = dt.iter().zip(error).map(|(d, e)| (d.ln(), e.ln())).collect();
    if points.len() < 2 || points.iter().any(|(x, y)| !x.is_finite() || !y.is_finite()) {
        return f64::NAN;
    }
    let n = points.len() as f64;
    let (mx, my) = points.iter().fold((0.0, 0.0), |(a, b), (x, y)| (a + x / n, b + y / n));
    let sxy: f64 = points.iter().map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = points.iter().map(|(x, _)| (x - mx).powi(2)).sum();
    sxy / sxx
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fitted_order_of_a_power_law_is_its_exponent() {
        let dt = [0.1, 0.05, 0.025, 0.0125];
        let error: Vec<f64> = dt.iter().map(|d: &f64| 3.0 * d.powf(1.5)).collect();
        assert!((fit_order(&dt, &error) - 1.5).abs() < 1e-12);
        assert!(fit_order(&dt[..1], &error[..1]).is_nan());
        assert!(fit_order(&dt, &[0.0, 1.0, 1.0, 1.0]).is_nan());
    }
}
