//! The scenes against rapier ([`lagrange_rapier::scene`]): each runs on both sides and
//! its compared quantities are judged by the tolerances stated (with their reasons)
//! beside their constants in each scene's module. The figures are printed
//! (`-- --nocapture`).
//!
//! `held-arm-box` does not pass as a whole: rapier's holding torques fall short of its
//! own statics by more than the tolerance (see `held_arm_box::TORQUE_TOLERANCE`). Its
//! test holds everything else to the tolerances, and asserts that deviation (so that it
//! fails, and the scene can be judged whole, once rapier carries the box's moment).
//!
//! The three take about 6 s in the test profile (the dependencies are optimized), so they
//! run with the rest of `cargo test --workspace`.

use lagrange_rapier::scene::{Check, Scene, SceneReport, held_arm_box};

/// The scene's report, printed.
fn run(scene: Scene) -> SceneReport {
    let report = scene.run().unwrap_or_else(|e| panic!("{}: {e}", scene.name()));
    println!("{report}");
    report
}

fn failures(checks: &[&Check]) -> Vec<String> {
    checks.iter().filter(|c| !c.passed()).map(|c| format!("{}: {} > {}", c.quantity, c.error, c.tolerance)).collect()
}

#[test]
fn held_arm_box_agrees_but_for_rapier_s_holding_torques() {
    let report = run(Scene::HeldArmBox);
    let (rapier_torques, others): (Vec<&Check>, Vec<&Check>) = report
        .checks
        .iter()
        .partition(|c| c.quantity.starts_with("rapier:") || c.quantity.starts_with("holding torque"));
    assert_eq!(rapier_torques.len(), 4, "two torque differences and rapier's two statics residuals");
    // Our torques against our statics, and the box's rest pose, within the tolerances.
    assert!(failures(&others).is_empty(), "{:#?}", failures(&others));
    // Rapier's torques miss part of the box's moment (0.022 N m at both joints, seen)…
    let residuals: Vec<&&Check> = rapier_torques.iter().filter(|c| c.quantity.starts_with("rapier:")).collect();
    for c in &residuals {
        assert!(c.error > held_arm_box::TORQUE_TOLERANCE && c.error < 0.05, "{}: {}", c.quantity, c.error);
    }
    // …and that is the whole difference between the two sides' torques.
    for (difference, residual) in rapier_torques.iter().filter(|c| c.quantity.starts_with("holding")).zip(&residuals) {
        let unexplained = (difference.error - residual.error).abs();
        assert!(unexplained < held_arm_box::TORQUE_TOLERANCE, "{}: {unexplained} N m unexplained", difference.quantity);
    }
    lagrange_test_support::expected_failure(
        "compare-rapier --scene held-arm-box: rapier's holding torques miss 0.022 N m of the resting box's moment (its own statics), beyond the 0.01 N m tolerance; ours match statics to 3e-4 N m",
    );
}

#[test]
fn quadruped_stand_agrees() {
    let report = run(Scene::QuadrupedStand);
    assert!(report.passed(), "{report:#?}");
}

#[test]
fn free_float_agrees() {
    let report = run(Scene::FreeFloat);
    assert!(report.passed(), "{report:#?}");
}
