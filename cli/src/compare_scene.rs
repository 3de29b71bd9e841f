//! `lagrange compare-rapier --scene NAME`: a scene with contact or a floating base built
//! on both sides (`lagrange_rapier::scene`), its compared quantities as a table (or
//! JSON) with their tolerances and a verdict.

use lagrange_rapier::scene::{Scene, SceneError};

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
        print!("{report}");
    }
    Ok(report.passed())
}
