//! `lagrange eval`: the machine-readable dynamics contract of DESIGN.md, with
//! actuators in the Robotics Toolbox's conventions (`mass_matrix`, `rnea`, `aba`
//! include the armature r² I_m; `rnea`, `aba` the actuators' friction; `bias`,
//! `gravity`, `coriolis_matrix` never friction).
//!
//! A model with loop closures adds, per state, `constrained_aba` (q̈ with the loops
//! closed), `constraint_forces` (Jᵀ λ) and `loop_residual`; the tree's quantities stay
//! as they are. With `--mimic coupled` (the default is `independent`, Pinocchio's) the
//! output is the reduced model of [`crate::eval_reduction`]: `joint_names` without the
//! followers, `dof` their count, and `follower_forces` per state.

use std::collections::{BTreeMap, BTreeSet};
use std::io::Read;
use std::path::Path;

use lagrange::{Data, Model};
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::eval_reduction::Reduction;
use crate::friction_args::FrictionArgs;
use crate::source::{self, LoadArgs};

/// The states file (also `opspace`'s). Other fields (a reference file's outputs, say)
/// are ignored with a warning.
#[derive(Deserialize)]
pub(crate) struct StatesFile {
    /// Order of the joint vectors in this file and in the output.
    pub(crate) joint_names: Option<Vec<String>>,
    pub(crate) states: Vec<State>,
    #[serde(flatten)]
    other: BTreeMap<String, serde_json::Value>,
}

/// One state; a missing vector is zero.
#[derive(Deserialize)]
pub(crate) struct State {
    q: Option<Vec<f64>>,
    pub(crate) qd: Option<Vec<f64>>,
    pub(crate) qdd: Option<Vec<f64>>,
    pub(crate) tau: Option<Vec<f64>>,
    #[serde(flatten)]
    other: BTreeMap<String, serde_json::Value>,
}

#[derive(Serialize)]
struct Output {
    model: String,
    /// nv.
    dof: usize,
    nq: usize,
    nv: usize,
    /// The joints after the free-flyer's block, in the order of the vectors.
    joint_names: Vec<String>,
    gravity: [f64; 3],
    /// The loop closures, when the model has some.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    loops: Vec<String>,
    /// The coupled joints left out of the vectors (`--mimic coupled`).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    followers: Vec<String>,
    results: Vec<StateResult>,
}

#[derive(Serialize)]
struct StateResult {
    rnea: Vec<f64>,
    mass_matrix: Vec<Vec<f64>>,
    bias: Vec<f64>,
    gravity: Vec<f64>,
    aba: Vec<f64>,
    coriolis_matrix: Vec<Vec<f64>>,
    kinetic_energy: f64,
    potential_energy: f64,
    /// [rad/s² or m/s²] q̈ with the loops closed (models with loops).
    #[serde(skip_serializing_if = "Option::is_none")]
    constrained_aba: Option<Vec<f64>>,
    /// [N m or N] Jᵀ λ, the joint forces the loop closures apply.
    #[serde(skip_serializing_if = "Option::is_none")]
    constraint_forces: Option<Vec<f64>>,
    /// [m or rad] the state's largest closure residual (0 on the manifold).
    #[serde(skip_serializing_if = "Option::is_none")]
    loop_residual: Option<f64>,
    /// [N m or N] each follower's joint force holding it to its leader (`--mimic coupled`).
    #[serde(skip_serializing_if = "Option::is_none")]
    follower_forces: Option<Vec<f64>>,
}

