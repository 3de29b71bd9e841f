//! Our dynamics against Pinocchio 4.1.0 (`tests/data/reference/`): UR5, a damped
//! double pendulum with zero-width limits, the Panda (tool frame, fixed joints,
//! prismatic and mimic fingers) and Baxter (a 19-joint two-armed tree); and, with a
//! free-flyer root (`Description::with_floating_base`, Pinocchio's
//! `JointModelFreeFlyer`), the Solo-12 quadruped and the 29-joint Unitree G1 humanoid,
//! where the centroidal momentum and its matrix, `integrate` and `difference` and a
//! zero-gravity state are compared too.
//!
//! Each quantity (RNEA, mass matrix, bias, gravity, ABA, Coriolis matrix, kinetic and
//! potential energy, centre of mass, tool position and Jacobian) is compared relative
//! to its own scale, the largest magnitude of Pinocchio's value in that state
//! (∞-norm), at 1e-9: no floor, so the double pendulum's small terms are held to the
//! same relative precision as the Puma's large ones. A quantity Pinocchio gives as
//! exactly zero (a Coriolis matrix or kinetic energy at q̇ = 0) must be exactly zero.

use std::path::PathBuf;

use lagrange::*;
use lagrange_cad::urdf::UrdfOptions;
use nalgebra::{DMatrix, DVector};
use serde::Deserialize;

const TOL: f64 = 1e-9;

#[derive(Deserialize)]
struct Reference {
    joint_names: Vec<String>,
    gravity: Vec<f64>,
    tool_frame: Option<String>,
    states: Vec<RefState>,
    /// Floating-base references: Pinocchio's free-flyer name, nq, total mass and the
    /// states again in zero gravity.
    root_joint: Option<String>,
    nq: Option<usize>,
    total_mass: Option<f64>,
    #[serde(default)]
    zero_gravity_states: Vec<RefState>,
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
    centroidal_momentum: Option<Vec<f64>>,
    centroidal_map: Option<Vec<Vec<f64>>>,
    integrate: Option<Vec<f64>>,
    difference: Option<Vec<f64>>,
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

/// Index maps between Pinocchio's vectors and ours: `v[k]` (`q[k]`) is our index of
/// Pinocchio's k-th velocity (configuration) coordinate. The free-flyer's block comes
/// first in both; each joint of `joint_names` is found by name.
struct Order {
    v: Vec<usize>,
    q: Vec<usize>,
}

impl Order {
    fn new(model: &Model, reference: &Reference) -> Order {
        let root = usize::from(reference.root_joint.is_some());
        if let Some(name) = &reference.root_joint {
            assert_eq!(model.joints()[0].name, *name, "the free-flyer is our first joint");
        }
        let (mut v, mut q): (Vec<usize>, Vec<usize>) = ((0..6 * root).collect(), (0..7 * root).collect());
        for name in &reference.joint_names {
            let k = model.joint_index(name).expect("same joints");
            v.push(model.idx_v(k));
            q.push(model.idx_q(k));
        }
        assert_eq!(v.len(), model.nv());
        assert_eq!(q.len(), model.nq());
        Order { v, q }
    }

    fn ours(order: &[usize], x: &[f64]) -> DVector<f64> {
        let mut out = DVector::zeros(x.len());
        for (k, &i) in order.iter().enumerate() {
            out[i] = x[k];
        }
        out
    }

    fn theirs(order: &[usize], x: &[f64]) -> Vec<f64> {
        order.iter().map(|&i| x[i]).collect()
    }

    fn matrix(&self, m: &DMatrix<f64>) -> Vec<f64> {
        self.v.iter().flat_map(|&r| self.v.iter().map(move |&c| m[(r, c)])).collect()
    }

