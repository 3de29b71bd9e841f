//! `lagrange opspace`: the dynamics of a frame in Cartesian space (chapter 5.3) at given
//! states — the task Jacobian and its derivative, Khatib's Λ, μ, p and, for a square
//! Jacobian, the chapter's D_X, C_X (erratum 4), φ_X — as JSON on stdout.
//!
//! The states file is `eval`'s (`q` and `qd` are read); D, C and φ are `eval`'s
//! `mass_matrix` (armatures included), `coriolis_matrix` and `gravity`.

use std::path::{Path, PathBuf};

use clap::{Args, ValueEnum};
use lagrange::{Data, FrameKind, Model, OperationalSpace, OperationalSpaceError, Task, TaskMatrix};
use nalgebra::DVector;
use serde::Serialize;

use crate::eval::{self, EvalError};
use crate::source::{self, LoadArgs};

/// The rows of a frame's Jacobian, by name.
const ROW_NAMES: [&str; 6] = ["x", "y", "z", "rx", "ry", "rz"];

/// The options of `lagrange opspace`.
#[derive(Args, Debug)]
pub struct OpspaceArgs {
    /// JSON file of states, as for `eval`: `{"joint_names": [...optional order...],
    /// "states": [{"q": [], "qd": []}]}`; missing vectors are zero; `-` reads standard input.
    #[arg(long)]
    states: PathBuf,
    /// The frame (a link or joint name) whose motion is the task; default: the last
    /// link of the last body.
    #[arg(long)]
    frame: Option<String>,
    /// The Jacobian rows of the task: `full` (all six), `position` (0–2) or
    /// `orientation` (3–5).
    #[arg(long, value_enum, default_value = "full", conflicts_with = "rows")]
    task: TaskRows,
    /// Any rows instead, in order: 0–2 the velocity x, y, z of the frame's origin, 3–5 the
    /// angular velocity about x, y, z (world axes); e.g. `0,1` for a planar arm's x, y.
    #[arg(long, value_delimiter = ',', value_name = "ROW,ROW,...")]
    rows: Option<Vec<usize>>,
    /// The largest condition number of the task Jacobian accepted; a state beyond it (a
    /// singular pose) is an error.
    #[arg(long, default_value_t = lagrange::DEFAULT_MAX_CONDITION, value_parser = parse_max_condition)]
    max_condition: f64,
    /// Pretty-print the JSON.
    #[arg(long)]
    pretty: bool,
}

/// The named row sets of `--task`.
#[derive(Clone, Copy, Debug, ValueEnum)]
enum TaskRows {
    /// Rows 0–5: position and orientation.
    Full,
    /// Rows 0–2: the position of the frame's origin.
    Position,
    /// Rows 3–5: the orientation.
    Orientation,
}

fn parse_max_condition(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(value) if value >= 1.0 => Ok(value),
        _ => Err(format!("`{text}` is not a condition number; expected a number ≥ 1, e.g. 1e8")),
    }
}

/// Why `opspace` stopped.
#[derive(Debug, thiserror::Error)]
pub enum OpspaceError {
    /// The model or the states file could not be read.
    #[error(transparent)]
    Eval(#[from] EvalError),
    /// `--frame` names no frame.
    #[error("the model has no frame `{name}`; its frames are {}", frames.join(", "))]
    UnknownFrame {
        /// The name given.
        name: String,
        /// The model's frames.
        frames: Vec<String>,
    },
    /// The model has loop closures or coupled joints.
    #[error(
        "{model} has loop closures or coupled joints; opspace evaluates open chains and trees (couplings are dropped with --mimic independent)"
    )]
    Constrained {
        /// The model's name.
        model: String,
    },
    /// `--rows` is not a set of rows.
    #[error("--rows: {0}")]
    Rows(OperationalSpaceError),
    /// More rows than degrees of freedom.
    #[error(
        "the task has {rows} rows but {model} has {dof} degrees of freedom; choose at most {dof} with --rows (e.g. --rows 0,1 for a planar arm's x, y) or --task position"
    )]
    TooManyRows {
        /// The model's name.
        model: String,
        /// The task's rows.
        rows: usize,
        /// The model's nv.
        dof: usize,
    },
    /// A state the task-space dynamics do not exist at.
    #[error("{path}: states[{state}]: frame `{frame}`, rows {rows:?}: {source}{hint}")]
    State {
        /// The states file.
        path: String,
        /// Index of the state.
        state: usize,
        /// The task's frame.
        frame: String,
        /// The task's rows.
        rows: Vec<usize>,
        /// What the library said.
        source: OperationalSpaceError,
        /// How to go on, if there is a way.
        hint: &'static str,
    },
    /// Writing the output failed.
    #[error("cannot write the output: {0}")]
    Output(#[from] serde_json::Error),
}

#[derive(Serialize)]
struct Output {
    model: String,
    dof: usize,
    /// The joints after a free-flyer's block, in the order of the Jacobian's columns.
    joint_names: Vec<String>,
    frame: String,
    rows: Vec<usize>,
    row_names: Vec<&'static str>,
    results: Vec<StateResult>,
}

/// One state's task-space dynamics; matrices as lists of rows.
#[derive(Serialize)]
struct StateResult {
    condition_number: f64,
    jacobian: Vec<Vec<f64>>,
    jacobian_dot: Vec<Vec<f64>>,
    lambda: Vec<Vec<f64>>,
    mu: Vec<f64>,
    p: Vec<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    d_x: Option<Vec<Vec<f64>>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    c_x: Option<Vec<Vec<f64>>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    phi_x: Option<Vec<f64>>,
}

