//! `lagrange compare-rapier`: the model against its rapier3d multibody twin, as a
//! table (or JSON) and a PNG, with an exit status by fixed tolerances.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use lagrange_rapier::compare::{
    AT_REST_DT, CompareError, IN_MOTION_SPEED, LoopReport, MAX_TRAJECTORY_ERROR_RATIO, MIN_CONVERGENCE_ORDER,
    QDD_AT_REST_TOLERANCE, QDD_IN_MOTION_FLOOR, QDD_IN_MOTION_PER_SECOND, REFERENCE, Run, Validation,
    ValidationOptions, step_label, validate,
};
use nalgebra::DVector;

use crate::compare_plot;
use crate::source::{self, LoadArgs};

/// Options of `lagrange compare-rapier`.
#[derive(Args, Debug)]
pub struct CompareRapierArgs {
    /// [s] length of each trajectory.
    #[arg(long, default_value_t = 1.0)]
    pub duration: f64,
    /// [s] the smallest step of the convergence study, a number or a fraction such as
    /// `1/7680`; the study runs 32, 16, 8, 4, 2 and 1 times it.
    #[arg(long, default_value = "1/7680", value_parser = parse_seconds)]
    pub dt: f64,
    /// [N m or N] constant joint torques for a second set of trajectories (gravity acts
    /// too): `V1,V2,…` one per joint, or one value for all. Saturated at effort limits.
    #[arg(long, value_name = "V1,V2,…")]
    pub torques: Option<String>,
    /// Print the whole result as JSON on stdout instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Draw the convergence study, the trajectory differences and the energy drift here.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Instead of a model, a scene with contact or a floating base built on both sides:
    /// `held-arm-box` (PD-held arm, box on it: holding torques, box rest pose),
    /// `quadruped-stand` (Solo-12 under PD: base height and orientation after 2 s) or
    /// `free-float` (Solo-12 in zero gravity: momentum). Exit status 1 when a check fails.
    #[arg(long, value_name = "NAME", value_parser = crate::compare_scene::parse_scene, conflicts_with_all = ["model", "torques", "plot"])]
    pub scene: Option<lagrange_rapier::scene::Scene>,
}

