//! `lagrange identify`: the base parameters of a robot from a log of its motion and
//! torques, by the weighted least squares of (5.43), with standard deviations, the
//! condition number, the fit residual, physical consistency and, on a second log, the
//! relative error of the predicted torques.

use std::path::{Path, PathBuf};

use clap::Args;
use lagrange::Data;
use lagrange::identification::{
    BaseParameters, Estimate, StandardParameters, inconsistencies, nearest_standard, regressor, weighted_least_squares,
};
use lagrange_cad::write::to_robot_toml;
use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use crate::identify_log::{self, Log, LogError};
use crate::parameter_args::{ModelError, ParameterArgs};
use crate::source::{self, LoadArgs, SourceError};

/// Options of `lagrange identify`.
#[derive(Args, Debug)]
pub struct IdentifyArgs {
    /// The log: CSV with header `time,q:JOINT,…,tau:JOINT,…` and optional `qd:JOINT`,
    /// `qdd:JOINT` columns (`simulate --csv` writes all of them; `excite` too).
    #[arg(long)]
    pub log: PathBuf,
    /// A second log, not used for the fit, on which the predicted torques are compared.
    #[arg(long, value_name = "FILE.csv")]
    pub validate: Option<PathBuf>,
    /// Print JSON on stdout instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Draw measured and predicted torques per joint here (PNG).
    #[arg(long, value_name = "P.png")]
    pub plot: Option<PathBuf>,
    /// Write the identified model here: `NAME.robot.toml` and `NAME.urdf` beside it,
    /// with the standard parameters nearest the model's that give the identified base
    /// parameters.
    #[arg(long, value_name = "NAME.robot.toml")]
    pub output: Option<PathBuf>,
    /// [Hz] cutoff of the zero-phase low-pass applied to q before differentiating it
    /// (logs without `qd:`/`qdd:` columns).
    #[arg(long, default_value_t = 5.0)]
    pub cutoff: f64,
    /// [rad/s or m/s] with Coulomb parameters, leave out samples where a joint moves
    /// slower than this (its friction level is undetermined near rest; a joint that
    /// sticks is not balanced by the model's friction).
    #[arg(long, default_value_t = 1e-3)]
    pub min_speed: f64,
    #[command(flatten)]
    pub parameters: ParameterArgs,
}

