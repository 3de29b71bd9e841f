//! `lagrange excite`: an exciting trajectory for identification (a finite Fourier
//! series within the joints' position and velocity limits, optimised for the condition
//! number of the stacked base regressor), as CSV with the torques the model needs.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use clap::Args;
use lagrange::Data;
use lagrange::identification::{ExcitationOptions, excite, position_range, regressor};
use nalgebra::DMatrix;

use crate::parameter_args::{ModelError, ParameterArgs};
use crate::source::{self, LoadArgs};

/// Options of `lagrange excite`.
#[derive(Args, Debug)]
pub struct ExciteArgs {
    /// \[s\] period of the Fourier series (its base frequency is 1 / period).
    #[arg(long, default_value_t = 10.0)]
    pub period: f64,
    /// Harmonics per joint.
    #[arg(long, default_value_t = 5)]
    pub harmonics: usize,
    /// Condition-number evaluations the search may spend.
    #[arg(long, default_value_t = 200)]
    pub evaluations: usize,
    /// Share (0, 1] of each joint's half range (and velocity limit) the motion may use.
    #[arg(long, default_value_t = 0.9)]
    pub range_fraction: f64,
    /// \[s\] time step of the CSV rows.
    #[arg(long, default_value_t = 0.01)]
    pub dt: f64,
    /// \[s\] length of the CSV (default: one period).
    #[arg(long)]
    pub duration: Option<f64>,
    /// Write the trajectory here (default: standard output): `time,q:J…,qd:J…,qdd:J…,tau:J…`
    /// with the model's own joint-side torques (rnea + friction), an identification log.
    #[arg(long, short, value_name = "FILE.csv")]
    pub output: Option<PathBuf>,
    /// Also write `time,position:J…` here: the trajectory as position targets for
    /// `lagrange simulate --command FILE.csv` (start it with the `--initial` printed).
    #[arg(long, value_name = "FILE.csv")]
    pub commands: Option<PathBuf>,
    #[command(flatten)]
    pub parameters: ParameterArgs,
}

/// What went wrong in `excite`.
#[derive(Debug, thiserror::Error)]
pub enum ExciteError {
    /// The model did not load.
    #[error(transparent)]
    Source(#[from] source::SourceError),
    /// The model cannot be identified.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// A bad option.
    #[error("{0}")]
    Option(String),
    /// Writing failed.
    #[error("cannot write {path}: {source}")]
    Write {
        /// The file.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
}

/// Runs `lagrange excite`.
pub fn run(model_path: &Path, args: &ExciteArgs, load: &LoadArgs) -> Result<(), ExciteError> {
    let positive = |v: f64| v.is_finite() && v > 0.0;
    if !(positive(args.period) && positive(args.dt) && args.harmonics > 0 && args.evaluations > 0) {
        return Err(ExciteError::Option(
            "--period and --dt must be positive numbers [s], --harmonics and --evaluations at least 1".into(),
        ));
    }
    if !(args.range_fraction > 0.0 && args.range_fraction <= 1.0) {
        return Err(ExciteError::Option(format!(
            "--range-fraction {}: expected a number in (0, 1]",
            args.range_fraction
        )));
    }
    let loaded = source::load(model_path, load)?;
    for warning in loaded.warnings() {
        eprintln!("warning: {warning}");
    }
    let model = loaded.model();
    let (parameters, base) = args.parameters.parameters(model)?;
    let options = ExcitationOptions {
        period: args.period,
        harmonics: args.harmonics,
        evaluations: args.evaluations,
        range_fraction: args.range_fraction,
        ..ExcitationOptions::default()
    };
    let found = excite(model, &parameters, &base, &options);
    let t = &found.trajectory;
    let names: Vec<&str> = model.joints().iter().map(|j| j.name.as_str()).collect();
    let (mut log, mut commands) = (String::from("time"), String::from("time"));
    for prefix in ["q", "qd", "qdd", "tau"] {
        for j in &names {
            let _ = write!(log, ",{prefix}:{j}");
        }
    }
    for j in &names {
        let _ = write!(commands, ",position:{j}");
    }
    log.push('\n');
    commands.push('\n');
    let theta = parameters.values(model);
    let mut data = Data::new(model);
    let mut y = DMatrix::zeros(model.nv(), parameters.len());
    let steps = (args.duration.unwrap_or(args.period) / args.dt).round() as usize;
    for step in 0..=steps {
        let time = step as f64 * args.dt;
        let (q, qd, qdd) = t.sample(time);
        regressor(model, &mut data, &parameters, &q, &qd, &qdd, &mut y);
        let tau = &y * &theta;
        let _ = write!(log, "{time}");
        let _ = write!(commands, "{time}");
        for v in q.iter().chain(&qd).chain(&qdd).chain(&tau) {
            let _ = write!(log, ",{v}");
        }
        for v in &q {
            let _ = write!(commands, ",{v}");
        }
        log.push('\n');
        commands.push('\n');
    }
    eprintln!(
        "{}: Fourier series of {} harmonics, period {} s; condition number of the {} base parameters' regressor {:.1}",
        loaded.name,
        args.harmonics,
        args.period,
        base.rank(),
        found.condition_number
    );
    for (j, name) in names.iter().enumerate() {
        let (lo, hi) = position_range(model, j);
        let (dq, dv) = t.extent(j, 4000);
        eprintln!(
            "  {name}: q in [{:.4}, {:.4}] of [{lo:.4}, {hi:.4}], |q̇| ≤ {dv:.4}{}",
            t.offset[j] - dq,
            t.offset[j] + dq,
            model.joints()[j].velocity_limit.map_or(String::new(), |v| format!(" of {v:.4}"))
        );
    }
    let write = |path: &Path, text: &str| {
        std::fs::write(path, text).map_err(|source| ExciteError::Write { path: path.display().to_string(), source })
    };
    match &args.output {
        Some(path) => {
            write(path, &log)?;
            eprintln!("wrote {}", path.display());
        }
        None => print!("{log}"),
    }
    if let Some(path) = &args.commands {
        write(path, &commands)?;
        let (q0, _, _) = t.sample(0.0);
        let q0: Vec<String> = q0.iter().map(|v| v.to_string()).collect();
        eprintln!(
            "wrote {}; simulate it with --command {} --initial q={}",
            path.display(),
            path.display(),
            q0.join(",")
        );
    }
    Ok(())
}
