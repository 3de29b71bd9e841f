//! The `lagrange` binary end to end, as a user runs it.

mod common;

use common::{lagrange, max_rel_error, reference, text};
use serde_json::Value;

/// `eval` with the reference file's own states and joint order equals Pinocchio.
fn eval_matches(urdf: &str, json: &str) {
    eval_matches_with(urdf, json, &[]);
}

/// `lagrange eval URDF --states JSON EXTRA…` reproduces the reference's outputs.
fn eval_matches_with(urdf: &str, json: &str, extra: &[&str]) {
    let expected: Value = serde_json::from_str(&std::fs::read_to_string(reference(json)).unwrap()).unwrap();
    let (urdf, states) = (reference(urdf), reference(json));
    let mut args = vec!["eval", urdf.to_str().unwrap(), "--states", states.to_str().unwrap()];
    args.extend(extra);
    let out = lagrange(&args, None);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let got: Value = serde_json::from_slice(&out.stdout).expect("stdout is only JSON");
    assert_eq!(got["joint_names"], expected["joint_names"]);
    let n_joints = expected["joint_names"].as_array().unwrap().len() as u64;
    let nv = expected["nv"].as_u64().unwrap_or(n_joints);
    assert_eq!((&got["dof"], &got["nv"]), (&Value::from(nv), &Value::from(nv)));
    assert_eq!(got["nq"], expected["nq"].as_u64().map_or(Value::from(nv), Value::from));
    for (s, want) in expected["states"].as_array().unwrap().iter().enumerate() {
        let result = &got["results"][s];
        for key in
            ["rnea", "mass_matrix", "bias", "gravity", "aba", "coriolis_matrix", "kinetic_energy", "potential_energy"]
        {
            let wanted = if want[key].is_number() { Value::Array(vec![want[key].clone()]) } else { want[key].clone() };
            let gotten =
                if result[key].is_number() { Value::Array(vec![result[key].clone()]) } else { result[key].clone() };
            let err = max_rel_error(&gotten, &wanted);
            assert!(err < 1e-9, "{json} state {s} {key}: relative error {err:e}");
        }
    }
}

#[test]
fn eval_ur5_matches_pinocchio() {
    eval_matches("ur5_robot.urdf", "pinocchio_ur5.json");
}

