//! `lagrange`: inspect robot descriptions and evaluate their dynamics.

mod bench;
mod bench_against;
mod bench_states;
mod check;
mod command_spec;
mod compare_plot;
mod compare_rapier;
mod compare_scene;
mod convert;
mod eval;
mod eval_reduction;
mod excite;
mod font;
mod friction_args;
mod identify;
mod identify_log;
mod identify_plot;
mod ikine;
mod inspect;
mod opspace;
mod parameter_args;
mod path;
mod path_plot;
mod plot;
mod regressor;
mod scene;
mod simulate;
mod source;
mod trajectory;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Reduced-coordinate robot dynamics from URDF, xacro, Simscape Multibody XML, robot.toml or
/// a built-in robot: inspect and check a robot, convert it, evaluate its dynamics, simulate it.
#[derive(Parser)]
#[command(name = "lagrange", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Print the tree of links and joints with kinds, axes, limits and masses, the
    /// total mass and centre of mass, each joint's actuator (gear ratio, rotor inertia
    /// and armature, friction, DC motor), the named poses and initial state, and every
    /// import warning.
    Inspect {
        /// A URDF (or xacro), a Simscape Multibody XML, a `.robot.toml` or `builtin:NAME`
        /// (a built-in robot such as `builtin:puma560`).
        model: PathBuf,
        #[command(flatten)]
        load: source::LoadArgs,
    },
    /// Evaluate the dynamics (RNEA, D(q), bias, gravity, ABA, C(q, q̇), energies) at
    /// given states and print them as JSON on stdout (warnings go to stderr).
    /// Actuators follow the Robotics Toolbox: the armature r² I_m is in `mass_matrix`,
    /// `rnea` and `aba`; the friction r² B q̇ + |r| T_c± (level by the sign of q̇, none
    /// at rest) in `rnea` and `aba` only.
    Eval {
        /// A URDF (or xacro), a Simscape Multibody XML, a `.robot.toml` or `builtin:NAME`
        /// (a built-in robot such as `builtin:puma560`).
        model: PathBuf,
        /// JSON file: `{"joint_names": [...optional order...], "states": [{"q": [], "qd": [], "qdd": [], "tau": []}]}`;
        /// missing vectors are zero; `-` reads standard input.
        #[arg(long)]
        states: PathBuf,
        /// Include the URDF's `<dynamics damping friction>` in `rnea` and `aba`
        /// (viscous damping · q̇ + friction · sgn q̇).
        #[arg(long)]
        urdf_dynamics: bool,
        /// Pretty-print the JSON.
        #[arg(long)]
        pretty: bool,
        #[command(flatten)]
        friction: friction_args::FrictionArgs,
        #[command(flatten)]
        load: source::LoadArgs,
    },
    /// The dynamics of a frame in Cartesian space (chapter 5.3) at given states, as JSON:
    /// the task Jacobian J (rows x, y, z, rx, ry, rz in world axes) and J̇, Λ = (J D⁻¹ Jᵀ)⁻¹,
    /// μ and p (Λ Ẍ + μ + p = F with τ = Jᵀ F) and, for a square J, the chapter's D_X, C_X
    /// (erratum 4) and φ_X. A singular pose is an error that gives the condition number.
    Opspace {
        /// A URDF (or xacro), a Simscape Multibody XML, a `.robot.toml` or `builtin:NAME`.
        model: PathBuf,
        #[command(flatten)]
        args: opspace::OpspaceArgs,
        #[command(flatten)]
        load: source::LoadArgs,
    },
    /// Simulate the robot under its commands (motors, friction, stops) and write the
    /// trajectory as CSV and a PNG plot; a progress bar shows long runs. Defaults: the
    /// model's default pose (qz for the Puma 560) at rest, zero torque, RK4, dt = 1 ms,
    /// 10 s.
    Simulate {
        /// A URDF (or xacro), a Simscape Multibody XML, a `.robot.toml` or `builtin:NAME`
        /// (a built-in robot such as `builtin:puma560`).
        model: PathBuf,
        #[command(flatten)]
        args: simulate::SimulateArgs,
        #[command(flatten)]
        load: source::LoadArgs,
    },
    /// Check that the robot can be simulated: every import warning and physical defect
    /// (impossible or implausible inertias, mirrored parts, massless moving links,
    /// millimetre meshes, a centre of mass outside its mesh, inverted limits, missing
    /// meshes) with its fix. Exit status 0 when the model can be simulated, 1 when it
    /// cannot (an import error, or a defect such as a non-positive-definite inertia on
    /// a moving link). `--repair` applies fixes and reports each one.
    Check {
        /// A URDF (or xacro), a Simscape Multibody XML, a `.robot.toml` or `builtin:NAME`.
        model: PathBuf,
        #[command(flatten)]
        args: check::CheckArgs,
        #[command(flatten)]
        load: source::LoadArgs,
    },
    /// Write the robot in another format: `--to urdf` (a Simscape export becomes a URDF
    /// with its meshes referenced relatively) or `--to robot.toml` (a URDF and a
    /// robot.toml with the actuators beside it).
    Convert {
        /// A URDF (or xacro), a Simscape Multibody XML, a `.robot.toml` or `builtin:NAME`.
        model: PathBuf,
        #[command(flatten)]
        args: convert::ConvertArgs,
        #[command(flatten)]
        load: source::LoadArgs,
    },
    /// Build the robot a second time from rapier3d multibody joints and compare (rigid
    /// bodies and rotor inertia; no friction, motors or stops): q̈ at rest at random
    /// poses (dt = 1e-4 s), q̈ in motion as dt shrinks, 1 s trajectories under gravity
    /// (and --torques) with a convergence study from 1/240 s to 1/7680 s and the energy
    /// drift of each simulator. Exit status 1 when the at-rest q̈ differ by more than
    /// 1e-3 (relative) or the fitted convergence order is below 0.8. With --scene NAME
    /// instead of a model: a scene with contact or a floating base on both sides.
    CompareRapier {
        /// A URDF (or xacro), a Simscape Multibody XML, a `.robot.toml` or `builtin:NAME`
        /// (a built-in robot such as `builtin:puma560`); not with --scene.
        #[arg(required_unless_present = "scene")]
        model: Option<PathBuf>,
        #[command(flatten)]
        args: compare_rapier::CompareRapierArgs,
        #[command(flatten)]
        load: source::LoadArgs,
    },
    /// Print the regressor Y(q, q̇, q̈) of τ = Y Θ (5.40) at given states as JSON, with the
    /// standard parameters Θ (ten per body, body frame, about its origin; armature and
    /// friction per joint), the base parameters β (the combinations the torques
    /// determine) and the model's values of both.
    Regressor {
        /// A URDF (or xacro), a Simscape Multibody XML, a `.robot.toml` or `builtin:NAME`.
        model: PathBuf,
        /// JSON file of `eval`: `{"joint_names": [...optional...], "states": [{"q": [], "qd": [], "qdd": []}]}`; `-` reads standard input.
        #[arg(long)]
        states: PathBuf,
        /// Pretty-print the JSON.
        #[arg(long)]
        pretty: bool,
        #[command(flatten)]
        parameters: parameter_args::ParameterArgs,
        #[command(flatten)]
        load: source::LoadArgs,
    },
    /// Write an exciting trajectory for identification as CSV: a Fourier series within
    /// the joint limits, optimised for the condition number of the base regressor,
    /// with the model's torques along it.
    Excite {
        /// A URDF (or xacro), a Simscape Multibody XML, a `.robot.toml` or `builtin:NAME`.
        model: PathBuf,
        #[command(flatten)]
        args: excite::ExciteArgs,
        #[command(flatten)]
        load: source::LoadArgs,
    },
    /// Identify the base parameters from a log of q (q̇, q̈) and τ by weighted least
    /// squares (5.43): estimates with standard deviations, condition number, fit
    /// residual, physical consistency, validation error; optionally a plot and the
    /// identified model as robot.toml.
    Identify {
        /// A URDF (or xacro), a Simscape Multibody XML, a `.robot.toml` or `builtin:NAME`.
        model: PathBuf,
        #[command(flatten)]
        args: identify::IdentifyArgs,
        #[command(flatten)]
        load: source::LoadArgs,
    },
    /// Inverse kinematics: the joint positions putting a frame at a pose. The built-in
    /// Puma 560's end effector has the closed form of its eight configurations (the
    /// Toolbox's `ikine_a`); any other frame or robot is solved numerically within the
    /// joint limits (Levenberg–Marquardt, seeded starts).
    Ikine {
        /// A URDF (or xacro), a Simscape Multibody XML, a `.robot.toml` or `builtin:NAME`.
        model: PathBuf,
        #[command(flatten)]
        args: ikine::IkineArgs,
        #[command(flatten)]
        load: source::LoadArgs,
    },
    /// A Cartesian straight line (the Toolbox's `ctraj`: trapezoidal time scaling,
    /// orientation on the SO(3) geodesic) solved step by step into joint positions and
    /// velocities, each step's inverse kinematics seeded from the previous one; CSV for
    /// `simulate --command`, PNG plot.
    Trajectory {
        /// A URDF (or xacro), a Simscape Multibody XML, a `.robot.toml` or `builtin:NAME`.
        model: PathBuf,
        #[command(flatten)]
        args: path::PathArgs,
        #[command(flatten)]
        load: source::LoadArgs,
    },
    /// Time the hot algorithms (rnea, crba, aba, bias, coriolis_matrix, frame_jacobian
    /// of the last body's frame) and one 1 ms simulation step per integrator: median ns
    /// per call over seeded random states within the joint limits, as a table or
    /// `--json`. Coupled joints are independent, as for `eval`.
    Bench {
        /// A URDF (or xacro), a Simscape Multibody XML, a `.robot.toml` or `builtin:NAME`.
        model: PathBuf,
        #[command(flatten)]
        args: bench::BenchArgs,
        #[command(flatten)]
        load: source::LoadArgs,
    },
}