/// What went wrong in `compare-rapier`.
#[derive(Debug, thiserror::Error)]
pub enum CompareRapierError {
    /// The model did not load.
    #[error(transparent)]
    Source(#[from] source::SourceError),
    /// A bad `--torques`.
    #[error("--torques `{spec}`: {problem}; expected V1,V2,… (one value per joint, or one for all)")]
    Torques {
        /// The argument.
        spec: String,
        /// What is wrong.
        problem: String,
    },
    /// A comparison could not run.
    #[error(transparent)]
    Compare(#[from] CompareError),
    /// Drawing failed.
    #[error(transparent)]
    Plot(#[from] compare_plot::PlotError),
    /// The JSON could not be written.
    #[error("cannot write the JSON: {0}")]
    Json(#[from] serde_json::Error),
}

/// A step in seconds: a number or a fraction `a/b`.
fn parse_seconds(text: &str) -> Result<f64, String> {
    let value = match text.split_once('/') {
        Some((a, b)) => {
            let (a, b) = (a.trim().parse::<f64>(), b.trim().parse::<f64>());
            match (a, b) {
                (Ok(a), Ok(b)) => a / b,
                _ => f64::NAN,
            }
        }
        None => text.trim().parse::<f64>().unwrap_or(f64::NAN),
    };
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(format!("`{text}` is not a positive number of seconds (such as 0.001 or 1/7680)"))
    }
}

/// Runs `lagrange compare-rapier`; `Ok(false)` when the tolerances are not met.
pub fn run(model_path: &Path, args: &CompareRapierArgs, load: &LoadArgs) -> Result<bool, CompareRapierError> {
    let loaded = source::load(model_path, load)?;
    for warning in loaded.warnings() {
        eprintln!("warning: {warning}");
    }
    let model = loaded.model();
    let mut options = ValidationOptions::new(model);
    options.duration = args.duration;
    options.smallest_dt = args.dt;
    options.initial_q = loaded.initial_q.clone();
    options.initial_qd = loaded.initial_qd.clone();
    options.poses = loaded.poses.iter().map(|(_, q)| q.clone()).collect();
    options.torques = args.torques.as_deref().map(|spec| parse_torques(spec, model.nv())).transpose()?;
    let bar = progress_bar(options.total_steps());
    let validation = validate(model, &options, &mut |done, _| bar.set_position(done))?;
    bar.finish_and_clear();
    if args.json {
        println!("{}", serde_json::to_string_pretty(&validation)?);
    } else {
        print!("{}", table(&validation, &options, &loaded.name));
    }
    if let Some(path) = &args.plot {
        compare_plot::draw(&validation, path)?;
        eprintln!("wrote {}", path.display());
    }
    Ok(validation.passed)
}

fn parse_torques(spec: &str, n: usize) -> Result<DVector<f64>, CompareRapierError> {
    let error = |problem: String| CompareRapierError::Torques { spec: spec.to_string(), problem };
    let values: Vec<f64> = spec
        .split(',')
        .map(|v| {
            v.trim()
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| error(format!("`{v}` is not a number")))
        })
        .collect::<Result<_, _>>()?;
    match values.len() {
        1 => Ok(DVector::from_element(n, values[0])),
        len if len == n => Ok(DVector::from_vec(values)),
        len => Err(error(format!("{len} values, the model has {n} joints"))),
    }
}

fn progress_bar(steps: u64) -> ProgressBar {
    let bar = ProgressBar::new(steps);
    bar.set_style(
        ProgressStyle::with_template("{spinner} comparing with rapier [{bar:40}] {percent}% of the steps, {eta} left")
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    bar
}

fn vector(v: &[f64]) -> String {
    let items: Vec<String> = v.iter().map(|x| format!("{x:.4}")).collect();
    format!("[{}]", items.join(", "))
}

/// The human-readable report.
fn table(v: &Validation, options: &ValidationOptions, name: &str) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "Robot `{name}` ({} joints) against rapier3d 0.36 multibody joints (f32), rigid bodies and rotor inertia",
        v.dof
    );
    let _ = writeln!(out, "(friction, DC motors and joint stops left out on both sides)");
    if let Some(l) = &v.loops {
        loops_note(&mut out, l);
    }
    let _ = writeln!(out);
    let ok = |pass: bool| if pass { "ok" } else { "FAILS" };
    let _ = writeln!(
        out,
        "q̈ at rest, dt = {AT_REST_DT:e} s, {} states: max |q̈_rapier − q̈_ours|∞ / max(1, |q̈_ours|∞) = {:.2e}  (≤ {QDD_AT_REST_TOLERANCE:e}: {})",
        v.at_rest.states,
        v.qdd_max_rel_error_at_rest,
        ok(v.at_rest.passed)
    );
    let _ = writeln!(
        out,
        "q̈ in motion, {} random states (|q̇| ≤ {IN_MOTION_SPEED} rad/s or m/s), the same measure; rapier's semi-implicit velocity terms \
         differ by O(dt): within {QDD_IN_MOTION_PER_SECOND} × dt + {QDD_IN_MOTION_FLOOR:e} (f32 floor)",
        v.in_motion.first().map_or(0, |c| c.states)
    );
    for check in &v.in_motion {
        let _ = writeln!(
            out,
            "  dt {:>8} s   max rel. error {:.2e}  (≤ {:.2e}: {})",
            format!("{:e}", check.dt),
            check.max_rel_error,
            check.tolerance,
            ok(check.passed)
        );
    }
    for run in &v.runs {
        run_table(&mut out, run, options);
    }
    if !v.inertia_floors.is_empty() {
        let _ = writeln!(out, "\nPrincipal moments raised for rapier (its f32 inverse inertia needs them non-zero):");
        for f in &v.inertia_floors {
            let added: Vec<String> = f.added.iter().map(|x| format!("{x:.2e}")).collect();
            let _ = writeln!(out, "  {}: + [{}] kg m² about its principal axes", f.link, added.join(", "));
        }
    }
    let order_ok = v.convergence_order >= MIN_CONVERGENCE_ORDER;
    let _ =
        writeln!(out, "\nconvergence order {:.3} (≥ {MIN_CONVERGENCE_ORDER}: {})", v.convergence_order, ok(order_ok));
    for run in v.runs.iter().filter(|r| r.convergence.moved) {
        let t = &run.trajectory;
        let _ = writeln!(
            out,
            "trajectory error under {} at dt = {} s: rapier {:.2e}, our euler {:.2e} rad or m, ratio {:.2} (≤ {MAX_TRAJECTORY_ERROR_RATIO}: {})",
            run.name,
            step_label(t.dt),
            t.rapier_error,
            t.euler_error,
            t.ratio,
            ok(t.passed)
        );
    }
    if !v.runs.iter().any(|r| r.convergence.moved) {
        let _ = writeln!(
            out,
            "nothing moved: the initial pose is an equilibrium under gravity; give --torques to exercise the robot"
        );
    }
    let _ = writeln!(out, "{}", if v.passed { "agreement within tolerance" } else { "NO agreement within tolerance" });
    out
}

/// How the loops are closed on each side, before the table.
fn loops_note(out: &mut String, l: &LoopReport) {
    let closures: Vec<String> = l.closures.iter().map(|(name, kind)| format!("`{name}` ({kind})")).collect();
    if !closures.is_empty() {
        let _ = writeln!(
            out,
            "Loop closures {}: ours by constrained_aba (the tree's q̈ corrected through the Delassus matrix); \
             on rapier's side each is an impulse joint between the two links",
            closures.join(", ")
        );
    }
    if !l.couplings.is_empty() {
        let _ = writeln!(
            out,
            "Couplings of {}: ours as constraint rows, rapier's as multibody DoF couplings",
            l.couplings.iter().map(|f| format!("`{f}`")).collect::<Vec<_>>().join(", ")
        );
    }
    let _ = writeln!(
        out,
        "rapier solves them after the tree's generalized_acceleration, so its q̈ is Δq̇/dt over one step: \
         {} + {} PGS iterations per substep (biased, then unbiased), softness {:e} Hz with damping ratio {}",
        l.pgs_iterations, l.relax_iterations, l.natural_frequency, l.damping_ratio
    );
    let _ = writeln!(
        out,
        "in motion, Δq̇/dt of rapier's second step (its first, from J q̇ = 0, misses the drift J̇ q̇), steps down to 1e-4 s \
         (f32 velocities); its trajectories keep q̇ tangent to the loop at each step's start, a one-step lag that raises \
         its error with one substep above the trees' ratio"
    );
}

fn run_table(out: &mut String, run: &Run, options: &ValidationOptions) {
    let c = &run.convergence;
    let drive = if run.name == "gravity" {
        "gravity".to_string()
    } else {
        format!("gravity and τ = {}", vector(&run.torques))
    };
    let _ = writeln!(
        out,
        "\nTrajectories over {} s under {drive}, from q = {}:",
        options.duration,
        vector(&options.initial_q.iter().copied().collect::<Vec<_>>())
    );
    let _ = writeln!(
        out,
        "  largest position error [rad or m] against {}, and energy drift |E − E₀ − W| [J]",
        reference_name()
    );
    let _ = writeln!(
        out,
        "  {:>8}  {:>10} {:>10} {:>10} {:>10}  | {:>10} {:>10} {:>10} {:>10}",
        "dt [s]", "rapier", "rapier ×4", "euler", "rk4", "rapier", "rapier ×4", "euler", "rk4"
    );
    for r in &c.rows {
        let _ = writeln!(
            out,
            "  {:>8}  {:>10.3e} {:>10.3e} {:>10.3e} {:>10.3e}  | {:>10.3e} {:>10.3e} {:>10.3e} {:>10.3e}",
            step_label(r.dt),
            r.rapier_error,
            r.rapier_default_error,
            r.euler_error,
            r.rk4_error,
            r.rapier_energy_drift,
            r.rapier_default_energy_drift,
            r.euler_energy_drift,
            r.rk4_energy_drift
        );
    }
    if c.moved {
        let _ = writeln!(
            out,
            "  {:>8}  {:>10.3} {:>10.3} {:>10.3}",
            "order", c.rapier_order, c.rapier_default_order, c.euler_order
        );
    } else {
        let _ = writeln!(out, "  the robot rests in an equilibrium: no error to fit");
    }
    let _ = writeln!(
        out,
        "  rapier: one substep per step (judged); rapier ×4: its default 4 substeps; euler, rk4: Lagrange's; reference drift {:.1e} J",
        c.reference_energy_drift
    );
}

fn reference_name() -> String {
    match REFERENCE {
        lagrange::simulate::Integrator::DormandPrince { rtol, .. } => {
            format!("Lagrange's Dormand–Prince (rtol {rtol:e})")
        }
        other => format!("Lagrange's {}", other.name()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_parse_as_numbers_or_fractions() {
        assert_eq!(parse_seconds("0.001"), Ok(0.001));
        assert_eq!(parse_seconds("1/7680"), Ok(1.0 / 7680.0));
        assert!(parse_seconds("0").is_err());
        assert!(parse_seconds("1/x").is_err());
    }

    #[test]
    fn torques_are_one_per_joint_or_one_for_all() {
        assert_eq!(parse_torques("2", 3).unwrap(), DVector::from_element(3, 2.0));
        assert_eq!(parse_torques("1, 2,3", 3).unwrap(), DVector::from_vec(vec![1.0, 2.0, 3.0]));
        assert!(parse_torques("1,2", 3).is_err());
        assert!(parse_torques("a", 3).is_err());
    }
}
