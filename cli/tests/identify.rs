//! `regressor`, `excite` and `identify` through the binary: the regressor against
//! `eval`, an excitation within the limits, identification from `excite`'s and
//! `simulate`'s logs, the identified model read back, and clear errors for bad logs.

mod common;

use std::path::{Path, PathBuf};

use common::{lagrange, numbers, text};
use serde_json::{Value, json};

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("lagrange_identify_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn run_ok(args: &[&str]) -> String {
    let out = lagrange(args, None);
    assert!(out.status.success(), "{args:?}: {}", text(&out.stderr));
    text(&out.stdout)
}

/// A CSV as (header, rows).
fn csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let body = std::fs::read_to_string(path).unwrap();
    let mut lines = body.lines();
    let header = lines.next().unwrap().split(',').map(str::to_string).collect();
    (header, lines.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect())
}

fn states() -> Value {
    json!({"states": [
        {"q": [0.1, -0.4, 0.7, -1.2, -0.3, 0.5, 0.9, 0.01, 0.02], "qd": [0.3, -0.2, 0.5, -0.7, 0.1, 0.4, -0.6, 0.05, -0.04],
         "qdd": [1.0, -0.5, 0.2, 0.3, -0.8, 0.6, 0.1, 0.2, -0.3]},
        {"q": [-0.6, 0.4, -0.2, -1.5, 0.8, 1.2, -0.3, 0.03, 0.01], "qd": [-0.5, 0.6, -0.1, 0.2, -0.9, 0.3, 0.7, -0.02, 0.06],
         "qdd": [-0.2, 0.9, -0.7, 0.4, 0.5, -1.1, 0.3, -0.1, 0.4]}
    ]})
}

/// The first `n` entries of every vector of `states`.
fn states_for(n: usize) -> Value {
    let mut s = states();
    for state in s["states"].as_array_mut().unwrap() {
        for key in ["q", "qd", "qdd"] {
            let v: Vec<Value> = state[key].as_array().unwrap()[..n].to_vec();
            state[key] = Value::Array(v);
        }
    }
    s
}

#[test]
fn regressor_times_theta_is_evals_rnea() {
    let panda = common::reference("panda.urdf");
    let panda = panda.to_str().unwrap();
    // The Panda's finger coupling is dropped (`eval`'s default); its joint damping is the
    // regressor's viscous friction, `eval --urdf-dynamics`'s.
    for (model, n, extra, mimic) in [
        ("builtin:puma560", 6, vec![], vec![]),
        ("builtin:scara", 3, vec![], vec![]),
        (panda, 9, vec!["--urdf-dynamics"], vec!["--mimic", "independent"]),
    ] {
        let states = states_for(n);
        let path = scratch(&format!("states_{n}.json"));
        std::fs::write(&path, states.to_string()).unwrap();
        let mut args = vec!["regressor", model, "--states", path.to_str().unwrap()];
        args.extend(&mimic);
        let out: Value = serde_json::from_str(&run_ok(&args)).unwrap();
        let eval = common::eval(model, &states, &extra);
        let theta = numbers(&out["nominal"]);
        let beta = numbers(&out["base_nominal"]);
        assert_eq!(out["parameters"].as_array().unwrap().len(), theta.len());
        for (k, result) in out["results"].as_array().unwrap().iter().enumerate() {
            let rnea = numbers(&eval["results"][k]["rnea"]);
            let scale = rnea.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
            for (rows, values) in [(&result["regressor"], &theta), (&result["base_regressor"], &beta)] {
                for (j, row) in rows.as_array().unwrap().iter().enumerate() {
                    let tau: f64 = numbers(row).iter().zip(values.iter()).map(|(y, t)| y * t).sum();
                    assert!((tau - rnea[j]).abs() < 1e-10 * scale, "{model} state {k} joint {j}: {tau} vs {}", rnea[j]);
                }
            }
        }
    }
}

