//! `lagrange check` gives a verdict on every CAD sample (exit status 0: it can be
//! simulated, 1: it cannot, with the reason), and `lagrange convert` writes a URDF
//! (and a robot.toml) that reads back as the same robot.

mod common;

use std::path::{Path, PathBuf};

use common::{lagrange, text};
use serde_json::Value;

/// `folder/file` of the samples kept in the repository or of the full collection
/// (the workspace's one helper, [`lagrange_test_support::sample`]); `None`, after a
/// `SKIPPED:` note, when neither has it.
fn sample(relative: &str) -> Option<String> {
    lagrange_test_support::sample(relative).map(|path| path.to_string_lossy().into_owned())
}

/// Runs `lagrange check FILE extra…`: exit status and stdout + stderr.
fn check(file: &str, extra: &[&str]) -> (i32, String) {
    let mut args = vec!["check", file];
    args.extend_from_slice(extra);
    let out = lagrange(&args, None);
    (out.status.code().unwrap_or(-1), format!("{}{}", text(&out.stdout), text(&out.stderr)))
}

/// Every sample: its expected exit status and lines its report must hold.
#[test]
fn every_sample_gets_a_verdict() {
    let cases: &[(&str, i32, &[&str])] = &[
        (
            "sm1g_icub_heidelberg01_legs_creo/LEGS_MECHANISM.xml",
            1,
            &[
                "Simscape Multibody XML",
                "link `SIM_SEA_L_HIP_1`: the inertia tensor is not positive definite",
                "Verdict: cannot be simulated",
            ],
        ),
        ("sm1g_fourbar_proe_lbm_in/fourbar.xml", 0, &["closes the kinematic loop", "Verdict: can be simulated"]),
        ("sm2g_v1_hexapod_link1_solidworks/Link1.xml", 0, &["Simscape Multibody XML", "Verdict: can be simulated"]),
        ("sm2g_v2_pendulum_solidworks_step/full assembly.xml", 0, &["is of type STEP", "Verdict: can be simulated"]),
        (
            "sm2g_v2_icub_wrist_creo/IC_021_G_207_MECH.xml",
            0,
            &["7 moving joints", "closes the kinematic loop", "Verdict: can be simulated"],
        ),
        ("urdf_fusion360_basic_robot_mm/urdf/Basic_Robot.xacro", 0, &["URDF (xacro)", "Verdict: can be simulated"]),
        (
            "urdf_onshape_adjustable_height_arm/robot.urdf",
            0,
            &["link `base`: the root link has no mass", "Verdict: can be simulated"],
        ),
        (
            "urdf_panda_pybullet_placeholder_inertia/urdf/panda.urdf",
            0,
            &["times that of the link's mesh", "Verdict: can be simulated"],
        ),
        (
            "urdf_puma560_handmade_bad/puma560_negative_ixx.urdf",
            1,
            &[
                "puma560_negative_ixx.urdf:84:5: link `Link2`: the inertia tensor is not positive definite",
                "Verdict: cannot be simulated: 1 error",
            ],
        ),
        ("urdf_puma560_handmade_bad/puma560_malformed_xml.urdf", 1, &["error: ", "expected well-formed XML"]),
        (
            "urdf_sw_exporter_robotic_arm/urdf/Robotic_Arm_URDF.urdf",
            0,
            &["joint `Joint_4`", "--repair swap-limits", "Verdict: can be simulated"],
        ),
        (
            "urdf_ur5_classic/urdf/ur5.urdf",
            0,
            &["link `wrist_3_link`", "--repair mesh-inertia", "Verdict: can be simulated"],
        ),
        (
            "mjcf_onshape_planar_2dof_closed_loop/robot.xml",
            1,
            &["an MJCF (MuJoCo) model, root <mujoco>, which Lagrange does not read"],
        ),
        (
            "sdf_onshape_quadruped_no_meshes/robot.sdf",
            1,
            &["an SDFormat (Gazebo) model, root <sdf>, which Lagrange does not read"],
        ),
    ];
    let mut checked = 0;
    for (relative, status, lines) in cases {
        let Some(file) = sample(relative) else { continue };
        let (code, out) = check(&file, &[]);
        assert_eq!(code, *status, "{relative}:\n{out}");
        for line in *lines {
            assert!(out.contains(line), "{relative}: no `{line}` in\n{out}");
        }
        assert!(!out.contains("panicked"), "{out}");
        checked += 1;
    }
    assert!(checked >= 5, "the samples kept in the repository are always checked");
}