/// What is wrong with a states file.
#[derive(Debug, thiserror::Error)]
pub enum EvalError {
    /// The model did not load.
    #[error(transparent)]
    Source(#[from] source::SourceError),
    /// The states file could not be read.
    #[error("cannot read states file {path}: {source}")]
    Read {
        /// The file.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The states file is not the expected JSON.
    #[error(
        "{path}:{line}:{column}: {message}; expected {{\"joint_names\": [...optional...], \"states\": [{{\"q\": [], \"qd\": [], \"qdd\": [], \"tau\": []}}]}}"
    )]
    Json {
        /// The file.
        path: String,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// serde_json's message.
        message: String,
    },
    /// `joint_names` is not a permutation of the model's joints.
    #[error("{path}: joint_names {problem}; the model's joints are {}", model_joints.join(", "))]
    JointNames {
        /// The file.
        path: String,
        /// What is wrong.
        problem: String,
        /// The model's joint names.
        model_joints: Vec<String>,
    },
    /// A quaternion of `q` is not of unit length.
    #[error(
        "{path}: states[{state}].q: the quaternion of joint `{joint}` (entries {first}–{last}, [qx, qy, qz, qw]) has norm {norm}; expected a unit quaternion"
    )]
    Quaternion {
        /// The file.
        path: String,
        /// Index of the state.
        state: usize,
        /// The joint.
        joint: String,
        /// 0-based index of its first entry in the file's `q`.
        first: usize,
        /// 0-based index of its last entry.
        last: usize,
        /// Its norm.
        norm: f64,
    },
    /// A vector has the wrong length.
    #[error("{path}: states[{state}].{field} {problem}")]
    Vector {
        /// The file.
        path: String,
        /// Index of the state.
        state: usize,
        /// `q`, `qd`, `qdd` or `tau`.
        field: &'static str,
        /// What is wrong.
        problem: String,
    },
    /// Writing the output failed.
    #[error("cannot write the output: {0}")]
    Output(#[from] serde_json::Error),
}

/// Runs `lagrange eval`.
pub fn run(
    model_path: &Path,
    states_path: &Path,
    urdf_dynamics: bool,
    pretty: bool,
    friction: &FrictionArgs,
    load: &LoadArgs,
) -> Result<(), EvalError> {
    // Pinocchio's contract: coupled joints are independent unless asked.
    let load = LoadArgs { mimic: Some(load.mimic.unwrap_or(source::Mimic::Independent)), ..load.clone() };
    let loaded = source::load(model_path, &load)?;
    for warning in loaded.warnings() {
        eprintln!("warning: {warning}");
    }
    let model = &friction.apply(loaded.model());
    let urdf_dynamics = urdf_dynamics && !friction.no_friction;
    let path = states_path.display().to_string();
    let file = read_states_file(states_path, "eval", "`q`, `qd`, `qdd`, `tau`")?;
    let reduction = Reduction::new(model);
    let order = Order::new(model, joint_order(model, reduction.as_ref(), file.joint_names.as_deref(), &path)?);
    let mut data = Data::new(model);
    let mut results = Vec::with_capacity(file.states.len());
    for (index, state) in file.states.iter().enumerate() {
        let vector = |field: &'static str, values: &Option<Vec<f64>>| {
            to_model_order(values, &order.v, DVector::zeros(model.nv()), &path, index, field)
        };
        let mut q = configuration(model, &order, state, &path, index)?;
        let (mut qd, mut qdd) = (vector("qd", &state.qd)?, vector("qdd", &state.qdd)?);
        let tau = vector("tau", &state.tau)?;
        if let Some(r) = &reduction {
            r.expand_configuration(&mut q);
            r.expand_velocity(&mut qd);
            r.expand_velocity(&mut qdd);
        }
        warn_open(model, &mut data, &q, &path, index);
        let input = Input { q: &q, qd: &qd, qdd: &qdd, tau: &tau };
        results.push(evaluate(model, &mut data, &order.v, &input, reduction.as_ref(), urdf_dynamics));
    }
    let g = model.gravity();
    let output = Output {
        model: loaded.name.clone(),
        dof: order.v.len(),
        nq: order.q.len(),
        nv: order.v.len(),
        joint_names: order.joints.iter().map(|&k| model.joints()[k].name.clone()).collect(),
        gravity: [g.x, g.y, g.z],
        loops: model.loops().iter().map(|l| l.name().to_string()).collect(),
        followers: if reduction.is_some() {
            model.couplings().iter().map(|c| c.spec.follower.clone()).collect()
        } else {
            Vec::new()
        },
        results,
    };
    write_json(&output, pretty)?;
    Ok(())
}

/// `value` as JSON on stdout (pretty-printed when `pretty`), then a newline.
pub(crate) fn write_json(value: &impl Serialize, pretty: bool) -> Result<(), serde_json::Error> {
    let stdout = std::io::stdout().lock();
    if pretty {
        serde_json::to_writer_pretty(stdout, value)?;
    } else {
        serde_json::to_writer(stdout, value)?;
    }
    println!();
    Ok(())
}

/// States (q, q̇, q̈) in a model's coordinates.
pub(crate) type States = Vec<(DVector<f64>, DVector<f64>, DVector<f64>)>;

