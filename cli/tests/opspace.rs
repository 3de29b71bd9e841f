//! `lagrange opspace` as a user runs it: its JSON equals the library's
//! `operational_space`, the forces balance through the binary (τ = Jᵀ F into `eval`'s
//! `aba`, then Λ Ẍ + μ + p = F) on the UR5 and the 9-joint Panda, and every mistake is
//! a clear error, never a panic.

mod common;

use common::*;
use lagrange::{Data, Task};
use nalgebra::{DMatrix, DVector};
use serde_json::{Value, json};

/// `lagrange opspace MODEL --states - args…` on `states`: (success, stdout as JSON or
/// Null, stderr).
fn opspace(model: &str, states: &Value, args: &[&str]) -> (bool, Value, String) {
    let mut all = vec!["opspace", model, "--states", "-"];
    all.extend_from_slice(args);
    let out = lagrange(&all, Some(&states.to_string()));
    let stderr = text(&out.stderr);
    assert!(!stderr.contains("panicked"), "{stderr}");
    (out.status.success(), serde_json::from_slice(&out.stdout).unwrap_or(Value::Null), stderr)
}

fn matrix(v: &Value) -> DMatrix<f64> {
    let rows = v.as_array().unwrap();
    let values = numbers(v);
    DMatrix::from_row_slice(rows.len(), values.len() / rows.len(), &values)
}

fn vector(v: &Value) -> DVector<f64> {
    DVector::from_vec(numbers(v))
}

fn json_matrix<S: nalgebra::RawStorage<f64, nalgebra::Dyn, nalgebra::Dyn>>(
    m: &nalgebra::Matrix<f64, nalgebra::Dyn, nalgebra::Dyn, S>,
) -> Value {
    json!(m.row_iter().map(|r| r.iter().copied().collect::<Vec<f64>>()).collect::<Vec<_>>())
}

#[test]
fn the_json_is_the_library_s_with_the_file_s_joint_order() {
    let path = reference("ur5_robot.urdf");
    let description = lagrange_cad::load(&path, &Default::default()).unwrap();
    let model = description.model();
    let (q, qd) = ([0.3, -1.2, 1.5, -0.7, 1.1, 0.4], [0.5, -0.3, 0.8, 0.2, -0.6, 0.9]);
    let mut data = Data::new(model);
    let task = Task::full(model.frame_id("tool0").unwrap());
    let (q_model, qd_model) = (DVector::from_row_slice(&q), DVector::from_row_slice(&qd));
    let os = lagrange::operational_space(model, &mut data, &q_model, &qd_model, &task).unwrap();
    let names: Vec<&str> = model.joints().iter().map(|j| j.name.as_str()).collect();
    // The file lists the joints tip first: the Jacobian's columns follow it.
    let reversed: Vec<&str> = names.iter().rev().copied().collect();
    let (rq, rqd): (Vec<f64>, Vec<f64>) = (q.iter().rev().copied().collect(), qd.iter().rev().copied().collect());
    let states = json!({"joint_names": reversed, "states": [{"q": rq, "qd": rqd}]});
    let (ok, out, stderr) = opspace(path.to_str().unwrap(), &states, &["--frame", "tool0"]);
    assert!(ok, "{stderr}");
    assert_eq!(out["joint_names"], json!(reversed));
    assert_eq!(out["rows"], json!([0, 1, 2, 3, 4, 5]));
    let r = &out["results"][0];
    let flip = |m: DMatrix<f64>| DMatrix::from_fn(6, 6, |i, k| m[(i, 5 - k)]);
    for (key, want) in [
        ("jacobian", json_matrix(&flip(DMatrix::from_fn(6, 6, |i, k| os.jacobian()[(i, k)])))),
        ("jacobian_dot", json_matrix(&flip(DMatrix::from_fn(6, 6, |i, k| os.jacobian_dot()[(i, k)])))),
        ("lambda", json_matrix(&os.lambda())),
        ("mu", json!(os.mu().iter().collect::<Vec<_>>())),
        ("p", json!(os.p().iter().collect::<Vec<_>>())),
        ("d_x", json_matrix(&os.d_x().unwrap())),
        ("c_x", json_matrix(&os.c_x().unwrap())),
        ("phi_x", json!(os.phi_x().unwrap().iter().collect::<Vec<_>>())),
        ("condition_number", json!(os.condition_number())),
    ] {
        assert_eq!(r[key], want, "{key}");
    }
}

