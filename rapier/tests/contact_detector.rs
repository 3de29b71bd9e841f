//! The contact detector's contacts: a box flat on the ground gives its four corners, a
//! ball one point, nothing lies beyond the margin, non-adjacent links collide and
//! adjacent ones are never tested, a free body's contacts name its index.
//!
//! Tolerances: ground contacts are computed in `f64` from `f64` poses (the shapes'
//! dimensions, 0.25 m and 0.5 m here, are exact in `f32`), so their distances and points
//! hold to 1e-12 m; contacts between two shapes come from parry3d's `f32` narrow phase
//! and hold to 1e-6 m.

mod common;

use common::{floating, folding_arm};
use lagrange::contact::{Contact, ContactDetector, Touches};
use lagrange::{Data, Transform, forward_kinematics};
use lagrange_cad::{Description, Surface};
use lagrange_rapier::collision::MeshMode;
use lagrange_rapier::contact::{FreeShape, Ground, RobotDetector, WorldShape, combine};
use nalgebra::{DVector, Vector3};
use parry3d::shape::SharedShape;

/// \[m\] tolerance of what is computed in `f64`.
const F64_ABS: f64 = 1e-12;
/// \[m\] tolerance of what parry3d computes in `f32` (positions of order 1 m).
const F32_ABS: f64 = 1e-6;
/// \[m\] the core's default margin.
const MARGIN: f64 = 5e-3;

/// The detector's contacts with the robot at `q`.
fn detect(description: &Description, detector: &mut RobotDetector, q: &[f64]) -> Vec<Contact> {
    let model = description.model();
    let mut data = Data::new(model);
    forward_kinematics(model, &mut data, &DVector::from_column_slice(q));
    let mut contacts = Vec::new();
    detector.detect(model, &data, MARGIN, &mut contacts);
    contacts
}

fn ground(height: f64) -> Ground {
    Ground { height, surface: Surface { friction: 0.6, restitution: 0.2 } }
}

