//! One compared quantity of a scene, and a scene's report.

use std::fmt;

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

impl fmt::Display for SceneReport {
    /// The report as a table: setup, one row per check (quantity, unit, both values,
    /// the judged number, its tolerance, the verdict, and what is judged), the notes
    /// and the verdict.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "Scene `{}` against rapier3d 0.36 (its multibody, colliders and contacts; f32)", self.scene)?;
        writeln!(f, "{}\n", self.setup)?;
        writeln!(
            f,
            "{:<92} {:>6} {:>13} {:>13} {:>10} {:>9}  verdict",
            "quantity", "unit", "ours", "rapier", "judged", "tolerance"
        )?;
        for c in &self.checks {
            let verdict = if c.passed() { "ok" } else { "FAILS" };
            writeln!(
                f,
                "{:<92} {:>6} {:>13.6e} {:>13.6e} {:>10.3e} {:>9.1e}  {verdict}",
                c.quantity, c.unit, c.ours, c.rapier, c.error, c.tolerance
            )?;
            writeln!(f, "    judged: {}", c.judged)?;
        }
        for note in &self.notes {
            writeln!(f, "note: {note}")?;
        }
        let verdict = if self.passed() { "agreement within tolerance" } else { "NO agreement within tolerance" };
        writeln!(f, "{verdict}")
    }
}