/// Through the binary: F → τ = Jᵀ F → `eval`'s aba → Ẍ = J q̈ + J̇ q̇, then
/// Λ Ẍ + μ + p = F (and D_X Ẍ + C_X Ẋ + φ_X = F for a square J). The largest residual
/// relative to the largest term.
fn balance_through_the_binary(model: &str, frame: &str, q: &[f64], qd: &[f64]) -> f64 {
    let states = json!({"states": [{"q": q, "qd": qd}]});
    let (ok, out, stderr) = opspace(model, &states, &["--frame", frame]);
    assert!(ok, "{stderr}");
    let r = &out["results"][0];
    let (j, j_dot, lambda, mu, p) =
        (matrix(&r["jacobian"]), matrix(&r["jacobian_dot"]), matrix(&r["lambda"]), vector(&r["mu"]), vector(&r["p"]));
    let f = DVector::from_fn(j.nrows(), |k, _| 40.0 * ((k as f64) * 1.7 + 0.3).sin());
    let tau = j.transpose() * &f;
    let evaluated = eval(model, &json!({"states": [{"q": q, "qd": qd, "tau": tau.as_slice()}]}), &[]);
    let (qdd, qd) = (vector(&evaluated["results"][0]["aba"]), DVector::from_column_slice(qd));
    let x_ddot = &j * qdd + &j_dot * &qd;
    let inertial = &lambda * &x_ddot;
    let scale = [f.amax(), inertial.amax(), mu.amax(), p.amax()].into_iter().fold(1.0, f64::max);
    let mut worst = (inertial + mu + p - &f).amax() / scale;
    if !r["d_x"].is_null() {
        let x_dot = &j * &qd;
        let chapter = matrix(&r["d_x"]) * &x_ddot + matrix(&r["c_x"]) * x_dot + vector(&r["phi_x"]);
        worst = worst.max((chapter - &f).amax() / scale);
    }
    worst
}

#[test]
fn forces_balance_on_the_ur5_and_the_panda() {
    let ur5 = reference("ur5_robot.urdf");
    let panda = reference("panda.urdf");
    let square = balance_through_the_binary(
        ur5.to_str().unwrap(),
        "tool0",
        &[0.3, -1.2, 1.5, -0.7, 1.1, 0.4],
        &[0.5, -0.3, 0.8, 0.2, -0.6, 0.9],
    );
    // Seven arm joints and two fingers: nine columns for six rows.
    let redundant = balance_through_the_binary(
        panda.to_str().unwrap(),
        "panda_hand_tcp",
        &[0.1, -0.6, 0.3, -2.0, 0.2, 1.6, 0.7, 0.02, 0.03],
        &[0.4, -0.2, 0.6, 0.3, -0.5, 0.7, -0.4, 0.01, -0.02],
    );
    println!("Λ Ẍ + μ + p = F through the binary: UR5 {square:.2e}, Panda {redundant:.2e}");
    assert!(square < 1e-9 && redundant < 1e-9, "UR5 {square:.2e}, Panda {redundant:.2e}");
}