/// The states of the file at `path` in `model`'s coordinates (q, q̇, q̈; missing
/// vectors zero) and the joints in the file's order (`joint_names`, else the model's):
/// the states file of `eval`, for a model without couplings (`regressor` reads it).
pub(crate) fn read_model_states(model: &Model, path: &Path) -> Result<(Vec<usize>, States), EvalError> {
    let name = path.display().to_string();
    let file = read_states_file(path, "regressor", "`q`, `qd`, `qdd`")?;
    let order = Order::new(model, joint_order(model, None, file.joint_names.as_deref(), &name)?);
    let mut states = Vec::with_capacity(file.states.len());
    for (index, state) in file.states.iter().enumerate() {
        let vector = |field: &'static str, values: &Option<Vec<f64>>| {
            to_model_order(values, &order.v, DVector::zeros(model.nv()), &name, index, field)
        };
        let q = configuration(model, &order, state, &name, index)?;
        states.push((q, vector("qd", &state.qd)?, vector("qdd", &state.qdd)?));
    }
    Ok((order.v, states))
}

/// Warns when state `index`'s configuration leaves a loop closure open (its
/// `constrained_aba` is then that of an open configuration).
fn warn_open(model: &Model, data: &mut Data, q: &DVector<f64>, path: &str, index: usize) {
    if model.loops().is_empty() {
        return;
    }
    let residual = lagrange::constraint_residual(model, data, q).amax();
    if residual > lagrange::constraint::CLOSURE_TOLERANCE {
        eprintln!(
            "warning: {path}: state {index}: q leaves the loops open by {residual:.3e} (m or rad); constrained_aba is that of the open configuration"
        );
    }
}

/// Names the fields of the states file that `command` does not read (`state_fields`
/// being those of a state it reads).
fn warn_ignored(file: &StatesFile, path: &str, command: &str, state_fields: &str) {
    for key in file.other.keys() {
        eprintln!("warning: {path}: ignoring field `{key}` ({command} reads `joint_names` and `states`)");
    }
    let state_keys: BTreeSet<&String> = file.states.iter().flat_map(|s| s.other.keys()).collect();
    for key in state_keys {
        eprintln!("warning: {path}: ignoring field `{key}` of the states ({command} reads {state_fields})");
    }
}

/// The states file at `states_path` (`-` is standard input), parsed; warns about the
/// fields that neither the file's layout nor a state's (`q`, `qd`, `qdd`, `tau`) has,
/// naming what `command` reads of a state (`state_fields`).
pub(crate) fn read_states_file(states_path: &Path, command: &str, state_fields: &str) -> Result<StatesFile, EvalError> {
    let path = states_path.display().to_string();
    let text = read_states(states_path).map_err(|source| EvalError::Read { path: path.clone(), source })?;
    let file: StatesFile = serde_json::from_str(&text).map_err(|e| EvalError::Json {
        path: path.clone(),
        line: e.line(),
        column: e.column(),
        message: e.to_string().split(" at line").next().unwrap_or_default().to_string(),
    })?;
    warn_ignored(&file, &path, command, state_fields);
    Ok(file)
}

/// State `index`'s configuration in the model's order: the neutral one when absent,
/// its quaternions checked.
pub(crate) fn configuration(
    model: &Model,
    order: &Order,
    state: &State,
    path: &str,
    index: usize,
) -> Result<DVector<f64>, EvalError> {
    let q = to_model_order(&state.q, &order.q, lagrange::configuration::neutral(model), path, index, "q")?;
    check_quaternions(model, order, &q, path, index)?;
    Ok(q)
}

fn read_states(path: &Path) -> std::io::Result<String> {
    if path == Path::new("-") {
        let mut text = String::new();
        std::io::stdin().read_to_string(&mut text)?;
        Ok(text)
    } else {
        std::fs::read_to_string(path)
    }
}

/// The joints the file's `joint_names` lists: every joint but a free-flyer root,
/// whose block always comes first.
fn listed_joints(model: &Model, reduction: Option<&Reduction>) -> Vec<usize> {
    let follows = |k: usize| reduction.is_some_and(|r| r.is_follower(model.idx_v(k)));
    (usize::from(model.has_floating_base())..model.n_joints()).filter(|&k| !follows(k)).collect()
}

