//! One compared quantity of a scene, and a scene's report.

use serde::Serialize;

/// A quantity measured on both sides and the number judged against its tolerance.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Check {
    /// What is measured (with its frame).
    pub quantity: String,
    /// Its unit (`m`, `rad`, `N m`, `kg m/s`, …).
    pub unit: &'static str,
    /// Lagrange's value.
    pub ours: f64,
    /// Rapier's value.
    pub rapier: f64,
    /// The number judged: |rapier − ours| unless [`Self::judged`] says otherwise.
    pub error: f64,
    /// The largest `error` that passes.
    pub tolerance: f64,
    /// What `error` is and why the tolerance is what it is.
    pub judged: &'static str,
}

impl Check {
    /// A check of |rapier − ours| ≤ `tolerance`.
    pub fn difference(
        quantity: impl Into<String>,
        unit: &'static str,
        ours: f64,
        rapier: f64,
        tolerance: f64,
        judged: &'static str,
    ) -> Self {
        Self { quantity: quantity.into(), unit, ours, rapier, error: (rapier - ours).abs(), tolerance, judged }
    }

    /// Whether the judged number is finite and within its tolerance.
    pub fn passed(&self) -> bool {
        self.error.is_finite() && self.error <= self.tolerance
    }
}

/// What a scene measured on both sides.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SceneReport {
    /// The scene's name (`held-arm-box`, …).
    pub scene: &'static str,
    /// What was built and run.
    pub setup: String,
    /// The compared quantities.
    pub checks: Vec<Check>,
    /// What was measured and is shown but not judged.
    pub notes: Vec<String>,
}

impl SceneReport {
    /// Whether every check passed.
    pub fn passed(&self) -> bool {
        self.checks.iter().all(Check::passed)
    }
}
