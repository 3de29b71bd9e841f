//! The hot algorithms allocate nothing after `Data::new`: a counting global
//! allocator (per thread) sees zero allocations while they run.

mod common;

use common::*;
use lagrange::*;
use lagrange_test_support::allocations::{Counting, allocations_in};

#[global_allocator]
static GLOBAL: Counting = Counting;

type Check<'a> = (&'a str, Box<dyn Fn(&mut Data) + 'a>);

#[test]
fn hot_algorithms_do_not_allocate() {
    let model = random_tree(7, 12);
    let n = model.nv();
    let mut r = rng(3);
    let (q, qd, qdd) = (random_vector(&mut r, n, 2.0), random_vector(&mut r, n, 2.0), random_vector(&mut r, n, 2.0));
    let f_ext = vec![Force::new(nalgebra::Vector3::x(), nalgebra::Vector3::y()); model.n_bodies()];
    let mut data = Data::new(&model);
    let frame = model.frames().len() - 1;
    let checks: Vec<Check> = vec![
        ("forward_kinematics", Box::new(|d| forward_kinematics(&model, d, &q))),
        ("forward_kinematics_motion", Box::new(|d| forward_kinematics_motion(&model, d, &q, &qd, Some(&qdd)))),
        ("update_frame_placements", Box::new(|d| update_frame_placements(&model, d))),
        (
            "rnea",
            Box::new(|d| {
                rnea(&model, d, &q, &qd, &qdd);
            }),
        ),
        (
            "rnea_with_external",
            Box::new(|d| {
                rnea_with_external(&model, d, &q, &qd, &qdd, &f_ext);
            }),
        ),
        (
            "crba",
            Box::new(|d| {
                crba(&model, d, &q);
            }),
        ),
        (
            "aba",
            Box::new(|d| {
                aba(&model, d, &q, &qd, &qdd);
            }),
        ),
        (
            "aba_with_external",
            Box::new(|d| {
                aba_with_external(&model, d, &q, &qd, &qdd, &f_ext);
            }),
        ),
        (
            "gravity_vector",
            Box::new(|d| {
                gravity_vector(&model, d, &q);
            }),
        ),
        (
            "bias",
            Box::new(|d| {
                bias(&model, d, &q, &qd);
            }),
        ),
        (
            "coriolis_matrix",
            Box::new(|d| {
                coriolis_matrix(&model, d, &q, &qd);
            }),
        ),
        ("christoffel_symbols", Box::new(|d| christoffel_symbols(&model, d, &q))),
        ("frame_jacobian", Box::new(|d| frame_jacobian(&model, d, &q, frame, Expressed::Local))),
        (
            "frame_jacobian_derivative_times_velocity",
            Box::new(|d| {
                frame_jacobian_derivative_times_velocity(&model, d, &q, &qd, frame, Expressed::World);
            }),
        ),
        (
            "frame_jacobian_time_variation",
            Box::new(|d| {
                frame_jacobian_time_variation(&model, d, &q, &qd, frame);
            }),
        ),
        ("body_com_jacobian", Box::new(|d| body_com_jacobian(&model, d, &q, 3))),
        ("center_of_mass_jacobian", Box::new(|d| center_of_mass_jacobian(&model, d, &q))),
        (
            "energy",
            Box::new(|d| {
                kinetic_energy(&model, d, &q, &qd);
                potential_energy(&model, d, &q);
            }),
        ),
    ];
    for (name, run) in &checks {
        let count = allocations_in(|| run(&mut data));
        assert_eq!(count, 0, "{name} allocated {count} times");
    }
    // The counter itself works: a Vec allocates.
    assert!(allocations_in(|| drop(std::hint::black_box(vec![1u8; 16]))) > 0);
}

#[test]
fn operational_space_does_not_allocate() {
    // The Puma's full task is square (D_X, C_X, φ_X too); its position task is redundant.
    let puma = lagrange::robots::puma560::robot();
    let model = &puma.model;
    let (q, qd) = (puma.pose("qn").unwrap().clone(), nalgebra::DVector::from_element(6, 0.4));
    let tool = model.frames().len() - 1;
    let mut data = Data::new(model);
    for task in [Task::position(tool), Task::full(tool)] {
        let count = allocations_in(|| assert!(operational_space(model, &mut data, &q, &qd, &task).is_ok()));
        assert_eq!(count, 0, "operational_space with rows {:?} allocated {count} times", task.rows());
    }
}

