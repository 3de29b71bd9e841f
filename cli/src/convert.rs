//! `lagrange convert`: a robot description as URDF, or as URDF plus a `*.robot.toml`
//! with what URDF cannot say.

use std::path::{Path, PathBuf};

use clap::{Args, ValueEnum};
use lagrange_cad::write::to_robot_toml;

use crate::check::write_urdf;
use crate::source::{self, LoadArgs, SourceError};

/// What `lagrange convert` writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Target {
    /// A URDF file.
    Urdf,
    /// A URDF file and a `.robot.toml` beside it whose `source` it is, with the actuators.
    #[value(name = "robot.toml")]
    RobotToml,
}

/// Options of `lagrange convert`.
#[derive(Args, Clone, Debug)]
pub struct ConvertArgs {
    /// The format to write.
    #[arg(long, value_enum)]
    pub to: Target,
    /// The file to write (`NAME.urdf`, or `NAME.robot.toml` with `NAME.urdf` beside
    /// it); by default the input's name with the new extension, in the input's folder.
    #[arg(long, short, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

/// Runs `lagrange convert`; prints the import warnings on stderr and the files written.
pub fn run(path: &Path, args: &ConvertArgs, load: &LoadArgs) -> Result<(), SourceError> {
    let description = source::load(path, load)?;
    let (robot, format) = (description.robot, description.format.name());
    for warning in &robot.report.warnings {
        eprintln!("warning: {warning}");
    }
    if args.to == Target::Urdf {
        for warning in urdf_losses(&robot.model) {
            eprintln!("warning: {warning}");
        }
    }
    let extension = match args.to {
        Target::Urdf => "urdf",
        Target::RobotToml => "robot.toml",
    };
    let output = args.output.clone().unwrap_or_else(|| default_output(path, robot.model.name(), extension));
    let stem = output.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let stem = stem.strip_suffix(".robot.toml").or_else(|| stem.strip_suffix(".urdf")).unwrap_or(&stem).to_string();
    let urdf_path = match args.to {
        Target::Urdf => output.clone(),
        Target::RobotToml => output.with_file_name(format!("{stem}.urdf")),
    };
    write_urdf(&robot, &urdf_path)?;
    println!("Wrote {} (from {format}: {} moving joints)", urdf_path.display(), robot.model.n_joints());
    if args.to == Target::RobotToml {
        let text = to_robot_toml(&robot.model, &format!("{stem}.urdf"));
        std::fs::write(&output, text).map_err(|source| SourceError::Write { path: output.clone(), source })?;
        println!("Wrote {}", output.display());
    }
    Ok(())
}

/// What a URDF cannot say about `model`: a gravity other than URDF readers' (0, 0,
/// −9.81) m/s², and loop closures (named). Couplings are written as `<mimic>`.
pub fn urdf_losses(model: &lagrange::Model) -> Vec<String> {
    let mut out = Vec::new();
    let g = model.gravity();
    if g != nalgebra::Vector3::new(0.0, 0.0, -9.81) {
        out.push(format!(
            "URDF cannot state gravity: the model's ({}, {}, {}) m/s² is lost (readers take (0, 0, -9.81)); `--to robot.toml` keeps it",
            g.x, g.y, g.z
        ));
    }
    if !model.loops().is_empty() {
        let names: Vec<String> =
            model.loops().iter().map(|l| format!("`{}` ({})", l.name(), l.kind().name())).collect();
        let verb = if names.len() == 1 { "is" } else { "are" };
        out.push(format!(
            "URDF cannot state loop closures: {} {verb} lost (the URDF is the spanning tree); `--to robot.toml` keeps them as [[loop]]",
            names.join(", ")
        ));
    }
    out
}

/// `dir/name.EXT` for input `dir/name.xml` (a built-in: `NAME.EXT` here).
fn default_output(path: &Path, robot_name: &str, extension: &str) -> PathBuf {
    let text = path.to_string_lossy();
    if text.starts_with("builtin:") {
        return PathBuf::from(format!("{robot_name}.{extension}"));
    }
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let stem = [".robot.toml", ".urdf.xacro", ".xacro", ".urdf", ".xml"]
        .iter()
        .find_map(|suffix| name.strip_suffix(suffix))
        .unwrap_or(&name)
        .to_string();
    path.with_file_name(format!("{stem}.{extension}"))
}
