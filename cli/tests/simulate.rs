//! `lagrange simulate` as a user runs it: the chapter's Puma fall with no flags, CSV
//! and PNG outputs, commands from the command line and from a CSV, clear errors.

mod common;

use std::path::PathBuf;

use common::*;
use serde_json::Value;

fn scratch_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("lagrange_simulate_{}_{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The last row of a CSV written by `simulate`, by column name.
fn last_row(csv: &str) -> std::collections::HashMap<String, f64> {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let last: Vec<f64> = lines.last().unwrap().split(',').map(|v| v.parse().unwrap()).collect();
    header.iter().map(|h| h.to_string()).zip(last).collect()
}

#[test]
fn puma560_falls_from_qz_with_no_flags() {
    let dir = scratch_dir("puma");
    let (csv, png) = (dir.join("fall.csv"), dir.join("fall.png"));
    let out = lagrange(
        &["simulate", "builtin:puma560", "--csv", csv.to_str().unwrap(), "--plot", png.to_str().unwrap()],
        None,
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    let text_csv = std::fs::read_to_string(&csv).unwrap();
    assert!(text_csv.starts_with("time,q:q1,q:q2,q:q3,q:q4,q:q5,q:q6,qd:q1,"), "{}", &text_csv[..80]);
    assert_eq!(text_csv.lines().count(), 10_002, "header, t = 0 and 10 000 steps of 1 ms");
    let last = last_row(&text_csv);
    assert!((last["time"] - 10.0).abs() < 1e-9);
    // With Coulomb friction (the default) joint 2 falls and comes to rest; energy went to friction.
    assert!(last["q:q2"] < -1.0 && last["qd:q2"] == 0.0, "{last:?}");
    let png_bytes = std::fs::read(&png).unwrap();
    assert_eq!(&png_bytes[1..4], b"PNG");
    assert!(png_bytes.len() > 20_000, "a real plot, not an empty image");
    assert!(text(&out.stderr).contains("friction"), "the energy summary");
}

#[test]
fn puma560_nofriction_fall_ends_where_the_toolbox_ends() {
    let reference: Value =
        serde_json::from_str(&std::fs::read_to_string(reference("rtb_puma560.json")).unwrap()).unwrap();
    let run = reference["fall"]["runs"].as_array().unwrap().iter().find(|r| r["rtol"].as_f64() == Some(1e-10)).unwrap();
    let expected = numbers(run["samples"]["q"].as_array().unwrap().last().unwrap());
    let dir = scratch_dir("nofriction");
    let csv = dir.join("fall.csv");
    let out = lagrange(&["simulate", "builtin:puma560", "--no-coulomb", "--csv", csv.to_str().unwrap()], None);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let last = last_row(&std::fs::read_to_string(&csv).unwrap());
    for (k, want) in expected.iter().enumerate() {
        let got = last[&format!("q:q{}", k + 1)];
        // RK4 at 1 ms against SciPy's RK45 at 1e-10.
        assert!((got - want).abs() < 1e-6, "q{}: {got} vs {want}", k + 1);
    }
}

#[test]
fn a_voltage_step_drives_the_geared_arm_and_currents_are_written() {
    let dir = scratch_dir("motor");
    let csv = dir.join("motor.csv");
    let out = lagrange(
        &[
            "simulate",
            "builtin:one_link_geared_arm",
            "--command",
            "voltage:12",
            "--duration",
            "0.5",
            "--csv",
            csv.to_str().unwrap(),
        ],
        None,
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    let text_csv = std::fs::read_to_string(&csv).unwrap();
    assert!(text_csv.lines().next().unwrap().contains("current:theta"));
    let first: Vec<f64> = text_csv.lines().nth(1).unwrap().split(',').map(|v| v.parse().unwrap()).collect();
    // At rest the current is v / R = 12 V / 2 Ω.
    assert!((first[4] - 6.0).abs() < 1e-12, "{first:?}");
    assert!(last_row(&text_csv)["qd:theta"] > 1.0);
}

#[test]
fn commands_from_a_csv_time_series_are_held_between_rows() {
    let dir = scratch_dir("series");
    let series = dir.join("torque.csv");
    std::fs::write(&series, "time,torque:q1,torque:q2\n0,0,0\n0.5,1.0,-1.0\n").unwrap();
    let csv = dir.join("out.csv");
    let out = lagrange(
        &[
            "simulate",
            "builtin:rr_simulink",
            "--command",
            series.to_str().unwrap(),
            "--duration",
            "1",
            "--csv",
            csv.to_str().unwrap(),
        ],
        None,
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    let text_csv = std::fs::read_to_string(&csv).unwrap();
    let rows: Vec<Vec<f64>> =
        text_csv.lines().skip(1).map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    let header: Vec<&str> = text_csv.lines().next().unwrap().split(',').collect();
    let tau1 = header.iter().position(|h| *h == "tau:q1").unwrap();
    assert_eq!(rows[100][tau1], 0.0, "t = 0.1 s: the first row holds");
    assert_eq!(rows[700][tau1], 1.0, "t = 0.7 s: the second row holds");
}

#[test]
fn bad_arguments_get_clear_errors() {
    let cases: [(&[&str], &str); 5] = [
        (&["simulate", "builtin:puma560", "--command", "voltage:1"], "joint `q1` has no DC motor"),
        (&["simulate", "builtin:puma560", "--command", "push:1"], "unknown kind `push`"),
        (&["simulate", "builtin:puma560", "--command", "torque:1,2"], "2 values for 6 joints"),
        (&["simulate", "builtin:puma560", "--initial", "qx"], "the model's poses are qz, qr, qn, qs"),
        (&["simulate", "builtin:puma560", "--initial", "q=1,2"], "2 values, the model has 6 configuration coordinates"),
    ];
    for (args, expected) in cases {
        let out = lagrange(args, None);
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        assert!(text(&out.stderr).contains(expected), "{args:?}: {}", text(&out.stderr));
    }
    let out = lagrange(&["simulate", "--help"], None);
    assert!(text(&out.stdout).contains("--integrator"));
}

#[test]
fn a_description_without_moving_joints_is_inspected_but_has_nothing_to_simulate() {
    let file = root().join(
        "cad_import/tests/data/urdf_corpus/example-robot-data/robots/hector_description/robots/quadrotor_base.urdf",
    );
    let file = file.to_str().unwrap();
    let inspect = lagrange(&["inspect", file], None);
    assert_eq!(inspect.status.code(), Some(0), "{}", text(&inspect.stderr));
    assert!(text(&inspect.stdout).contains("0 moving joints"), "{}", text(&inspect.stdout));
    let simulate = lagrange(&["simulate", file], None);
    assert_eq!(simulate.status.code(), Some(1));
    assert!(
        text(&simulate.stderr).contains("has no moving joint: there is nothing to move"),
        "{}",
        text(&simulate.stderr)
    );
}

#[test]
fn a_floating_quadruped_falls_freely_with_its_base_in_the_csv() {
    let dir = scratch_dir("solo");
    let (csv, png) = (dir.join("solo.csv"), dir.join("solo.png"));
    let urdf = reference("solo12.urdf");
    let args = [
        "simulate",
        urdf.to_str().unwrap(),
        "--floating-base",
        "--duration",
        "0.5",
        "--initial",
        "qd=0,0,0,0,0,1,0,0,0,0,0,0,0,0,0,0,0,0",
    ];
    let mut args = args.to_vec();
    args.extend(["--csv", csv.to_str().unwrap(), "--plot", png.to_str().unwrap()]);
    let out = lagrange(&args, None);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let text_csv = std::fs::read_to_string(&csv).unwrap();
    let header = text_csv.lines().next().unwrap();
    assert!(
        header.starts_with("time,q:root_joint.x,q:root_joint.y,q:root_joint.z,q:root_joint.qx,q:root_joint.qy,q:root_joint.qz,q:root_joint.qw,q:FL_HAA,"),
        "{header}"
    );
    assert!(header.contains(",qd:root_joint.vx,qd:root_joint.vy,qd:root_joint.vz,qd:root_joint.wx,qd:root_joint.wy,qd:root_joint.wz,qd:FL_HAA,"));
    let last = last_row(&text_csv);
    let quaternion: f64 = ["qx", "qy", "qz", "qw"].iter().map(|c| last[&format!("q:root_joint.{c}")].powi(2)).sum();
    assert!((quaternion.sqrt() - 1.0).abs() < 1e-12, "unit quaternion");
    // No ground yet: the base falls ½ g t² and turns at 1 rad/s about its z axis.
    assert!((last["q:root_joint.z"] + 0.5 * 9.81 * 0.25).abs() < 0.05, "{last:?}");
    assert!((last["qd:root_joint.wz"] - 1.0).abs() < 0.2, "{last:?}");
    let first_energy: f64 = text_csv.lines().nth(1).unwrap().split(',').next_back().unwrap().parse().unwrap();
    assert!((last["energy"] - first_energy).abs() < 1e-6 * first_energy.abs().max(1.0), "passive: energy kept");
    assert_eq!(&std::fs::read(&png).unwrap()[1..4], b"PNG");
    // A target on the floating base is refused with the joint's name.
    let out =
        lagrange(&["simulate", urdf.to_str().unwrap(), "--floating-base", "--command", "root_joint=position:0"], None);
    assert!(
        text(&out.stderr)
            .contains("joint `root_joint` is a floating joint; commands drive joints with one degree of freedom"),
        "{}",
        text(&out.stderr)
    );
}
