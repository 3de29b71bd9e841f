//! The world: a floating box robot dropped on the ground comes to rest at its
//! half-height; a rapier box dropped on a robot's link stops on it (the robot's contact
//! impulses reach the rapier body); a rapier box rests on the world's ground; a world
//! refuses a mismatched step, and Dormand–Prince with the simulator's error.
//!
//! Tolerances: the robot's rest height within 0.1 mm of its half-height (the core's
//! slop; 4e-6 m is seen), its speed below 1e-9 m/s (3e-13 seen) and its contacts
//! carrying its weight to 1e-6; the rapier box, whose state is `f32`, at rest on the
//! link within 0.1 mm (1.2e-5 m seen, rapier's own allowed penetration does not apply:
//! the core solves this contact) and below 1e-6 m/s, the plate carrying its weight to
//! 1e-6 and turning by less than 1e-10 rad; a rapier box on the world's ground (rapier's
//! own contact) within 0.2 mm of its half-height and below 1e-3 m/s (rapier's jitter).

mod common;

use common::load_urdf;
use lagrange::Transform;
use lagrange::simulate::{Integrator, SimState, Simulator};
use lagrange_cad::{Description, Surface};
use lagrange_rapier::collision::MeshMode;
use lagrange_rapier::contact::{Ground, RobotDetector};
use lagrange_rapier::world::{FreeBody, World, WorldError};
use nalgebra::{DVector, Vector3};
use parry3d::shape::SharedShape;

const DT: f64 = 1e-3;

/// A world with `description` at `q` in it, stepped by semi-implicit Euler.
fn world_with(description: &Description, q: &[f64]) -> World {
    let model = description.model().clone();
    let mut world = World::new(DT, model.gravity()).expect("world");
    let detector =
        RobotDetector::from_robot(&description.robot, &description.collision, MeshMode::ConvexHull).expect("shapes");
    let simulator = Simulator::new(model.clone(), Integrator::SemiImplicitEuler, DT).expect("simulator");
    let state = SimState::new(DVector::from_column_slice(q), DVector::zeros(model.nv()));
    world.add_robot(simulator, state, detector).expect("robot");
    world
}

#[test]
fn a_floating_box_dropped_on_the_ground_rests_at_its_half_height() {
    let urdf = r#"<robot name="crate"><link name="body">
      <inertial><mass value="2"/><inertia ixx="0.0133" ixy="0" ixz="0" iyy="0.0133" iyz="0" izz="0.0133"/></inertial>
      <collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link></robot>"#;
    let description = load_urdf("crate", urdf).with_floating_base().expect("floats");
    let mut world = world_with(&description, &[0.0, 0.0, 0.4, 0.0, 0.0, 0.0, 1.0]);
    world.set_ground(Ground { height: 0.0, surface: Surface::DEFAULT }).expect("ground");
    let mut touched = false;
    for _ in 0..2000 {
        world.step().expect("steps");
        touched |= !world.robots()[0].contacts().is_empty();
    }
    assert!(touched);
    let robot = &world.robots()[0];
    let (z, speed) = (robot.state().q[2], robot.state().qd.norm());
    assert!((z - 0.1).abs() < 1e-4, "rests at z = {z} m");
    assert!(speed < 1e-9, "still moves at {speed}");
    assert_eq!(robot.contacts().len(), 4, "on its four corners");
    // It carries its weight: the mean normal forces sum to m g.
    let lift: f64 = robot.contacts().iter().map(|c| c.force.z).sum();
    assert!((lift - 2.0 * 9.81).abs() < 1e-6 * 2.0 * 9.81, "{lift} N");
}

/// A turntable: a 1 m × 1 m plate, its top at z = 0.55, on a hinge about z.
const TURNTABLE: &str = r#"<robot name="turntable">
  <link name="base"/>
  <link name="plate">
    <inertial><mass value="5"/><inertia ixx="0.42" ixy="0" ixz="0" iyy="0.42" iyz="0" izz="0.83"/></inertial>
    <collision><geometry><box size="1.0 1.0 0.1"/></geometry></collision></link>
  <joint name="spin" type="continuous"><parent link="base"/><child link="plate"/><origin xyz="0 0 0.5"/><axis xyz="0 0 1"/></joint>
</robot>"#;

