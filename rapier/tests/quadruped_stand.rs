//! The bundled Solo-12 quadruped (a floating base) dropped onto the ground in a crouch,
//! standing under joint PD: after 2 s its base stands at the height its forward
//! kinematics gives for its feet on the ground (the lowest point of the foot hulls at
//! z = 0) at the measured joint angles within 2 mm, and its base is level within 1°.
//!
//! The gains are stiff enough for the 1° (kp 20 N m/rad, kd 0.5 N m s/rad; at kp 5 the
//! hind legs, which carry more of the body whose centre of mass is 16 mm behind the
//! base centre, sag by about 2°).

use lagrange::simulate::{Gains, Integrator};
use lagrange_rapier::scene::solo::standing_world;
use nalgebra::{UnitQuaternion, Vector3};

const DT: f64 = 1e-3;

#[test]
fn the_quadruped_stands_on_its_feet_at_the_height_its_kinematics_gives() {
    let mut world = standing_world(DT, Integrator::Rk4, 0.25, Gains { kp: 20.0, kd: 0.5 }, false).unwrap();
    let model = world.robots()[0].simulator().model().clone();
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