#[test]
fn json_reports_the_verdict_the_findings_and_their_fixes() {
    let Some(file) = sample("sm1g_icub_heidelberg01_legs_creo/LEGS_MECHANISM.xml") else { return };
    let out = lagrange(&["check", &file, "--json"], None);
    assert_eq!(out.status.code(), Some(1));
    let json: Value = serde_json::from_slice(&out.stdout).expect("stdout is only JSON");
    assert_eq!(json["can_simulate"], false);
    assert_eq!(json["format"], "Simscape Multibody XML");
    let findings = json["findings"]["findings"].as_array().expect("findings");
    let errors: Vec<&Value> = findings.iter().filter(|f| f["severity"] == "error").collect();
    assert!(
        errors
            .iter()
            .any(|f| f["link"] == "SIM_SEA_L_HIP_1" && f["location"].as_str().is_some_and(|l| l.ends_with(":2744:13"))),
        "{errors:#?}"
    );
    // An import error is JSON too.
    let out = lagrange(&["check", "/nonexistent/robot.urdf", "--json"], None);
    assert_eq!(out.status.code(), Some(1));
    let json: Value = serde_json::from_slice(&out.stdout).expect("stdout is only JSON");
    assert!(json["error"].as_str().is_some_and(|e| e.contains("cannot read the file")), "{json}");
}

#[test]
fn repair_fixes_what_it_names_and_reports_each_change() {
    let Some(file) = sample("urdf_puma560_handmade_bad/puma560_negative_ixx.urdf") else { return };
    let (code, out) = check(&file, &["--repair", "balance-inertia"]);
    assert_eq!(code, 1, "Link2's negative moment is not balanced away:\n{out}");
    assert!(out.contains("Repairs (1):") && out.contains("link `Link3`: inertia about the centre of mass"), "{out}");
    assert!(
        !out.contains("<link name=\"Link3\">: impossible inertia"),
        "a repaired defect is not listed again:\n{out}"
    );
    let (_, unknown) = check(&file, &["--repair", "magic"]);
    assert!(unknown.contains("no repair is called `magic`; expected one of mesh-inertia"), "{unknown}");
}