/// Runs `lagrange opspace`.
pub fn run(model_path: &Path, args: &OpspaceArgs, load: &LoadArgs) -> Result<(), OpspaceError> {
    // As eval: coupled joints are independent unless asked.
    let load = LoadArgs { mimic: Some(load.mimic.unwrap_or(source::Mimic::Independent)), ..load.clone() };
    let loaded = source::load(model_path, &load).map_err(EvalError::from)?;
    for warning in loaded.warnings() {
        eprintln!("warning: {warning}");
    }
    let model = loaded.model();
    if model.has_constraints() {
        return Err(OpspaceError::Constrained { model: loaded.name.clone() });
    }
    let frame = frame(model, args.frame.as_deref())?;
    let task = task(args, frame)?.with_max_condition(args.max_condition);
    if task.rows().len() > model.nv() {
        let (model, rows, dof) = (loaded.name.clone(), task.rows().len(), model.nv());
        return Err(OpspaceError::TooManyRows { model, rows, dof });
    }
    let path = args.states.display().to_string();
    let file = eval::read_states_file(&args.states, "opspace", "`q`, `qd`")?;
    let unread =
        [("qdd", file.states.iter().any(|s| s.qdd.is_some())), ("tau", file.states.iter().any(|s| s.tau.is_some()))];
    for (key, _) in unread.iter().filter(|(_, present)| *present) {
        eprintln!("warning: {path}: ignoring field `{key}` of the states (opspace reads `q`, `qd`)");
    }
    let order = eval::Order::new(model, eval::joint_order(model, None, file.joint_names.as_deref(), &path)?);
    let mut data = Data::new(model);
    let mut results = Vec::with_capacity(file.states.len());
    for (index, state) in file.states.iter().enumerate() {
        let q = eval::configuration(model, &order, state, &path, index)?;
        let qd = eval::to_model_order(&state.qd, &order.v, DVector::zeros(model.nv()), &path, index, "qd")?;
        let os = lagrange::operational_space(model, &mut data, &q, &qd, &task).map_err(|source| {
            let hint = match source {
                OperationalSpaceError::Singular { .. } => "; --max-condition sets the largest",
                _ => "",
            };
            let (frame, rows) = (model.frames()[frame].name.clone(), task.rows().to_vec());
            OpspaceError::State { path: path.clone(), state: index, frame, rows, source, hint }
        })?;
        results.push(state_result(os, &order.v));
    }
    let output = Output {
        model: loaded.name.clone(),
        dof: model.nv(),
        joint_names: order.joints.iter().map(|&k| model.joints()[k].name.clone()).collect(),
        frame: model.frames()[frame].name.clone(),
        rows: task.rows().to_vec(),
        row_names: task.rows().iter().map(|&r| ROW_NAMES[r]).collect(),
        results,
    };
    let stdout = std::io::stdout().lock();
    if args.pretty {
        serde_json::to_writer_pretty(stdout, &output)?;
    } else {
        serde_json::to_writer(stdout, &output)?;
    }
    println!();
    Ok(())
}

/// The frame `--frame` names, else the last link frame of the last body.
fn frame(model: &Model, name: Option<&str>) -> Result<usize, OpspaceError> {
    let Some(name) = name else {
        // Every body has the frame of its link.
        let last = model.n_bodies() - 1;
        return Ok(model.frames().iter().rposition(|f| f.body == last && f.kind == FrameKind::Link).unwrap_or(0));
    };
    model.frame_id(name).ok_or_else(|| OpspaceError::UnknownFrame {
        name: name.to_string(),
        frames: model.frames().iter().map(|f| f.name.clone()).collect(),
    })
}

/// The task of `--rows` or `--task`.
fn task(args: &OpspaceArgs, frame: usize) -> Result<Task, OpspaceError> {
    match (&args.rows, args.task) {
        (Some(rows), _) => Task::new(frame, rows).map_err(OpspaceError::Rows),
        (None, TaskRows::Full) => Ok(Task::full(frame)),
        (None, TaskRows::Position) => Ok(Task::position(frame)),
        (None, TaskRows::Orientation) => Ok(Task::orientation(frame)),
    }
}

/// One state's output, the Jacobians' columns in the file's order `columns`.
fn state_result(os: &OperationalSpace, columns: &[usize]) -> StateResult {
    let rows = |m: &TaskMatrix, columns: &[usize]| -> Vec<Vec<f64>> {
        m.row_iter().map(|row| columns.iter().map(|&c| row[c]).collect()).collect()
    };
    let task_columns: Vec<usize> = (0..os.rows()).collect();
    let square = |m: Option<TaskMatrix>| m.map(|m| rows(&m, &task_columns));
    StateResult {
        condition_number: os.condition_number(),
        jacobian: rows(&os.jacobian(), columns),
        jacobian_dot: rows(&os.jacobian_dot(), columns),
        lambda: rows(&os.lambda(), &task_columns),
        mu: os.mu().iter().copied().collect(),
        p: os.p().iter().copied().collect(),
        d_x: square(os.d_x()),
        c_x: square(os.c_x()),
        phi_x: os.phi_x().map(|v| v.iter().copied().collect()),
    }
}
