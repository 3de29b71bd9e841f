//! `lagrange ikine` and `lagrange trajectory` through the binary: the Puma 560's
//! eight closed-form solutions with their limit flags, the chapter's straight line
//! (50 rows, every row on the line by forward kinematics to 1e-9 m), the unraised line
//! refused, the CSV replayed by `simulate --command` within a stated bound, the PNG,
//! and bad input refused with a clear message.

mod common;

use common::{lagrange, text};
use lagrange::robots::builtin;
use lagrange::{Data, forward_kinematics, frame_placement};
use nalgebra::{DVector, Vector3};
use serde_json::Value;

const PUMA: &str = "builtin:puma560";
/// The chapter's line raised by the Toolbox's 0.67183 m pedestal.
const FROM: &str = "0.6,-0.5,0.67183";
const TO: &str = "0.4,0.5,0.87183";

fn run_ok(args: &[&str]) -> String {
    let out = lagrange(args, None);
    assert!(out.status.success(), "{args:?}: {}", text(&out.stderr));
    text(&out.stdout)
}

fn run_err(args: &[&str]) -> String {
    let out = lagrange(args, None);
    assert!(!out.status.success(), "{args:?} should fail");
    let stderr = text(&out.stderr);
    assert!(!stderr.contains("panicked"), "{stderr}");
    stderr
}

