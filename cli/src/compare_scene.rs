//! `lagrange compare-rapier --scene NAME`: a scene with contact or a floating base built
//! on both sides (`lagrange_rapier::scene`), its compared quantities as a table (or
//! JSON) with their tolerances and a verdict.

use std::fmt::Write as _;

use lagrange_rapier::scene::{Scene, SceneError, SceneReport};

/// What went wrong in a scene comparison.
#[derive(Debug, thiserror::Error)]
pub enum CompareSceneError {
    /// The scene could not be built or run.
    #[error(transparent)]
    Scene(#[from] SceneError),
    /// The JSON could not be written.
    #[error("cannot write the JSON: {0}")]
    Json(#[from] serde_json::Error),
}

/// A scene's name on the command line.
pub fn parse_scene(name: &str) -> Result<Scene, String> {
    name.parse().map_err(|e: SceneError| e.to_string())
}

/// Runs `scene` and prints its table (or JSON); `Ok(false)` when a check fails.
pub fn run(scene: Scene, json: bool) -> Result<bool, CompareSceneError> {
    let report = scene.run()?;
    if json {
        let value = serde_json::json!({ "report": report, "passed": report.passed() });
        println!("{}", serde_json::to_string_pretty(&value)?);
    } else {
        print!("{}", table(&report));
    }
    Ok(report.passed())
}

/// The human-readable report.
fn table(report: &SceneReport) -> String {
    let mut out = String::new();
    let _ =
        writeln!(out, "Scene `{}` against rapier3d 0.36 (its multibody, colliders and contacts; f32)", report.scene);
    let _ = writeln!(out, "{}\n", report.setup);
    let _ = writeln!(
        out,
        "{:<86} {:>6} {:>13} {:>13} {:>10} {:>9}  verdict",
        "quantity", "unit", "ours", "rapier", "judged", "tolerance"
    );
    for c in &report.checks {
        let _ = writeln!(
            out,
            "{:<86} {:>6} {:>13.6e} {:>13.6e} {:>10.3e} {:>9.1e}  {}",
            c.quantity,
            c.unit,
            c.ours,
            c.rapier,
            c.error,
            c.tolerance,
            if c.passed() { "ok" } else { "FAILS" }
        );
        let _ = writeln!(out, "    judged: {}", c.judged);
    }
    for note in &report.notes {
        let _ = writeln!(out, "note: {note}");
    }
    let verdict = if report.passed() { "agreement within tolerance" } else { "NO agreement within tolerance" };
    let _ = writeln!(out, "{verdict}");
    out
}