/// The model's joint indices in the file's order (`joint_names`, else the model's),
/// without the free-flyer root.
pub(crate) fn joint_order(
    model: &Model,
    reduction: Option<&Reduction>,
    names: Option<&[String]>,
    path: &str,
) -> Result<Vec<usize>, EvalError> {
    let listed = listed_joints(model, reduction);
    let Some(names) = names else {
        return Ok(listed);
    };
    let model_joints = || listed.iter().map(|&k| model.joints()[k].name.clone()).collect();
    let problem =
        |problem: String| EvalError::JointNames { path: path.to_string(), problem, model_joints: model_joints() };
    let mut order = Vec::with_capacity(names.len());
    for name in names {
        let index = model.joint_index(name).filter(|k| listed.contains(k)).ok_or_else(|| {
            let what = if reduction.is_some() { " (nor a coupled follower)" } else { "" };
            problem(format!("names `{name}`, which is not a moving joint of the model after the root{what}"))
        })?;
        if order.contains(&index) {
            return Err(problem(format!("names `{name}` twice")));
        }
        order.push(index);
    }
    if order.len() != listed.len() {
        let missing: Vec<String> =
            listed.iter().filter(|k| !order.contains(k)).map(|&k| model.joints()[k].name.clone()).collect();
        return Err(problem(format!("lacks {}", missing.join(", "))));
    }
    Ok(order)
}

/// The file's layout: the free-flyer root's block first (7 q, 6 v), then each joint of
/// `joints` with its own entries (1, or 4 q and 3 v for a spherical joint).
pub(crate) struct Order {
    /// Model joint indices after the root, in the file's order.
    pub(crate) joints: Vec<usize>,
    /// `v[k]`: the model's index of the file's k-th velocity entry.
    pub(crate) v: Vec<usize>,
    /// `q[k]`: the model's index of the file's k-th configuration entry.
    q: Vec<usize>,
}

impl Order {
    pub(crate) fn new(model: &Model, joints: Vec<usize>) -> Self {
        let root = usize::from(model.has_floating_base());
        let (mut v, mut q) = (Vec::with_capacity(model.nv()), Vec::with_capacity(model.nq()));
        for k in (0..root).chain(joints.iter().copied()) {
            let kind = model.joints()[k].kind;
            v.extend(model.idx_v(k)..model.idx_v(k) + kind.nv());
            q.extend(model.idx_q(k)..model.idx_q(k) + kind.nq());
        }
        Self { joints, v, q }
    }
}

/// The file's `values` in the model's order (`map`, see [`Order`]); `default` when absent.
pub(crate) fn to_model_order(
    values: &Option<Vec<f64>>,
    map: &[usize],
    default: DVector<f64>,
    path: &str,
    state: usize,
    field: &'static str,
) -> Result<DVector<f64>, EvalError> {
    let Some(values) = values else {
        return Ok(default);
    };
    let mut v = default;
    let error = |problem: String| EvalError::Vector { path: path.to_string(), state, field, problem };
    if values.len() != map.len() {
        let per = if field == "q" { "configuration coordinates" } else { "degrees of freedom" };
        return Err(error(format!("has {} entries, expected {} ({per})", values.len(), map.len())));
    }
    for (k, &model_index) in map.iter().enumerate() {
        v[model_index] = values[k];
    }
    Ok(v)
}

/// Every quaternion of `q` has unit length within 1e-6 (the algorithms normalise
/// what is left).
fn check_quaternions(
    model: &Model,
    order: &Order,
    q: &DVector<f64>,
    path: &str,
    state: usize,
) -> Result<(), EvalError> {
    for (k, joint) in model.joints().iter().enumerate() {
        let Some(range) = lagrange::configuration::quaternion_range(joint.kind, model.idx_q(k)) else { continue };
        let norm = q.rows(range.start, 4).norm();
        if (norm - 1.0).abs() > 1e-6 {
            let first = order.q.iter().position(|&i| i == range.start).unwrap_or(range.start);
            return Err(EvalError::Quaternion {
                path: path.to_string(),
                state,
                joint: joint.name.clone(),
                first,
                last: first + 3,
                norm,
            });
        }
    }
    Ok(())
}

/// One state, in the model's full coordinates (followers expanded).
struct Input<'a> {
    q: &'a DVector<f64>,
    qd: &'a DVector<f64>,
    qdd: &'a DVector<f64>,
    tau: &'a DVector<f64>,
}

