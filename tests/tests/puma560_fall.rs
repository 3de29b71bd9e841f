//! The chapter's `p560.nofriction().fdyn(10, [], qz)`: the Puma 560 falling from qz
//! for 10 s with no torque, Coulomb friction dropped (viscous G²B and armature G²Jm
//! kept), against the Robotics Toolbox 1.5.0 integrating the same model with SciPy's
//! RK45 at rtol = atol = 1e-10 (`tests/data/reference/rtb_puma560.json`).

use std::path::PathBuf;

use lagrange::Actuator;
use lagrange::simulate::{Integrator, SimState, Simulator};
use nalgebra::DVector;
use serde_json::Value;

/// [rad or rad/s] the largest difference from the Toolbox's fall that passes: both
/// integrations carry tolerances of 1e-10 over 10 s of a damped fall, and the
/// difference measured is 3.2e-10 (printed by the test); 5e-10 leaves room for the two
/// error controllers, not for a modelling error.
const FALL_TOLERANCE: f64 = 5e-10;

fn reference() -> Value {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/reference/rtb_puma560.json");
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn vector(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

#[test]
fn puma560_fall_from_qz_matches_the_robotics_toolbox() {
    let reference = reference();
    let run = reference["fall"]["runs"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["rtol"].as_f64() == Some(1e-10))
        .expect("the tight-tolerance run");
    let samples = &run["samples"];
    let times = vector(&samples["t"]);
    let dt = samples["dt"].as_f64().unwrap();
    let robot = lagrange::robots::builtin("puma560").unwrap();
    // The Toolbox's qlim are kinematic ranges that fdyn does not enforce (the arm
    // falls to q2 ≈ −1.6 rad, past qlim's −45°).
    let model = robot.model.map_actuators(Actuator::without_coulomb).with_limits_enforced(false);
    let mut sim = Simulator::new(model, Integrator::DormandPrince { rtol: 1e-11, atol: 1e-12 }, dt).unwrap();
    let qz = robot.poses.iter().find(|(name, _)| *name == "qz").unwrap().1.clone();
    let mut state = SimState::at_rest(qz);
    let mut worst = 0.0_f64;
    let mut previous_energy = sim.mechanical_energy(&state);
    for (s, t) in times.iter().enumerate() {
        if s > 0 {
            sim.step(&mut state).unwrap();
        }
        assert!((state.time - t).abs() < 1e-9, "sample {s}: t = {} vs {t}", state.time);
        let q_rtb = DVector::from_vec(vector(&samples["q"][s]));
        let qd_rtb = DVector::from_vec(vector(&samples["qd"][s]));
        worst = worst.max((&state.q - q_rtb).amax()).max((&state.qd - qd_rtb).amax());
        // Viscous friction only ever takes energy away.
        let e = sim.mechanical_energy(&state);
        assert!(e <= previous_energy + 1e-9, "t = {t}: energy rose");
        previous_energy = e;
    }
    eprintln!("largest difference from the Toolbox over the 10 s fall: {worst:.2e} rad or rad/s");
    assert!(worst < FALL_TOLERANCE, "largest difference {worst:e} rad or rad/s");
    // The arm ends hanging, joint 2 near −1.6 rad as in the chapter's figure.
    assert!((state.q[1] + 1.598).abs() < 1e-2);
}