#[test]
fn a_box_flat_on_the_ground_touches_at_its_four_corners() {
    let robot = floating("cube", r#"<box size="0.5 0.5 0.5"/>"#);
    let mut detector = RobotDetector::from_robot(&robot.robot, &robot.collision, MeshMode::ConvexHull).expect("builds");
    detector.set_ground(Some(ground(0.1))).expect("ground");
    for gap in [1e-3, -2e-3] {
        let (x, y) = (0.3, -0.7);
        let contacts = detect(&robot, &mut detector, &[x, y, 0.1 + 0.25 + gap, 0.0, 0.0, 0.0, 1.0]);
        assert_eq!(contacts.len(), 4, "{contacts:?}");
        let mut corners: Vec<(f64, f64)> = contacts.iter().map(|c| (c.point.x - x, c.point.y - y)).collect();
        corners.sort_by(|a, b| a.partial_cmp(b).expect("finite"));
        let expected = [(-0.25, -0.25), (-0.25, 0.25), (0.25, -0.25), (0.25, 0.25)];
        for (c, e) in corners.iter().zip(expected) {
            assert!((c.0 - e.0).abs() < F64_ABS && (c.1 - e.1).abs() < F64_ABS, "{c:?} vs {e:?}");
        }
        let surface = combine(Surface::DEFAULT, ground(0.0).surface);
        for c in &contacts {
            assert_eq!(c.body, 1);
            assert_eq!(c.touches, Touches::Static);
            assert_eq!(c.normal, Vector3::z());
            assert!((c.distance - gap).abs() < F64_ABS, "{} vs {gap}", c.distance);
            // Halfway between the box's bottom (0.1 + gap) and the plane (0.1).
            assert!((c.point.z - (0.1 + 0.5 * gap)).abs() < F64_ABS);
            assert_eq!((c.friction, c.restitution), (surface.friction, surface.restitution));
        }
    }
    // The average of 0.8 and 0.6, of 0 and 0.2.
    assert!((combine(Surface::DEFAULT, ground(0.0).surface).friction - 0.7).abs() < F64_ABS);
    assert!((combine(Surface::DEFAULT, ground(0.0).surface).restitution - 0.1).abs() < F64_ABS);
}

#[test]
fn a_ball_touches_the_ground_at_one_point_at_its_height_less_its_radius() {
    let robot = floating("ball", r#"<sphere radius="0.25"/>"#);
    let mut detector = RobotDetector::from_robot(&robot.robot, &robot.collision, MeshMode::ConvexHull).expect("builds");
    detector.set_ground(Some(ground(-0.5))).expect("ground");
    let height = 0.25 - 0.5 + 3e-3;
    let contacts = detect(&robot, &mut detector, &[0.2, 0.1, height, 0.1, 0.2, 0.3, 0.927_361_849_549_570_3]);
    assert_eq!(contacts.len(), 1, "{contacts:?}");
    let c = contacts[0];
    assert!((c.distance - (height - 0.25 - -0.5)).abs() < F64_ABS, "{}", c.distance);
    assert!((c.point - Vector3::new(0.2, 0.1, -0.5 + 1.5e-3)).norm() < F64_ABS, "{}", c.point);
    assert_eq!(c.normal, Vector3::z());
}

#[test]
fn nothing_is_reported_beyond_the_margin() {
    let robot = floating("far_cube", r#"<box size="0.5 0.5 0.5"/>"#);
    let mut detector = RobotDetector::from_robot(&robot.robot, &robot.collision, MeshMode::ConvexHull).expect("builds");
    detector.set_ground(Some(ground(0.0))).expect("ground");
    let table = SharedShape::cuboid(1.0, 1.0, 0.5);
    let x_world_table = Transform::from_translation(Vector3::new(3.0, 0.0, 0.0));
    detector
        .add_static(WorldShape { shape: table, x_world_shape: x_world_table, surface: Surface::DEFAULT })
        .expect("static");
    // 1 mm beyond the margin above the ground, 1 mm beyond it from the table's side.
    let x = 3.0 - 1.0 - 0.25 - MARGIN - 1e-3;
    assert!(detect(&robot, &mut detector, &[x, 0.0, 0.25 + MARGIN + 1e-3, 0.0, 0.0, 0.0, 1.0]).is_empty());
    // Within it, both are found: 4 corners on the ground, a face against the table's.
    let x = 3.0 - 1.0 - 0.25 - 2e-3;
    let contacts = detect(&robot, &mut detector, &[x, 0.0, 0.25 + 1e-3, 0.0, 0.0, 0.0, 1.0]);
    let side: Vec<&Contact> = contacts.iter().filter(|c| c.normal.x < -0.5).collect();
    assert_eq!(contacts.len() - side.len(), 4);
    assert!(!side.is_empty());
    for c in side {
        assert!((c.normal - -Vector3::x()).norm() < F32_ABS, "{}", c.normal);
        assert!((c.distance - 2e-3).abs() < F32_ABS, "{}", c.distance);
        assert!((c.point.x - (3.0 - 1.0 - 1e-3)).abs() < F32_ABS, "{}", c.point);
    }
}

#[test]
fn a_forearm_folded_onto_the_base_collides_and_adjacent_links_are_not_tested() {
    let robot = folding_arm("folding");
    let mut detector = RobotDetector::from_robot(&robot.robot, &robot.collision, MeshMode::ConvexHull).expect("builds");
    // Only the base (world, body 0) and the forearm (body 2) are not joined.
    let bodies: Vec<[usize; 2]> =
        detector.self_pairs().iter().map(|[i, j]| [detector.shapes()[*i].body, detector.shapes()[*j].body]).collect();
    assert_eq!(bodies, vec![[0, 2]]);
    // Straight up: the upper arm's shape touches the base's, but they are joined.
    assert!(detect(&robot, &mut detector, &[0.0, 0.0]).is_empty());
    // Shoulder tilted by θ about y, elbow folded by π − 2θ: the forearm comes back down
    // along (sin θ, 0, −cos θ) and its far end's lower edge (x = +0.05 in the forearm)
    // sinks 0.05 sin θ below the base's top face, z = 0.1.
    let theta: f64 = 0.3;
    let contacts = detect(&robot, &mut detector, &[theta, std::f64::consts::PI - 2.0 * theta]);
    assert!(!contacts.is_empty());
    for c in &contacts {
        assert_eq!((c.body, c.touches), (2, Touches::Static), "{c:?}");
        assert!((c.normal - Vector3::z()).norm() < F32_ABS, "{}", c.normal);
    }
    let deepest = contacts.iter().map(|c| c.distance).fold(f64::INFINITY, f64::min);
    assert!((deepest - -0.05 * theta.sin()).abs() < F32_ABS, "{deepest}");
    // With a floating base the base is body 1, a robot body: the forearm (body 3)
    // touches it, and adjacent pairs are still left out.
    let robot = folding_arm("folding_floating").with_floating_base().expect("floats");
    let mut detector = RobotDetector::from_robot(&robot.robot, &robot.collision, MeshMode::ConvexHull).expect("builds");
    let bodies: Vec<[usize; 2]> =
        detector.self_pairs().iter().map(|[i, j]| [detector.shapes()[*i].body, detector.shapes()[*j].body]).collect();
    assert_eq!(bodies, vec![[1, 3]]);
    let q = [0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, theta, std::f64::consts::PI - 2.0 * theta];
    let contacts = detect(&robot, &mut detector, &q);
    assert!(!contacts.is_empty());
    for c in &contacts {
        assert_eq!((c.body, c.touches), (3, Touches::Robot(1)), "{c:?}");
        assert!((c.normal - Vector3::z()).norm() < F32_ABS, "{}", c.normal);
    }
    let deepest = contacts.iter().map(|c| c.distance).fold(f64::INFINITY, f64::min);
    assert!((deepest - -0.05 * theta.sin()).abs() < F32_ABS, "{deepest}");
}

#[test]
fn a_free_body_s_contacts_carry_its_index_and_push_the_robot_away_from_it() {
    let robot = floating("pushed", r#"<box size="0.5 0.5 0.5"/>"#);
    let mut detector = RobotDetector::from_robot(&robot.robot, &robot.collision, MeshMode::ConvexHull).expect("builds");
    let ball = |x: f64| FreeShape {
        body: 3,
        shape: SharedShape::ball(0.25),
        x_world_shape: Transform::from_translation(Vector3::new(x, 0.0, 1.0)),
        surface: Surface { friction: 0.2, restitution: 0.5 },
    };
    assert_eq!(detector.add_free(ball(5.0)).expect("free"), 0);
    assert!(detect(&robot, &mut detector, &[0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]).is_empty());
    // The ball 1 mm into the box's +x face.
    detector.free_shape_mut(0).expect("shape 0").x_world_shape = ball(0.5 - 1e-3).x_world_shape;
    let contacts = detect(&robot, &mut detector, &[0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
    assert_eq!(contacts.len(), 1, "{contacts:?}");
    let c = contacts[0];
    assert_eq!((c.body, c.touches), (1, Touches::External(3)));
    assert!((c.normal - -Vector3::x()).norm() < F32_ABS, "{}", c.normal);
    assert!((c.distance - -1e-3).abs() < F32_ABS, "{}", c.distance);
    assert!((c.point - Vector3::new(0.25 - 0.5e-3, 0.0, 1.0)).norm() < F32_ABS, "{}", c.point);
    assert!((c.friction - 0.5).abs() < F64_ABS && (c.restitution - 0.25).abs() < F64_ABS);
}