/// Every quantity of the contract at one state. Friction (the actuators', and the
/// URDF's `<dynamics>` when `urdf_dynamics`) enters `rnea` and `aba` only, with the
/// Robotics Toolbox's sign: `rnea` = D q̈ + C q̇ + φ + friction(q̇) and `aba` solves
/// that equation for q̈. The armature r² I_m is in D(q) itself. With a `reduction`
/// every vector and matrix is the reduced model's.
fn evaluate(
    model: &Model,
    data: &mut Data,
    order: &[usize],
    input: &Input,
    reduction: Option<&Reduction>,
    urdf_dynamics: bool,
) -> StateResult {
    let Input { q, qd, qdd, tau } = *input;
    let friction = friction(model, qd, urdf_dynamics);
    let rnea = lagrange::rnea(model, data, q, qd, qdd) + &friction;
    let mass_matrix = lagrange::crba(model, data, q).clone();
    let bias = lagrange::bias(model, data, q, qd).clone();
    let gravity = lagrange::gravity_vector(model, data, q).clone();
    let coriolis = lagrange::coriolis_matrix(model, data, q, qd).clone();
    let (vector, matrix) = (
        |v: &DVector<f64>| reorder(&reduction.map_or_else(|| v.clone(), |r| r.reduce_vector(v)), order),
        |m: &DMatrix<f64>| reorder_matrix(&reduction.map_or_else(|| m.clone(), |r| r.reduce_matrix(m)), order),
    );
    let aba = match reduction {
        None => lagrange::aba(model, data, q, qd, &(tau - &friction)).clone(),
        Some(r) => r.solve(&r.reduce_matrix(&mass_matrix), &(tau - r.reduce_vector(&(&bias + &friction)))),
    };
    let mut result = StateResult {
        rnea: vector(&rnea),
        mass_matrix: matrix(&mass_matrix),
        bias: vector(&bias),
        gravity: vector(&gravity),
        aba: reorder(&aba, order),
        coriolis_matrix: matrix(&coriolis),
        kinetic_energy: lagrange::kinetic_energy(model, data, q, qd),
        potential_energy: lagrange::potential_energy(model, data, q),
        constrained_aba: None,
        constraint_forces: None,
        loop_residual: None,
        follower_forces: None,
    };
    if model.has_constraints() {
        // The couplings are rows too: q̈ = G q̈_r, and Gᵀ Jᵀ λ keeps the loops' forces only.
        let qdd = lagrange::constrained_aba(model, data, q, qd, &(tau - &friction)).clone();
        let forces = data.constraints.forces.clone();
        let couplings = model.couplings().len();
        let multipliers = &data.constraints.multipliers;
        let follower_forces = multipliers.rows(multipliers.len() - couplings, couplings).iter().copied().collect();
        if !model.loops().is_empty() {
            result.constrained_aba = Some(reorder(&qdd, order));
            result.constraint_forces = Some(vector(&forces));
            result.loop_residual = Some(lagrange::constraint_residual(model, data, q).amax());
        }
        if reduction.is_some() {
            result.follower_forces = Some(follower_forces);
        }
    }
    result
}

/// [N m or N] the joint-side friction torque at joint speeds `qd`: each actuator's
/// (r² B_m + B_l) q̇ + (|r| T_c + T_c,joint) at the level of sgn q̇ (Stribeck rise
/// included; zero at rest), plus with `urdf_dynamics` the URDF's
/// damping · q̇ + friction · sgn q̇.
fn friction(model: &Model, qd: &DVector<f64>, urdf_dynamics: bool) -> DVector<f64> {
    DVector::from_iterator(
        model.nv(),
        (0..model.nv()).map(|k| (model.dof_joint(k), qd[k])).map(|(joint, v)| {
            let declared = if urdf_dynamics {
                let sign = if v > 0.0 {
                    1.0
                } else if v < 0.0 {
                    -1.0
                } else {
                    0.0
                };
                joint.dynamics.damping * v + joint.dynamics.friction * sign
            } else {
                0.0
            };
            joint.actuator.friction_torque(v) + declared
        }),
    )
}

fn reorder(v: &DVector<f64>, order: &[usize]) -> Vec<f64> {
    order.iter().map(|&k| v[k]).collect()
}

fn reorder_matrix(m: &DMatrix<f64>, order: &[usize]) -> Vec<Vec<f64>> {
    order.iter().map(|&r| order.iter().map(|&c| m[(r, c)]).collect()).collect()
}
