//! Zero heap allocations per call and per step. A counting global allocator (per
//! thread, `lagrange_test_support::allocations`) sees none
//!
//! - while each public function that works on a [`Data`] (or on preallocated buffers)
//!   runs, after `Data::new`, on a fixed-base tree, a floating tree with spherical
//!   joints, the four-bar loop, a coupled gripper and the Puma 560: the first call and
//!   a repeated one ([`public_functions_do_not_allocate`]);
//! - while a [`Simulator`] steps, after `Simulator::new` and one warm-up step, with
//!   every integrator, in every configuration of [`SCENARIOS`]: friction (viscous,
//!   Coulomb, Stribeck; sticking and slipping), joint stops that are hit, DC motors
//!   (each command, stiff and not), external wrenches, contact (static, self-contact,
//!   free bodies, stops and sticking in the solve), loops (one that cannot close too)
//!   and couplings ([`simulator_steps_do_not_allocate`]).
//!
//! [`every_public_data_function_is_checked`] reads `core/src` and fails when a public
//! function taking a `Data` or a `SimState` is neither checked here nor exempted by
//! name ([`EXEMPT`], with the reason it allocates by design).

mod common;
mod sim_common;

use std::cell::RefCell;
use std::collections::BTreeSet;

use common::{plus, random_configuration, random_floating_tree, random_inertia, random_tree, random_vector, rng};
use lagrange::actuator::{Coulomb, DcMotor, Stribeck};
use lagrange::contact::{Contact, ContactDetector, ExternalBody, Touches};
use lagrange::identification::{StandardParameters, regressor};
use lagrange::simulate::{Command, Controller, Gains, Integrator, SimError, SimState, Simulator, Workspace};
use lagrange::*;
use lagrange_test_support::allocations::{Counting, allocations_in};
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use sim_common::planar_chain;

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Public functions taking a `Data` or a `SimState` that allocate by design, with why.
const EXEMPT: [(&str, &str); 3] = [
    (
        "inverse_kinematics",
        "returns an owned IkSolution (its q is a DVector) and builds the per-call solver state (bounds, the closest configuration)",
    ),
    ("inverse_kinematics_all", "returns a Vec of owned IkSolutions"),
    (
        "condition_number",
        "identification design: stacks the base regressor over the samples into a new matrix and takes its SVD",
    ),
];

/// The [`Simulator`] methods taking a `SimState`, all run by [`simulator_steps_do_not_allocate`].
const SIMULATOR_METHODS: [&str; 8] = [
    "Simulator::step",
    "Simulator::step_with",
    "Simulator::step_with_contacts",
    "Simulator::evaluate",
    "Simulator::mechanical_energy",
    "Simulator::magnetic_energy",
    "Simulator::project_state",
    "Simulator::constraint_residual",
];

/// Allocations that are known defects outside this test's reach: `(check, where and
/// why)`. Each is asserted to allocate (so that a fix shows up here) and named on
/// stderr as an expected failure. Empty: nothing checked allocates.
const KNOWN_DEFECTS: [(&str, &str); 0] = [];

// ---------------------------------------------------------------------------------
// Every public function on a `Data`.
// ---------------------------------------------------------------------------------

/// A model with a state to run the algorithms at, and the buffers the functions that
/// write outside `Data` need.
struct Case {
    name: &'static str,
    model: Model,
    q: DVector<f64>,
    qd: DVector<f64>,
    qdd: DVector<f64>,
    /// Off the constraint manifold (equal to `q` without constraints).
    q_open: DVector<f64>,
    f_ext: Vec<Force>,
    /// Every other one-degree-of-freedom coordinate, for `aba_locked`.
    locked: Vec<bool>,
    frame: usize,
    body: usize,
    parameters: StandardParameters,
    /// Built outside the checks: the constructor reads the Puma's DH table (a `Vec`).
    puma: kinematics::PumaGeometry,
    y: RefCell<DMatrix<f64>>,
    q_work: RefCell<DVector<f64>>,
    v_work: RefCell<DVector<f64>>,
}

impl Case {
    fn new(name: &'static str, model: Model, q: DVector<f64>, seed: u64) -> Case {
        let mut r = rng(seed);
        let (nv, nq) = (model.nv(), model.nq());
        let (qd, qdd) = (random_vector(&mut r, nv, 1.5), random_vector(&mut r, nv, 1.5));
        let q_open =
            if model.has_constraints() { plus(&model, &q, &DVector::from_element(nv, 0.02)) } else { q.clone() };
        let f_ext = (0..model.n_bodies())
            .map(|i| Force::new(Vector3::new(0.3, -0.2, 1.0) * i as f64, Vector3::new(0.1, 0.2, -0.1)))
            .collect();
        let locked = (0..nv).map(|k| k % 2 == 0 && model.dof_joint(k).kind.is_scalar()).collect();
        let parameters = StandardParameters::new(&model, model.is_scalar());
        let y = RefCell::new(DMatrix::zeros(nv, parameters.len()));
        let (frame, body) = (model.frames().len() - 1, model.n_bodies() - 1);
        Case {
            name,
            q,
            qd,
            qdd,
            q_open,
            f_ext,
            locked,
            frame,
            body,
            parameters,
            puma: kinematics::PumaGeometry::puma560(),
            y,
            q_work: RefCell::new(DVector::zeros(nq)),
            v_work: RefCell::new(DVector::zeros(nv)),
            model,
        }
    }
}

fn cases() -> Vec<Case> {
    let mut r = rng(3);
    let tree = random_tree(7, 12);
    let q_tree = random_vector(&mut r, tree.nv(), 2.0);
    let floating = random_floating_tree(5, 8);
    assert!(floating.joints().iter().any(|j| j.kind == JointKind::Spherical));
    let q_floating = random_configuration(&mut r, &floating, 1.0);
    let four_bar = robots::four_bar::robot();
    let gripper = gripper();
    let puma = robots::puma560::robot();
    vec![
        Case::new("random tree", tree, q_tree, 11),
        Case::new("floating tree with spherical joints", floating, q_floating, 12),
        Case::new("four-bar loop", four_bar.model.clone(), four_bar.default_pose().clone(), 13),
        Case::new("coupled gripper", gripper, DVector::from_vec(vec![0.4, 0.02, -0.01]), 14),
        Case::new("puma560", puma.model.clone(), puma.pose("qn").unwrap().clone(), 15),
    ]
}

type Check<'a> = (&'static str, Box<dyn Fn(&mut Data) + 'a>);