/// `compare-rapier`: the scene of `--scene`, or the model comparison of MODEL (clap
/// requires one of them).
fn compare_rapier_or_scene(
    model: Option<&std::path::Path>,
    args: &compare_rapier::CompareRapierArgs,
    load: &source::LoadArgs,
) -> Result<bool, String> {
    match (args.scene, model) {
        (Some(scene), _) => compare_scene::run(scene, args.json).map_err(|e| e.to_string()),
        (None, Some(model)) => compare_rapier::run(model, args, load).map_err(|e| e.to_string()),
        (None, None) => Err("give a MODEL or --scene NAME".to_string()),
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Inspect { model, load } => inspect::run(&model, &load).map_err(|e| e.to_string()),
        Command::Eval { model, states, urdf_dynamics, pretty, friction, load } => {
            eval::run(&model, &states, urdf_dynamics, pretty, &friction, &load).map_err(|e| e.to_string())
        }
        Command::Opspace { model, args, load } => opspace::run(&model, &args, &load).map_err(|e| e.to_string()),
        Command::Simulate { model, args, load } => simulate::run(&model, &args, &load).map_err(|e| e.to_string()),
        Command::Check { model, args, load } => match check::run(&model, &args, &load) {
            Ok(true) => Ok(()),
            // The report gives the verdict; no error message.
            Ok(false) => return ExitCode::FAILURE,
            Err(error) => Err(error.to_string()),
        },
        Command::Convert { model, args, load } => convert::run(&model, &args, &load).map_err(|e| e.to_string()),
        Command::CompareRapier { model, args, load } => match compare_rapier_or_scene(model.as_deref(), &args, &load) {
            Ok(true) => Ok(()),
            // The report says why; no error message.
            Ok(false) => return ExitCode::FAILURE,
            Err(error) => Err(error.to_string()),
        },
        Command::Regressor { model, states, pretty, parameters, load } => {
            regressor::run(&model, &states, pretty, &parameters, &load).map_err(|e| e.to_string())
        }
        Command::Excite { model, args, load } => excite::run(&model, &args, &load).map_err(|e| e.to_string()),
        Command::Identify { model, args, load } => identify::run(&model, &args, &load).map_err(|e| e.to_string()),
        Command::Ikine { model, args, load } => ikine::run(&model, &args, &load).map_err(|e| e.to_string()),
        Command::Trajectory { model, args, load } => path::run(&model, &args, &load).map_err(|e| e.to_string()),
        Command::Bench { model, args, load } => bench::run(&model, &args, &load).map_err(|e| e.to_string()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: {error}");
            ExitCode::FAILURE
        }
    }
}