#[test]
fn a_rapier_box_dropped_on_a_robot_link_stops_on_it() {
    // The turntable: the box's weight cannot turn it.
    let description = load_urdf("turntable", TURNTABLE);
    let mut world = world_with(&description, &[0.0]);
    let drop = Transform::from_translation(Vector3::new(0.1, -0.05, 1.0));
    let index = world.add_body(FreeBody::at_rest(SharedShape::cuboid(0.1, 0.1, 0.1), 500.0, drop)).expect("box");
    assert_eq!(index, 0);
    assert!((world.body_mass(0).expect("body") - 4.0).abs() < 1e-5, "0.2 m cube at 500 kg/m³ weighs 4 kg");
    let mut touched = false;
    for _ in 0..2000 {
        world.step().expect("steps");
        touched |=
            world.robots()[0].contacts().iter().any(|c| c.contact.touches == lagrange::contact::Touches::External(0));
    }
    assert!(touched);
    let pose = world.body_pose(0).expect("body");
    let (v, w) = world.body_velocity(0).expect("body");
    assert!((pose.translation.z - 0.65).abs() < 1e-4, "box at z = {}", pose.translation.z);
    assert!(v.norm() < 1e-6 && w.norm() < 1e-6, "box still moves: {v}, {w}");
    // The plate felt the box and did not turn.
    let robot = &world.robots()[0];
    let lift: f64 = robot.contacts().iter().map(|c| -c.force.z).sum();
    assert!((lift - 4.0 * 9.81).abs() < 1e-6 * 4.0 * 9.81, "the plate carries {lift} N");
    assert!(robot.state().q[0].abs() < 1e-10, "the plate turned by {}", robot.state().q[0]);
}

/// A world of step `DT` and the planar arm `rp_arm` (no collision shapes) simulated by
/// `integrator` with step `dt`, and what adding it gave.
fn rp_arm_world(integrator: Integrator, dt: f64) -> (World, Result<usize, WorldError>) {
    let description = Description::builtin("rp_arm").expect("builtin");
    let mut world = World::new(DT, description.model().gravity()).expect("world");
    let detector =
        RobotDetector::from_robot(&description.robot, &description.collision, MeshMode::ConvexHull).expect("shapes");
    let simulator = Simulator::new(description.model().clone(), integrator, dt).expect("simulator");
    let state = SimState::new(description.initial_q.clone(), description.initial_qd.clone());
    let added = world.add_robot(simulator, state, detector);
    (world, added)
}

#[test]
fn a_world_refuses_a_robot_with_another_step() {
    let (_, added) = rp_arm_world(Integrator::Rk4, 2e-3);
    let error = added.expect_err("refused");
    assert!(matches!(error, WorldError::StepMismatch { robot_dt: 2e-3, world_dt: DT, .. }), "{error}");
    assert!(matches!(World::new(0.0, Vector3::zeros()), Err(WorldError::BadStep { dt: 0.0 })));
}

#[test]
fn dormand_prince_is_refused_with_the_simulator_s_error() {
    let (mut world, added) = rp_arm_world(Integrator::DormandPrince { rtol: 1e-8, atol: 1e-10 }, DT);
    added.expect("robot");
    let error = world.step().expect_err("refused");
    assert_eq!(error, WorldError::Sim(lagrange::simulate::SimError::ContactNeedsFixedStep), "{error}");
}

#[test]
fn a_rapier_box_rests_on_the_world_s_ground() {
    let mut world = World::new(DT, Vector3::new(0.0, 0.0, -9.81)).expect("world");
    world.set_ground(Ground { height: -1.0, surface: Surface::DEFAULT }).expect("ground");
    let drop = Transform::from_translation(Vector3::new(5.0, 0.0, 0.0));
    world.add_body(FreeBody::cuboid(Vector3::new(0.2, 0.4, 0.1), 500.0, drop)).expect("box");
    for _ in 0..2000 {
        world.step().expect("steps");
    }
    let z = world.body_pose(0).expect("body").translation.z;
    let (v, w) = world.body_velocity(0).expect("body");
    // Rapier's own contact: it leaves ~0.1 mm of penetration and ~1e-4 of jitter.
    assert!((z - (-1.0 + 0.05)).abs() < 2e-4, "box at z = {z}");
    assert!(v.norm() < 1e-3 && w.norm() < 1e-3, "box still moves: {v}, {w}");
}