fn temp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("lagrange-ikine-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// The rows of a CSV as (header, numbers per row).
fn read_csv(path: &std::path::Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let body = std::fs::read_to_string(path).unwrap();
    let mut lines = body.lines();
    let header = lines.next().unwrap().split(',').map(str::to_string).collect();
    let rows = lines.map(|l| l.split(',').map(|c| c.parse().unwrap()).collect()).collect();
    (header, rows)
}

#[test]
fn all_eight_puma_solutions_with_their_limit_flags() {
    let json: Value = serde_json::from_str(&run_ok(&["ikine", PUMA, "--pose", FROM, "--all", "--json"])).unwrap();
    let solutions = json["solutions"].as_array().unwrap();
    let flags: Vec<bool> = json["within_limits"].as_array().unwrap().iter().map(|f| f.as_bool().unwrap()).collect();
    assert_eq!(solutions.len(), 8);
    // At the line's first point only the right-arm, elbow-down, flipped wrist keeps the limits.
    assert_eq!(flags, [false, false, false, false, false, false, false, true]);
    assert_eq!(json["configurations"][7], "rdf");
    // Without --all only the solutions within the limits.
    let json: Value = serde_json::from_str(&run_ok(&["ikine", PUMA, "--pose", FROM, "--json"])).unwrap();
    assert_eq!(json["solutions"].as_array().unwrap().len(), 1);
    assert_eq!(json["solutions"][0], solutions[7]);
}

#[test]
fn numerical_ik_for_another_frame() {
    // Link 3's origin at the Toolbox's nominal pose qn: a point it can reach.
    let robot = builtin("puma560").unwrap();
    let (model, link3) = (&robot.model, robot.model.frame_id("link3").unwrap());
    let mut data = Data::new(model);
    forward_kinematics(model, &mut data, &robot.poses[2].1);
    let target = frame_placement(model, &data, link3).translation;
    let pose = format!("{:?},{:?},{:?}", target.x, target.y, target.z);
    let stdout = run_ok(&["ikine", PUMA, "--pose", &pose, "--frame", "link3", "--position-only", "--json"]);
    let json: Value = serde_json::from_str(&stdout).unwrap();
    let q: Vec<f64> = json["solutions"][0].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    forward_kinematics(model, &mut data, &DVector::from_vec(q));
    let p = frame_placement(model, &data, link3).translation;
    assert!((p - target).norm() < 1e-10, "{p} vs {target}");
    assert_eq!(json["within_limits"][0], true);
}

#[test]
fn bad_input_is_refused_clearly() {
    let stderr = run_err(&["ikine", PUMA, "--pose", "0.6,-0.5"]);
    assert!(stderr.contains("has 2 numbers; expected X,Y,Z"), "{stderr}");
    let stderr = run_err(&["ikine", PUMA, "--pose", "0.6,abc,0.7"]);
    assert!(stderr.contains("`abc` in `0.6,abc,0.7` is not a finite number"), "{stderr}");
    let stderr = run_err(&["ikine", PUMA, "--pose", FROM, "--frame", "gripper"]);
    assert!(
        stderr.contains("--frame gripper: robot `puma560` has no such frame; its link frames are link0"),
        "{stderr}"
    );
    let stderr = run_err(&["trajectory", PUMA, "--from", FROM, "--to", TO, "--frame", "gripper"]);
    assert!(stderr.contains("no such frame"), "{stderr}");
}

#[test]
fn the_unraised_line_is_out_of_reach() {
    let stderr = run_err(&["trajectory", PUMA, "--from", "0.6,-0.5,0.0", "--to", "0.4,0.5,0.2"]);
    assert!(
        stderr.contains("step 1 of 50, the pose at (0.60000, -0.50000, 0.00000) m, is out of reach")
            && stderr.contains("is 0.15321 m out of the arm's reach"),
        "{stderr}"
    );
    let stderr = run_err(&["ikine", PUMA, "--pose", "0.6,-0.5,0.0"]);
    assert!(stderr.contains("0.15321 m out of the arm's reach"), "{stderr}");
}

/// The chapter's example: 50 rows on the line, a PNG, and `simulate --command` tracking it.
///
/// The replay runs the Toolbox's `nofriction()` (`--no-coulomb`): the computed-torque
/// controller cancels the rigid dynamics and viscous friction exactly, so each joint's
/// error e = q − q* obeys ë + 2ω ė + ω² e = q̈* (ω = 10 rad/s, no acceleration
/// feed-forward), from e(0) = ė(0) = 0. The impulse response t e^{−ωt} is positive
/// with integral 1/ω², so |e| ≤ max|q̈*| / ω²; targets held for one step of dt = 1 ms
/// lag by at most max|q̇*| · dt more. q* is the CSV's cubic Hermite interpolant (what
/// `--command` tracks), whose q̈* is largest at the rows.
#[test]
fn the_chapter_line_in_fifty_rows_replayed_by_simulate() {
    let (csv, png, sim) = (temp("line.csv"), temp("line.png"), temp("sim.csv"));
    let stdout = run_ok(&[
        "trajectory",
        PUMA,
        "--from",
        FROM,
        "--to",
        TO,
        "--steps",
        "50",
        "--csv",
        csv.to_str().unwrap(),
        "--plot",
        png.to_str().unwrap(),
    ]);
    assert!(stdout.contains("50 rows over 5 s"), "{stdout}");
    let bytes = std::fs::read(&png).unwrap();
    assert!(bytes.starts_with(b"\x89PNG") && bytes.len() > 10_000);

    let (header, rows) = read_csv(&csv);
    let joints = ["q1", "q2", "q3", "q4", "q5", "q6"];
    let expected: Vec<String> = std::iter::once("time".to_string())
        .chain(joints.iter().map(|j| format!("q:{j}")))
        .chain(joints.iter().map(|j| format!("qd:{j}")))
        .collect();
    assert_eq!(header, expected);
    assert_eq!(rows.len(), 50);
    assert_eq!((rows[0][0], rows[49][0]), (0.0, 5.0));
    let model = builtin("puma560").unwrap().model;
    let link6 = model.frame_id("link6").unwrap();
    let mut data = Data::new(&model);
    let (a, b) = (Vector3::new(0.6, -0.5, 0.67183), Vector3::new(0.4, 0.5, 0.87183));
    for (k, row) in rows.iter().enumerate() {
        forward_kinematics(&model, &mut data, &DVector::from_row_slice(&row[1..7]));
        let p = frame_placement(&model, &data, link6).translation;
        let s = (p - a).dot(&(b - a)) / (b - a).norm_squared();
        assert!((p - (a + (b - a) * s)).norm() < 1e-9 && (-1e-12..=1.0 + 1e-12).contains(&s), "row {k}: {p}");
    }
    assert!((rows[0][1..7].iter().zip(&rows[49][1..7])).any(|(x, y)| (x - y).abs() > 0.5), "the arm moves");

    let initial = format!("q={}", rows[0][1..7].iter().map(|v| format!("{v:?}")).collect::<Vec<_>>().join(","));
    run_ok(&[
        "simulate",
        PUMA,
        "--command",
        csv.to_str().unwrap(),
        "--initial",
        &initial,
        "--duration",
        "5",
        "--no-coulomb",
        "--csv",
        sim.to_str().unwrap(),
    ]);
    let (sim_header, samples) = read_csv(&sim);
    let column = |name: &str| sim_header.iter().position(|h| h == name).unwrap();
    let (omega, dt) = (10.0, 1e-3);
    let (mut qdd_max, mut qd_max, mut error_max) = (0.0f64, 0.0f64, 0.0f64);
    for j in 0..6 {
        for w in rows.windows(2) {
            let (h, dq) = (w[1][0] - w[0][0], w[1][1 + j] - w[0][1 + j]);
            let (m0, m1) = (w[0][7 + j], w[1][7 + j]);
            qdd_max = qdd_max.max((6.0 * dq / (h * h) - (4.0 * m0 + 2.0 * m1) / h).abs());
            qdd_max = qdd_max.max((-6.0 * dq / (h * h) + (2.0 * m0 + 4.0 * m1) / h).abs());
            qd_max = qd_max.max(m0.abs());
        }
        for sample in &samples {
            let t = sample[0];
            let i = rows.partition_point(|r| r[0] <= t).clamp(1, rows.len() - 1) - 1;
            let (r0, r1) = (&rows[i], &rows[i + 1]);
            let h = r1[0] - r0[0];
            let u = ((t - r0[0]) / h).clamp(0.0, 1.0);
            let (p0, m0, p1, m1) = (r0[1 + j], r0[7 + j] * h, r1[1 + j], r1[7 + j] * h);
            let target = (2.0 * u.powi(3) - 3.0 * u * u + 1.0) * p0
                + (u.powi(3) - 2.0 * u * u + u) * m0
                + (3.0 * u * u - 2.0 * u.powi(3)) * p1
                + (u.powi(3) - u * u) * m1;
            error_max = error_max.max((sample[column(&format!("q:{}", joints[j]))] - target).abs());
        }
    }
    let bound = qdd_max / (omega * omega) + qd_max * dt;
    eprintln!("tracking error {error_max:.3e} rad, bound {bound:.3e} rad (max |q̈*| {qdd_max:.3} rad/s²)");
    assert!(error_max <= bound, "tracking error {error_max} rad above the bound {bound} rad");
}