#[test]
fn excite_identify_validate_plot_and_read_back() {
    let (log, other, plot, toml) =
        (scratch("ex.csv"), scratch("ex2.csv"), scratch("fit.png"), scratch("identified.robot.toml"));
    let model = "builtin:puma560";
    let log_s = log.to_str().unwrap();
    run_ok(&["excite", model, "--evaluations", "10", "-o", log_s]);
    run_ok(&["excite", model, "--evaluations", "5", "--period", "7", "-o", other.to_str().unwrap()]);
    // Within the limits, sampled every 10 ms over one period.
    let (header, rows) = csv(&log);
    assert_eq!(header[..3], ["time", "q:q1", "q:q2"]);
    assert_eq!(rows.len(), 1001);
    let limits = [(-2.792526803190927, 2.792526803190927), (-std::f64::consts::FRAC_PI_4, 1.25 * std::f64::consts::PI)];
    for row in &rows {
        for (j, (lo, hi)) in limits.iter().enumerate() {
            assert!(row[1 + j] > *lo && row[1 + j] < *hi, "q{} = {}", j + 1, row[1 + j]);
        }
    }
    let out = run_ok(&[
        "identify",
        model,
        "--log",
        log_s,
        "--validate",
        other.to_str().unwrap(),
        "--json",
        "--plot",
        plot.to_str().unwrap(),
        "--output",
        toml.to_str().unwrap(),
    ]);
    let report: Value = serde_json::from_str(&out).unwrap();
    let parameters = report["parameters"].as_array().unwrap();
    assert_eq!(parameters.len(), 58);
    let scale = parameters.iter().map(|p| p["nominal"].as_f64().unwrap().abs()).fold(0.0, f64::max);
    for p in parameters {
        let (value, nominal) = (p["value"].as_f64().unwrap(), p["nominal"].as_f64().unwrap());
        assert!((value - nominal).abs() < 1e-8 * scale, "{}: {value} vs {nominal}", p["name"]);
        assert!(p["std_dev"].as_f64().unwrap() < 1e-9 * scale);
    }
    let condition = report["condition_number"].as_f64().unwrap();
    assert!(condition > 1.0 && condition < 1e3, "{condition}");
    assert!(report["residual"].as_f64().unwrap() < 1e-12);
    assert!(report["validation_rel_error"].as_f64().unwrap() < 1e-12);
    // The Toolbox's own Puma is not physically consistent (link 1 massless with inertia,
    // link 3 against the triangle inequality), and so neither is what it identifies.
    assert_eq!(report["physically_consistent"], false);
    assert_eq!(report["inconsistencies"].as_array().unwrap().len(), 2);
    assert_eq!(&std::fs::read(&plot).unwrap()[..4], b"\x89PNG");
    // The written model loads and has the same dynamics.
    let toml_s = toml.to_str().unwrap();
    run_ok(&["inspect", toml_s]);
    let s = states_for(6);
    let (a, b) = (common::eval(model, &s, &[]), common::eval(toml_s, &s, &[]));
    for key in ["rnea", "mass_matrix", "gravity", "aba"] {
        for k in 0..2 {
            let error = common::max_rel_error(&b["results"][k][key], &a["results"][k][key]);
            assert!(error < 1e-9, "{key}: {error:e}");
        }
    }
}

