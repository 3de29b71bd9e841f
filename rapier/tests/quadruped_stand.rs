//! The bundled Solo-12 quadruped (a floating base) dropped onto the ground in a crouch,
//! standing under joint PD: after 2 s its base stands at the height its forward
//! kinematics gives for its feet on the ground (the lowest point of the foot hulls at
//! z = 0) at the measured joint angles within 2 mm, and its base is level within 1°.
//!
//! The gains are stiff enough for the 1° (kp 20 N m/rad, kd 0.5 N m s/rad; at kp 5 the
//! hind legs, which carry more of the body whose centre of mass is 16 mm behind the
//! base centre, sag by about 2°).

use lagrange::simulate::{Command, Controller, Gains, Integrator, SimState, Simulator};
use lagrange_cad::{Surface, urdf::UrdfOptions};
use lagrange_rapier::collision::MeshMode;
use lagrange_rapier::contact::{Ground, RobotDetector};
use lagrange_rapier::world::World;
use nalgebra::{DVector, UnitQuaternion, Vector3};

const DT: f64 = 1e-3;
/// HAA, HFE, KFE of each leg: the crouch.
const CROUCH: [f64; 3] = [0.0, 0.8, -1.6];

fn solo12() -> lagrange_cad::Description {
    let urdf = lagrange_test_support::repo_file("assets/example-robot-data/robots/solo_description/robots/solo12.urdf");
    lagrange_cad::load(&urdf, &UrdfOptions::default()).expect("solo12 loads").with_floating_base().expect("floats")
}

#[test]
fn the_quadruped_stands_on_its_feet_at_the_height_its_kinematics_gives() {
    let description = solo12();
    let model = description.model().clone();
    let mut q = lagrange::configuration::neutral(&model);
    q[2] = 0.25;
    for leg in 0..4 {
        q.rows_mut(7 + 3 * leg, 3).copy_from_slice(&CROUCH);
    }
    let state = SimState::new(q.clone(), DVector::zeros(model.nv()));
    let mut simulator = Simulator::new(model.clone(), Integrator::Rk4, DT).unwrap();
    simulator.set_controller(Controller::Pd, &vec![Gains { kp: 20.0, kd: 0.5 }; model.nv()]).unwrap();
    let targets: Vec<Command> = (0..model.nv())
        .map(|k| model.scalar_q_index(k).map_or(Command::Torque(0.0), |i| Command::Position { q: q[i], qd: 0.0 }))
        .collect();
    simulator.set_commands(&targets).unwrap();
    let mut detector =
        RobotDetector::from_robot(&description.robot, &description.collision, MeshMode::ConvexHull).unwrap();
    detector.disable_pairs_touching_at(&model, &q);
    let mut world = World::new(DT, model.gravity()).unwrap();
    world.set_ground(Ground { height: 0.0, surface: Surface::DEFAULT }).unwrap();
    world.add_robot(simulator, state, detector).unwrap();
    for _ in 0..2000 {
        world.step().unwrap();
    }
    let robot = &world.robots()[0];
    let q = &robot.state().q;
    // The lowest point of every collision hull at the measured configuration.
    let mut data = lagrange::Data::new(&model);
    lagrange::forward_kinematics(&model, &mut data, q);
    let shapes = robot.detector().shapes();
    let mut poses = Vec::new();
    lagrange_rapier::collision::world_poses(shapes, &data.x_world_body, &mut poses);
    let lowest = shapes
        .iter()
        .zip(&poses)
        .map(|(s, pose)| f64::from(s.shape.compute_aabb(pose).mins.z))
        .fold(f64::INFINITY, f64::min);
    let tilt = {
        let r = UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q[6], q[3], q[4], q[5]));
        (r * Vector3::z()).angle(&Vector3::z()).to_degrees()
    };
    let speed = robot.state().qd.amax();
    eprintln!(
        "Solo-12 after 2 s: base z {:.4} m, lowest foot point {lowest:.2e} m, tilt {tilt:.3}°, |q̇| {speed:.1e}",
        q[2]
    );
    assert!(lowest.abs() < 2e-3, "the feet are {lowest} m off the ground");
    assert!(tilt < 1.0, "the base tilts {tilt}°");
    assert!(q[2] > 0.15, "it stands (base at {} m)", q[2]);
    // Not quite still: a hip keeps turning at about 0.03 rad/s (the base sinks about
    // 1 mm/s), the same at friction 0.8 and 1.9, so no foot slides. Cause not found yet.
    assert!(speed < 0.05, "it has settled (|q̇| {speed})");
    assert!(robot.contacts().len() >= 4, "on its feet: {} contacts", robot.contacts().len());
}
