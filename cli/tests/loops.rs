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

/// G: the 9 × 8 map from the Panda's reduced velocities to its full ones, built from
/// the joint names alone (`panda_finger_joint2` mimics `panda_finger_joint1`, multiplier
/// 1, offset 0, in the URDF).
fn panda_coupling_map(full: &[String], reduced: &[String]) -> nalgebra::DMatrix<f64> {
    let mut g = nalgebra::DMatrix::zeros(full.len(), reduced.len());
    for (i, name) in full.iter().enumerate() {
        let leader = if name == "panda_finger_joint2" { "panda_finger_joint1" } else { name.as_str() };
        g[(i, reduced.iter().position(|r| r == leader).unwrap())] = 1.0;
    }
    g
}

fn names(v: &serde_json::Value) -> Vec<String> {
    v.as_array().unwrap().iter().map(|n| n.as_str().unwrap().to_string()).collect()
}

fn matrix(v: &serde_json::Value) -> nalgebra::DMatrix<f64> {
    let rows = v.as_array().unwrap();
    let n = numbers(v);
    nalgebra::DMatrix::from_row_slice(rows.len(), n.len() / rows.len(), &n)
}

/// Relative agreement to 1e-12 of the largest entry.
fn assert_close(what: &str, got: &nalgebra::DMatrix<f64>, expected: &nalgebra::DMatrix<f64>) {
    assert_eq!(got.shape(), expected.shape(), "{what}");
    let error = (got - expected).amax() / expected.amax().max(1.0);
    assert!(error < 1e-12, "{what}: relative error {error:e}\n{got}\n{expected}");
}

#[test]
fn eval_with_coupled_mimic_is_the_reduced_model_built_by_hand() {
    let panda = "assets/cad_samples/urdf_panda_pybullet_placeholder_inertia/urdf/panda.urdf";
    // Reduced states (8 coordinates): the fingers open 1 and 3 cm, moving.
    let reduced_states = [
        (
            [0.3, -0.7, 0.2, -2.1, 0.4, 1.6, -0.5, 0.01],
            [0.5, -0.3, 0.8, 0.2, -0.6, 0.4, 1.1, 0.02],
            [1.0, 0.5, -0.7, 0.3, 0.9, -1.2, 0.4, 0.1],
            [2.0, -5.0, 1.5, 3.0, -0.4, 0.8, 0.2, 4.0],
        ),
        (
            [-1.1, 0.4, -0.6, -1.0, -0.9, 2.4, 1.3, 0.03],
            [-0.2, 0.7, -0.4, 0.9, 0.3, -0.8, 0.5, -0.05],
            [0.0, -0.4, 0.6, 1.5, -0.3, 0.2, -1.0, -0.2],
            [-3.0, 12.0, -2.0, 7.0, 0.5, -0.3, 0.1, -2.0],
        ),
    ];
    let states = json!({"states": reduced_states.iter().map(|(q, qd, qdd, tau)| json!({"q": q, "qd": qd, "qdd": qdd, "tau": tau})).collect::<Vec<_>>()});
    let coupled = eval(panda, &states, &["--mimic", "coupled"]);
    let reduced_names = names(&coupled["joint_names"]);
    assert_eq!(coupled["dof"], json!(8));
    assert_eq!(coupled["followers"], json!(["panda_finger_joint2"]));
    assert!(!reduced_names.iter().any(|n| n == "panda_finger_joint2"), "{reduced_names:?}");

    // The independent model (the default, Pinocchio's) at the expanded states q = G q_r
    // (offset 0), q̇ = G q̇_r, q̈ = G q̈_r; τ = G τ_r would load the follower, so the
    // independent rnea is asked at q̈ = G q̈_r and folded with Gᵀ.
    let independent_names = names(&eval(panda, &json!({"states": [{}]}), &[])["joint_names"]);
    assert_eq!(independent_names.len(), 9);
    let g = panda_coupling_map(&independent_names, &reduced_names);
    let vector = |v: &[f64; 8]| nalgebra::DMatrix::from_column_slice(8, 1, v);
    let expand = |v: &[f64; 8]| (&g * vector(v)).as_slice().to_vec();
    let full_states = json!({"states": reduced_states.iter().flat_map(|(q, qd, qdd, _)| [
        json!({"q": expand(q), "qd": expand(qd), "qdd": expand(qdd)}),
        json!({"q": expand(q), "qd": expand(qd)}),
    ]).collect::<Vec<_>>()});
    let full = eval(panda, &full_states, &[]);
    assert!(full.get("followers").is_none());
    for (k, (_, _, _, tau)) in reduced_states.iter().enumerate() {
        let (at_qdd, at_rest) = (&full["results"][2 * k], &full["results"][2 * k + 1]);
        let result = &coupled["results"][k];
        let column = |v: &serde_json::Value| nalgebra::DMatrix::from_column_slice(numbers(v).len(), 1, &numbers(v));
        let d = matrix(&at_qdd["mass_matrix"]);
        let reduced_mass = g.transpose() * &d * &g;
        assert_close("mass_matrix = Gᵀ D G", &matrix(&result["mass_matrix"]), &reduced_mass);
        assert_close(
            "coriolis_matrix = Gᵀ C G",
            &matrix(&result["coriolis_matrix"]),
            &(g.transpose() * matrix(&at_qdd["coriolis_matrix"]) * &g),
        );
        assert_close("bias = Gᵀ b", &column(&result["bias"]), &(g.transpose() * column(&at_qdd["bias"])));
        assert_close("gravity = Gᵀ φ", &column(&result["gravity"]), &(g.transpose() * column(&at_qdd["gravity"])));
        assert_close("rnea = Gᵀ rnea(G q̈_r)", &column(&result["rnea"]), &(g.transpose() * column(&at_qdd["rnea"])));
        // aba: Gᵀ D G q̈_r = τ_r − Gᵀ (b + friction), the latter the rnea at q̈ = 0.
        let rhs = vector(tau) - g.transpose() * column(&at_rest["rnea"]);
        let aba = reduced_mass.clone().cholesky().unwrap().solve(&rhs);
        assert_close("aba", &column(&result["aba"]), &aba);
        // The follower's force: what its joint must supply for q̈ = G q̈_r with no
        // command of its own, (D G q̈_r + b + friction)_f.
        let follower = independent_names.iter().position(|n| n == "panda_finger_joint2").unwrap();
        let needed = &d * &g * &aba + column(&at_rest["rnea"]);
        let force = numbers(&result["follower_forces"]);
        assert_eq!(force.len(), 1);
        let error = (force[0] - needed[follower]).abs() / needed[follower].abs().max(1.0);
        assert!(error < 1e-12, "follower force {} vs {} N", force[0], needed[follower]);
        assert_eq!(result["kinetic_energy"], at_qdd["kinetic_energy"]);
    }
}

#[test]
fn eval_with_independent_mimic_is_the_default_pinocchio_contract() {
    let panda = "assets/cad_samples/urdf_panda_pybullet_placeholder_inertia/urdf/panda.urdf";
    let states = json!({"states": [{"q": [0.3, -0.7, 0.2, -2.1, 0.4, 1.6, -0.5, 0.01, 0.02]}]});
    let default = eval(panda, &states, &[]);
    let independent = eval(panda, &states, &["--mimic", "independent"]);
    assert_eq!(default, independent);
    assert_eq!(default["dof"], json!(9));
    assert!(default.get("followers").is_none() && default["results"][0].get("follower_forces").is_none());
}
