//! `lagrange regressor`: Y(q, q̇, q̈) of (5.40) at given states, with the standard and
//! base parameters' names and the model's values, as JSON on stdout.

use std::path::Path;

use lagrange::Data;
use lagrange::identification::regressor;
use nalgebra::DMatrix;
use serde::Serialize;

use crate::eval::{self, EvalError};
use crate::parameter_args::{ModelError, ParameterArgs};
use crate::source::{self, LoadArgs};

#[derive(Serialize)]
struct Output {
    model: String,
    /// The joints, in the order of the rows.
    joint_names: Vec<String>,
    /// The standard parameters Θ (columns of `regressor`).
    parameters: Vec<String>,
    /// Θ of the model (SI).
    nominal: Vec<f64>,
    /// The base parameters β (columns of `base_regressor`), each the combination it stands for.
    base_parameters: Vec<String>,
    /// β of the model.
    base_nominal: Vec<f64>,
    results: Vec<StateResult>,
}

#[derive(Serialize)]
struct StateResult {
    /// nv × p: τ = Y Θ [N m or N].
    regressor: Vec<Vec<f64>>,
    /// nv × r: τ = Y_base β.
    base_regressor: Vec<Vec<f64>>,
}

/// What went wrong in `regressor`.
#[derive(Debug, thiserror::Error)]
pub enum RegressorError {
    /// The model did not load.
    #[error(transparent)]
    Source(#[from] source::SourceError),
    /// The model cannot be identified.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The states file is wrong.
    #[error(transparent)]
    States(#[from] EvalError),
    /// Writing the output failed.
    #[error("cannot write the output: {0}")]
    Output(#[from] serde_json::Error),
}

/// Runs `lagrange regressor`.
pub fn run(
    model_path: &Path,
    states: &Path,
    pretty: bool,
    args: &ParameterArgs,
    load: &LoadArgs,
) -> Result<(), RegressorError> {
    let loaded = source::load(model_path, load)?;
    for warning in loaded.warnings() {
        eprintln!("warning: {warning}");
    }
    let model = loaded.model();
    let (parameters, base) = args.parameters(model)?;
    let (order, states) = eval::read_model_states(model, states)?;
    let mut data = Data::new(model);
    let mut y = DMatrix::zeros(model.nv(), parameters.len());
    let rows = |m: &DMatrix<f64>| order.iter().map(|&r| m.row(r).iter().copied().collect()).collect();
    let results = states
        .iter()
        .map(|(q, qd, qdd)| {
            regressor(model, &mut data, &parameters, q, qd, qdd, &mut y);
            StateResult { regressor: rows(&y), base_regressor: rows(&base.reduce(&y)) }
        })
        .collect();
    let nominal = parameters.values(model);
    let output = Output {
        model: loaded.name.clone(),
        joint_names: order.iter().map(|&k| model.dof_joint(k).name.clone()).collect(),
        parameters: parameters.names().to_vec(),
        nominal: nominal.iter().copied().collect(),
        base_parameters: base.names().to_vec(),
        base_nominal: base.project(&nominal).iter().copied().collect(),
        results,
    };
    eval::write_json(&output, pretty)?;
    Ok(())
}
