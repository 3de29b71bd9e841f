//! Our dynamics against Pinocchio 4.1.0 (`tests/data/reference/`): UR5, a damped
//! double pendulum with zero-width limits, the Panda (tool frame, fixed joints,
//! prismatic and mimic fingers) and Baxter (a 19-joint two-armed tree).
//!
//! Each quantity (RNEA, mass matrix, bias, gravity, ABA, Coriolis matrix, kinetic and
//! potential energy, centre of mass, tool position and Jacobian) is compared relative
//! to its own scale, the largest magnitude of Pinocchio's value in that state
//! (∞-norm), at 1e-9: no floor, so the double pendulum's small terms are held to the
//! same relative precision as the Puma's large ones. A quantity Pinocchio gives as
//! exactly zero (a Coriolis matrix or kinetic energy at q̇ = 0) must be exactly zero.

use std::path::PathBuf;

use lagrange::*;
use lagrange_cad::urdf::{self, UrdfOptions};
use nalgebra::{DMatrix, DVector};
use serde::Deserialize;

const TOL: f64 = 1e-9;

#[derive(Deserialize)]
struct Reference {
    joint_names: Vec<String>,
    gravity: Vec<f64>,
    tool_frame: Option<String>,
    states: Vec<RefState>,
}

#[derive(Deserialize)]
struct RefState {
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
    tau: Vec<f64>,
    rnea: Vec<f64>,
    mass_matrix: Vec<Vec<f64>>,
    bias: Vec<f64>,
    gravity: Vec<f64>,
    aba: Vec<f64>,
    coriolis_matrix: Vec<Vec<f64>>,
    kinetic_energy: f64,
    potential_energy: f64,
    com: Option<Vec<f64>>,
    tool_jacobian: Option<Vec<Vec<f64>>>,
    tool_position: Option<Vec<f64>>,
}

fn data_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/reference")
}

/// The largest relative difference seen, and where.
#[derive(Default)]
struct Worst {
    relative: f64,
    what: String,
}

impl Worst {
    /// `got` equals `want` within [`TOL`] × the largest |want| (exactly, when `want` is
    /// all zero); remembers the largest relative difference.
    fn close(&mut self, what: &str, got: &[f64], want: &[f64]) {
        assert_eq!(got.len(), want.len(), "{what}: length");
        let scale = want.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        let err = got.iter().zip(want).fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
        assert!(err <= TOL * scale, "{what}: error {err:.3e} > {TOL:e} × {scale:.3e}\n got  {got:?}\n want {want:?}");
        let relative = if err == 0.0 { 0.0 } else { err / scale };
        if relative > self.relative {
            *self = Worst { relative, what: what.to_string() };
        }
    }
}

fn flat(rows: &[Vec<f64>]) -> Vec<f64> {
    rows.iter().flatten().copied().collect()
}

fn check(urdf_file: &str, reference_file: &str) {
    let robot = urdf::load(&data_dir().join(urdf_file), &UrdfOptions::default()).expect("reference URDF imports");
    let model = &robot.model;
    let text = std::fs::read_to_string(data_dir().join(reference_file)).unwrap();
    let reference: Reference = serde_json::from_str(&text).unwrap();
    Worst::default().close("gravity", model.gravity().as_slice(), &reference.gravity);
    // order[k]: our index of Pinocchio's k-th joint.
    let order: Vec<usize> = reference.joint_names.iter().map(|n| model.joint_index(n).expect("same joints")).collect();
    assert_eq!(order.len(), model.nv());
    let to_ours = |v: &[f64]| {
        let mut out = DVector::zeros(v.len());
        for (k, &i) in order.iter().enumerate() {
            out[i] = v[k];
        }
        out
    };
    let to_ref = |v: &DVector<f64>| order.iter().map(|&i| v[i]).collect::<Vec<f64>>();
    let to_ref_matrix =
        |m: &DMatrix<f64>| order.iter().flat_map(|&r| order.iter().map(move |&c| m[(r, c)])).collect::<Vec<f64>>();
    let mut worst = Worst::default();
    let mut close = |what: &str, got: &[f64], want: &[f64]| worst.close(what, got, want);
    let mut data = Data::new(model);
    for (s, st) in reference.states.iter().enumerate() {
        let (q, qd, qdd, tau) = (to_ours(&st.q), to_ours(&st.qd), to_ours(&st.qdd), to_ours(&st.tau));
        let what = |name: &str| format!("{reference_file} state {s} {name}");
        close(&what("rnea"), &to_ref(rnea(model, &mut data, &q, &qd, &qdd)), &st.rnea);
        close(&what("mass_matrix"), &to_ref_matrix(crba(model, &mut data, &q)), &flat(&st.mass_matrix));
        close(&what("bias"), &to_ref(bias(model, &mut data, &q, &qd)), &st.bias);
        close(&what("gravity"), &to_ref(gravity_vector(model, &mut data, &q)), &st.gravity);
        close(&what("aba"), &to_ref(aba(model, &mut data, &q, &qd, &tau)), &st.aba);
        close(
            &what("coriolis"),
            &to_ref_matrix(coriolis_matrix(model, &mut data, &q, &qd)),
            &flat(&st.coriolis_matrix),
        );
        close(&what("kinetic_energy"), &[kinetic_energy(model, &mut data, &q, &qd)], &[st.kinetic_energy]);
        close(&what("potential_energy"), &[potential_energy(model, &mut data, &q)], &[st.potential_energy]);
        if let Some(com) = &st.com {
            close(&what("com"), center_of_mass(model, &mut data, &q).as_slice(), com);
        }
        if let (Some(jac), Some(pos), Some(tool)) = (&st.tool_jacobian, &st.tool_position, &reference.tool_frame) {
            let frame = model.frame_id(tool).expect("tool frame exists");
            forward_kinematics(model, &mut data, &q);
            close(&what("tool position"), frame_placement(model, &data, frame).translation.as_slice(), pos);
            frame_jacobian(model, &mut data, &q, frame, Expressed::World);
            let ours: Vec<f64> =
                (0..6).flat_map(|r| order.iter().map(move |&c| (r, c))).map(|(r, c)| data.jacobian[(r, c)]).collect();
            close(&what("tool jacobian"), &ours, &flat(jac));
        }
    }
    eprintln!("{reference_file}: largest relative difference {:.1e} ({})", worst.relative, worst.what);
}

#[test]
fn ur5_matches_pinocchio() {
    check("ur5_robot.urdf", "pinocchio_ur5.json");
}

#[test]
fn ur5_tool_frame_jacobian_and_com_match_pinocchio() {
    check("ur5_robot.urdf", "pinocchio_ur5_tool.json");
}

#[test]
fn damped_double_pendulum_with_zero_width_limits_matches_pinocchio() {
    check("double_pendulum.urdf", "pinocchio_double_pendulum.json");
}

#[test]
fn panda_with_hand_and_mimic_fingers_matches_pinocchio() {
    check("panda.urdf", "pinocchio_panda.json");
}

#[test]
fn baxter_two_armed_tree_matches_pinocchio() {
    check("baxter.urdf", "pinocchio_baxter.json");
}
