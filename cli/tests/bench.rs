//! `lagrange bench` as a user runs it: every figure of `--json` is present and positive
//! (the Panda with its 9 joints, coupled fingers independent, and a floating base), and
//! bad input is a clear error, never a panic.

mod common;

use common::*;
use serde_json::Value;

/// The figures `--json` must give, in ns per call.
const FIGURES: [&str; 9] = [
    "rnea_ns",
    "crba_ns",
    "aba_ns",
    "bias_ns",
    "coriolis_ns",
    "jacobian_ns",
    "step_euler_ns",
    "step_rk4_ns",
    "step_dopri5_ns",
];

/// `lagrange bench MODEL --json` with a tiny batch setup: (success, stdout as JSON or
/// Null, stderr).
fn bench(model: &str, extra: &[&str]) -> (bool, Value, String) {
    let mut args = vec!["bench", model, "--json", "--batches", "1", "--states", "3", "--rounds", "1"];
    args.extend_from_slice(extra);
    let out = lagrange(&args, None);
    let stderr = text(&out.stderr);
    assert!(!stderr.contains("panicked"), "{stderr}");
    (out.status.success(), serde_json::from_slice(&out.stdout).unwrap_or(Value::Null), stderr)
}

#[test]
fn json_has_every_figure_positive() {
    let model = reference("panda.urdf");
    let (ok, json, stderr) = bench(model.to_str().unwrap(), &[]);
    assert!(ok, "{stderr}");
    for key in FIGURES {
        let ns = json[key].as_f64().unwrap_or_else(|| panic!("no `{key}` in {json}"));
        assert!(ns > 0.0 && ns.is_finite(), "{key} = {ns}");
    }
    assert_eq!(json["model"], "panda");
    assert_eq!(json["nv"], 9, "the fingers' coupling is dropped, as for eval");
    assert_eq!(
        (json["batches"].as_u64(), json["states"].as_u64(), json["rounds"].as_u64()),
        (Some(1), Some(3), Some(1))
    );
    assert_eq!(json["calls_per_batch"], 3);
    assert!(json["frame"].is_string());
    assert_eq!(json["debug_build"], cfg!(debug_assertions));
    if cfg!(debug_assertions) {
        assert!(stderr.contains("debug build"), "{stderr}");
    }
}

#[test]
fn floating_base_and_builtin_robots() {
    let model = reference("ur5_robot.urdf");
    let (ok, json, stderr) = bench(model.to_str().unwrap(), &["--floating-base"]);
    assert!(ok, "{stderr}");
    assert_eq!((json["nq"].as_u64(), json["nv"].as_u64()), (Some(13), Some(12)));
    let (ok, json, stderr) = bench("builtin:puma560", &[]);
    assert!(ok, "{stderr}");
    assert!(json["step_dopri5_ns"].as_f64().is_some_and(|ns| ns > 0.0));
}

#[test]
fn table_without_json() {
    let out = lagrange(&["bench", "builtin:puma560", "--batches", "1", "--states", "2", "--rounds", "1"], None);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let table = text(&out.stdout);
    for row in
        ["rnea", "crba", "aba", "bias", "coriolis_matrix", "frame_jacobian", "step euler", "step rk4", "step dopri5"]
    {
        assert!(table.contains(row), "{table}");
    }
}

#[test]
fn bad_input_is_a_clear_error() {
    let (ok, _, stderr) = bench("no/such/robot.urdf", &[]);
    assert!(!ok && stderr.contains("no/such/robot.urdf"), "{stderr}");
    let (ok, _, stderr) = bench("builtin:nonesuch", &[]);
    assert!(!ok && stderr.contains("no built-in robot is called `nonesuch`"), "{stderr}");
    let out = lagrange(&["bench", "builtin:puma560", "--batches", "0"], None);
    let stderr = text(&out.stderr);
    assert!(!out.status.success() && stderr.contains("--batches"), "{stderr}");
    let out = lagrange(&["bench", "builtin:puma560", "--states", "many"], None);
    let stderr = text(&out.stderr);
    assert!(!out.status.success() && stderr.contains("--states"), "{stderr}");
}
