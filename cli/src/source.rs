//! Loading the MODEL argument of every command: a URDF (or xacro), a Simscape
//! Multibody XML, a `.robot.toml` or `builtin:NAME`.

use std::path::{Path, PathBuf};

use clap::{Args, ValueEnum};
use lagrange_cad::urdf::UrdfOptions;
use lagrange_cad::{Description, GravitySource};
use nalgebra::Vector3;

/// Options shared by every command that reads a model.
#[derive(Args, Clone, Debug)]
pub struct LoadArgs {
    /// A folder to search for `package://NAME/...` meshes (the folder NAME itself or
    /// a folder containing it); repeatable.
    #[arg(long = "package-path", value_name = "DIR")]
    pub package_paths: Vec<PathBuf>,
    /// Read mesh files outside the model's folder (its folder and the parent of that)
    /// and the package paths; by default they are reported and not read.
    #[arg(long)]
    pub allow_outside_paths: bool,
    /// Let the root link float: a free-flyer `root_joint` joins it to the world
    /// (Pinocchio's `JointModelFreeFlyer`; q gains [x y z qx qy qz qw] and q̇
    /// [vx vy vz wx wy wz] first, in the root link's axes).
    #[arg(long)]
    pub floating_base: bool,
    /// Read this SRDF (disabled collision pairs, group states as poses) instead of the
    /// one beside the URDF (`<stem>.srdf` in its folder or `../srdf/<stem>.srdf`);
    /// not for `builtin:` robots.
    #[arg(long, value_name = "FILE")]
    pub srdf: Option<PathBuf>,
    /// How URDF `<mimic>` joints move: `coupled`, each following its leader as
    /// q = multiplier · q_leader + offset, or `independent`, each a free coordinate of
    /// its own (as Pinocchio's buildModel reads them). The default is `coupled`, but
    /// `independent` for `eval` and `opspace`, whose contract is Pinocchio's.
    #[arg(long, value_enum, value_name = "MODE")]
    pub mimic: Option<Mimic>,
    /// Gravitational acceleration X,Y,Z [m/s², in the file's world frame] instead of
    /// the model's (a Simscape export takes its tool's default, a URDF (0, 0, −9.81)).
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_gravity, allow_hyphen_values = true)]
    pub gravity: Option<Gravity>,
}

/// How `<mimic>` joints move (`--mimic`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Mimic {
    /// Each follows its leader (an equality constraint).
    Coupled,
    /// Each is a free coordinate (the couplings are dropped).
    Independent,
}

/// [m/s², world frame] a gravity given on the command line (`--gravity X,Y,Z`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gravity(pub Vector3<f64>);

/// `X,Y,Z` as three finite numbers [m/s²]; the error says what was expected.
pub fn parse_gravity(text: &str) -> Result<Gravity, String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let expected = "expected three numbers X,Y,Z in m/s² (the file's world frame), e.g. 0,0,-9.81";
    if parts.len() != 3 {
        return Err(format!("`{text}` has {} components; {expected}", parts.len()));
    }
    let mut g = [0.0; 3];
    for (slot, part) in g.iter_mut().zip(&parts) {
        *slot = part
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("`{part}` in `{text}` is not a finite number; {expected}"))?;
    }
    Ok(Gravity(Vector3::new(g[0], g[1], g[2])))
}

impl LoadArgs {
    /// The import options these arguments give.
    fn urdf_options(&self) -> UrdfOptions {
        UrdfOptions {
            package_paths: self.package_paths.clone(),
            allow_outside_paths: self.allow_outside_paths,
            ..UrdfOptions::default()
        }
    }
}

/// Why a model could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum SourceError {
    /// The importer refused the file (boxed: import errors carry file, element and
    /// expectation, and every command's result would otherwise be that large).
    #[error(transparent)]
    Import(Box<lagrange_cad::error::ImportError>),
    /// `builtin:NAME` names no built-in robot.
    #[error("builtin:{name}: no built-in robot is called `{name}`; expected one of {}", list(.names))]
    UnknownBuiltin {
        /// The name given.
        name: String,
        /// The built-in robots.
        names: &'static [&'static str],
    },
    /// `--srdf` was given with a built-in robot, which has no link names from a file.
    #[error("builtin:{name}: --srdf {}: a built-in robot is not read with an SRDF; expected a URDF, Simscape or robot.toml MODEL", srdf.display())]
    SrdfWithBuiltin {
        /// The built-in's name.
        name: String,
        /// The SRDF given.
        srdf: PathBuf,
    },
    /// The repaired model could not be built.
    #[error("the repaired model cannot be built: {0}")]
    Repair(Box<lagrange::BuildError>),
    /// The model with a floating base could not be built.
    #[error("the floating-base model cannot be built: {0}")]
    Floating(Box<lagrange::BuildError>),
    /// An output file could not be written.
    #[error("{}: cannot write the file: {source}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// What the operating system said.
        source: std::io::Error,
    },
}

impl From<lagrange_cad::error::ImportError> for SourceError {
    fn from(error: lagrange_cad::error::ImportError) -> Self {
        SourceError::Import(Box::new(error))
    }
}

fn list(names: &[&str]) -> String {
    names.iter().map(|n| format!("builtin:{n}")).collect::<Vec<_>>().join(", ")
}

/// Loads the MODEL argument `path`: a description file in any format Lagrange reads
/// (told by its contents) or `builtin:NAME`. The caller shows the warnings.
pub fn load(path: &Path, args: &LoadArgs) -> Result<Description, SourceError> {
    let text = path.to_string_lossy();
    let description = match (text.strip_prefix("builtin:"), &args.srdf) {
        (Some(name), Some(srdf)) => {
            return Err(SourceError::SrdfWithBuiltin { name: name.to_string(), srdf: srdf.clone() });
        }
        (Some(name), None) => Description::builtin(name)
            .ok_or_else(|| SourceError::UnknownBuiltin { name: name.to_string(), names: lagrange::robots::names() })?,
        (None, Some(srdf)) => lagrange_cad::load_with_srdf(path, &args.urdf_options(), srdf)?,
        (None, None) => lagrange_cad::load(path, &args.urdf_options())?,
    };
    let mut description = apply_model_options(description, args);
    if !args.floating_base {
        return Ok(description);
    }
    description = description.with_floating_base().map_err(|e| SourceError::Floating(Box::new(e)))?;
    Ok(description)
}

/// `--mimic independent` drops the couplings; `--gravity` replaces the gravity.
fn apply_model_options(mut description: Description, args: &LoadArgs) -> Description {
    if args.mimic == Some(Mimic::Independent) {
        description.robot.model = description.robot.model.without_couplings();
    }
    if let Some(Gravity(g)) = args.gravity {
        description.robot.model = description.robot.model.with_gravity(g);
        description.robot.gravity_source = GravitySource::Override { by: "--gravity".to_string() };
    }
    description
}
