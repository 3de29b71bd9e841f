//! Graph → tree on small synthetic multibody graphs, written as first-generation
//! files: loop cutting, joint order, reversed joints, grounds, disconnected bodies.

mod common;

use std::path::Path;

use lagrange::{Data, forward_kinematics};
use lagrange_cad::simscape::{SimscapeOptions, parse_str};
use lagrange_cad::{ImportError, Robot, WarningKind};
use nalgebra::{DVector, Rotation3, Vector3};

/// A body: name, whether it is a ground, \[mm\] position of its CG and CS1.
struct B(&'static str, bool, [f64; 3]);
/// A joint: base, follower, primitive, axis.
struct J(&'static str, &'static str, &'static str, [f64; 3]);

fn frame(name: &str, reference: Option<usize>, p: [f64; 3]) -> String {
    let r = reference.map(|r| format!(" ref=\"{r}\"")).unwrap_or_default();
    format!(
        "<Frame{r}><name>\"{name}\"</name><position>{},{},{}</position><positionOrigin>\"WORLD\"</positionOrigin>\
         <positionReferenceFrame>\"WORLD\"</positionReferenceFrame><positionUnits>\"mm\"</positionUnits>\
         <orientation>1,0,0,0,1,0,0,0,1</orientation><orientationType>\"3x3 Transform\"</orientationType>\
         <orientationUnits>\"rad\"</orientationUnits><orientationReferenceFrame>\"WORLD\"</orientationReferenceFrame></Frame>\n",
        p[0], p[1], p[2]
    )
}

/// The file of a graph; joint frames sit at the follower's CG.
fn file(bodies: &[B], joints: &[J]) -> String {
    let at = |name: &str| bodies.iter().find(|b| b.0 == name).map_or([0.0; 3], |b| b.2);
    let mut frames: Vec<Vec<String>> = bodies.iter().map(|_| Vec::new()).collect();
    let mut joint_text = String::new();
    for (k, J(base, follower, primitive, axis)) in joints.iter().enumerate() {
        let (rb, rf) = (2 * k + 1, 2 * k + 2);
        for (body, r) in [(base, rb), (follower, rf)] {
            if let Some(i) = bodies.iter().position(|b| b.0 == *body) {
                let name = format!("CS{}", frames[i].len() + 2);
                frames[i].push(frame(&name, Some(r), at(follower)));
            }
        }
        joint_text += &format!(
            "<SimpleJoint><name>\"{base}--{follower}\"</name>\
             <base><JointSide><connection><Frame ref=\"{rb}\"></Frame></connection></JointSide></base>\
             <follower><JointSide><connection><Frame ref=\"{rf}\"></Frame></connection></JointSide></follower>\
             <primitives><Primitive><name>\"{primitive}\"</name><referenceFrame>\"WORLD\"</referenceFrame>\
             <axis>{},{},{}</axis></Primitive></primitives></SimpleJoint>\n",
            axis[0], axis[1], axis[2]
        );
    }
    let (mut body_text, mut ground_text) = (String::new(), String::new());
    for (B(name, is_ground, p), frames) in bodies.iter().zip(&frames) {
        if *is_ground {
            let own = frames.first().cloned().unwrap_or_else(|| frame("CS1", None, *p));
            ground_text += &format!("<Ground><name>\"{name}\"</name><frame>{own}</frame></Ground>\n");
        } else {
            body_text += &format!(
                "<Body><name>\"{name}\"</name><mass>1</mass><massUnits>\"kg\"</massUnits>\
                 <inertia>0.01,0,0,0,0.01,0,0,0,0.01</inertia><inertiaUnits>\"kg*m^2\"</inertiaUnits>\
                 <frames>{}{}{}</frames></Body>\n",
                frame("CG", None, *p),
                frame("CS1", None, *p),
                frames.concat()
            );
        }
    }
    format!(
        "<PhysicalModelingXMLFile><name>\"graph\"</name><SimMechanics>\n<bodies>\n{body_text}</bodies>\n\
         <joints>\n{joint_text}</joints>\n<grounds>\n{ground_text}</grounds>\n</SimMechanics></PhysicalModelingXMLFile>\n"
    )
}

fn robot(bodies: &[B], joints: &[J]) -> Robot {
    parse_str(&file(bodies, joints), Path::new("graph.xml"), &SimscapeOptions::default())
        .unwrap_or_else(|e| panic!("{e}"))
}

fn joint_names(robot: &Robot) -> Vec<&str> {
    robot.model.joints().iter().map(|j| j.name.as_str()).collect()
}

const Z: [f64; 3] = [0.0, 0.0, 1.0];

#[test]
fn a_triangle_loop_is_cut_at_the_joint_found_last() {
    let bodies = [
        B("G", true, [0.0; 3]),
        B("A", false, [100.0, 0.0, 0.0]),
        B("B", false, [200.0, 0.0, 0.0]),
        B("C", false, [150.0, 80.0, 0.0]),
    ];
    let joints = [
        J("G", "A", "revolute", Z),
        J("A", "B", "revolute", Z),
        J("B", "C", "revolute", Z),
        J("C", "A", "revolute", Z),
    ];
    let robot = robot(&bodies, &joints);
    let cut: Vec<_> = robot.report.of_kind(WarningKind::ClosedLoop).collect();
    assert_eq!(cut.len(), 1, "{:?}", robot.report.warnings);
    assert_eq!(cut[0].element, "<SimpleJoint name=\"B--C\">");
    assert!(cut[0].message.contains("B → A → C → B"), "{}", cut[0].message);
    assert!(cut[0].message.contains("closed by a revolute loop-closure constraint (5 rows)"), "{}", cut[0].message);
    assert_eq!(joint_names(&robot), ["G--A", "A--B", "C--A"]);
    let closure = &robot.model.loops()[0].spec;
    assert_eq!((closure.name.as_str(), closure.link_a.as_str(), closure.link_b.as_str()), ("B--C", "B", "C"));
    assert_eq!(robot.report.warnings.len(), 1);
}

#[test]
fn joints_are_depth_first_siblings_in_document_order() {
    let bodies = [
        B("G", true, [0.0; 3]),
        B("Base", false, [0.0; 3]),
        B("A", false, [100.0, 0.0, 0.0]),
        B("B", false, [200.0, 0.0, 0.0]),
        B("C", false, [0.0, 100.0, 0.0]),
        B("D", false, [300.0, 0.0, 0.0]),
    ];
    let joints = [
        J("G", "Base", "weld", Z),
        J("Base", "A", "revolute", Z),
        J("A", "B", "revolute", Z),
        J("Base", "C", "prismatic", Z),
        J("B", "D", "revolute", Z),
    ];
    let robot = robot(&bodies, &joints);
    assert_eq!(joint_names(&robot), ["Base--A", "A--B", "B--D", "Base--C"]);
    assert!(robot.report.warnings.is_empty(), "{:?}", robot.report.warnings);
}

#[test]
fn a_reversed_joint_keeps_the_files_sign_of_q() {
    // The ground is the follower: it turns by +q about z relative to A, so A turns by −q.
    let bodies = [B("G", true, [0.0; 3]), B("A", false, [100.0, 0.0, 0.0])];
    let robot = robot(&bodies, &[J("A", "G", "revolute", Z)]);
    assert_eq!(robot.model.nv(), 1);
    let mut data = Data::new(&robot.model);
    let q = 0.3;
    forward_kinematics(&robot.model, &mut data, &DVector::from_element(1, q));
    let com = data.x_world_body[1].transform_point(&robot.model.inertia(1).com());
    // The joint sits at the follower's CG, the world origin here.
    let expected = Rotation3::from_axis_angle(&Vector3::z_axis(), -q) * Vector3::new(0.1, 0.0, 0.0);
    assert!((com - expected).norm() < 1e-12, "{com:?} vs {expected:?}");
}

#[test]
fn a_disconnected_body_is_welded_with_a_warning() {
    let bodies = [B("G", true, [0.0; 3]), B("A", false, [100.0, 0.0, 0.0]), B("Loose", false, [0.0, 0.0, 500.0])];
    let robot = robot(&bodies, &[J("G", "A", "revolute", Z)]);
    assert_eq!(robot.model.nv(), 1);
    let inferred: Vec<_> = robot.report.of_kind(WarningKind::InferredJoint).collect();
    assert_eq!(inferred.len(), 1);
    assert!(inferred[0].message.contains("`Loose`"), "{}", inferred[0].message);
    // Welded to the world at its export pose.
    let loose = robot.model.frames().iter().find(|f| f.name == "Loose").map(|f| (f.body, f.x_body_frame));
    let (body, x) = loose.unwrap_or_else(|| panic!("no frame Loose"));
    assert_eq!(body, 0);
    assert!((x.translation - Vector3::new(0.0, 0.0, 0.5)).norm() < 1e-15);
}

#[test]
fn further_grounds_are_part_of_the_world() {
    let bodies = [
        B("G1", true, [0.0; 3]),
        B("G2", true, [0.0, 0.0, 1000.0]),
        B("A", false, [100.0, 0.0, 0.0]),
        B("B", false, [0.0, 0.0, 900.0]),
    ];
    let robot = robot(&bodies, &[J("G1", "A", "revolute", Z), J("G2", "B", "revolute", Z)]);
    assert_eq!(robot.model.nv(), 2);
    assert!(robot.report.warnings.is_empty(), "{:?}", robot.report.warnings);
    // A joint to a further ground closes a loop through the world, even when the
    // ground comes later in the file.
    let bodies = [B("G1", true, [0.0; 3]), B("A", false, [100.0, 0.0, 0.0]), B("G2", true, [0.0, 0.0, 1000.0])];
    let robot = self::robot(&bodies, &[J("G1", "A", "revolute", Z), J("A", "G2", "revolute", Z)]);
    let cut: Vec<_> = robot.report.of_kind(WarningKind::ClosedLoop).collect();
    assert_eq!(cut.len(), 1);
    assert_eq!(cut[0].element, "<SimpleJoint name=\"A--G2\">");
    assert!(cut[0].message.contains("A → G1 → G2 → A"), "{}", cut[0].message);
}

#[test]
fn a_loop_of_welds_is_cut_harmlessly() {
    let bodies = [
        B("G", true, [0.0; 3]),
        B("A", false, [100.0, 0.0, 0.0]),
        B("B", false, [200.0, 0.0, 0.0]),
        B("C", false, [200.0, 50.0, 0.0]),
    ];
    let joints = [J("G", "A", "revolute", Z), J("A", "B", "weld", Z), J("B", "C", "weld", Z), J("C", "A", "weld", Z)];
    let robot = robot(&bodies, &joints);
    let cut: Vec<_> = robot.report.of_kind(WarningKind::ClosedLoop).collect();
    assert_eq!(cut.len(), 1);
    assert!(cut[0].message.contains("changes nothing"), "{}", cut[0].message);
    assert_eq!(robot.model.nv(), 1);
    // With a revolute in the loop, the cut matters.
    let joints =
        [J("G", "A", "revolute", Z), J("A", "B", "revolute", Z), J("B", "C", "weld", Z), J("C", "A", "weld", Z)];
    let robot = self::robot(&bodies, &joints);
    assert!(robot.report.of_kind(WarningKind::ClosedLoop).all(|w| w.message.contains("closed by a weld loop-closure")));
    assert_eq!(robot.model.loops().len(), 1);
}

#[test]
fn a_joint_from_a_body_to_itself_is_a_loop() {
    let bodies = [B("G", true, [0.0; 3]), B("A", false, [100.0, 0.0, 0.0])];
    let robot = robot(&bodies, &[J("G", "A", "revolute", Z), J("A", "A", "revolute", Z)]);
    assert_eq!(robot.model.nv(), 1);
    assert_eq!(robot.report.of_kind(WarningKind::ClosedLoop).count(), 1);
    // On one body it closes nothing: no closure.
    assert!(robot.model.loops().is_empty());
}

#[test]
fn two_bodies_with_one_name_are_an_error() {
    let bodies = [B("G", true, [0.0; 3]), B("A", false, [100.0, 0.0, 0.0]), B("A", false, [200.0, 0.0, 0.0])];
    let text = file(&bodies, &[J("G", "A", "revolute", Z)]);
    let e = parse_str(&text, Path::new("graph.xml"), &SimscapeOptions::default()).err();
    assert!(matches!(&e, Some(ImportError::DuplicateName { kind: "body", name, .. }) if name == "A"), "{e:?}");
}

#[test]
fn an_empty_model_is_an_error() {
    let e = parse_str(&file(&[], &[]), Path::new("graph.xml"), &SimscapeOptions::default()).err();
    assert!(matches!(&e, Some(ImportError::RootCount { .. })), "{e:?}");
}

#[test]
fn a_model_without_ground_floats_at_its_export_pose() {
    let bodies = [B("A", false, [100.0, 0.0, 0.0]), B("B", false, [200.0, 50.0, 0.0])];
    let robot = robot(&bodies, &[J("A", "B", "revolute", Z)]);
    let model = &robot.model;
    assert!(model.has_floating_base());
    assert_eq!((model.nq(), model.nv()), (8, 7));
    assert_eq!(joint_names(&robot), [lagrange::ROOT_JOINT, "A--B"]);
    let inferred: Vec<_> = robot.report.of_kind(WarningKind::InferredJoint).collect();
    assert_eq!(inferred.len(), 1);
    let warning = inferred[0];
    assert_eq!(warning.element, "<Body name=\"A\">");
    assert!((model.total_mass() - 2.0).abs() < 1e-15);
    assert_eq!(
        warning.message,
        "the model has no ground, so it floats: a free-flyer `root_joint` joins body `A` to the world at its export pose"
    );
    // The neutral configuration is the export pose: B's centre of mass where the file puts it.
    let mut data = Data::new(model);
    let q = lagrange::configuration::neutral(model);
    forward_kinematics(model, &mut data, &q);
    let com = data.x_world_body[2].transform_point(&model.inertia(2).com());
    assert!((com - Vector3::new(0.2, 0.05, 0.0)).norm() < 1e-12, "{com:?}");
}
