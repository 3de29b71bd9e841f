//! `lagrange simulate --ground`, `--friction`, `--drop`: a floating crate dropped on the
//! ground rests on its four corners, a dropped box rests on it, the CSV and the summary
//! carry the contacts, no flag changes nothing, dopri5 is refused with the simulator's
//! error, and Solo-12 runs on its feet (its collision meshes are not bundled: the
//! real URDF is refused naming the mesh, a copy with a box base and sphere feet runs).
//!
//! Tolerances: the crate's rest height within 0.1 mm of its half-height (the core's
//! slop), its penetration below 0.1 mm and its speed below 1e-9 m/s.

mod common;

use std::collections::HashMap;
use std::path::PathBuf;

use common::*;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("lagrange_simulate_contact_{}_{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A 2 kg cube of 0.2 m with a box collision, written in `dir`.
fn crate_urdf(dir: &std::path::Path) -> String {
    let path = dir.join("crate.urdf");
    std::fs::write(
        &path,
        r#"<robot name="crate"><link name="body">
<inertial><mass value="2"/><inertia ixx="0.0133" ixy="0" ixz="0" iyy="0.0133" iyz="0" izz="0.0133"/></inertial>
<collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link></robot>"#,
    )
    .unwrap();
    path.to_str().unwrap().to_string()
}

/// The header and the last row of a CSV, by column name.
fn last_row(csv: &str) -> (String, HashMap<String, f64>) {
    let mut lines = csv.lines();
    let header = lines.next().unwrap().to_string();
    let last: Vec<f64> = lines.last().unwrap().split(',').map(|v| v.parse().unwrap()).collect();
    let row = header.split(',').map(str::to_string).zip(last).collect();
    (header, row)
}

fn run_crate(name: &str, extra: &[&str]) -> (String, HashMap<String, f64>, String) {
    let dir = scratch(name);
    let (urdf, csv) = (crate_urdf(&dir), dir.join("run.csv"));
    let mut args = vec!["simulate", &urdf, "--floating-base", "--initial", "q=0,0,0.3,0,0,0,1"];
    args.extend(["--integrator", "euler", "--duration", "1.5", "--csv", csv.to_str().unwrap()]);
    args.extend(extra);
    let out = lagrange(&args, None);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let (header, row) = last_row(&std::fs::read_to_string(&csv).unwrap());
    (header, row, text(&out.stderr))
}

#[test]
fn a_crate_dropped_on_the_ground_rests_on_its_four_corners() {
    let (header, last, stderr) = run_crate("ground", &["--ground"]);
    assert!(header.ends_with(",energy,contacts,penetration"), "{header}");
    assert!((last["q:root_joint.z"] - 0.1).abs() < 1e-4, "{last:?}");
    assert_eq!(last["contacts"], 4.0);
    assert!(last["penetration"] < 1e-4, "{last:?}");
    let speed: f64 =
        ["vx", "vy", "vz", "wx", "wy", "wz"].iter().map(|c| last[&format!("qd:root_joint.{c}")].powi(2)).sum();
    assert!(speed.sqrt() < 1e-9, "{last:?}");
    assert!(stderr.contains("contacts: 4 at the end, at most 4 at once; largest penetration"), "{stderr}");
}

#[test]
fn a_raised_ground_and_a_dropped_box_are_contacts_of_the_crate() {
    let (_, last, stderr) =
        run_crate("drop", &["--ground=0.05", "--friction", "0.5", "--drop", "box:0.1,0.1,0.1@0.02,0,0.7"]);
    assert!((last["q:root_joint.z"] - 0.15).abs() < 1e-4, "{last:?}");
    // Four corners on the ground, the box's four on the crate's top.
    assert_eq!(last["contacts"], 8.0, "{last:?}");
    assert!(stderr.contains("contacts: 8 at the end"), "{stderr}");
}

#[test]
fn without_scene_flags_nothing_changes() {
    let (header, last, stderr) = run_crate("alone", &[]);
    assert!(header.ends_with(",energy"), "{header}");
    assert!(!header.contains("contacts"));
    // Free fall from 0.3 m for 1.5 s.
    assert!(last["q:root_joint.z"] < -9.0, "{last:?}");
    assert!(!stderr.contains("contacts:"), "{stderr}");
}

#[test]
fn dopri5_with_contact_gives_the_simulator_s_error() {
    let dir = scratch("dopri");
    let urdf = crate_urdf(&dir);
    let out = lagrange(&["simulate", &urdf, "--floating-base", "--ground", "--integrator", "dopri5"], None);
    assert!(!out.status.success());
    assert!(
        text(&out.stderr).contains("contact needs a fixed-step integrator (euler or rk4)"),
        "{}",
        text(&out.stderr)
    );
}

#[test]
fn a_bad_drop_or_friction_is_refused_clearly() {
    let dir = scratch("bad");
    let urdf = crate_urdf(&dir);
    let out = lagrange(&["simulate", &urdf, "--floating-base", "--drop", "ball:0.1@0,0,1"], None);
    assert!(!out.status.success());
    assert!(text(&out.stderr).contains("only boxes can be dropped"), "{}", text(&out.stderr));
    let out = lagrange(&["simulate", &urdf, "--floating-base", "--drop", "box:0.1,-0.1,0.1@0,0,1"], None);
    assert!(text(&out.stderr).contains("expected three positive lengths"), "{}", text(&out.stderr));
    let out = lagrange(&["simulate", &urdf, "--floating-base", "--ground", "--friction", "-1"], None);
    assert!(text(&out.stderr).contains("friction is -1; expected a finite number in [0, ∞)"), "{}", text(&out.stderr));
}

/// Solo-12 with its collision meshes replaced: a 0.4 × 0.2 × 0.06 m box on the base,
/// a sphere of 17.5 mm on each foot, nothing on the other links.
fn solo12_primitives(dir: &std::path::Path) -> String {
    let urdf = std::fs::read_to_string(reference("solo12.urdf")).unwrap();
    let mut out = String::new();
    let mut rest = urdf.as_str();
    while let Some(start) = rest.find("<collision>") {
        let link = rest[..start].rsplit("<link name=\"").next().unwrap().split('"').next().unwrap();
        let end = rest[start..].find("</collision>").unwrap() + start + "</collision>".len();
        out.push_str(&rest[..start]);
        if link == "base_link" {
            out.push_str(r#"<collision><geometry><box size="0.4 0.2 0.06"/></geometry></collision>"#);
        } else if link.ends_with("_FOOT") {
            out.push_str(r#"<collision><geometry><sphere radius="0.0175"/></geometry></collision>"#);
        }
        rest = &rest[end..];
    }
    out.push_str(rest);
    let path = dir.join("solo12_primitives.urdf");
    std::fs::write(&path, out).unwrap();
    path.to_str().unwrap().to_string()
}

#[test]
fn solo12_falls_onto_the_ground_and_reports_contacts() {
    // The real URDF's collision meshes are not bundled: refused, naming the mesh.
    let real = reference("solo12.urdf");
    let out =
        lagrange(&["simulate", real.to_str().unwrap(), "--floating-base", "--ground", "--duration", "0.01"], None);
    assert!(!out.status.success());
    let stderr = text(&out.stderr);
    assert!(
        stderr.contains("solo_12_base.stl (link `base_link`)") && stderr.contains("could not be resolved"),
        "{stderr}"
    );
    let dir = scratch("solo12");
    let (urdf, csv) = (solo12_primitives(&dir), dir.join("solo.csv"));
    // Standing on straight legs, feet 12.5 mm above the ground; unpowered, it sinks.
    let q0 = format!("q=0,0,0.35,0,0,0,1{}", ",0".repeat(12));
    let out = lagrange(
        &["simulate", &urdf, "--floating-base", "--ground", "--initial", &q0]
            .into_iter()
            .chain(["--integrator", "euler", "--duration", "1", "--csv", csv.to_str().unwrap()])
            .collect::<Vec<_>>(),
        None,
    );
    let stderr = text(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let (_, last) = last_row(&std::fs::read_to_string(&csv).unwrap());
    assert!(last["contacts"] >= 4.0, "{last:?}");
    assert!(last["penetration"] < 1e-3, "{last:?}");
    // The base box (half-height 0.03 m) sinks no deeper than the slop.
    assert!(last["q:root_joint.z"] > 0.03 - 1e-4, "{last:?}");
    assert!(stderr.contains("contacts: "), "{stderr}");
}