#[test]
fn the_rr_arm_planar_task_by_default_frame() {
    let states = json!({"states": [{"q": [0.3, -1.1], "qd": [0.7, -0.4]}]});
    let (ok, out, stderr) = opspace("builtin:rr_payload", &states, &["--rows", "0,1"]);
    assert!(ok, "{stderr}");
    assert_eq!(out["frame"], "payload", "the last body's link");
    assert_eq!(out["row_names"], json!(["x", "y"]));
    let r = &out["results"][0];
    assert_eq!(matrix(&r["jacobian"]).shape(), (2, 2));
    assert!(max_rel_error(&r["lambda"], &r["d_x"]) < 1e-12);
    assert!(max_rel_error(&r["p"], &r["phi_x"]) < 1e-12);
    // The README's worked example, to the digits it prints.
    for (key, shown, tolerance) in [
        ("condition_number", json!(3.984), 5e-4),
        ("lambda", json!([[4.157, -1.961], [-1.961, 4.781]]), 5e-4),
        ("mu", json!([0.2542, -0.5149]), 5e-5),
        ("p", json!([-25.64, 55.83]), 5e-3),
        ("c_x", json!([[0.4237, 0.5164], [-0.1131, -1.022]]), 5e-4),
    ] {
        let error = numbers(&r[key]).iter().zip(numbers(&shown)).fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
        assert!(error <= tolerance, "{key}: {} against the README's {shown}", r[key]);
    }
    // p holds the arm: Jᵀ p = φ.
    let gravity = vector(&eval("builtin:rr_payload", &states, &[])["results"][0]["gravity"]);
    let held = matrix(&r["jacobian"]).transpose() * vector(&r["p"]);
    assert!((held - &gravity).amax() < 1e-12 * gravity.amax());
    let (_, position, _) = opspace(
        "builtin:puma560",
        &json!({"states": [{"q": [0.1, 0.7, -2.9, 0.2, 0.8, 0.3]}]}),
        &["--task", "position"],
    );
    let r = &position["results"][0];
    assert_eq!(matrix(&r["jacobian"]).shape(), (3, 6));
    assert!(r.get("d_x").is_none(), "a 3 × 6 Jacobian has no D_X");
}

#[test]
fn mistakes_are_clear_errors() {
    let at = |q: &[f64]| json!({"states": [{"q": q}]});
    let cases: [(&str, Value, &[&str], &[&str]); 8] = [
        ("builtin:puma560", at(&[0.0; 6]), &[], &["states[0]", "singular", "condition number is", "--max-condition"]),
        ("builtin:rr_payload", at(&[0.4, 0.0]), &["--rows", "0,1"], &["singular", "condition number is"]),
        ("builtin:rr_payload", at(&[0.4, 0.5]), &[], &["6 rows", "2 degrees of freedom", "--rows 0,1"]),
        ("builtin:rr_payload", at(&[0.4, 0.5]), &["--rows", "0,7"], &["--rows", "row 7 is out of range"]),
        ("builtin:rr_payload", at(&[0.4, 0.5]), &["--rows", "1,1"], &["listed twice"]),
        ("builtin:rr_payload", at(&[0.4, 0.5]), &["--frame", "hand"], &["no frame `hand`", "payload"]),
        ("builtin:rr_payload", at(&[0.4]), &["--rows", "0,1"], &["states[0].q has 1 entries, expected 2"]),
        ("builtin:rr_payload", json!({"states": 3}), &["--rows", "0,1"], &["expected {\"joint_names\""]),
    ];
    for (model, states, args, expected) in cases {
        let (ok, _, stderr) = opspace(model, &states, args);
        assert!(!ok, "{model} {args:?} succeeded");
        for e in expected {
            assert!(stderr.contains(e), "{model} {args:?}: `{e}` not in\n{stderr}");
        }
    }
    // eval's states files work, what opspace does not read named.
    let eval_file = json!({"states": [{"q": [0.4, 0.5], "qdd": [1.0, 2.0], "speed": 3}]});
    let (ok, _, stderr) = opspace("builtin:rr_payload", &eval_file, &["--rows", "0,1"]);
    assert!(ok && stderr.contains("ignoring field `qdd` of the states (opspace reads `q`, `qd`)"), "{stderr}");
    assert!(stderr.contains("ignoring field `speed` of the states"), "{stderr}");
    // The bound is the user's: nearly stretched, accepted at 1e8, refused at 1e4.
    let nearly = at(&[0.4, 1e-6]);
    assert!(opspace("builtin:rr_payload", &nearly, &["--rows", "0,1"]).0);
    let (ok, _, stderr) = opspace("builtin:rr_payload", &nearly, &["--rows", "0,1", "--max-condition", "1e4"]);
    assert!(!ok && stderr.contains("the largest accepted is 1.000e4"), "{stderr}");
    let (ok, _, stderr) = opspace("builtin:rr_payload", &nearly, &["--max-condition", "0.5"]);
    assert!(!ok && stderr.contains("expected a number ≥ 1"), "{stderr}");
}