#[test]
fn a_free_robot_and_a_rapier_box_conserve_momentum_through_their_contact_in_zero_gravity() {
    // A 1.5 kg floating ball (r = 0.1 m) thrown at a 0.2 m rapier box of 1 kg,
    // off-centre so both spin. rapier's bodies are f32: momentum to 1e-6 relative.
    let urdf = r#"<robot name="ball"><link name="body">
      <inertial><mass value="1.5"/><inertia ixx="0.006" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.006"/></inertial>
      <collision><geometry><sphere radius="0.1"/></geometry></collision></link></robot>"#;
    let description = load_urdf("ball", urdf).with_floating_base().expect("floats");
    let model = description.model().with_gravity(Vector3::zeros());
    let mut world = World::new(DT, Vector3::zeros()).expect("world");
    let box_at = Transform::from_translation(Vector3::new(0.5, 0.06, 0.0));
    let body = world.add_body(FreeBody::cuboid(Vector3::new(0.2, 0.2, 0.2), 125.0, box_at)).expect("box");
    let detector =
        RobotDetector::from_robot(&description.robot, &description.collision, MeshMode::ConvexHull).expect("shapes");
    let simulator = Simulator::new(model.clone(), Integrator::Rk4, DT).expect("simulator");
    let mut q = lagrange::configuration::neutral(&model);
    q[0] = 0.0;
    let mut qd = DVector::zeros(6);
    qd[0] = 1.0;
    world.add_robot(simulator, SimState::new(q, qd), detector).expect("robot");
    let momentum = |world: &World| {
        let robot = &world.robots()[0];
        let mut data = lagrange::Data::new(&model);
        let h = lagrange::centroidal_momentum(&model, &mut data, &robot.state().q, &robot.state().qd);
        let (v, _) = world.body_velocity(body).expect("box velocity");
        h.linear + v * world.body_mass(body).expect("box mass")
    };
    let p0 = momentum(&world);
    let mut touched = false;
    for _ in 0..600 {
        world.step().expect("steps");
        touched |= !world.robots()[0].contacts().is_empty();
    }
    let p = momentum(&world);
    let error = (p - p0).norm() / p0.norm();
    eprintln!("ball against rapier box: momentum off by {error:.1e} (relative)");
    assert!(touched, "they collided");
    assert!(world.body_velocity(body).expect("velocity").0.x > 0.1, "the box was pushed");
    assert!(error < 1e-6, "momentum changed by {error}");
}

#[test]
fn a_robot_stepped_outside_the_world_moves_as_one_inside_it() {
    // The turntable with a box dropped on its plate: once as the world's own robot, once
    // stepped by the caller between `begin_step` and `end_step`.
    let description = load_urdf("turntable", TURNTABLE);
    let drop = Transform::from_translation(Vector3::new(0.3, -0.05, 0.7));
    let body = FreeBody::at_rest(SharedShape::cuboid(0.1, 0.1, 0.1), 500.0, drop);
    let mut inside = world_with(&description, &[0.0]);
    inside.add_body(body.clone()).expect("box");
    let mut outside = World::new(DT, description.model().gravity()).expect("world");
    outside.add_body(body).expect("box");
    let mut detector =
        RobotDetector::from_robot(&description.robot, &description.collision, MeshMode::ConvexHull).expect("shapes");
    outside.attach(&mut detector).expect("attached");
    let mut simulator = Simulator::new(description.model().clone(), Integrator::SemiImplicitEuler, DT).expect("sim");
    let mut state = SimState::new(DVector::from_column_slice(&[0.0]), DVector::zeros(1));
    let mut touched = false;
    for _ in 0..500 {
        inside.step().expect("steps");
        outside.begin_step();
        outside.place_free_shapes(&mut detector);
        simulator.step_with_contacts(&mut state, &mut detector, outside.external_bodies_mut()).expect("steps");
        outside.end_step();
        touched |= !simulator.contacts().is_empty();
    }
    assert!(touched, "the box reached the plate");
    assert_eq!(inside.body_pose(0), outside.body_pose(0));
    assert_eq!(inside.robots()[0].state().qd, state.qd);
    assert_eq!(inside.time(), outside.time());
}
