//! The contact detector allocates nothing once every shape pair has been in contact:
//! a counting global allocator (per thread) sees zero allocations over detections of a
//! box on the ground against a static box and a free ball, and of a folded arm's
//! self-collision.

mod common;

use common::{floating, folding_arm};
use lagrange::contact::{ContactDetector, Touches};
use lagrange::{Data, Transform, forward_kinematics};
use lagrange_cad::Surface;
use lagrange_rapier::collision::MeshMode;
use lagrange_rapier::contact::{FreeShape, Ground, RobotDetector, WorldShape};
use lagrange_test_support::allocations::{Counting, allocations_in};
use nalgebra::{DVector, Vector3};
use parry3d::shape::SharedShape;

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn detection_allocates_nothing_after_the_first() {
    let cube = floating("alloc_box", r#"<box size="0.5 0.5 0.5"/>"#);
    let mut detector = RobotDetector::from_robot(&cube.robot, &cube.collision, MeshMode::ConvexHull).expect("builds");
    detector.set_ground(Some(Ground { height: 0.0, surface: Surface::DEFAULT })).expect("ground");
    let wall = Transform::from_translation(Vector3::new(0.75 - 1e-3, 0.0, 0.25));
    let wall = WorldShape { shape: SharedShape::cuboid(0.5, 0.5, 0.5), x_world_shape: wall, surface: Surface::DEFAULT };
    detector.add_static(wall).expect("static");
    let ball = Transform::from_translation(Vector3::new(-0.5 + 1e-3, 0.0, 0.25));
    let ball = FreeShape { body: 0, shape: SharedShape::ball(0.25), x_world_shape: ball, surface: Surface::DEFAULT };
    detector.add_free(ball).expect("free");

    let arm = folding_arm("alloc_arm");
    let mut arm_detector = RobotDetector::from_robot(&arm.robot, &arm.collision, MeshMode::ConvexHull).expect("builds");

    let (mut cube_data, mut arm_data) = (Data::new(cube.model()), Data::new(arm.model()));
    let mut contacts = Vec::new();
    let mut q_cube = DVector::from_vec(vec![0.0, 0.0, 0.25 - 1e-3, 0.0, 0.0, 0.0, 1.0]);
    let mut q_arm = DVector::from_vec(vec![0.3, std::f64::consts::PI - 0.6]);
    let mut run = |contacts: &mut Vec<_>, k: usize| {
        q_cube[2] = 0.25 - 1e-3 * (1.0 + 0.1 * k as f64);
        q_arm[0] = 0.3 + 1e-3 * k as f64;
        forward_kinematics(cube.model(), &mut cube_data, &q_cube);
        forward_kinematics(arm.model(), &mut arm_data, &q_arm);
        contacts.clear();
        detector.detect(cube.model(), &cube_data, 5e-3, contacts);
        arm_detector.detect(arm.model(), &arm_data, 5e-3, contacts);
    };
    run(&mut contacts, 0);
    let seen = |t: Touches| contacts.iter().any(|c| c.touches == t);
    assert!(seen(Touches::Static) && seen(Touches::External(0)), "{contacts:?}");
    assert!(contacts.iter().any(|c| c.body == 2), "the arm's self-collision");
    let allocations = allocations_in(|| {
        for k in 1..20 {
            run(&mut contacts, k);
        }
    });
    assert_eq!(allocations, 0, "{allocations} allocations in 19 detections");
}