/// Every public function of the crate that works on a `Data`, by its name; and, after
/// them, those that work on preallocated buffers (`module::name`).
fn algorithm_checks(c: &Case) -> Vec<Check<'_>> {
    let (m, q, qd, qdd) = (&c.model, &c.q, &c.qd, &c.qdd);
    let (frame, body) = (c.frame, c.body);
    let point = Vector3::new(0.1, -0.2, 0.3);
    vec![
        ("forward_kinematics", Box::new(move |d| forward_kinematics(m, d, q))),
        ("forward_kinematics_motion", Box::new(move |d| forward_kinematics_motion(m, d, q, qd, Some(qdd)))),
        ("update_frame_placements", Box::new(move |d| update_frame_placements(m, d))),
        (
            "frame_placement",
            Box::new(move |d| {
                std::hint::black_box(frame_placement(m, d, frame));
            }),
        ),
        (
            "frame_velocity",
            Box::new(move |d| {
                std::hint::black_box(frame_velocity(m, d, frame, Expressed::Local));
                std::hint::black_box(frame_velocity(m, d, frame, Expressed::World));
            }),
        ),
        (
            "frame_classical_acceleration",
            Box::new(move |d| {
                std::hint::black_box(frame_classical_acceleration(m, d, frame, Expressed::Local));
                std::hint::black_box(frame_classical_acceleration(m, d, frame, Expressed::World));
            }),
        ),
        (
            "frame_jacobian_derivative_times_velocity",
            Box::new(move |d| {
                frame_jacobian_derivative_times_velocity(m, d, q, qd, frame, Expressed::World);
                frame_jacobian_derivative_times_velocity(m, d, q, qd, frame, Expressed::Local);
            }),
        ),
        (
            "frame_jacobian",
            Box::new(move |d| {
                frame_jacobian(m, d, q, frame, Expressed::Local);
                frame_jacobian(m, d, q, frame, Expressed::World);
            }),
        ),
        (
            "point_jacobian",
            Box::new(move |d| {
                forward_kinematics(m, d, q);
                point_jacobian(m, d, body, &point);
            }),
        ),
        ("body_com_jacobian", Box::new(move |d| body_com_jacobian(m, d, q, body))),
        (
            "center_of_mass",
            Box::new(move |d| {
                std::hint::black_box(center_of_mass(m, d, q));
            }),
        ),
        ("center_of_mass_jacobian", Box::new(move |d| center_of_mass_jacobian(m, d, q))),
        (
            "frame_jacobian_time_variation",
            Box::new(move |d| {
                frame_jacobian_time_variation(m, d, q, qd, frame);
            }),
        ),
        (
            "rnea",
            Box::new(move |d| {
                rnea(m, d, q, qd, qdd);
            }),
        ),
        (
            "rnea_with_external",
            Box::new(move |d| {
                rnea_with_external(m, d, q, qd, qdd, &c.f_ext);
            }),
        ),
        (
            "gravity_vector",
            Box::new(move |d| {
                gravity_vector(m, d, q);
            }),
        ),
        (
            "bias",
            Box::new(move |d| {
                bias(m, d, q, qd);
            }),
        ),
        (
            "crba",
            Box::new(move |d| {
                crba(m, d, q);
            }),
        ),
        (
            "aba",
            Box::new(move |d| {
                aba(m, d, q, qd, qdd);
            }),
        ),
        (
            "aba_with_external",
            Box::new(move |d| {
                aba_with_external(m, d, q, qd, qdd, &c.f_ext);
            }),
        ),
        (
            "aba_locked",
            Box::new(move |d| {
                aba_locked(m, d, q, qd, qdd, Some(&c.f_ext), &c.locked);
            }),
        ),
        (
            "christoffel_symbols",
            Box::new(move |d| {
                // Defined for joints with one degree of freedom each (it panics otherwise).
                if m.is_scalar() {
                    christoffel_symbols(m, d, q);
                }
            }),
        ),
        (
            "coriolis_matrix",
            Box::new(move |d| {
                coriolis_matrix(m, d, q, qd);
            }),
        ),
        (
            "kinetic_energy",
            Box::new(move |d| {
                std::hint::black_box(kinetic_energy(m, d, q, qd));
            }),
        ),
        (
            "potential_energy",
            Box::new(move |d| {
                std::hint::black_box(potential_energy(m, d, q));
            }),
        ),
        (
            "centroidal_momentum",
            Box::new(move |d| {
                std::hint::black_box(centroidal_momentum(m, d, q, qd));
            }),
        ),
        ("centroidal_map", Box::new(move |d| centroidal_map(m, d, q))),
        (
            "operational_space",
            Box::new(move |d| {
                // Position, orientation and full tasks: redundant, square or refused
                // (too many rows, singular); each outcome allocates nothing.
                for task in [Task::position(frame), Task::orientation(frame), Task::full(frame)] {
                    let _ = std::hint::black_box(operational_space(m, d, q, qd, &task).is_ok());
                }
            }),
        ),
        (
            "constrained_aba",
            Box::new(move |d| {
                constrained_aba(m, d, q, qd, qdd);
            }),
        ),
        (
            "constraint_residual",
            Box::new(move |d| {
                constraint_residual(m, d, &c.q_open);
            }),
        ),
        (
            "constraint_jacobian",
            Box::new(move |d| {
                constraint_jacobian(m, d, q);
            }),
        ),
        (
            "constraint_drift",
            Box::new(move |d| {
                constraint_drift(m, d, q, qd);
            }),
        ),
        (
            "constraint_rank",
            Box::new(move |d| {
                std::hint::black_box(constraint_rank(m, d, q));
            }),
        ),
        (
            "loop_frames",
            Box::new(move |d| {
                forward_kinematics(m, d, q);
                for l in m.loops() {
                    std::hint::black_box(constraint::loop_frames(d, l));
                }
            }),
        ),
        (
            "project_configuration",
            Box::new(move |d| {
                let mut q_work = c.q_work.borrow_mut();
                q_work.copy_from(&c.q_open);
                project_configuration(m, d, &mut q_work).unwrap();
            }),
        ),
        (
            "project_velocity",
            Box::new(move |d| {
                let mut v = c.v_work.borrow_mut();
                v.copy_from(qd);
                project_velocity(m, d, q, &mut v);
            }),
        ),
        ("regressor", Box::new(move |d| regressor(m, d, &c.parameters, q, qd, qdd, &mut c.y.borrow_mut()))),
        (
            "Data::christoffel",
            Box::new(move |d| {
                if m.is_scalar() {
                    christoffel_symbols(m, d, q);
                    let n = m.nv();
                    std::hint::black_box(d.christoffel(0, n - 1, n / 2));
                }
            }),
        ),
        // Functions on preallocated buffers (no `Data`).
        (
            "configuration::{integrate, difference, dexp_inverse, transport_velocity, normalize}",
            Box::new(move |_| {
                let (mut out_q, mut out_v) = (c.q_work.borrow_mut(), c.v_work.borrow_mut());
                configuration::integrate(m, q.as_slice(), qd.as_slice(), out_q.as_mut_slice());
                configuration::normalize(m, out_q.as_mut_slice());
                configuration::difference(m, q.as_slice(), out_q.as_slice(), out_v.as_mut_slice());
                configuration::dexp_inverse(m, qd.as_slice(), qdd.as_slice(), out_v.as_mut_slice());
                out_v.copy_from(qdd);
                configuration::transport_velocity(m, qd.as_slice(), out_v.as_mut_slice());
            }),
        ),
        (
            "kinematics::{pose_error, interpolate_pose, pose_velocity, rotation_log, within_limits}",
            Box::new(move |d| {
                forward_kinematics(m, d, q);
                let (a, b) = (d.x_world_body[1], d.x_world_body[body]);
                std::hint::black_box(kinematics::pose_error(&a, &b));
                std::hint::black_box(kinematics::interpolate_pose(&a, &b, 0.3));
                std::hint::black_box(kinematics::pose_velocity(&a, &b, 0.7));
                std::hint::black_box(kinematics::rotation_log(&b.rotation));
                if m.is_scalar() {
                    std::hint::black_box(kinematics::within_limits(m, q, 0.0));
                }
            }),
        ),
        (
            "kinematics::{puma_ikine, puma_ikine_all, Trapezoidal::at, Quintic::at}",
            Box::new(move |d| {
                forward_kinematics(m, d, q);
                let geometry = &c.puma;
                let target = d.x_world_body[body];
                let _ = std::hint::black_box(kinematics::puma_ikine_all(geometry, &target));
                let first = kinematics::PumaConfiguration::all()[0];
                let _ = std::hint::black_box(kinematics::puma_ikine(geometry, &target, first));
                std::hint::black_box(kinematics::Trapezoidal::new(0.0, 1.0, 2.0).at(0.3));
                std::hint::black_box(kinematics::Quintic::new(0.0, 1.0, 0.5, 0.0, 2.0).at(1.3));
            }),
        ),
    ]
}

