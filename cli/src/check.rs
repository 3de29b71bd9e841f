//! `lagrange check`: can this robot be simulated? Every import warning and physical
//! finding with its fix, optionally the repairs applied, and a verdict as exit status.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use clap::Args;
use lagrange_cad::check::{self, CheckOptions, CheckReport, Repair, RepairKind, RepairOptions, Severity};
use lagrange_cad::write::{UrdfWriteOptions, to_urdf};
use lagrange_cad::{Robot, Warning};
use serde::Serialize;

use crate::source::{self, LoadArgs, SourceError};

/// Options of `lagrange check`.
#[derive(Args, Clone, Debug)]
pub struct CheckArgs {
    /// Print the report as JSON on stdout (for programs).
    #[arg(long)]
    pub json: bool,
    /// Apply a repair and report it: mirrored-inertia, mirror-twin, mesh-inertia,
    /// balance-inertia, mesh-scale, swap-limits, or `all`; repeatable. The verdict is then the repaired
    /// model's.
    #[arg(long, value_name = "NAME", value_parser = RepairKind::from_arg)]
    pub repair: Vec<Vec<RepairKind>>,
    /// [kg/m³] with `--repair mesh-inertia`: the density that gives a massless link
    /// moved by a joint the mass and inertia of its mesh.
    #[arg(long, value_name = "KG_PER_M3")]
    pub density: Option<f64>,
    /// Write the robot (repaired, with `--repair`) as URDF to FILE, meshes referenced
    /// relative to its folder.
    #[arg(long, short, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Do not read mesh files (skips the mesh-based checks).
    #[arg(long)]
    pub no_meshes: bool,
}

/// What `--json` prints.
#[derive(Serialize)]
struct JsonReport<'a> {
    file: String,
    format: &'a str,
    robot: &'a str,
    moving_joints: usize,
    mass_kg: f64,
    can_simulate: bool,
    import_warnings: Vec<String>,
    findings: &'a CheckReport,
    repairs: &'a [Repair],
}

/// Runs `lagrange check`; `Ok(true)` when the model (repaired, if asked) can be simulated.
pub fn run(path: &Path, args: &CheckArgs, load: &LoadArgs) -> Result<bool, SourceError> {
    let (robot, format) = match source::load(path, load) {
        Ok(description) => (description.robot, description.format.name()),
        Err(error) if args.json => {
            let json = serde_json::json!({ "file": path.display().to_string(), "can_simulate": false, "error": error.to_string() });
            println!("{json:#}");
            return Ok(false);
        }
        Err(error) => return Err(error),
    };
    let check_options = CheckOptions { read_meshes: !args.no_meshes, ..CheckOptions::default() };
    let repairs: Vec<RepairKind> = args.repair.iter().flatten().copied().collect();
    // Import warnings a finding reports (before or after the repairs) are listed once,
    // as findings, or not at all once repaired.
    let before = check::check(&robot, &check_options);
    let mut listed: Vec<Warning> = before.findings.iter().filter_map(|f| f.import_warning.clone()).collect();
    let (robot, applied) = if repairs.is_empty() {
        (robot, Vec::new())
    } else {
        let options = RepairOptions { repairs, density: args.density, check: check_options.clone() };
        match check::repair(&robot, &options) {
            Ok(repaired) => repaired,
            Err(error) => return Err(SourceError::Repair(Box::new(error))),
        }
    };
    let report = if applied.is_empty() { before } else { check::check(&robot, &check_options) };
    listed.extend(report.findings.iter().filter_map(|f| f.import_warning.clone()));
    let warnings: Vec<&Warning> = robot.report.warnings.iter().filter(|w| !listed.contains(w)).collect();
    if args.json {
        let json = JsonReport {
            file: path.display().to_string(),
            format,
            robot: robot.model.name(),
            moving_joints: robot.model.nv(),
            mass_kg: robot.model.total_mass(),
            can_simulate: report.can_simulate(),
            import_warnings: warnings.iter().map(|w| w.to_string()).collect(),
            findings: &report,
            repairs: &applied,
        };
        println!("{}", serde_json::to_string_pretty(&json).unwrap_or_default());
    } else {
        print!("{}", text_report(path, format, &robot, &warnings, &report, &applied));
    }
    if let Some(output) = &args.output {
        write_urdf(&robot, output)?;
        if !args.json {
            println!("Wrote {}", output.display());
        }
    }
    Ok(report.can_simulate())
}

fn text_report(
    path: &Path,
    format: &str,
    robot: &Robot,
    warnings: &[&Warning],
    report: &CheckReport,
    applied: &[Repair],
) -> String {
    let model = &robot.model;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{}: {format}, robot `{}`: {} moving joints, {:.6} kg",
        path.display(),
        model.name(),
        model.nv(),
        model.total_mass()
    );
    out += &crate::inspect::constraints(model, &lagrange::configuration::neutral(model), "export");
    if !applied.is_empty() {
        let _ = writeln!(out, "\nRepairs ({}):", applied.len());
        for repair in applied {
            let _ = writeln!(out, "  {repair}");
        }
    }
    if !warnings.is_empty() {
        let _ = writeln!(out, "\nImport warnings ({}):", warnings.len());
        for warning in warnings {
            let _ = writeln!(out, "  {warning}");
        }
    }
    if !report.findings.is_empty() {
        let _ = writeln!(out, "\nPhysical checks ({}):", report.findings.len());
        for finding in &report.findings {
            let _ = writeln!(out, "  {finding}");
        }
    }
    let count = |s| report.findings.iter().filter(|f| f.severity == s).count();
    let errors = plural(count(Severity::Error), "error");
    let cautions = plural(count(Severity::Warning) + warnings.len(), "warning");
    let _ = writeln!(out);
    if report.can_simulate() {
        let _ = writeln!(out, "Verdict: can be simulated ({cautions}).");
    } else {
        let _ = writeln!(
            out,
            "Verdict: cannot be simulated: {errors} ({cautions}). The fixes above say how; \
             `--repair NAME` applies those that name one."
        );
    }
    out
}

/// `1 error`, `2 errors`.
fn plural(n: usize, noun: &str) -> String {
    if n == 1 { format!("1 {noun}") } else { format!("{n} {noun}s") }
}

/// Writes `robot` as URDF to `output`.
pub fn write_urdf(robot: &Robot, output: &Path) -> Result<(), SourceError> {
    let dir = output.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new(".")).to_path_buf();
    let text = to_urdf(robot, &UrdfWriteOptions { output_dir: Some(dir) });
    std::fs::write(output, text).map_err(|source| SourceError::Write { path: output.to_path_buf(), source })
}