#[test]
fn eval_double_pendulum_with_damping_and_zero_width_limits_matches_pinocchio() {
    eval_matches("double_pendulum.urdf", "pinocchio_double_pendulum.json");
    // Its warnings go to stderr only.
    let out = lagrange(
        &["eval", reference("double_pendulum.urdf").to_str().unwrap(), "--states", "-"],
        Some(r#"{"states": [{}]}"#),
    );
    assert!(out.status.success());
    assert!(text(&out.stderr).contains("warning"), "{}", text(&out.stderr));
    let _: Value = serde_json::from_slice(&out.stdout).expect("stdout is only JSON");
}

#[test]
fn eval_baxter_tree_matches_pinocchio() {
    eval_matches("baxter.urdf", "pinocchio_baxter.json");
}

#[test]
fn eval_floating_base_quadruped_matches_pinocchio_free_flyer() {
    eval_matches_with("solo12.urdf", "pinocchio_solo12_floating.json", &["--floating-base"]);
}

#[test]
fn eval_floating_base_humanoid_matches_pinocchio_free_flyer() {
    eval_matches_with("g1_29dof_rev_1_0.urdf", "pinocchio_g1_29dof_floating.json", &["--floating-base"]);
}

#[test]
fn eval_floating_base_refuses_a_quaternion_that_is_not_unit_and_a_short_q() {
    let urdf = reference("solo12.urdf");
    let run =
        |states: &str| lagrange(&["eval", urdf.to_str().unwrap(), "--floating-base", "--states", "-"], Some(states));
    let q = |quaternion: &str| format!("[0, 0, 0.3, {quaternion}, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]");
    let out = run(&format!(r#"{{"states": [{{"q": {}}}]}}"#, q("0, 0, 0, 2")));
    assert!(!out.status.success());
    assert_eq!(
        text(&out.stderr).lines().last().unwrap(),
        "error: -: states[0].q: the quaternion of joint `root_joint` (entries 3–6, [qx, qy, qz, qw]) has norm 2; expected a unit quaternion"
    );
    let out = run(r#"{"states": [{"q": [0, 0, 0]}]}"#);
    assert!(text(&out.stderr).contains("states[0].q has 3 entries, expected 19 (configuration coordinates)"));
    // Without q, the configuration is neutral: the root at the origin, axes aligned.
    let out = run(r#"{"states": [{}]}"#);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let got: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!((got["nq"].as_u64(), got["nv"].as_u64(), got["dof"].as_u64()), (Some(19), Some(18), Some(18)));
    assert_eq!(got["results"][0]["mass_matrix"].as_array().unwrap().len(), 18);
    assert_eq!(got["joint_names"][0], "FL_HAA");
}

#[test]
fn urdf_dynamics_adds_damping_and_friction() {
    let urdf = reference("double_pendulum.urdf");
    let states = r#"{"states": [{"q": [0.1, 0.2], "qd": [0.5, -0.25], "tau": [0.0, 0.0]}]}"#;
    let plain: Value =
        serde_json::from_slice(&lagrange(&["eval", urdf.to_str().unwrap(), "--states", "-"], Some(states)).stdout)
            .unwrap();
    let damped: Value = serde_json::from_slice(
        &lagrange(&["eval", urdf.to_str().unwrap(), "--states", "-", "--urdf-dynamics"], Some(states)).stdout,
    )
    .unwrap();
    // double_pendulum.urdf declares damping="0.05" on both joints and no friction.
    let damping = [0.05, 0.05];
    let qd = [0.5, -0.25];
    for k in 0..2 {
        let extra = damping[k] * qd[k];
        let diff = damped["results"][0]["rnea"][k].as_f64().unwrap() - plain["results"][0]["rnea"][k].as_f64().unwrap();
        assert!((diff - extra).abs() < 1e-12, "joint {k}: {diff} vs {extra}");
        assert!(extra != 0.0, "the sample has non-zero dynamics");
    }
}

#[test]
fn eval_follows_the_given_joint_order() {
    let urdf = reference("ur5_robot.urdf");
    let forward = r#"{"states": [{"q": [0.1, 0.2, 0.3, 0.4, 0.5, 0.6], "qd": [1, 2, 3, 4, 5, 6]}]}"#;
    let reversed = r#"{"joint_names": ["wrist_3_joint", "wrist_2_joint", "wrist_1_joint", "elbow_joint", "shoulder_lift_joint", "shoulder_pan_joint"],
                       "states": [{"q": [0.6, 0.5, 0.4, 0.3, 0.2, 0.1], "qd": [6, 5, 4, 3, 2, 1]}]}"#;
    let a: Value =
        serde_json::from_slice(&lagrange(&["eval", urdf.to_str().unwrap(), "--states", "-"], Some(forward)).stdout)
            .unwrap();
    let b: Value =
        serde_json::from_slice(&lagrange(&["eval", urdf.to_str().unwrap(), "--states", "-"], Some(reversed)).stdout)
            .unwrap();
    for k in 0..6 {
        assert_eq!(a["results"][0]["bias"][k], b["results"][0]["bias"][5 - k]);
        for l in 0..6 {
            assert_eq!(a["results"][0]["mass_matrix"][k][l], b["results"][0]["mass_matrix"][5 - k][5 - l]);
        }
    }
    assert_eq!(b["joint_names"][0], "wrist_3_joint");
}

#[test]
fn eval_reports_bad_states_files() {
    let urdf = reference("ur5_robot.urdf");
    let urdf = urdf.to_str().unwrap();
    let cases = [
        ("{\"states\": [\n  {\"q\": [1, 2,]}]}", "-:2:15: trailing comma"),
        (r#"{"states": [{"q": [1, 2]}]}"#, "states[0].q has 2 entries, expected 6 (configuration coordinates)"),
        (
            r#"{"joint_names": ["elbow"], "states": []}"#,
            "joint_names names `elbow`, which is not a moving joint of the model",
        ),
        (r#"{"states": [{"qdd": [1, 2]}]}"#, "states[0].qdd has 2 entries"),
        (
            r#"{"joint_names": ["elbow_joint"], "states": []}"#,
            "joint_names lacks shoulder_pan_joint, shoulder_lift_joint, wrist_1_joint",
        ),
    ];
    for (input, expected) in cases {
        let out = lagrange(&["eval", urdf, "--states", "-"], Some(input));
        assert_eq!(out.status.code(), Some(1), "{input}");
        assert!(out.stdout.is_empty());
        assert!(text(&out.stderr).contains(expected), "{input}: {}", text(&out.stderr));
    }
}

#[test]
fn eval_names_the_fields_it_ignores() {
    let urdf = reference("ur5_robot.urdf");
    let out = lagrange(
        &["eval", urdf.to_str().unwrap(), "--states", "-"],
        Some(r#"{"robot": "x", "states": [{"speed": 1}]}"#),
    );
    assert!(out.status.success());
    let stderr = text(&out.stderr);
    assert!(stderr.contains("ignoring field `robot`"), "{stderr}");
    assert!(stderr.contains("ignoring field `speed` of the states"), "{stderr}");
}

#[test]
fn inspect_shows_the_tree_masses_and_warnings() {
    let out = lagrange(&["inspect", "assets/ur5/ur5_robot.urdf"], None);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    for expected in [
        "Robot `ur5`",
        "6 moving joints",
        "── shoulder_pan_joint (revolute) axis [0.0000, 0.0000, 1.0000], limits [-6.2832, 6.2832] rad, effort 150 N m, velocity 3.15 rad/s",
        "[shoulder_link] 3.7000 kg",
        "wrist_3_link-tool0_fixed_joint (fixed)",
        "[tool0] massless",
        "Total mass",
        "Centre of mass",
    ] {
        assert!(stdout.contains(expected), "missing `{expected}` in\n{stdout}");
    }
}

#[test]
fn inspect_rejects_malformed_files_with_a_location() {
    let dir = std::env::temp_dir().join(format!("lagrange_cli_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.urdf");
    std::fs::write(&bad, "<robot name=\"r\">\n  <link name=\"a\">\n</robot>\n").unwrap();
    let out = lagrange(&["inspect", bad.to_str().unwrap()], None);
    assert_eq!(out.status.code(), Some(1));
    let stderr = text(&out.stderr);
    assert!(stderr.contains(&format!("{}:3:", bad.display())), "{stderr}");
}

#[test]
fn every_command_has_help() {
    for command in [&["--help"][..], &["inspect", "--help"], &["eval", "--help"]] {
        let out = lagrange(command, None);
        assert!(out.status.success());
        assert!(text(&out.stdout).contains("Usage"));
    }
}

#[test]
fn inspect_floating_base_shows_the_free_flyer_and_the_coordinates() {
    let urdf = reference("solo12.urdf");
    let out = lagrange(&["inspect", urdf.to_str().unwrap(), "--floating-base"], None);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    assert!(stdout.contains("13 moving joints (18 degrees of freedom, 19 configuration coordinates)"), "{stdout}");
    assert!(
        stdout.contains("[universe] massless\n└── root_joint (floating: q [x y z qx qy qz qw], q̇ [vx vy vz wx wy wz])"),
        "{stdout}"
    );
    let out = lagrange(&["inspect", urdf.to_str().unwrap()], None);
    assert!(text(&out.stdout).contains("12 moving joints (12 degrees of freedom, 12 configuration coordinates)"));
}