    /// A 6 × nv matrix's columns in Pinocchio's order, row-major.
    fn columns(&self, m: &nalgebra::Matrix6xX<f64>) -> Vec<f64> {
        (0..6).flat_map(|r| self.v.iter().map(move |&c| m[(r, c)])).collect()
    }
}

fn check(urdf_file: &str, reference_file: &str) {
    let text = std::fs::read_to_string(data_dir().join(reference_file)).unwrap();
    let reference: Reference = serde_json::from_str(&text).unwrap();
    let description =
        lagrange_cad::load(&data_dir().join(urdf_file), &UrdfOptions::default()).expect("reference URDF imports");
    let description = match reference.root_joint {
        Some(_) => description.with_floating_base().expect("the root floats"),
        None => description,
    };
    let model = description.model();
    assert_eq!(model.nq(), reference.nq.unwrap_or(model.nv()), "nq");
    let mut worst = Worst::default();
    worst.close("gravity", model.gravity().as_slice(), &reference.gravity);
    if let Some(mass) = reference.total_mass {
        worst.close("total mass", &[model.moving_mass()], &[mass]);
    }
    let order = Order::new(model, &reference);
    for (s, state) in reference.states.iter().enumerate() {
        check_state(model, &reference, &order, state, &format!("{reference_file} state {s}"), &mut worst);
    }
    let weightless = model.with_gravity(nalgebra::Vector3::zeros());
    for (s, state) in reference.zero_gravity_states.iter().enumerate() {
        let what = format!("{reference_file} zero-gravity state {s}");
        check_state(&weightless, &reference, &order, state, &what, &mut worst);
    }
    eprintln!("{reference_file}: largest relative difference {:.1e} ({})", worst.relative, worst.what);
}

fn check_state(model: &Model, reference: &Reference, order: &Order, st: &RefState, label: &str, worst: &mut Worst) {
    let mut close = |what: &str, got: &[f64], want: &[f64]| worst.close(&format!("{label} {what}"), got, want);
    let v_ours = |x: &[f64]| Order::ours(&order.v, x);
    let v_theirs = |x: &DVector<f64>| Order::theirs(&order.v, x.as_slice());
    let (q, qd, qdd, tau) = (Order::ours(&order.q, &st.q), v_ours(&st.qd), v_ours(&st.qdd), v_ours(&st.tau));
    let mut data = Data::new(model);
    close("rnea", &v_theirs(rnea(model, &mut data, &q, &qd, &qdd)), &st.rnea);
    close("mass_matrix", &order.matrix(crba(model, &mut data, &q)), &flat(&st.mass_matrix));
    close("bias", &v_theirs(bias(model, &mut data, &q, &qd)), &st.bias);
    close("gravity", &v_theirs(gravity_vector(model, &mut data, &q)), &st.gravity);
    close("aba", &v_theirs(aba(model, &mut data, &q, &qd, &tau)), &st.aba);
    close("coriolis", &order.matrix(coriolis_matrix(model, &mut data, &q, &qd)), &flat(&st.coriolis_matrix));
    close("kinetic_energy", &[kinetic_energy(model, &mut data, &q, &qd)], &[st.kinetic_energy]);
    close("potential_energy", &[potential_energy(model, &mut data, &q)], &[st.potential_energy]);
    if let Some(com) = &st.com {
        close("com", center_of_mass(model, &mut data, &q).as_slice(), com);
    }
    if let Some(h) = &st.centroidal_momentum {
        let ours = centroidal_momentum(model, &mut data, &q, &qd);
        close("centroidal momentum", &[ours.linear.as_slice(), ours.angular.as_slice()].concat(), h);
    }
    if let Some(ag) = &st.centroidal_map {
        centroidal_map(model, &mut data, &q);
        close("centroidal map", &order.columns(&data.centroidal_map), &flat(ag));
    }
    if let (Some(q_next), Some(displacement)) = (&st.integrate, &st.difference) {
        let v = &qd * 0.1;
        let mut ours = DVector::zeros(model.nq());
        configuration::integrate(model, q.as_slice(), v.as_slice(), ours.as_mut_slice());
        close("integrate", &Order::theirs(&order.q, ours.as_slice()), q_next);
        let mut back = DVector::zeros(model.nv());
        configuration::difference(model, q.as_slice(), ours.as_slice(), back.as_mut_slice());
        close("difference", &v_theirs(&back), displacement);
    }
    if let (Some(jac), Some(pos), Some(tool)) = (&st.tool_jacobian, &st.tool_position, &reference.tool_frame) {
        let frame = model.frame_id(tool).expect("tool frame exists");
        forward_kinematics(model, &mut data, &q);
        close("tool position", frame_placement(model, &data, frame).translation.as_slice(), pos);
        frame_jacobian(model, &mut data, &q, frame, Expressed::World);
        let ours: Vec<f64> =
            (0..6).flat_map(|r| order.v.iter().map(move |&c| (r, c))).map(|(r, c)| data.jacobian[(r, c)]).collect();
        close("tool jacobian", &ours, &flat(jac));
    }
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

#[test]
fn floating_solo12_quadruped_matches_pinocchio_free_flyer() {
    check("solo12.urdf", "pinocchio_solo12_floating.json");
}

#[test]
fn floating_g1_humanoid_with_29_joints_matches_pinocchio_free_flyer() {
    check("g1_29dof_rev_1_0.urdf", "pinocchio_g1_29dof_floating.json");
}
