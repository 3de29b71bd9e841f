//! Closed loops and coupled joints through the `lagrange` tool as a user runs it:
//! `simulate` keeps the built-in four-bar closed and writes `loop_residual` and
//! projects an open initial state; `eval` adds
//! `constrained_aba`, `constraint_forces` and `loop_residual` beside the tree's
//! quantities.

mod common;

use std::collections::HashMap;
use std::path::PathBuf;

use common::*;
use nalgebra::DVector;
use serde_json::json;

fn scratch_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("lagrange_loops_{}_{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The CSV's header and rows by column.
fn columns(csv: &str) -> HashMap<String, Vec<f64>> {
    let mut lines = csv.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(str::to_string).collect();
    let mut columns: HashMap<String, Vec<f64>> = header.iter().map(|h| (h.clone(), Vec::new())).collect();
    for line in lines {
        for (h, v) in header.iter().zip(line.split(',')) {
            columns.get_mut(h).unwrap().push(v.parse().unwrap());
        }
    }
    columns
}

#[test]
fn the_four_bar_simulates_closed_with_every_integrator() {
    let dir = scratch_dir("simulate");
    for integrator in ["euler", "rk4", "dopri5"] {
        let csv = dir.join(format!("{integrator}.csv"));
        let out = lagrange(
            &[
                "simulate",
                "builtin:four_bar",
                "--duration",
                "2",
                "--integrator",
                integrator,
                "--csv",
                csv.to_str().unwrap(),
            ],
            None,
        );
        assert!(out.status.success(), "{}", text(&out.stderr));
        let text_csv = std::fs::read_to_string(&csv).unwrap();
        assert!(
            text_csv.starts_with("time,q:crank,q:coupler,q:rocker,qd:crank,qd:coupler,qd:rocker,tau:crank,")
                && text_csv.lines().next().unwrap().ends_with(",energy,loop_residual"),
            "{}",
            text_csv.lines().next().unwrap()
        );
        let c = columns(&text_csv);
        let residual = c["loop_residual"].iter().fold(0.0_f64, |m, r| m.max(*r));
        assert!(residual < 1e-9, "{integrator}: loop residual {residual:e} m");
        let crank = &c["q:crank"];
        let swing = crank.iter().fold(0.0_f64, |m, q| m.max((q - crank[0]).abs()));
        assert!(swing > 1.0, "{integrator}: the crank swings under gravity ({swing} rad)");
        if integrator != "euler" {
            let energy = &c["energy"];
            let drift = energy.iter().fold(0.0_f64, |m, e| m.max((e - energy[0]).abs())) / energy[0];
            assert!(drift < 1e-6, "{integrator}: K + P drifts by {drift:e}");
        }
    }
}

#[test]
fn an_open_initial_state_is_projected_onto_the_loop() {
    let out = lagrange(&["simulate", "builtin:four_bar", "--duration", "0.01", "--initial", "q=0.6,0.05,1.2"], None);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(text(&out.stderr).contains("projected onto them"), "{}", text(&out.stderr));
}

#[test]
fn eval_adds_the_constrained_quantities_beside_the_tree_s() {
    let robot = lagrange::robots::four_bar::robot();
    let q = robot.pose("crank_90").unwrap().clone();
    let (qd, tau) = (DVector::from_vec(vec![1.5, -1.0, 0.4]), DVector::from_vec(vec![0.3, 0.0, -0.1]));
    let mut data = lagrange::Data::new(&robot.model);
    let mut qd_closed = qd.clone();
    lagrange::project_velocity(&robot.model, &mut data, &q, &mut qd_closed);
    let states = json!({"states": [{"q": q.as_slice(), "qd": qd_closed.as_slice(), "tau": tau.as_slice()}]});
    let out = eval("builtin:four_bar", &states, &[]);
    assert_eq!(out["loops"], json!(["coupler_rocker"]));
    let result = &out["results"][0];
    let expected = lagrange::constrained_aba(&robot.model, &mut data, &q, &qd_closed, &tau).clone();
    let forces = data.constraints.forces.clone();
    let got = numbers(&result["constrained_aba"]);
    for (g, e) in got.iter().zip(expected.iter()) {
        assert!((g - e).abs() <= 1e-12 * e.abs().max(1.0), "constrained_aba {got:?} vs {expected:?}");
    }
    let got_forces = numbers(&result["constraint_forces"]);
    for (g, e) in got_forces.iter().zip(forces.iter()) {
        assert!((g - e).abs() <= 1e-12 * e.abs().max(1.0), "constraint_forces {got_forces:?} vs {forces:?}");
    }
    assert!(result["loop_residual"].as_f64().unwrap() < 1e-15);
    // The tree's aba stays the open tree's.
    let tree = lagrange::aba(&robot.model, &mut data, &q, &qd_closed, &tau).clone();
    let aba = numbers(&result["aba"]);
    assert!(aba.iter().zip(tree.iter()).all(|(g, e)| (g - e).abs() <= 1e-12 * e.abs().max(1.0)), "{aba:?}");
    // A tree model's output has none of the fields.
    let tree_out = eval("builtin:rr_payload", &json!({"states": [{}]}), &[]);
    assert!(tree_out.get("loops").is_none() && tree_out["results"][0].get("constrained_aba").is_none());
}