/// What went wrong in `identify`.
#[derive(Debug, thiserror::Error)]
pub enum IdentifyError {
    /// The model did not load or the output could not be written.
    #[error(transparent)]
    Source(#[from] SourceError),
    /// The model cannot be identified.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// A log is wrong.
    #[error(transparent)]
    Log(#[from] LogError),
    /// The least squares failed.
    #[error("{}: {source}", log.display())]
    LeastSquares {
        /// The log.
        log: PathBuf,
        /// Why.
        source: lagrange::identification::LeastSquaresError,
    },
    /// Drawing failed.
    #[error(transparent)]
    Plot(#[from] crate::plot::PlotError),
    /// JSON output failed.
    #[error("cannot write the output: {0}")]
    Output(#[from] serde_json::Error),
}

#[derive(Serialize)]
struct Parameter {
    name: String,
    value: f64,
    std_dev: f64,
    nominal: f64,
}

#[derive(Serialize)]
struct Output {
    model: String,
    log: String,
    /// Samples used and equations (samples × joints).
    samples: usize,
    equations: usize,
    /// Whether q̇, q̈ were computed from q.
    differentiated: bool,
    parameters: Vec<Parameter>,
    condition_number: f64,
    /// ‖τ − Y β‖ / ‖τ‖ on the log.
    residual: f64,
    /// [N m or N] per joint, the estimated standard deviation of the torque error.
    joint_sigma: Vec<(String, f64)>,
    physically_consistent: bool,
    inconsistencies: Vec<String>,
    /// The standard parameters nearest the model's that give the identified base ones.
    standard_parameters: Vec<(String, f64)>,
    #[serde(skip_serializing_if = "Option::is_none")]
    validation_rel_error: Option<f64>,
}

/// The stacked base regressor and torques of a log's samples.
pub struct Stack {
    /// \[s\] per sample.
    pub time: Vec<f64>,
    /// (samples × nv) × r.
    pub y: DMatrix<f64>,
    /// samples × nv, sample-major [N m or N].
    pub tau: DVector<f64>,
}

/// Runs `lagrange identify`.
pub fn run(model_path: &Path, args: &IdentifyArgs, load: &LoadArgs) -> Result<(), IdentifyError> {
    let loaded = source::load(model_path, load)?;
    for warning in loaded.warnings() {
        eprintln!("warning: {warning}");
    }
    let model = loaded.model();
    let (parameters, base) = args.parameters.parameters(model)?;
    let log = identify_log::read(model, &args.log, args.cutoff)?;
    let fit = stack(model, &parameters, &base, &log, args.min_speed);
    let estimate = weighted_least_squares(&fit.y, &fit.tau, model.nv())
        .map_err(|source| IdentifyError::LeastSquares { log: args.log.clone(), source })?;
    let nominal = parameters.values(model);
    let standard = nearest_standard(&base, &nominal, &estimate.values);
    let problems: Vec<String> =
        inconsistencies(&parameters, &nominal, &standard).iter().map(ToString::to_string).collect();
    let validation = match &args.validate {
        Some(path) => {
            let log = identify_log::read(model, path, args.cutoff)?;
            let check = stack(model, &parameters, &base, &log, args.min_speed);
            let predicted = &check.y * &estimate.values;
            Some((check.tau.clone(), predicted, check.time))
        }
        None => None,
    };
    let validation_rel_error = validation.as_ref().map(|(tau, predicted, _)| (predicted - tau).norm() / tau.norm());
    let output = Output {
        model: loaded.name.clone(),
        log: args.log.display().to_string(),
        samples: fit.time.len(),
        equations: fit.tau.len(),
        differentiated: log.differentiated,
        parameters: (0..base.rank())
            .map(|i| Parameter {
                name: base.names()[i].clone(),
                value: estimate.values[i],
                std_dev: estimate.std_dev[i],
                nominal: base.project(&nominal)[i],
            })
            .collect(),
        condition_number: estimate.condition_number,
        residual: estimate.relative_residual,
        joint_sigma: model.joints().iter().map(|j| j.name.clone()).zip(estimate.joint_sigma.iter().copied()).collect(),
        physically_consistent: problems.is_empty(),
        inconsistencies: problems,
        standard_parameters: parameters.names().iter().cloned().zip(standard.iter().copied()).collect(),
        validation_rel_error,
    };
    if args.json {
        serde_json::to_writer_pretty(std::io::stdout().lock(), &output)?;
        println!();
    } else {
        print_table(&output, &estimate, args.validate.as_deref());
    }
    if let Some(path) = &args.plot {
        let names: Vec<String> = model.joints().iter().map(|j| j.name.clone()).collect();
        let fitted = (&fit.time[..], &fit.tau, &(&fit.y * &estimate.values));
        let checked = validation.as_ref().map(|(tau, predicted, time)| (&time[..], tau, predicted));
        crate::identify_plot::draw(model.name(), &names, fitted, checked, path)?;
        eprintln!("wrote {}", path.display());
    }
    if let Some(path) = &args.output {
        write_model(&loaded.robot, &parameters, &standard, path)?;
    }
    Ok(())
}

/// The base regressor and torques of `log`, leaving out (with Coulomb parameters)
/// samples where a joint moves slower than `min_speed`.
pub fn stack(
    model: &lagrange::Model,
    parameters: &StandardParameters,
    base: &BaseParameters,
    log: &Log,
    min_speed: f64,
) -> Stack {
    let nv = model.nv();
    let coulomb = parameters.has_actuators();
    let used: Vec<&identify_log::Sample> =
        log.samples.iter().filter(|s| !coulomb || s.qd.iter().all(|v| v.abs() >= min_speed)).collect();
    let mut data = Data::new(model);
    let mut y = DMatrix::zeros(nv, parameters.len());
    let mut stacked = DMatrix::zeros(used.len() * nv, base.rank());
    let mut tau = DVector::zeros(used.len() * nv);
    for (s, sample) in used.iter().enumerate() {
        regressor(model, &mut data, parameters, &sample.q, &sample.qd, &sample.qdd, &mut y);
        stacked.rows_mut(s * nv, nv).copy_from(&base.reduce(&y));
        tau.rows_mut(s * nv, nv).copy_from(&sample.tau);
    }
    Stack { time: used.iter().map(|s| s.time).collect(), y: stacked, tau }
}

fn print_table(output: &Output, estimate: &Estimate, validate: Option<&Path>) {
    println!(
        "{}: {} base parameters from {} samples ({} equations) of {}{}",
        output.model,
        output.parameters.len(),
        output.samples,
        output.equations,
        output.log,
        if output.differentiated { " (q̇, q̈ from q)" } else { "" }
    );
    let width = output.parameters.iter().map(|p| p.name.chars().count()).max().unwrap_or(10).min(70);
    println!("  {:>3}  {:<width$}  {:>15}  {:>10}  {:>15}", "#", "base parameter", "estimate", "std dev", "model");
    for (i, p) in output.parameters.iter().enumerate() {
        println!("  {:>3}  {:<width$}  {:>15.9}  {:>10.3e}  {:>15.9}", i + 1, p.name, p.value, p.std_dev, p.nominal);
    }
    let sigma: Vec<String> = output.joint_sigma.iter().map(|(j, s)| format!("{j} {s:.3e}")).collect();
    println!("condition number {:.1}; fit residual ‖τ − Yβ‖/‖τ‖ = {:.3e}", estimate.condition_number, output.residual);
    println!("torque error σ per joint [N m or N]: {}", sigma.join(", "));
    if output.physically_consistent {
        println!(
            "physically consistent: yes (the standard parameters nearest the model's that give these base parameters have positive masses, valid inertias about the centres of mass, non-negative armatures and viscous friction)"
        );
    } else {
        println!(
            "physically consistent: no; the standard parameters nearest the model's that give these base parameters have:"
        );
        for problem in &output.inconsistencies {
            println!("  {problem}");
        }
    }
    if let (Some(error), Some(path)) = (output.validation_rel_error, validate) {
        println!("validation on {}: relative RMS torque error {error:.3e}", path.display());
    }
}

/// Writes `NAME.urdf` and `NAME.robot.toml` (at `path`) of the robot with the standard
/// parameters `theta`.
fn write_model(
    robot: &lagrange_cad::Robot,
    parameters: &StandardParameters,
    theta: &DVector<f64>,
    path: &Path,
) -> Result<(), SourceError> {
    let mut robot = robot.clone();
    robot.model = parameters.apply(&robot.model, theta);
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let stem = name.strip_suffix(".robot.toml").unwrap_or(&name).to_string();
    let urdf = path.with_file_name(format!("{stem}.urdf"));
    crate::check::write_urdf(&robot, &urdf)?;
    let text = to_robot_toml(&robot.model, &format!("{stem}.urdf"));
    std::fs::write(path, text).map_err(|source| SourceError::Write { path: path.to_path_buf(), source })?;
    eprintln!("wrote {} and {}", path.display(), urdf.display());
    Ok(())
}