#[test]
fn constrained_dynamics_and_projections_do_not_allocate() {
    let robot = lagrange::robots::four_bar::robot();
    let model = &robot.model;
    let q = robot.default_pose().clone();
    let (qd, tau) = (nalgebra::DVector::from_vec(vec![1.0, -0.5, 0.3]), nalgebra::DVector::from_element(3, 0.2));
    let mut data = Data::new(model);
    let (mut q_open, mut qd_open) = (&q + nalgebra::DVector::from_element(3, 0.01), qd.clone());
    let checks: Vec<Check> = vec![
        (
            "constrained_aba",
            Box::new(|d| {
                constrained_aba(model, d, &q, &qd, &tau);
            }),
        ),
        (
            "constraint rows",
            Box::new(|d| {
                constraint_residual(model, d, &q);
                constraint_jacobian(model, d, &q);
                constraint_drift(model, d, &q, &qd);
                constraint_rank(model, d, &q);
            }),
        ),
    ];
    for (name, run) in &checks {
        let count = allocations_in(|| run(&mut data));
        assert_eq!(count, 0, "{name} allocated {count} times");
    }
    let count = allocations_in(|| {
        project_configuration(model, &mut data, &mut q_open).unwrap();
        project_velocity(model, &mut data, &q_open, &mut qd_open);
    });
    assert_eq!(count, 0, "the projections allocated {count} times");
}

#[test]
fn simulator_steps_do_not_allocate() {
    use lagrange::simulate::{Integrator, SimState, Simulator};
    let model = random_tree(4, 6);
    for integrator in
        [Integrator::SemiImplicitEuler, Integrator::Rk4, Integrator::DormandPrince { rtol: 1e-8, atol: 1e-10 }]
    {
        let mut sim = Simulator::new(model.clone(), integrator, 1e-3).unwrap();
        let mut state = SimState::at_rest(nalgebra::DVector::from_element(6, 0.3));
        state.qd.fill(0.1);
        sim.step(&mut state).unwrap();
        let count = allocations_in(|| {
            for _ in 0..10 {
                sim.step(&mut state).unwrap();
            }
        });
        assert_eq!(count, 0, "{integrator:?} allocated {count} times in 10 steps");
        // With a closed loop (the state projected after every step).
        let robot = lagrange::robots::four_bar::robot();
        let mut sim = Simulator::new(robot.model.clone(), integrator, 1e-3).unwrap();
        let mut state = SimState::at_rest(robot.default_pose().clone());
        sim.step(&mut state).unwrap();
        let count = allocations_in(|| {
            for _ in 0..10 {
                sim.step(&mut state).unwrap();
            }
        });
        assert_eq!(count, 0, "{integrator:?} with a loop allocated {count} times in 10 steps");
    }
}

/// Every body's origin against the plane z = 0 (enough contacts to exercise the solve).
struct OriginsOnPlane;

impl lagrange::contact::ContactDetector for OriginsOnPlane {
    fn detect(&mut self, _: &Model, data: &Data, margin: f64, contacts: &mut Vec<lagrange::contact::Contact>) {
        for (body, x) in data.x_world_body.iter().enumerate().skip(1) {
            if x.translation.z < margin {
                contacts.push(lagrange::contact::Contact {
                    body,
                    touches: lagrange::contact::Touches::Static,
                    point: x.translation,
                    normal: nalgebra::Vector3::z(),
                    distance: x.translation.z,
                    friction: 0.8,
                    restitution: 0.2,
                });
            }
        }
    }
}

#[test]
fn floating_and_contact_steps_do_not_allocate() {
    use lagrange::simulate::{Integrator, SimState, Simulator};
    let model = random_floating_tree(5, 6);
    let mut r = rng(3);
    for integrator in [Integrator::SemiImplicitEuler, Integrator::Rk4] {
        let mut sim = Simulator::new(model.clone(), integrator, 1e-3).unwrap();
        let mut q = random_configuration(&mut r, &model, 0.5);
        q[2] = 0.05;
        let mut state = SimState::new(q, random_vector(&mut r, model.nv(), 0.5));
        let mut detector = OriginsOnPlane;
        // The first steps size the contact buffers.
        for _ in 0..50 {
            sim.step_with_contacts(&mut state, &mut detector, &mut []).unwrap();
        }
        let mut touched = 0;
        let count = allocations_in(|| {
            for _ in 0..20 {
                sim.step_with_contacts(&mut state, &mut detector, &mut []).unwrap();
                touched += sim.contacts().len();
                sim.step(&mut state).unwrap();
            }
        });
        assert!(touched > 0, "the bodies touch the plane");
        assert_eq!(count, 0, "{integrator:?} allocated {count} times in 20 contact steps");
    }
}
