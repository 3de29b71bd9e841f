//! The full validation against rapier3d (1 s trajectories from the default pose under
//! gravity and under unit-acceleration torques, steps 1/240 s to 1/7680 s, q̈ at rest
//! at dt = 1e-4 s and in motion at dt = 1e-2 … 1e-5 s): every built-in robot, the
//! bundled UR5 and the importable CAD sample URDFs pass every fixed tolerance but the
//! named [`EXPECTED_FAILURES`], and the figures table the README quotes is printed.
//!
//! It runs in every `cargo test` (about 70 s in the dev profile, whose dependencies
//! are optimised; 43 s in release); `-- --nocapture` shows the table. The short study
//! of `rapier_agreement.rs` is the quick check while working on the comparison.

mod rapier_models;

use std::time::Instant;

use lagrange_rapier::compare::{MIN_CONVERGENCE_ORDER, Validation, step_label, validate};

/// The models whose full study fails on purpose, each with why: named expected
/// failures, never looser bounds. The four-bar's q̈ at rest and in motion and its
/// order pass; rapier's one-substep impulse closure lags the loop by a step, so its
/// trajectory error is 3.6 × our Euler's, above the bound of 3 (the figures are pinned
/// by `rapier/tests/loops.rs`, the README's "Closed loops against rapier").
const EXPECTED_FAILURES: &[(&str, &str)] =
    &[("builtin:four_bar", "rapier's impulse closure lags one step: trajectory error ratio above 3")];

#[test]
fn every_model_passes_the_full_validation() {
    let start = Instant::now();
    let mut failures = Vec::new();
    let mut rows = Vec::new();
    for case in rapier_models::cases() {
        let v = validate(&case.model, &case.options(), &mut |_, _| {}).unwrap_or_else(|e| panic!("{}: {e}", case.name));
        if let Some((_, why)) = EXPECTED_FAILURES.iter().find(|(name, _)| *name == case.name) {
            assert_fails_on_trajectories_only(&case.name, &v);
            lagrange_test_support::expected_failure(&format!("{}: {why}", case.name));
        } else if !v.passed {
            failures.push(format!("{}: {}", case.name, serde_json::to_string(&verdicts(&v)).unwrap_or_default()));
        }
        rows.push(row(&case.name, &v));
    }
    let smallest = rows.first().map_or(String::new(), |(_, dt)| dt.clone());
    println!(
        "\nFull study: q̈ in motion max rel. error at dt = 1e-2, 1e-3, 1e-4, 1e-5 s; order and the error at {smallest} s"
    );
    println!(
        "the worse of the gravity and torque runs; ratio = rapier's error / our euler's at {smallest} s (worst run);"
    );
    println!("energy drifts of the gravity run at {smallest} s.\n");
    println!(
        "| model | q̈ at rest | q̈ in motion 1e-2 / 1e-3 / 1e-4 / 1e-5 | order | error at {smallest} s [rad or m] | ratio to our euler | rapier drift [J] | our euler drift [J] |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for (line, _) in &rows {
        println!("{line}");
    }
    println!("\n{} models in {:.1} s", rows.len(), start.elapsed().as_secs_f64());
    assert!(failures.is_empty(), "not within tolerance:\n{}", failures.join("\n"));
}

/// An expected failure fails the trajectory check and nothing else.
fn assert_fails_on_trajectories_only(name: &str, v: &Validation) {
    assert!(!v.passed, "{name} is expected to fail but passes: remove it from EXPECTED_FAILURES");
    assert!(v.at_rest.passed && v.qdd_in_motion_passed, "{name}: {}", verdicts(v));
    assert!(v.convergence_order >= MIN_CONVERGENCE_ORDER, "{name}: {}", verdicts(v));
    assert!(v.runs.iter().any(|r| !r.trajectory.passed), "{name}: {}", verdicts(v));
}

/// One markdown row of the figures table, and the smallest step's label.
fn row(name: &str, v: &Validation) -> (String, String) {
    let gravity = &v.runs[0].convergence;
    let finest = gravity.rows.last().expect("rows");
    let motion: Vec<String> = v.in_motion.iter().map(|c| format!("{:.1e}", c.max_rel_error)).collect();
    let line = format!(
        "| {name} | {:.1e} | {} | {:.3} | {:.1e} | {:.2} | {:.1e} | {:.1e} |",
        v.qdd_max_rel_error_at_rest,
        motion.join(" / "),
        v.convergence_order,
        v.trajectory_max_error,
        v.trajectory_error_ratio,
        finest.rapier_energy_drift,
        finest.euler_energy_drift
    );
    (line, step_label(finest.dt))
}

/// Which checks failed, for the failure message.
fn verdicts(v: &Validation) -> serde_json::Value {
    serde_json::json!({
        "at_rest": v.at_rest.passed,
        "in_motion": v.in_motion.iter().map(|c| (c.dt, c.max_rel_error, c.tolerance)).collect::<Vec<_>>(),
        "order": v.convergence_order,
        "trajectories": v.runs.iter().map(|r| (r.name, r.trajectory.ratio, r.trajectory.passed)).collect::<Vec<_>>(),
    })
}