/// Whether a count is as expected for `check`: zero, or (a known defect) non-zero.
fn judge(check: &str, count: usize, failures: &mut Vec<String>) {
    match KNOWN_DEFECTS.iter().find(|(name, _)| check.starts_with(name)) {
        Some((_, why)) => {
            lagrange_test_support::expected_failure(&format!("{check} allocates ({count} times): {why}"));
            if count == 0 {
                failures.push(format!("{check} no longer allocates: remove it from KNOWN_DEFECTS"));
            }
        }
        None if count > 0 => failures.push(format!("{check} allocated {count} times")),
        None => {}
    }
}

#[test]
fn public_functions_do_not_allocate() {
    let mut failures = Vec::new();
    let mut calls = 0;
    for case in cases() {
        let mut data = Data::new(&case.model);
        let checks = algorithm_checks(&case);
        for (name, run) in &checks {
            // The first call after `Data::new`, then a repeated one.
            for call in ["first", "repeated"] {
                let count = allocations_in(|| run(&mut data));
                judge(&format!("{name} ({}, {call} call)", case.name), count, &mut failures);
                calls += 1;
            }
        }
    }
    // The counter itself works: a Vec allocates.
    assert!(allocations_in(|| drop(std::hint::black_box(vec![1u8; 16]))) > 0);
    assert!(failures.is_empty(), "{} of {calls} calls allocated:\n  {}", failures.len(), failures.join("\n  "));
}

// ---------------------------------------------------------------------------------
// The list is complete.
// ---------------------------------------------------------------------------------

/// Every `pub fn` below `core/src` with a `&Data`, `&mut Data`, `&SimState` or
/// `&mut SimState` parameter, as `name` (free functions) or `Type::name` (methods), outside the
/// `#[cfg(test)]` modules.
fn public_data_functions() -> BTreeSet<String> {
    let mut found = BTreeSet::new();
    let mut paths = vec![std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("src")];
    while let Some(path) = paths.pop() {
        if path.is_dir() {
            paths.extend(std::fs::read_dir(&path).unwrap().map(|e| e.unwrap().path()));
            continue;
        }
        if path.extension().is_none_or(|e| e != "rs") {
            continue;
        }
        let source = std::fs::read_to_string(&path).unwrap();
        let text = source.split("\n#[cfg(test)]").next().unwrap();
        for (at, _) in text.match_indices("pub fn ") {
            let rest = &text[at + "pub fn ".len()..];
            let name: String = rest.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
            let signature = without_lifetimes(&rest[..rest.find(['{', ';']).unwrap_or(rest.len())]);
            // The parameters only (a return type may name a Data without taking one).
            let signature = signature.split("->").next().unwrap_or("");
            let takes = ["&mut Data", "&Data", "&mut SimState", "&SimState"].iter().any(|t| {
                signature
                    .match_indices(t)
                    .any(|(i, _)| !signature[i + t.len()..].starts_with(|c: char| c.is_alphanumeric() || c == '_'))
            });
            if !takes {
                continue;
            }
            let indented = !text[..at].ends_with('\n');
            match text[..at].rfind("\nimpl").filter(|_| indented) {
                Some(i) => found.insert(format!("{}::{name}", impl_type(&text[i + "\nimpl".len()..]))),
                None => found.insert(name),
            };
        }
    }
    found
}