#[test]
fn simulate_writes_abas_qdd_and_its_log_identifies_the_robot() {
    let (log, commands, sim) = (scratch("rr.csv"), scratch("rr_targets.csv"), scratch("rr_sim.csv"));
    let model = "builtin:rr_payload";
    let out = lagrange(
        &[
            "excite",
            model,
            "--evaluations",
            "10",
            "-o",
            log.to_str().unwrap(),
            "--commands",
            commands.to_str().unwrap(),
        ],
        None,
    );
    assert!(out.status.success());
    let stderr = text(&out.stderr);
    let initial = stderr.split("--initial ").nth(1).unwrap().trim().to_string();
    run_ok(&[
        "simulate",
        model,
        "--command",
        commands.to_str().unwrap(),
        "--initial",
        &initial,
        "--duration",
        "10",
        "--csv",
        sim.to_str().unwrap(),
    ]);
    // qdd: columns are ABA's q̈ at each row's state and torque.
    let (header, rows) = csv(&sim);
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let picked: Vec<&Vec<f64>> = rows.iter().step_by(997).collect();
    let states: Vec<Value> = picked
        .iter()
        .map(|r| {
            json!({"q": [r[col("q:q1")], r[col("q:q2")]], "qd": [r[col("qd:q1")], r[col("qd:q2")]],
                   "tau": [r[col("tau:q1")], r[col("tau:q2")]]})
        })
        .collect();
    let eval = common::eval(model, &json!({ "states": states }), &[]);
    for (k, r) in picked.iter().enumerate() {
        let aba = numbers(&eval["results"][k]["aba"]);
        for (j, name) in ["qdd:q1", "qdd:q2"].iter().enumerate() {
            assert!(
                (r[col(name)] - aba[j]).abs() < 1e-12 * aba[j].abs().max(1.0),
                "{name}: {} vs {}",
                r[col(name)],
                aba[j]
            );
        }
    }
    let report: Value =
        serde_json::from_str(&run_ok(&["identify", model, "--log", sim.to_str().unwrap(), "--json"])).unwrap();
    for p in report["parameters"].as_array().unwrap() {
        let (value, nominal) = (p["value"].as_f64().unwrap(), p["nominal"].as_f64().unwrap());
        assert!((value - nominal).abs() < 1e-8 * nominal.abs().max(1.0), "{}: {value} vs {nominal}", p["name"]);
    }
    assert_eq!(report["physically_consistent"], true);
    // Without qd: and qdd: columns, q is filtered and differentiated: close, not exact.
    let (header, rows) = csv(&log);
    let keep: Vec<usize> = (0..header.len()).filter(|&c| !header[c].starts_with("qd")).collect();
    let mut stripped = keep.iter().map(|&c| header[c].clone()).collect::<Vec<_>>().join(",") + "\n";
    for r in &rows {
        stripped += &(keep.iter().map(|&c| r[c].to_string()).collect::<Vec<_>>().join(",") + "\n");
    }
    let q_only = scratch("rr_q_only.csv");
    std::fs::write(&q_only, stripped).unwrap();
    let report: Value =
        serde_json::from_str(&run_ok(&["identify", model, "--log", q_only.to_str().unwrap(), "--json"])).unwrap();
    assert_eq!(report["differentiated"], true);
    for p in report["parameters"].as_array().unwrap() {
        let (value, nominal) = (p["value"].as_f64().unwrap(), p["nominal"].as_f64().unwrap());
        assert!((value - nominal).abs() < 2e-2 * nominal.abs().max(1.0), "{}: {value} vs {nominal}", p["name"]);
    }
}

#[test]
fn bad_logs_are_refused_with_file_line_and_what_was_expected() {
    let cases = [
        ("time,q:q1,q:q2,tau:q1\n0,0,0,0\n", ":1: no column `tau:q2`"),
        ("time,q:q1,q:elbow,tau:q1,tau:q2\n0,0,0,0,0\n", ":1: column `q:elbow`: the model has no joint `elbow`"),
        (
            "time,q:q1,q:q2,tau:q1,tau:q2\n0,0,0,0,0\n0.1,0,zero,0,0\n",
            ":3: column `q:q2`: `zero` is not a finite number",
        ),
        ("time,q:q1,q:q2,tau:q1,tau:q2\n0,0,0,0,0\n0.1,0,0,0\n", ":3: 4 cells, expected 5"),
        ("", ":1: empty file"),
    ];
    for (k, (body, expected)) in cases.iter().enumerate() {
        let path = scratch(&format!("bad_{k}.csv"));
        std::fs::write(&path, body).unwrap();
        let out = lagrange(&["identify", "builtin:rr_payload", "--log", path.to_str().unwrap()], None);
        let stderr = text(&out.stderr);
        assert!(!out.status.success() && !stderr.contains("panicked"), "{stderr}");
        assert!(stderr.contains(&format!("{}{expected}", path.display())), "{stderr}");
    }
    // Too few samples for the parameters: an error, not a panic.
    let path = scratch("short.csv");
    std::fs::write(&path, "time,q:q1,q:q2,qd:q1,qd:q2,qdd:q1,qdd:q2,tau:q1,tau:q2\n0,0,0,1,1,0,0,1,1\n").unwrap();
    let out = lagrange(&["identify", "builtin:rr_payload", "--log", path.to_str().unwrap()], None);
    assert!(!out.status.success() && text(&out.stderr).contains("needs more samples"), "{}", text(&out.stderr));
}
