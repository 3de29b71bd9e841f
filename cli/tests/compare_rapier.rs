//! `lagrange compare-rapier` as a user runs it: JSON with the agreed fields (the
//! in-motion and trajectory checks among them), the table, the PNG, the exit status by
//! the fixed tolerances, clear errors. Short studies
//! (`--duration 0.25 --dt 1/960`) keep the debug run quick.

mod common;

use common::*;
use serde_json::Value;

const SHORT: [&str; 4] = ["--duration", "0.25", "--dt", "1/960"];

fn compare(model: &str, extra: &[&str]) -> std::process::Output {
    let mut args = vec!["compare-rapier", model];
    args.extend_from_slice(&SHORT);
    args.extend_from_slice(extra);
    lagrange(&args, None)
}

#[test]
fn json_has_the_agreed_fields_and_the_puma_agrees() {
    let out = compare("builtin:puma560", &["--json", "--torques", "1,-2,1,0.1,0.1,0.1"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let v: Value = serde_json::from_slice(&out.stdout).expect("stdout is only JSON");
    let at_rest = v["qdd_max_rel_error_at_rest"].as_f64().unwrap();
    let order = v["convergence_order"].as_f64().unwrap();
    let error = v["trajectory_max_error"].as_f64().unwrap();
    assert!(at_rest < 1e-4, "{at_rest}");
    assert!((order - 1.0).abs() < 0.05, "{order}");
    assert!(error > 0.0 && error < 1e-2, "{error}");
    assert_eq!(v["passed"], Value::Bool(true));
    let runs = v["runs"].as_array().unwrap();
    assert_eq!(runs.iter().map(|r| r["name"].as_str().unwrap()).collect::<Vec<_>>(), ["gravity", "torques"]);
    assert_eq!(runs[0]["convergence"]["rows"].as_array().unwrap().len(), 6);
    // q̈ in motion and the trajectory error are judged, and `passed` depends on them.
    let in_motion = v["in_motion"].as_array().unwrap();
    assert_eq!(in_motion.len(), 4);
    let tolerances = &v["tolerances"];
    let (per_second, floor) =
        (tolerances["qdd_in_motion_per_second"].as_f64().unwrap(), tolerances["qdd_in_motion_floor"].as_f64().unwrap());
    for check in in_motion {
        let (dt, error, tolerance) = (
            check["dt"].as_f64().unwrap(),
            check["max_rel_error"].as_f64().unwrap(),
            check["tolerance"].as_f64().unwrap(),
        );
        assert!((tolerance - (per_second * dt + floor)).abs() < 1e-15, "{check}");
        assert_eq!(check["passed"], Value::Bool(error <= tolerance), "{check}");
    }
    let ratio = v["trajectory_error_ratio"].as_f64().unwrap();
    let max_ratio = tolerances["max_trajectory_error_ratio"].as_f64().unwrap();
    assert!(ratio > 0.0 && ratio <= max_ratio, "{ratio}");
    for run in runs {
        let t = &run["trajectory"];
        let expected = t["rapier_error"].as_f64().unwrap() / t["euler_error"].as_f64().unwrap();
        assert!((t["ratio"].as_f64().unwrap() - expected).abs() < 1e-12, "{t}");
    }
    let all = v["at_rest"]["passed"] == Value::Bool(true)
        && v["qdd_in_motion_passed"] == Value::Bool(true)
        && order >= tolerances["min_convergence_order"].as_f64().unwrap()
        && runs.iter().all(|r| r["trajectory"]["passed"] == Value::Bool(true));
    assert_eq!(v["passed"], Value::Bool(all));
}

#[test]
fn the_table_and_the_plot() {
    let png = std::env::temp_dir().join(format!("lagrange_compare_rapier_{}.png", std::process::id()));
    let out = compare("assets/ur5/ur5_robot.urdf", &["--plot", png.to_str().unwrap()]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let table = text(&out.stdout);
    for expected in [
        "q̈ at rest, dt = 1e-4 s",
        "q̈ in motion",
        "1e-5 s   max rel. error",
        "Trajectories over 0.25 s under gravity",
        "order",
        "trajectory error under gravity at dt = 1/960 s",
        "agreement within tolerance",
    ] {
        assert!(table.contains(expected), "{expected} missing from\n{table}");
    }
    let bytes = std::fs::read(&png).expect("the PNG is written");
    assert_eq!(&bytes[1..4], b"PNG");
    let _ = std::fs::remove_file(png);
}

#[test]
fn a_robot_resting_in_an_equilibrium_has_no_order_and_exits_1() {
    // The geared arm hangs down: gravity alone moves nothing, so nothing converges.
    let out = compare("builtin:one_link_geared_arm", &[]);
    assert_eq!(out.status.code(), Some(1));
    let table = text(&out.stdout);
    assert!(table.contains("nothing moved") && table.contains("NO agreement"), "{table}");
    assert!(!text(&out.stderr).contains("error:"), "{}", text(&out.stderr));
    // A torque moves it.
    assert!(compare("builtin:one_link_geared_arm", &["--torques", "0.5"]).status.success());
}

#[test]
fn bad_arguments_are_errors() {
    let out = compare("builtin:scara", &["--torques", "1,2"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("--torques `1,2`: 2 values, the model has 3 joints"), "{}", text(&out.stderr));
    let out = lagrange(&["compare-rapier", "builtin:scara", "--dt", "1/0"], None);
    assert!(!out.status.success());
    assert!(text(&out.stderr).contains("not a positive number of seconds"), "{}", text(&out.stderr));
    let out = lagrange(&["compare-rapier", "builtin:scara", "--duration", "0.001"], None);
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("is longer than the duration 0.001 s"), "{}", text(&out.stderr));
}

#[test]
fn a_scene_is_named_or_refused() {
    let out = lagrange(&["compare-rapier", "--scene", "juggling"], None);
    assert!(!out.status.success());
    let err = text(&out.stderr);
    assert!(err.contains("no scene `juggling`; expected one of held-arm-box, quadruped-stand, free-float"), "{err}");
    // A scene takes no model, and without either there is nothing to compare.
    let out = lagrange(&["compare-rapier", "builtin:scara", "--scene", "free-float"], None);
    assert!(!out.status.success());
    assert!(text(&out.stderr).contains("cannot be used with"), "{}", text(&out.stderr));
    let out = lagrange(&["compare-rapier"], None);
    assert!(!out.status.success());
    assert!(text(&out.stderr).contains("<MODEL>"), "{}", text(&out.stderr));
}

#[test]
fn a_scene_prints_its_checks_and_verdict() {
    let out = lagrange(&["compare-rapier", "--scene", "free-float", "--json"], None);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let json: Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(json["passed"], true);
    assert_eq!(json["report"]["scene"], "free-float");
    assert_eq!(json["report"]["checks"].as_array().map(Vec::len), Some(4));
    // held-arm-box fails on rapier's holding torques: exit status 1, a table that says so.
    let out = lagrange(&["compare-rapier", "--scene", "held-arm-box"], None);
    assert_eq!(out.status.code(), Some(1));
    let table = text(&out.stdout);
    assert!(table.contains("FAILS") && table.contains("NO agreement within tolerance"), "{table}");
}