/// `s` without lifetimes (`&'a mut Data` → `&mut Data`), whitespace collapsed.
fn without_lifetimes(s: &str) -> String {
    let mut out = String::new();
    let mut chars = s.chars().peekable();
    while let Some(c) = chars.next() {
        if c == '\'' {
            while chars.next_if(|c| c.is_alphanumeric() || *c == '_').is_some() {}
            chars.next_if_eq(&' ');
        } else {
            out.push(c);
        }
    }
    out.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// The type of an `impl` header (`<'a> Trait for Type<'a> {` → `Type`).
fn impl_type(header: &str) -> String {
    let header = header.lines().next().unwrap_or("");
    let mut header = header.trim_start();
    if header.starts_with('<') {
        let mut depth = 0;
        let end = header
            .char_indices()
            .find(|&(_, c)| {
                depth += match c {
                    '<' => 1,
                    '>' => -1,
                    _ => 0,
                };
                depth == 0
            })
            .map_or(0, |(i, _)| i + 1);
        header = &header[end..];
    }
    let header = header.rsplit(" for ").next().unwrap_or(header).trim_start();
    header.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect()
}

#[test]
fn every_public_data_function_is_checked() {
    let found = public_data_functions();
    let case = Case::new("gripper", gripper(), DVector::from_vec(vec![0.4, 0.02, -0.01]), 1);
    let mut listed: BTreeSet<String> = algorithm_checks(&case).iter().map(|(name, _)| name.to_string()).collect();
    listed.extend(SIMULATOR_METHODS.iter().map(|s| s.to_string()));
    listed.extend(EXEMPT.iter().map(|(name, _)| name.to_string()));
    let missing: Vec<_> = found.difference(&listed).collect();
    assert!(
        missing.is_empty(),
        "public functions taking a Data or a SimState that this test neither checks nor exempts: {missing:?} \
         (add a check to `algorithm_checks` or a step scenario, or an entry with the reason to EXEMPT)"
    );
    // What is listed by a function's name exists (a renamed function is not left behind).
    let named: Vec<_> = listed.iter().filter(|n| !n.contains([':', ' '])).filter(|n| !found.contains(*n)).collect();
    assert!(named.is_empty(), "listed but not found in core/src: {named:?}");
    assert!(found.len() >= 40, "the scan found only {} functions: {found:?}", found.len());
    eprintln!("{} public functions take a Data or a SimState ({} exempt): {found:?}", found.len(), EXEMPT.len());
}

// ---------------------------------------------------------------------------------
// Simulation steps.
// ---------------------------------------------------------------------------------

/// What a scenario's measured steps saw, to check that they did what the scenario
/// claims (a stop hit, a joint held, contacts made).
#[derive(Default)]
struct Trace {
    /// The state after the warm-up step and after the last step.
    start: Option<SimState>,
    end: Option<SimState>,
    /// Steps after which some velocity is exactly zero while another is not.
    held_steps: usize,
    /// Contacts after the warm-up step, and the most in any measured step.
    warm_up_contacts: usize,
    most_contacts: usize,
    /// Steps with a contact on another body of the robot or on a free body.
    self_contact_steps: usize,
    external_contact_steps: usize,
    /// [m or rad] the largest constraint residual after a step.
    largest_residual: f64,
}

impl Trace {
    fn gained(&self, field: fn(&SimState) -> f64) -> f64 {
        field(self.end.as_ref().unwrap()) - field(self.start.as_ref().unwrap())
    }

    fn summary(&self) -> String {
        format!(
            "held in {} steps, contacts {} after the warm-up and {} at most ({} steps with self-contact, {} with a \
             free body), residual ≤ {:.1e}, gained: impacts {:.2e} J, friction {:.2e} J, contact {:.2e} J, \
             electrical {:.2e} J, external {:.2e} J",
            self.held_steps,
            self.warm_up_contacts,
            self.most_contacts,
            self.self_contact_steps,
            self.external_contact_steps,
            self.largest_residual,
            self.gained(|s| s.energy.impacts),
            self.gained(|s| s.energy.friction),
            self.gained(|s| s.energy.contact),
            self.gained(|s| s.energy.electrical),
            self.gained(|s| s.energy.external_work),
        )
    }
}

/// One step configuration: a simulator after `Simulator::new`, its initial state and
/// what it touches.
struct Scenario {
    sim: Simulator,
    state: SimState,
    /// `None`: `Simulator::step`; otherwise `step_with_contacts` with the detector and
    /// the free bodies.
    world: Option<(Box<dyn ContactDetector>, Vec<ExternalBody>)>,
    steps: usize,
    /// What the measured steps must have done, and the check.
    expects: &'static str,
    check: fn(&Trace) -> bool,
}

type Build = fn(Integrator) -> Scenario;

/// The step configurations: name, whether it needs contact (then only the fixed-step
/// integrators), builder.
const SCENARIOS: [(&str, bool, Build); 18] = [
    ("random tree", false, random_tree_scenario),
    ("floating tree with spherical joints", false, floating_scenario),
    ("viscous, Coulomb and Stribeck friction", false, friction_scenario),
    ("joint stops", false, stops_scenario),
    ("DC motors", false, |i| motor_scenario(i, 2e-3, Controller::ComputedTorque)),
    ("stiff DC motors, PD controller", false, |i| motor_scenario(i, 1e-5, Controller::Pd)),
    ("external wrenches", false, external_wrench_scenario),
    ("four-bar loop", false, four_bar_scenario),
    ("four-bar loop with motor, friction and stops", false, four_bar_stops_scenario),
    ("coupling", false, coupling_scenario),
    ("a loop that cannot close", false, open_loop_scenario),
    ("contact: floating tree on a plane", true, contact_tree_scenario),
    ("contact: a tilted box dropped on a plane", true, |i| box_drop_scenario(i, 0.0)),
    ("contact: a bouncing box (restitution)", true, |i| box_drop_scenario(i, 0.8)),
    ("contact: stops and sticking in the solve", true, flap_scenario),
    ("contact: a ball hitting a free body", true, free_body_scenario),
    ("contact: self-contact", true, self_contact_scenario),
    ("contact: a four-bar pressed on a plane", true, four_bar_contact_scenario),
];

const INTEGRATORS: [Integrator; 3] =
    [Integrator::SemiImplicitEuler, Integrator::Rk4, Integrator::DormandPrince { rtol: 1e-8, atol: 1e-10 }];

#[test]
fn simulator_steps_do_not_allocate() {
    let mut failures = Vec::new();
    let mut used = BTreeSet::new();
    let mut configurations = 0;
    for (name, contact, build) in SCENARIOS {
        for integrator in INTEGRATORS {
            let label = format!("{name}, {}", integrator.name());
            if contact && matches!(integrator, Integrator::DormandPrince { .. }) {
                // Refused, without allocating.
                let mut s = build(Integrator::Rk4);
                let mut sim = Simulator::new(s.sim.model().clone(), integrator, s.sim.dt()).unwrap();
                let (detector, bodies) = s.world.as_mut().unwrap();
                let mut result = Ok(());
                let count = allocations_in(|| result = sim.step_with_contacts(&mut s.state, detector.as_mut(), bodies));
                assert_eq!(result, Err(SimError::ContactNeedsFixedStep), "{label}");
                judge(&format!("{label}: the refusal"), count, &mut failures);
                continue;
            }
            configurations += 1;
            run_scenario(&label, build(integrator), &mut failures, &mut used);
        }
    }
    for method in SIMULATOR_METHODS {
        assert!(used.contains(method), "{method} was never run");
    }
    eprintln!("{configurations} step configurations");
    assert!(failures.is_empty(), "{} allocating:\n  {}", failures.len(), failures.join("\n  "));
}

/// A simulator method run at a state.
type Method = fn(&mut Simulator, &mut SimState);

fn run_scenario(label: &str, mut s: Scenario, failures: &mut Vec<String>, used: &mut BTreeSet<&'static str>) {
    // Without contact, every other step runs in a shared workspace (`step_with`).
    let mut workspace = Workspace::new(s.sim.model());
    let mut step = |s: &mut Scenario, k: usize| match &mut s.world {
        None if k % 2 == 1 => s.sim.step_with(&mut s.state, &mut workspace).unwrap(),
        None => s.sim.step(&mut s.state).unwrap(),
        Some((detector, bodies)) => s.sim.step_with_contacts(&mut s.state, detector.as_mut(), bodies).unwrap(),
    };
    if s.world.is_some() {
        used.insert("Simulator::step_with_contacts");
    } else {
        used.extend(["Simulator::step", "Simulator::step_with"]);
    }
    // One warm-up step.
    step(&mut s, 0);
    let mut trace =
        Trace { start: Some(s.state.clone()), warm_up_contacts: s.sim.contacts().len(), ..Trace::default() };
    let (mut total, mut first) = (0, None);
    for k in 0..s.steps {
        let count = allocations_in(|| step(&mut s, k));
        if count > 0 {
            total += count;
            first.get_or_insert(k);
        }
        let qd = &s.state.qd;
        trace.held_steps += (qd.iter().any(|v| *v == 0.0) && qd.iter().any(|v| *v != 0.0)) as usize;
        let contacts = s.sim.contacts();
        trace.most_contacts = trace.most_contacts.max(contacts.len());
        trace.self_contact_steps += contacts.iter().any(|c| matches!(c.contact.touches, Touches::Robot(_))) as usize;
        trace.external_contact_steps +=
            contacts.iter().any(|c| matches!(c.contact.touches, Touches::External(_))) as usize;
        trace.largest_residual = trace.largest_residual.max(s.sim.constraint_residual(&s.state));
    }
    trace.end = Some(s.state.clone());
    eprintln!("{label}: {}", trace.summary());
    let step_name = if s.world.is_some() { "step_with_contacts" } else { "step" };
    if let Some(k) = first {
        judge(&format!("{label}: {step_name} ({total} times in {} steps, from step {k})", s.steps), total, failures);
    } else {
        judge(&format!("{label}: {step_name}"), 0, failures);
    }
    assert!(
        (s.check)(&trace),
        "{label}: the measured steps did not do what the scenario is for: {}\n{}",
        s.expects,
        trace.summary()
    );
    // The state-reading methods, at the final state.
    let state = &mut s.state;
    let sim = &mut s.sim;
    let methods: [(&'static str, Method); 5] = [
        ("Simulator::evaluate", |sim, state| sim.evaluate(state)),
        ("Simulator::mechanical_energy", |sim, state| {
            std::hint::black_box(sim.mechanical_energy(state));
        }),
        ("Simulator::magnetic_energy", |sim, state| {
            std::hint::black_box(sim.magnetic_energy(state));
        }),
        ("Simulator::constraint_residual", |sim, state| {
            std::hint::black_box(sim.constraint_residual(state));
        }),
        ("Simulator::project_state", |sim, state| {
            // A state that cannot close is refused by name (that error allocates).
            if sim.constraint_residual(state) < 1e-6 {
                sim.project_state(state).unwrap();
            }
        }),
    ];
    for (method, run) in methods {
        used.insert(method);
        let count = allocations_in(|| run(sim, state));
        judge(&format!("{label}: {method}"), count, failures);
    }
}

fn random_tree_scenario(integrator: Integrator) -> Scenario {
    let model = random_tree(4, 6);
    let mut sim = Simulator::new(model, integrator, 1e-3).unwrap();
    sim.set_commands(&[Command::Torque(0.5); 6]).unwrap();
    let mut state = SimState::at_rest(DVector::from_element(6, 0.3));
    state.qd.fill(0.1);
    Scenario { sim, state, world: None, steps: 50, expects: "moving", check: |t| t.gained(|s| s.q.norm()) != 0.0 }
}

fn floating_scenario(integrator: Integrator) -> Scenario {
    let model = random_floating_tree(5, 6);
    assert!(model.joints().iter().any(|j| j.kind == JointKind::Spherical));
    let mut r = rng(8);
    let q = random_configuration(&mut r, &model, 0.5);
    let state = SimState::new(q, random_vector(&mut r, model.nv(), 1.0));
    let sim = Simulator::new(model, integrator, 1e-3).unwrap();
    Scenario { sim, state, world: None, steps: 50, expects: "moving", check: |t| t.gained(|s| s.q[2]) != 0.0 }
}

/// Joint 1 held by Coulomb friction, joint 2 (geared, Stribeck) swinging until its
/// velocity crosses zero, joint 3 with viscous friction only.
fn friction_scenario(integrator: Integrator) -> Scenario {
    let stuck = Actuator {
        joint_viscous: 0.05,
        joint_coulomb: Coulomb { positive: 30.0, negative: -25.0 },
        ..Actuator::default()
    };
    let slipping = Actuator {
        gear_ratio: 10.0,
        rotor_inertia: 1e-5,
        motor_viscous: 1e-4,
        motor_coulomb: Coulomb::symmetric(0.01),
        stribeck: Some(Stribeck { static_levels: Coulomb::symmetric(0.3), velocity: 0.05 }),
        ..Actuator::default()
    };
    let viscous = Actuator { joint_viscous: 0.02, ..Actuator::default() };
    let model = planar_chain("friction", &[(stuck, None), (slipping, None), (viscous, None)]);
    let sim = Simulator::new(model, integrator, 2e-3).unwrap();
    let state = SimState::at_rest(DVector::from_vec(vec![0.3, 1.1, -0.5]));
    Scenario {
        sim,
        state,
        world: None,
        steps: 600,
        expects: "a joint held by static friction while others move, and friction losses",
        check: |t| t.held_steps > 300 && t.gained(|s| s.energy.friction) > 0.0,
    }
}

fn stops() -> PositionLimits {
    PositionLimits { lower: -0.4, upper: 0.4, enforced: true }
}

/// Two joints driven into their stops; the second sticks there (Coulomb).
fn stops_scenario(integrator: Integrator) -> Scenario {
    let sticky = Actuator { joint_coulomb: Coulomb::symmetric(0.05), ..Actuator::default() };
    let model = planar_chain("stops", &[(Actuator::default(), Some(stops())), (sticky, Some(stops()))]);
    let sim = Simulator::new(model, integrator, 1e-3).unwrap();
    let state = SimState::new(DVector::from_vec(vec![0.2, -0.3]), DVector::from_vec(vec![3.0, -2.0]));
    Scenario {
        sim,
        state,
        world: None,
        steps: 300,
        expects: "a stop hit (impact losses) and a joint held at it",
        check: |t| t.gained(|s| s.energy.impacts) > 0.0 && t.held_steps > 0,
    }
}

/// Four geared DC motors of inductance `inductance` [H] (one with none): a saturated
/// voltage, an algebraic-current voltage, a limited current and a position target
/// (velocity target with the PD controller).
fn motor_scenario(integrator: Integrator, inductance: f64, controller: Controller) -> Scenario {
    let motor = |inductance| DcMotor {
        resistance: 1.2,
        inductance,
        torque_constant: 0.05,
        back_emf: 0.05,
        voltage_limit: Some(12.0),
        current_limit: Some(3.0),
    };
    let geared = |m| Actuator {
        gear_ratio: 20.0,
        rotor_inertia: 3e-5,
        motor_viscous: 2e-5,
        joint_viscous: 0.01,
        motor: Some(m),
        ..Actuator::default()
    };
    let joints = [geared(motor(inductance)), geared(motor(0.0)), geared(motor(inductance)), geared(motor(inductance))];
    let model = planar_chain("motors", &joints.map(|a| (a, None)));
    let mut sim = Simulator::new(model, integrator, 1e-3).unwrap();
    let target = match controller {
        Controller::Pd => Command::Velocity(0.5),
        Controller::ComputedTorque => Command::Position { q: 0.5, qd: 0.0 },
    };
    sim.set_controller(controller, &[Gains::critically_damped(10.0); 4]).unwrap();
    sim.set_commands(&[Command::Voltage(24.0), Command::Voltage(-6.0), Command::Current(5.0), target]).unwrap();
    Scenario {
        sim,
        state: SimState::at_rest(DVector::from_vec(vec![0.1, -0.2, 0.3, 0.0])),
        world: None,
        steps: 100,
        expects: "electrical energy supplied",
        check: |t| t.gained(|s| s.energy.electrical) > 0.0 && t.gained(|s| s.energy.resistive) > 0.0,
    }
}

/// A wrench on the tool of a chain whose first joint is held by friction (the locked
/// path) and whose others swing (ABA with external forces).
fn external_wrench_scenario(integrator: Integrator) -> Scenario {
    let stuck = Actuator { joint_coulomb: Coulomb::symmetric(40.0), ..Actuator::default() };
    let free = Actuator::default();
    let model = planar_chain("wrench", &[(stuck, None), (free, None), (free, None)]);
    let tool = model.frame_id("tool").unwrap();
    let mut sim = Simulator::new(model, integrator, 1e-3).unwrap();
    sim.add_external_wrench(tool, Force::new(Vector3::new(0.0, 5.0, -10.0), Vector3::new(0.5, 0.0, 0.2)));
    sim.add_external_wrench(tool, Force::new(Vector3::new(3.0, 0.0, 0.0), Vector3::zeros()));
    Scenario {
        sim,
        state: SimState::at_rest(DVector::from_vec(vec![0.2, 0.5, -0.3])),
        world: None,
        steps: 100,
        expects: "external work done while a joint is held",
        check: |t| t.gained(|s| s.energy.external_work) != 0.0 && t.held_steps > 0,
    }
}

fn four_bar_scenario(integrator: Integrator) -> Scenario {
    let robot = robots::four_bar::robot();
    let mut sim = Simulator::new(robot.model.clone(), integrator, 1e-3).unwrap();
    sim.set_commands(&[Command::Torque(0.5), Command::Torque(0.0), Command::Torque(-0.1)]).unwrap();
    Scenario {
        sim,
        state: SimState::at_rest(robot.default_pose().clone()),
        world: None,
        steps: 100,
        expects: "the loop moving and kept closed",
        check: |t| t.gained(|s| s.q[0]) != 0.0 && t.largest_residual < 1e-8,
    }
}

/// The four-bar with stops on the crank, a voltage-driven motor on it and Coulomb
/// friction on the coupler joint.
fn four_bar_with_stops() -> Model {
    use robots::four_bar::{G, LENGTHS, bar};
    let [d, a, b, c] = LENGTHS;
    let at_x = |x: f64| Transform::from_translation(Vector3::new(x, 0.0, 0.0));
    let revolute = |name: &str, parent: &str, child: &str, x: f64| {
        JointSpec::new(name, JointType::Moving(JointKind::Revolute), parent, child, at_x(x), Vector3::z())
    };
    let mut crank = revolute("crank", "link0", "link1", 0.0);
    crank.limits = Some(PositionLimits { lower: 0.45, upper: 0.6, enforced: true });
    crank.actuator = Actuator {
        gear_ratio: 20.0,
        rotor_inertia: 3e-5,
        motor: Some(DcMotor::new(1.2, 2e-2, 0.05, 0.05).unwrap()),
        ..Actuator::default()
    };
    let mut coupler = revolute("coupler", "link1", "link2", a);
    coupler.actuator = Actuator { joint_coulomb: Coulomb::symmetric(0.05), joint_viscous: 0.01, ..Actuator::default() };
    let mut builder = ModelBuilder::new("four_bar_with_stops");
    builder
        .gravity(Vector3::new(0.0, -G, 0.0))
        .add_link("link0", SpatialInertia::zero())
        .add_link("link1", bar(a))
        .add_link("link2", bar(b))
        .add_link("link3", bar(c))
        .add_joint(crank)
        .add_joint(coupler)
        .add_joint(revolute("rocker", "link0", "link3", d))
        .add_loop(LoopSpec {
            name: "coupler_rocker".into(),
            link_a: "link2".into(),
            x_link_a_frame: at_x(b),
            link_b: "link3".into(),
            x_link_b_frame: at_x(c),
            kind: LoopKind::Revolute,
            axis: Vector3::z(),
        });
    builder.build().unwrap()
}

fn four_bar_stops_scenario(integrator: Integrator) -> Scenario {
    let mut sim = Simulator::new(four_bar_with_stops(), integrator, 1e-3).unwrap();
    sim.set_commands(&[Command::Voltage(-6.0), Command::Torque(0.0), Command::Torque(0.0)]).unwrap();
    let mut state =
        SimState::new(robots::four_bar::robot().default_pose().clone(), DVector::from_vec(vec![-3.0, 0.0, 0.0]));
    sim.project_state(&mut state).unwrap();
    Scenario {
        sim,
        state,
        world: None,
        steps: 300,
        expects: "the crank stopped at its stop, the loop kept closed",
        check: |t| t.gained(|s| s.energy.impacts) > 0.0 && t.held_steps > 0 && t.largest_residual < 1e-8,
    }
}

/// Two prismatic fingers on a hand, the second following the first (q₂ = −q₁ + 0.01).
fn gripper() -> Model {
    let mut r = rng(41);
    let finger = |name: &str| {
        let mut j = JointSpec::new(
            name,
            JointType::Moving(JointKind::Prismatic),
            "hand",
            format!("{name}_link"),
            Transform::from_translation(Vector3::new(0.0, 0.0, 0.1)),
            Vector3::y(),
        );
        j.actuator = Actuator { gear_ratio: 10.0, rotor_inertia: 1e-4, ..Actuator::default() };
        j
    };
    let mut wrist = JointSpec::new(
        "wrist",
        JointType::Moving(JointKind::Revolute),
        "base",
        "hand",
        Transform::identity(),
        Vector3::x(),
    );
    wrist.actuator = Actuator { joint_coulomb: Coulomb::symmetric(0.02), joint_viscous: 0.01, ..Actuator::default() };
    let mut b = ModelBuilder::new("gripper");
    b.gravity(Vector3::new(0.0, -9.81, -3.0));
    b.add_link("base", SpatialInertia::zero())
        .add_link("hand", random_inertia(&mut r))
        .add_link("finger1_link", random_inertia(&mut r))
        .add_link("finger2_link", random_inertia(&mut r))
        .add_joint(wrist);
    b.add_joint(finger("finger1")).add_joint(finger("finger2"));
    b.add_coupling(CouplingSpec {
        follower: "finger2".into(),
        leader: "finger1".into(),
        multiplier: -1.0,
        offset: 0.01,
    });
    b.build().unwrap()
}

fn coupling_scenario(integrator: Integrator) -> Scenario {
    let mut sim = Simulator::new(gripper(), integrator, 1e-3).unwrap();
    sim.set_commands(&[Command::Torque(0.0), Command::Torque(2.0), Command::Torque(-1.0)]).unwrap();
    let mut state = SimState::new(DVector::from_vec(vec![0.4, 0.02, -0.01]), DVector::from_vec(vec![-0.7, 0.3, -0.3]));
    sim.project_state(&mut state).unwrap();
    Scenario {
        sim,
        state,
        world: None,
        steps: 100,
        expects: "the fingers moving, coupled",
        check: |t| t.gained(|s| s.q[1]) != 0.0 && t.largest_residual < 1e-8,
    }
}

/// Two 0.2 m arms pivoted 1 m apart whose tips a spherical closure joins: it never
/// closes, so every step's projection ends open.
fn open_loop_scenario(integrator: Integrator) -> Scenario {
    let sim = Simulator::new(sim_common::arms_apart(), integrator, 1e-3).unwrap();
    Scenario {
        sim,
        state: SimState::new(DVector::from_vec(vec![0.3, 2.0]), DVector::from_vec(vec![0.5, -0.5])),
        world: None,
        steps: 50,
        expects: "the loop left open",
        check: |t| t.largest_residual > 0.1,
    }
}

/// Every body's origin against the plane z = 0.
struct OriginsOnPlane;

impl ContactDetector for OriginsOnPlane {
    fn detect(&mut self, _: &Model, data: &Data, margin: f64, contacts: &mut Vec<Contact>) {
        for (body, x) in data.x_world_body.iter().enumerate().skip(1) {
            if x.translation.z < margin {
                contacts.push(Contact {
                    body,
                    touches: Touches::Static,
                    point: x.translation,
                    normal: Vector3::z(),
                    distance: x.translation.z,
                    friction: 0.8,
                    restitution: 0.2,
                });
            }
        }
    }
}

fn with_contacts(
    detector: impl ContactDetector + 'static,
    bodies: Vec<ExternalBody>,
) -> Option<(Box<dyn ContactDetector>, Vec<ExternalBody>)> {
    Some((Box::new(detector), bodies))
}

fn contact_tree_scenario(integrator: Integrator) -> Scenario {
    let model = random_floating_tree(5, 6);
    let mut r = rng(3);
    let mut q = random_configuration(&mut r, &model, 0.5);
    q[2] = 0.05;
    let state = SimState::new(q, random_vector(&mut r, model.nv(), 0.5));
    let sim = Simulator::new(model, integrator, 1e-3).unwrap();
    Scenario {
        sim,
        state,
        world: with_contacts(OriginsOnPlane, Vec::new()),
        steps: 100,
        expects: "contacts",
        check: |t| t.most_contacts > 0,
    }
}

/// \[m\] half-sides of the box.
const HALF: [f64; 3] = [0.2, 0.15, 0.1];

/// A free box, or (with a flap) a box with a flap hinged on its side with stops and
/// Coulomb friction ([`sim_common::box_with_flap`]).
fn box_robot(flap: bool) -> Model {
    if flap {
        return sim_common::box_with_flap(2.0, HALF);
    }
    let [a, b, c] = HALF;
    let mut builder = ModelBuilder::new("box");
    let body = SpatialInertia::from_mass_com_inertia(
        2.0,
        Vector3::zeros(),
        inertia::solid_box(2.0, 2.0 * a, 2.0 * b, 2.0 * c),
    );
    builder.add_link("box", body).floating_base(true);
    builder.build().unwrap()
}

/// The box's corners (and the flap's tip corners) against the plane z = 0.
struct BoxOnPlane {
    restitution: f64,
}

impl ContactDetector for BoxOnPlane {
    fn detect(&mut self, _: &Model, data: &Data, margin: f64, contacts: &mut Vec<Contact>) {
        let mut touch = |body: usize, local: Vector3<f64>| {
            let p = data.x_world_body[body].transform_point(&local);
            if p.z < margin {
                contacts.push(Contact {
                    body,
                    touches: Touches::Static,
                    point: p - Vector3::z() * (0.5 * p.z),
                    normal: Vector3::z(),
                    distance: p.z,
                    friction: 0.8,
                    restitution: self.restitution,
                });
            }
        };
        for corner in 0..8 {
            touch(1, Vector3::from_fn(|i, _| if corner >> i & 1 == 1 { HALF[i] } else { -HALF[i] }));
        }
        if data.x_world_body.len() > 2 {
            for y in [-0.1, 0.1] {
                touch(2, Vector3::new(0.2, y, 0.0));
            }
        }
    }
}

/// The box dropped tilted, so its corners touch one after the other (the number of
/// contacts grows during the measured steps).
fn box_drop_scenario(integrator: Integrator, restitution: f64) -> Scenario {
    let model = box_robot(false);
    let mut q = configuration::neutral(&model);
    // Tilted about x and y; the lowest corner 2 mm above the plane.
    let (ax, ay) = (0.15_f64, 0.1_f64);
    let (h, w) = ((ax * 0.5).sin(), (ax * 0.5).cos());
    let (k, v) = ((ay * 0.5).sin(), (ay * 0.5).cos());
    let quaternion = [h * v, w * k, h * k, w * v];
    q.as_mut_slice()[3..7].copy_from_slice(&quaternion);
    q[2] = 0.22;
    let state = SimState::new(q, DVector::from_vec(vec![0.1, 0.0, -1.0, 0.0, 0.0, 0.0]));
    let sim = Simulator::new(model, integrator, 1e-3).unwrap();
    Scenario {
        sim,
        state,
        world: with_contacts(BoxOnPlane { restitution }, Vec::new()),
        steps: 400,
        expects: "more contacts during the measured steps than after the warm-up step",
        check: |t| t.warm_up_contacts < t.most_contacts,
    }
}

fn flap_scenario(integrator: Integrator) -> Scenario {
    let model = box_robot(true);
    let mut q = configuration::neutral(&model);
    q[2] = 0.11;
    q[7] = 0.3;
    let mut qd = DVector::zeros(model.nv());
    qd[6] = 2.0;
    let sim = Simulator::new(model, integrator, 1e-3).unwrap();
    Scenario {
        sim,
        state: SimState::new(q, qd),
        world: with_contacts(BoxOnPlane { restitution: 0.0 }, Vec::new()),
        steps: 300,
        expects: "contacts with the hinge on its stop or sticking",
        check: |t| t.most_contacts >= 4 && t.held_steps > 0 && t.gained(|s| s.energy.contact) < 0.0,
    }
}

/// A floating ball of radius `BALL` against a free ball of the same radius.
const BALL: f64 = 0.05;

/// The robot's ball against the free ball (centred at the origin) and against the
/// floor z = −`BALL`.
struct BallOnBall;

impl ContactDetector for BallOnBall {
    fn detect(&mut self, _: &Model, data: &Data, margin: f64, contacts: &mut Vec<Contact>) {
        let p = data.x_world_body[1].translation;
        let distance = p.norm() - 2.0 * BALL;
        if distance < margin {
            let normal = p.normalize();
            contacts.push(Contact {
                body: 1,
                touches: Touches::External(0),
                point: normal * (BALL + 0.5 * distance),
                normal,
                distance,
                friction: 0.3,
                restitution: 0.5,
            });
        }
        let distance = p.z;
        if distance < margin {
            let point = Vector3::new(p.x, p.y, -BALL);
            let (normal, friction, restitution) = (Vector3::z(), 0.0, 0.0);
            contacts.push(Contact {
                body: 1,
                touches: Touches::Static,
                point,
                normal,
                distance,
                friction,
                restitution,
            });
        }
    }
}

/// The ball, 1 mm into the floor (the position correction, with the free body held
/// still, runs for some steps) and 3 mm from the free ball, hits it at 1 m/s.
fn free_body_scenario(integrator: Integrator) -> Scenario {
    let mut builder = ModelBuilder::new("ball");
    let ball = SpatialInertia::from_mass_com_inertia(1.0, Vector3::zeros(), Matrix3::identity() * (0.4 * BALL * BALL));
    builder.add_link("ball", ball).floating_base(true).gravity(Vector3::zeros());
    let model = builder.build().unwrap();
    let mut q = configuration::neutral(&model);
    q[0] = -2.0 * BALL - 3e-3;
    q[2] = -1e-3;
    let state = SimState::new(q, DVector::from_vec(vec![1.0, 0.0, 0.0, 0.0, 0.0, 0.0]));
    let free = ExternalBody {
        mass: 2.0,
        inertia: Matrix3::identity() * (0.8 * BALL * BALL),
        center_of_mass: Vector3::zeros(),
        linear_velocity: Vector3::zeros(),
        angular_velocity: Vector3::zeros(),
    };
    let sim = Simulator::new(model, integrator, 1e-3).unwrap();
    Scenario {
        sim,
        state,
        world: with_contacts(BallOnBall, vec![free]),
        steps: 20,
        expects: "an impact on the free body, the floor's penetration corrected",
        check: |t| {
            t.external_contact_steps > 0
                && t.gained(|s| s.energy.contact) < 0.0
                && t.gained(|s| s.q[2]) > 0.0
                && t.end.as_ref().unwrap().qd[0] < 1.0
        },
    }
}

/// A two-link planar chain whose second link folds onto the first: a self-contact
/// between the second link's tip and the first link when the elbow passes 1.2 rad.
struct Fold;

impl ContactDetector for Fold {
    fn detect(&mut self, _: &Model, data: &Data, margin: f64, contacts: &mut Vec<Contact>) {
        let (x1, x2) = (&data.x_world_body[1], &data.x_world_body[2]);
        let relative = x1.rotation.transpose() * x2.rotation;
        let elbow = relative[(0, 2)].atan2(relative[(0, 0)]);
        let distance = 0.4 * (1.2 - elbow);
        if distance < margin {
            let tip = x2.transform_point(&Vector3::new(0.0, 0.0, -0.4));
            let axis = x2.rotation * Vector3::y();
            // Against the elbow's motion.
            let normal = -axis.cross(&(tip - x2.translation)).normalize();
            contacts.push(Contact {
                body: 2,
                touches: Touches::Robot(1),
                point: tip,
                normal,
                distance,
                friction: 0.5,
                restitution: 0.0,
            });
        }
    }
}

fn self_contact_scenario(integrator: Integrator) -> Scenario {
    let model = planar_chain("fold", &[(Actuator::default(), None), (Actuator::default(), None)]);
    let mut sim = Simulator::new(model.with_gravity(Vector3::zeros()), integrator, 1e-3).unwrap();
    sim.set_commands(&[Command::Torque(0.0), Command::Torque(2.0)]).unwrap();
    Scenario {
        sim,
        state: SimState::new(DVector::from_vec(vec![0.0, 1.1]), DVector::from_vec(vec![0.0, 1.0])),
        world: with_contacts(Fold, Vec::new()),
        steps: 200,
        expects: "a self-contact",
        check: |t| t.self_contact_steps > 0,
    }
}

/// The four-bar's bars' ends against the floor y = −0.1 (gravity is −y).
struct FourBarOnFloor;

impl ContactDetector for FourBarOnFloor {
    fn detect(&mut self, _: &Model, data: &Data, margin: f64, contacts: &mut Vec<Contact>) {
        let floor = -0.1;
        for (body, length) in [(1, 0.2), (2, 0.5), (3, 0.4)] {
            let p = data.x_world_body[body].transform_point(&Vector3::new(length, 0.0, 0.0));
            let distance = p.y - floor;
            if distance < margin {
                contacts.push(Contact {
                    body,
                    touches: Touches::Static,
                    point: p,
                    normal: Vector3::y(),
                    distance,
                    friction: 0.5,
                    restitution: 0.0,
                });
            }
        }
    }
}

fn four_bar_contact_scenario(integrator: Integrator) -> Scenario {
    let robot = robots::four_bar::robot();
    let mut sim = Simulator::new(robot.model.clone(), integrator, 1e-3).unwrap();
    // The crank (its end at y = 0.1) driven down onto the floor.
    sim.set_commands(&[Command::Torque(-2.0), Command::Torque(0.0), Command::Torque(0.0)]).unwrap();
    Scenario {
        sim,
        state: SimState::at_rest(robot.default_pose().clone()),
        world: with_contacts(FourBarOnFloor, Vec::new()),
        steps: 400,
        expects: "contacts on the loop, kept closed",
        check: |t| t.most_contacts > 0 && t.largest_residual < 1e-6,
    }
}