#[test]
fn a_repaired_robot_is_written_as_urdf_that_checks_clean() {
    let Some(file) = sample("urdf_sw_exporter_robotic_arm/urdf/Robotic_Arm_URDF.urdf") else { return };
    let dir = temp_dir("repair");
    let output = dir.join("arm.urdf");
    let (code, out) = check(&file, &["--repair", "swap-limits", "--output", output.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}");
    assert!(out.contains("(--repair swap-limits)") && out.contains("Wrote"), "{out}");
    let (code, again) = check(output.to_str().unwrap(), &[]);
    assert_eq!(code, 0, "{again}");
    assert!(!again.contains("--repair swap-limits"), "the limits are swapped in the file:\n{again}");
    let _ = std::fs::remove_dir_all(&dir);
}

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("lagrange_cli_{name}_{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

/// The total mass and moving joints `lagrange inspect` prints.
fn inspect_summary(file: &Path) -> (String, String) {
    let out = lagrange(&["inspect", file.to_str().unwrap()], None);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    let line = |prefix: &str| stdout.lines().find(|l| l.starts_with(prefix)).unwrap_or_default().to_string();
    (line("Total mass"), stdout.lines().find(|l| l.contains("moving joints")).unwrap_or_default().to_string())
}

#[test]
fn a_simscape_export_converts_to_a_urdf_and_a_robot_toml_that_read_back_the_same() {
    let Some(file) = sample("sm2g_v2_icub_wrist_creo/IC_021_G_207_MECH.xml") else { return };
    let dir = temp_dir("convert");
    let output = dir.join("wrist.robot.toml");
    let out = lagrange(&["convert", &file, "--to", "robot.toml", "--output", output.to_str().unwrap()], None);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    assert!(stdout.contains("wrist.urdf (from Simscape Multibody XML: 7 moving joints)"), "{stdout}");
    assert!(dir.join("wrist.urdf").is_file() && output.is_file());
    let original = inspect_summary(Path::new(&file));
    assert_eq!(inspect_summary(&dir.join("wrist.urdf")), original);
    assert_eq!(inspect_summary(&output), original);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn convert_refuses_formats_it_does_not_read() {
    let Some(file) = sample("sdf_onshape_quadruped_no_meshes/robot.sdf") else { return };
    let out = lagrange(&["convert", &file, "--to", "urdf", "--output", "/tmp/never.urdf"], None);
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("SDFormat"), "{}", text(&out.stderr));
    assert!(!Path::new("/tmp/never.urdf").exists());
}

#[test]
fn inspect_and_check_list_the_loop_closures_and_the_mechanisms_freedoms() {
    let out = lagrange(&["inspect", "assets/fourbar/fourbar.xml"], None);
    let stdout = text(&out.stdout);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(stdout.contains("Constraints: 5 rows, rank 2 at the initial pose"), "{stdout}");
    assert!(stdout.contains("1 of 3 degrees of freedom remain"), "{stdout}");
    assert!(stdout.contains("Coupler--Rocker  revolute     Coupler → Rocker  5 rows"), "{stdout}");
    assert!(stdout.contains("[0.0000, -9.8100, 0.0000] m/s² (the file states none: the default of the SimMechanics"));
    let (code, stdout) = check("assets/fourbar/fourbar.xml", &[]);
    assert_eq!(code, 0, "{stdout}");
    assert!(stdout.contains("rank 2 at the export pose"), "{stdout}");
}

#[test]
fn gravity_and_mimic_flags_change_the_model() {
    let out = lagrange(&["inspect", "assets/fourbar/fourbar.xml", "--gravity", "0,0,-9.80665"], None);
    let stdout = text(&out.stdout);
    assert!(stdout.contains("[0.0000, 0.0000, -9.8066] m/s² (overridden by --gravity)"), "{stdout}");
    let out = lagrange(&["inspect", "assets/fourbar/fourbar.xml", "--gravity", "0,x,1"], None);
    assert!(!out.status.success());
    assert!(text(&out.stderr).contains("`x` in `0,x,1` is not a finite number; expected three numbers X,Y,Z"));
    let panda = "assets/cad_samples/urdf_panda_pybullet_placeholder_inertia/urdf/panda.urdf";
    let coupled = text(&lagrange(&["inspect", panda], None).stdout);
    assert!(coupled.contains("panda_finger_joint2 = 1 · panda_finger_joint1 + 0"), "{coupled}");
    let independent = text(&lagrange(&["inspect", panda, "--mimic", "independent"], None).stdout);
    assert!(!independent.contains("Constraints:"), "{independent}");
}

#[test]
fn convert_to_urdf_says_what_urdf_cannot_state() {
    let dir = std::env::temp_dir().join(format!("lagrange_convert_loops_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let urdf = dir.join("fourbar.urdf");
    let out = lagrange(&["convert", "assets/fourbar/fourbar.xml", "--to", "urdf", "-o", urdf.to_str().unwrap()], None);
    let stderr = text(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(stderr.contains("URDF cannot state gravity: the model's (0, -9.81, 0) m/s² is lost"), "{stderr}");
    assert!(stderr.contains("URDF cannot state loop closures: `Coupler--Rocker` (revolute)"), "{stderr}");
    let toml = dir.join("fourbar.robot.toml");
    let out =
        lagrange(&["convert", "assets/fourbar/fourbar.xml", "--to", "robot.toml", "-o", toml.to_str().unwrap()], None);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let back = text(&lagrange(&["inspect", toml.to_str().unwrap()], None).stdout);
    assert!(back.contains("Coupler--Rocker  revolute"), "{back}");
    assert!(back.contains("[0.0000, -9.8100, 0.0000] m/s² (stated by the file)"), "{back}");
    let _ = std::fs::remove_dir_all(&dir);
}
