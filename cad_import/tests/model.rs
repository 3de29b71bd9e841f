//! The model built from a URDF: inertias rotated into the link frame, joint order,
//! axes, placements, limits, friction and gravity as the file says.

use std::f64::consts::FRAC_PI_2;
use std::path::Path;

use lagrange::JointKind;
use lagrange_cad::Robot;
use lagrange_cad::urdf::{UrdfOptions, parse_str};
use nalgebra::{Matrix3, Vector3};

fn import(text: &str, options: &UrdfOptions) -> Robot {
    match parse_str(text, Path::new("m.urdf"), options) {
        Ok(robot) => robot,
        Err(e) => panic!("{e}"),
    }
}

const TOL: f64 = 1e-12;

#[test]
fn inertia_is_rotated_into_the_link_frame() {
    // The inertial frame is the link frame turned by +90° about z: its x axis is the
    // link's y axis, so ixx (about the inertial x) becomes the link's iyy.
    let text = format!(
        "<robot name=\"r\"><link name=\"a\"><inertial>\
         <origin xyz=\"0.1 0.2 0.3\" rpy=\"0 0 {FRAC_PI_2}\"/><mass value=\"2\"/>\
         <inertia ixx=\"1\" ixy=\"0.1\" ixz=\"0\" iyy=\"2\" iyz=\"0\" izz=\"3\"/></inertial></link></robot>"
    );
    let robot = import(&text, &UrdfOptions::default());
    let inertia = robot.model.inertia(0);
    assert!((inertia.mass - 2.0).abs() < TOL);
    assert!((inertia.com() - Vector3::new(0.1, 0.2, 0.3)).norm() < TOL);
    // Rz(90°) maps x → y, y → −x: [[iyy, −ixy, 0], [−ixy, ixx, 0], [0, 0, izz]].
    let expected = Matrix3::new(2.0, -0.1, 0.0, -0.1, 1.0, 0.0, 0.0, 0.0, 3.0);
    assert!((inertia.inertia_com() - expected).norm() < 1e-12, "{}", inertia.inertia_com());
}

#[test]
fn products_of_inertia_are_the_off_diagonal_entries_as_written() {
    let text = "<robot name=\"r\"><link name=\"a\"><inertial><mass value=\"1\"/>\
         <inertia ixx=\"1\" ixy=\"-0.1\" ixz=\"0.2\" iyy=\"2\" iyz=\"-0.3\" izz=\"3\"/></inertial></link></robot>";
    let robot = import(text, &UrdfOptions::default());
    let expected = Matrix3::new(1.0, -0.1, 0.2, -0.1, 2.0, -0.3, 0.2, -0.3, 3.0);
    assert!((robot.model.inertia(0).inertia_com() - expected).norm() < TOL);
}

#[test]
fn joints_are_depth_first_with_siblings_in_document_order() {
    // Document order: a_joint, b_joint (siblings under root), then c_joint below a.
    let link = |name: &str| {
        format!(
            "<link name=\"{name}\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>"
        )
    };
    let joint = |name: &str, parent: &str, child: &str| {
        format!(
            "<joint name=\"{name}\" type=\"continuous\"><parent link=\"{parent}\"/><child link=\"{child}\"/></joint>"
        )
    };
    let text = format!(
        "<robot name=\"r\">{}{}{}{}{}{}{}</robot>",
        link("c"),
        joint("b_joint", "root", "b"),
        link("root"),
        joint("c_joint", "a", "c"),
        link("a"),
        joint("a_joint", "root", "a"),
        link("b"),
    );
    let robot = import(&text, &UrdfOptions::default());
    let names: Vec<&str> = robot.model.joints().iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, ["b_joint", "a_joint", "c_joint"]);
}

#[test]
fn joint_placement_axis_kind_and_friction() {
    let text = "<robot name=\"r\"><link name=\"a\"/>\
        <link name=\"b\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>\
        <link name=\"c\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>\
        <joint name=\"slide\" type=\"prismatic\"><origin xyz=\"1 2 3\" rpy=\"0.1 0.2 0.3\"/><parent link=\"a\"/><child link=\"b\"/>\
          <axis xyz=\"0 0 2\"/><limit lower=\"-0.5\" upper=\"0.5\" effort=\"100\" velocity=\"1\"/><dynamics damping=\"0.7\" friction=\"0.2\"/></joint>\
        <joint name=\"turn\" type=\"continuous\"><parent link=\"b\"/><child link=\"c\"/></joint></robot>";
    let robot = import(text, &UrdfOptions::default());
    let [slide, turn] = robot.model.joints() else { panic!("two joints") };
    assert_eq!(slide.kind, JointKind::Prismatic);
    assert!((slide.axis.into_inner() - Vector3::z()).norm() < TOL);
    let expected = lagrange::Transform::from_xyz_rpy(Vector3::new(1.0, 2.0, 3.0), Vector3::new(0.1, 0.2, 0.3));
    assert!((slide.x_parent_joint.rotation - expected.rotation).norm() < TOL);
    assert!((slide.x_parent_joint.translation - expected.translation).norm() < TOL);
    let limits = slide.limits.expect("limits");
    assert_eq!((limits.lower, limits.upper, limits.enforced), (-0.5, 0.5, true));
    assert_eq!((slide.effort_limit, slide.velocity_limit), (Some(100.0), Some(1.0)));
    assert_eq!((slide.dynamics.damping, slide.dynamics.friction), (0.7, 0.2));
    // Defaults: axis (1, 0, 0), origin zero, no friction.
    assert_eq!(turn.kind, JointKind::Continuous);
    assert!((turn.axis.into_inner() - Vector3::x()).norm() < TOL);
    assert!(turn.x_parent_joint.translation.norm() < TOL);
    assert_eq!(turn.dynamics, lagrange::JointDynamics::default());
    // The massless base is worth a warning, the axis "0 0 2" a note.
    let kinds: Vec<_> = robot.report.warnings.iter().map(|w| w.kind).collect();
    assert_eq!(kinds, [lagrange_cad::WarningKind::NoInertial, lagrange_cad::WarningKind::AxisNormalised]);
}

#[test]
fn fixed_joints_merge_and_gravity_comes_from_the_options() {
    let text = "<robot name=\"r\"><link name=\"a\"/>\
        <link name=\"b\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>\
        <link name=\"tool\"><inertial><mass value=\"0.5\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>\
        <joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/><limit lower=\"-1\" upper=\"1\"/></joint>\
        <joint name=\"weld\" type=\"fixed\"><origin xyz=\"0 0 1\"/><parent link=\"b\"/><child link=\"tool\"/></joint></robot>";
    let options = UrdfOptions { gravity: Vector3::new(0.0, -9.81, 0.0), ..UrdfOptions::default() };
    let robot = import(text, &options);
    assert_eq!(robot.model.nv(), 1);
    assert_eq!(robot.model.name(), "r");
    assert!((robot.model.inertia(1).mass - 1.5).abs() < TOL);
    assert_eq!(robot.model.gravity(), Vector3::new(0.0, -9.81, 0.0));
    assert!(robot.model.frame_id("tool").is_some());
    assert_eq!(UrdfOptions::default().gravity, Vector3::new(0.0, 0.0, -9.81));
}
