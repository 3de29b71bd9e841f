//! Suspicious but readable input imports, with one located warning per problem.

use std::path::Path;

use lagrange::simulate::{Command, Integrator, SimState, Simulator};
use lagrange_cad::check::Severity;
use lagrange_cad::urdf::{UrdfOptions, parse_str};
use lagrange_cad::{Geometry, Robot, Warning, WarningKind};
use nalgebra::{DVector, Vector3};

fn import(text: &str) -> Robot {
    match parse_str(text, Path::new("/nowhere/w.urdf"), &UrdfOptions::default()) {
        Ok(robot) => robot,
        Err(e) => panic!("{e}"),
    }
}

/// The only warning of `kind`, checked to be at `line:column`.
fn only(robot: &Robot, kind: WarningKind, line: u32, column: u32) -> Warning {
    let found: Vec<&Warning> = robot.report.of_kind(kind).collect();
    assert_eq!(found.len(), 1, "{kind:?} in {:#?}", robot.report.warnings);
    let warning = found[0].clone();
    let location = warning.location.as_ref().expect("a location");
    assert_eq!((location.line, location.column), (line, column), "{warning}");
    warning
}

const INERTIAL: &str =
    "<inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>";

/// A base and a massive link `b` joined by `joint` (line 4).
fn arm(joint: &str) -> String {
    format!(
        "<robot name=\"r\">\n  <link name=\"a\">{INERTIAL}</link>\n  <link name=\"b\">{INERTIAL}</link>\n{joint}\n</robot>"
    )
}

#[test]
fn a_link_without_inertial_is_massless_with_a_warning() {
    let robot = import(&arm(
        "  <joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n  <link name=\"tool\"/>\n  <joint name=\"t\" type=\"fixed\"><parent link=\"b\"/><child link=\"tool\"/></joint>",
    ));
    let w = only(&robot, WarningKind::NoInertial, 5, 3);
    assert_eq!(w.to_string(), "/nowhere/w.urdf:5:3: <link name=\"tool\">: no <inertial>; imported massless");
    assert_eq!(robot.model.total_mass(), 2.0);
}

#[test]
fn impossible_inertias_are_reported_at_the_inertial() {
    let text = "<robot name=\"r\">\n  <link name=\"a\">\n    <inertial>\n      <mass value=\"2\"/>\n      <inertia ixx=\"-0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.2\" iyz=\"0\" izz=\"0.2\"/>\n    </inertial>\n  </link>\n</robot>";
    let robot = import(text);
    let found: Vec<&Warning> = robot.report.of_kind(WarningKind::InertiaDefect).collect();
    assert!(!found.is_empty());
    for w in found {
        assert_eq!(w.location.as_ref().map(|l| (l.line, l.column)), Some((3, 5)));
        assert_eq!(w.element, "<inertial> in <link name=\"a\">");
    }
    let triangle = text.replace("-0.1", "0.1").replace("izz=\"0.2\"", "izz=\"0.5\"");
    let w = only(&import(&triangle), WarningKind::InertiaDefect, 3, 5);
    assert!(w.message.contains("triangle inequality"), "{w}");
    let massless = text.replace("value=\"2\"", "value=\"0\"").replace("-0.1", "0.1");
    let w = only(&import(&massless), WarningKind::InertiaDefect, 3, 5);
    assert!(w.message.contains("the mass is 0 kg but the inertia tensor is not zero"), "{w}");
    // A massless link with a zero tensor is simply massless.
    let nothing = massless.replace("0.1", "0").replace("0.2", "0");
    assert!(import(&nothing).report.warnings.is_empty());
}

#[test]
fn a_massless_moved_body_is_reported() {
    let text = "<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"b\"><inertial><mass value=\"0\"/><inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial></link>\n  <joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/></joint>\n</robot>";
    let robot = import(text);
    let w = only(&robot, WarningKind::MasslessMovingLink, 3, 3);
    assert!(w.message.starts_with("massless moving link: joint `j` moves link `b`"), "{w}");
    // Mass welded to the moved link counts.
    let welded = text.replace(
        "</robot>",
        &format!("  <link name=\"c\">{INERTIAL}</link>\n  <joint name=\"w\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/></joint>\n</robot>"),
    );
    assert_eq!(import(&welded).report.of_kind(WarningKind::MasslessMovingLink).count(), 0);
}

#[test]
fn zero_width_and_inverted_limits_are_kept_but_not_enforced() {
    let joint = "  <joint name=\"j\" type=\"revolute\">\n    <parent link=\"a\"/><child link=\"b\"/>\n    <limit lower=\"0.5\" upper=\"0.5\" effort=\"10\" velocity=\"2\"/>\n  </joint>";
    let robot = import(&arm(joint));
    let w = only(&robot, WarningKind::ZeroWidthLimits, 6, 5);
    assert_eq!(w.element, "<limit> in <joint name=\"j\">");
    assert!(w.message.contains("lower = upper = 0.5 rad"), "{w}");
    let limits = robot.model.joints()[0].limits.expect("limits kept");
    assert_eq!((limits.lower, limits.upper, limits.enforced), (0.5, 0.5, false));
    assert_eq!(robot.model.joints()[0].effort_limit, Some(10.0));
    assert_eq!(robot.model.joints()[0].velocity_limit, Some(2.0));

    let robot = import(&arm(&joint.replace("upper=\"0.5\"", "upper=\"-2.5\"").replace("revolute", "prismatic")));
    let w = only(&robot, WarningKind::InvertedLimits, 6, 5);
    assert!(w.message.contains("lower 0.5 m > upper -2.5 m"), "{w}");
    let limits = robot.model.joints()[0].limits.expect("limits kept");
    assert_eq!((limits.lower, limits.upper, limits.enforced), (0.5, -2.5, false));

    let robot = import(&arm(&joint.replace("upper=\"0.5\"", "upper=\"1.5\"")));
    assert!(robot.report.warnings.is_empty(), "{:?}", robot.report.warnings);
    assert!(robot.model.joints()[0].limits.expect("limits").enforced);
}

#[test]
fn missing_and_ignored_limits_are_reported() {
    let robot = import(&arm("  <joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/></joint>"));
    only(&robot, WarningKind::MissingLimits, 4, 3);
    assert_eq!(robot.model.joints()[0].limits, None);
    let continuous = "  <joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/>\n    <limit lower=\"-1\" upper=\"1\" effort=\"5\"/></joint>";
    let robot = import(&arm(continuous));
    only(&robot, WarningKind::IgnoredLimits, 5, 5);
    assert_eq!(robot.model.joints()[0].limits, None);
    assert_eq!(robot.model.joints()[0].effort_limit, Some(5.0));
}

#[test]
fn mimic_joints_are_coupled_with_a_note() {
    let text = format!(
        "<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"b\">{INERTIAL}</link>\n  <link name=\"c\">{INERTIAL}</link>\n\
        \x20 <joint name=\"j1\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/></joint>\n\
        \x20 <joint name=\"j2\" type=\"continuous\"><parent link=\"a\"/><child link=\"c\"/>\n    <mimic joint=\"j1\" multiplier=\"-1\"/>\n  </joint>\n</robot>"
    );
    let robot = import(&text);
    let w = only(&robot, WarningKind::Mimic, 7, 5);
    assert_eq!(w.kind.severity(), lagrange_cad::check::Severity::Note);
    assert!(w.message.contains("joint `j2` follows `j1`: q = -1 · q_j1 + 0 (a coupling"), "{w}");
    // Both joints stay coordinates; the coupling (URDF's default offset 0) ties them.
    assert_eq!(robot.model.nv(), 2);
    let c = &robot.model.couplings()[0].spec;
    assert_eq!((c.follower.as_str(), c.leader.as_str(), c.multiplier, c.offset), ("j2", "j1", -1.0, 0.0));
    assert_eq!(robot.model.n_constraint_rows(), 1);
}

#[test]
fn a_mimic_defaults_to_multiplier_one_and_a_mimic_of_a_fixed_joint_is_ignored() {
    let text = format!(
        "<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"b\">{INERTIAL}</link>\n  <link name=\"c\">{INERTIAL}</link>\n\
        \x20 <joint name=\"j1\" type=\"prismatic\"><parent link=\"a\"/><child link=\"b\"/><limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n\
        \x20 <joint name=\"j2\" type=\"fixed\"><parent link=\"a\"/><child link=\"c\"/>\n    <mimic joint=\"j1\"/>\n  </joint>\n</robot>"
    );
    let robot = import(&text);
    let w = only(&robot, WarningKind::MimicIgnored, 7, 5);
    assert!(w.message.contains("joint `j2` mimics `j1`, but it is not a moving joint"), "{w}");
    assert!(robot.model.couplings().is_empty());
    let text = text
        .replace("type=\"fixed\"", "type=\"prismatic\"")
        .replace("<mimic", "<limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/><mimic");
    let robot = import(&text);
    let c = &robot.model.couplings()[0].spec;
    assert_eq!((c.multiplier, c.offset), (1.0, 0.0));
}

#[test]
fn unknown_elements_and_attributes_are_reported_but_ignore_list_is_silent() {
    let text = format!(
        "<robot name=\"r\">\n  <gazebo reference=\"a\"><material>Gazebo/Grey</material></gazebo><sensor name=\"imu\" type=\"imu\"/>\n\
        \x20 <xacro:include xmlns:xacro=\"http://www.ros.org/wiki/xacro\" filename=\"x.xacro\"/>\n  <link name=\"a\" colour=\"red\">{INERTIAL}<sensor/></link>\n  <link name=\"b\">{INERTIAL}</link>\n\
        \x20 <joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/><calibration rising=\"0\"/><safety_controller k_velocity=\"1\"/></joint>\n</robot>"
    );
    // The root does not declare the xacro namespace, so the file is not expanded.
    let robot = import(&text);
    let unknown: Vec<String> = robot.report.of_kind(WarningKind::UnknownElement).map(|w| w.to_string()).collect();
    assert_eq!(
        unknown,
        [
            "/nowhere/w.urdf:3:3: <xacro:include>: unknown element <xacro:include> ignored (xacro is not expanded; run xacro first)",
            "/nowhere/w.urdf:4:127: <sensor> in <link name=\"a\">: unknown element <sensor> ignored",
        ]
    );
    let w = only(&robot, WarningKind::UnknownAttribute, 4, 18);
    assert!(w.message.contains("unknown attribute `colour` ignored"), "{w}");
    assert_eq!(robot.report.warnings.len(), 3);
}

#[test]
fn repeated_elements_are_reported() {
    let joint = "  <joint name=\"j\" type=\"fixed\"><origin xyz=\"1 0 0\"/><origin xyz=\"2 0 0\"/><parent link=\"a\"/><child link=\"b\"/></joint>";
    let robot = import(&arm(joint));
    only(&robot, WarningKind::RepeatedElement, 4, 53);
}

#[test]
fn missing_meshes_are_warnings() {
    let text = "<robot name=\"r\">\n  <link name=\"a\">\n    <visual><geometry><mesh filename=\"meshes/a.stl\"/></geometry></visual>\n\
        \x20   <collision><geometry><mesh filename=\"package://nothing_here/a.stl\"/></geometry></collision>\n\
        \x20   <collision><geometry><mesh filename=\"http://example.com/a.stl\"/></geometry></collision>\n  </link>\n</robot>";
    let robot = import(text);
    let missing: Vec<String> = robot.report.of_kind(WarningKind::MissingMesh).map(|w| w.to_string()).collect();
    assert_eq!(
        missing,
        [
            "/nowhere/w.urdf:3:5: <visual> in <link name=\"a\">: mesh `meshes/a.stl`: file /nowhere/meshes/a.stl not found",
            "/nowhere/w.urdf:4:5: <collision> in <link name=\"a\">: mesh `package://nothing_here/a.stl`: package `nothing_here` not found (add its folder to the package paths)",
            "/nowhere/w.urdf:5:5: <collision> in <link name=\"a\">: mesh `http://example.com/a.stl`: `http://` URIs are not supported",
        ]
    );
    assert!(matches!(&robot.visuals[0].geometry, Geometry::Mesh { resolved: None, .. }));
}

#[test]
fn materials_are_named_defined_or_reported() {
    let text = "<robot name=\"r\">\n  <material name=\"blue\"><color rgba=\"0 0 1 1\"/></material>\n  <link name=\"a\">\n\
        \x20   <visual><geometry><box size=\"1 1 1\"/></geometry><material name=\"blue\"/></visual>\n\
        \x20   <visual><geometry><sphere radius=\"1\"/></geometry><material name=\"\"><color rgba=\"1 0 0 1\"/></material></visual>\n\
        \x20   <visual><geometry><sphere radius=\"1\"/></geometry><material name=\"green\"/></visual>\n\
        \x20   <visual><geometry><sphere radius=\"1\"/></geometry><material name=\"grey\"><texture filename=\"grey.png\"/></material></visual>\n  </link>\n</robot>";
    let robot = import(text);
    let names: Vec<Option<&str>> = robot.visuals.iter().map(|v| v.material.as_deref()).collect();
    assert_eq!(names, [Some("blue"), Some("a:visual1"), None, Some("grey")]);
    assert_eq!(robot.material("blue").and_then(|m| m.color), Some([0.0, 0.0, 1.0, 1.0]));
    assert_eq!(robot.material("a:visual1").and_then(|m| m.color), Some([1.0, 0.0, 0.0, 1.0]));
    assert_eq!(robot.material("grey").and_then(|m| m.texture.as_deref()), Some("grey.png"));
    let w = only(&robot, WarningKind::Material, 6, 54);
    assert!(w.message.contains("material `green` is not defined"), "{w}");
}

#[test]
fn shapes_are_read_with_their_origins() {
    let text = "<robot name=\"r\">\n  <link name=\"a\">\n\
        \x20   <visual><origin xyz=\"0 0 1\"/><geometry><cylinder radius=\"0.1\" length=\"2\"/></geometry></visual>\n\
        \x20   <collision><geometry><box size=\"1 2 3\"/></geometry></collision>\n\
        \x20   <collision><geometry><mesh filename=\"m.stl\" scale=\"0.001 0.001 0.001\"/></geometry></collision>\n\
        \x20   <collision><geometry><capsule radius=\"1\" length=\"1\"/></geometry></collision>\n  </link>\n</robot>";
    let robot = import(text);
    assert_eq!(robot.visuals.len(), 1);
    assert_eq!(robot.visuals[0].link, "a");
    assert_eq!(robot.visuals[0].origin.translation.z, 1.0);
    assert_eq!(robot.visuals[0].geometry, Geometry::Cylinder { radius: 0.1, length: 2.0 });
    assert_eq!(robot.collisions.len(), 2);
    assert_eq!(robot.collisions[0].geometry, Geometry::Box { size: [1.0, 2.0, 3.0].into() });
    let Geometry::Mesh { uri, scale, .. } = &robot.collisions[1].geometry else { panic!("a mesh") };
    assert_eq!((uri.as_str(), scale.x), ("m.stl", 0.001));
    let w = only(&robot, WarningKind::Geometry, 6, 26);
    assert!(w.message.contains("unknown shape <capsule>; expected box, cylinder, sphere or mesh"), "{w}");
}

#[test]
fn transmissions_old_and_ros_style() {
    let text = format!(
        "<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"b\">{INERTIAL}</link>\n  <link name=\"c\">{INERTIAL}</link>\n\
        \x20 <joint name=\"j1\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/></joint>\n\
        \x20 <joint name=\"j2\" type=\"continuous\"><parent link=\"b\"/><child link=\"c\"/></joint>\n\
        \x20 <transmission name=\"old\" type=\"pr2_mechanism_model/SimpleTransmission\"><actuator name=\"m1\"/><joint name=\"j1\"/><mechanicalReduction>50</mechanicalReduction></transmission>\n\
        \x20 <transmission name=\"ros\"><type>transmission_interface/SimpleTransmission</type><joint name=\"j2\"><hardwareInterface>x</hardwareInterface></joint>\
        <actuator name=\"m2\"><hardwareInterface>x</hardwareInterface><mechanicalReduction>-20</mechanicalReduction></actuator></transmission>\n\
        \x20 <transmission name=\"bad\"><joint name=\"ghost\"/><actuator name=\"m3\"/></transmission>\n\
        \x20 <transmission name=\"bare\"><joint name=\"j1\"/></transmission>\n</robot>"
    );
    let robot = import(&text);
    let got: Vec<(&str, &str, f64)> =
        robot.transmissions.iter().map(|t| (t.name.as_str(), t.joint.as_str(), t.mechanical_reduction)).collect();
    assert_eq!(got, [("old", "j1", 50.0), ("ros", "j2", -20.0), ("bare", "j1", 1.0)]);
    let warnings: Vec<String> = robot.report.of_kind(WarningKind::Transmission).map(|w| w.to_string()).collect();
    assert_eq!(
        warnings,
        [
            "/nowhere/w.urdf:9:28: <joint name=\"ghost\">: joint `ghost` does not exist; the transmission is ignored",
            "/nowhere/w.urdf:10:3: <transmission name=\"bare\">: no <mechanicalReduction>; a reduction of 1 is assumed",
            "/nowhere/w.urdf:10:29: <joint name=\"j1\">: joint `j1` is already driven by transmission `old` (reduction 50); this reduction 1 replaces it",
        ]
    );
    // The reductions are the joints' gear ratios (the last transmission of a joint wins).
    let ratios: Vec<f64> = robot.model.joints().iter().map(|j| j.actuator.gear_ratio).collect();
    assert_eq!(ratios, [1.0, -20.0]);
}

#[test]
fn a_zero_reduction_leaves_the_gear_ratio_at_one() {
    let text = format!(
        "<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"b\">{INERTIAL}</link>\n\
        \x20 <joint name=\"j1\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/></joint>\n\
        \x20 <transmission name=\"t\"><joint name=\"j1\"/><mechanicalReduction>0</mechanicalReduction></transmission>\n</robot>"
    );
    let robot = import(&text);
    assert_eq!(robot.model.joints()[0].actuator.gear_ratio, 1.0);
    assert_eq!(robot.model.joints()[0].actuator.armature(), 0.0);
    let w = only(&robot, WarningKind::Transmission, 5, 3);
    assert!(w.message.contains("a mechanical reduction of 0 cannot drive the joint; its gear ratio stays 1"), "{w}");
}

#[test]
fn a_robot_without_name_is_named_after_the_file() {
    // urdfdom refuses it; the meaning is clear.
    let robot = import(&format!("<robot>\n  <link name=\"a\">{INERTIAL}</link>\n</robot>"));
    let w = only(&robot, WarningKind::UnnamedRobot, 1, 1);
    assert_eq!(
        w.to_string(),
        "/nowhere/w.urdf:1:1: <robot>: no `name` (urdfdom refuses such a file); the robot is called `w` after the file"
    );
    assert_eq!(robot.model.name(), "w");
}

#[test]
fn a_texture_without_filename_is_ignored_with_a_note() {
    // As the iCub and Romeo descriptions write it.
    let text = "<robot name=\"r\">\n  <link name=\"a\">\n    <visual><geometry><box size=\"1 1 1\"/></geometry>\n\
        \x20     <material name=\"metal\"><texture/><color rgba=\"0 0 0 1\"/></material></visual>\n  </link>\n</robot>";
    let robot = import(text);
    let w = only(&robot, WarningKind::EmptyElement, 4, 30);
    assert_eq!(
        w.to_string(),
        "/nowhere/w.urdf:4:30: <texture> in <material name=\"metal\">: a <texture> without `filename` names no texture; ignored"
    );
    assert_eq!(w.kind.severity(), Severity::Note);
    let metal = robot.material("metal").expect("defined by its colour");
    assert_eq!((metal.color, metal.texture.as_deref()), (Some([0.0, 0.0, 0.0, 1.0]), None));
    assert_eq!(robot.visuals[0].material.as_deref(), Some("metal"));
}

/// The `NoLimitValue` warnings of `robot`, as displayed.
fn no_limit_warnings(robot: &Robot) -> Vec<String> {
    robot.report.of_kind(WarningKind::NoLimitValue).map(|w| w.to_string()).collect()
}

#[test]
fn effort_and_velocity_of_zero_or_less_are_no_limit() {
    let joint = "  <joint name=\"elbow\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>\n    <limit lower=\"-1\" upper=\"1\" effort=\"0\" velocity=\"-2\"/></joint>";
    let robot = import(&arm(joint));
    assert_eq!(
        no_limit_warnings(&robot),
        [
            "/nowhere/w.urdf:5:5: <limit> in <joint name=\"elbow\">: joint `elbow`: effort=\"0\" (N m) is no limit; imported with no effort limit",
            "/nowhere/w.urdf:5:5: <limit> in <joint name=\"elbow\">: joint `elbow`: velocity=\"-2\" (rad/s) is no limit; imported with no velocity limit",
        ]
    );
    let elbow = &robot.model.joints()[0];
    assert_eq!((elbow.effort_limit, elbow.velocity_limit), (None, None));
    assert!(elbow.limits.expect("position limits kept").enforced);
    // A prismatic joint's are in N and m/s; a negative effort (which made the
    // simulator's clamp panic) is no limit either.
    let slider = joint.replace("revolute", "prismatic").replace("effort=\"0\"", "effort=\"-3\"");
    let warnings = no_limit_warnings(&import(&arm(&slider)));
    assert!(warnings[0].ends_with("joint `elbow`: effort=\"-3\" (N) is no limit; imported with no effort limit"));
    assert!(warnings[1].ends_with("joint `elbow`: velocity=\"-2\" (m/s) is no limit; imported with no velocity limit"));
    // Positive values are limits; a fixed joint's are not checked (they mean nothing).
    let fine = joint.replace("effort=\"0\" velocity=\"-2\"", "effort=\"30\" velocity=\"2\"");
    let robot = import(&arm(&fine));
    assert_eq!((robot.model.joints()[0].effort_limit, robot.model.joints()[0].velocity_limit), (Some(30.0), Some(2.0)));
    assert!(no_limit_warnings(&robot).is_empty());
    assert!(no_limit_warnings(&import(&arm(&joint.replace("revolute", "fixed")))).is_empty());
}

#[test]
fn a_limit_without_effort_or_velocity_has_none_with_a_warning() {
    // urdfdom refuses such a <limit>; the meaning is clear.
    let joint = "  <joint name=\"elbow\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>\n    <limit lower=\"-1\" upper=\"1\"/></joint>";
    let robot = import(&arm(joint));
    assert_eq!(
        no_limit_warnings(&robot),
        [
            "/nowhere/w.urdf:5:5: <limit> in <joint name=\"elbow\">: joint `elbow`: no `effort` (urdfdom refuses a <limit> without it); imported with no effort limit",
            "/nowhere/w.urdf:5:5: <limit> in <joint name=\"elbow\">: joint `elbow`: no `velocity` (urdfdom refuses a <limit> without it); imported with no velocity limit",
        ]
    );
    assert_eq!(robot.model.joints()[0].effort_limit, None);
}

#[test]
fn the_bundled_double_pendulum_with_effort_zero_is_driven() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/data/reference/double_pendulum.urdf");
    let robot = lagrange_cad::urdf::load(&path, &UrdfOptions::default()).expect("opens");
    let places: Vec<(u32, u32)> = robot
        .report
        .of_kind(WarningKind::NoLimitValue)
        .filter_map(|w| w.location.as_ref().map(|l| (l.line, l.column)))
        .collect();
    assert_eq!(places, [(99, 5), (99, 5), (159, 5), (159, 5)]);
    assert!(robot.model.joints().iter().all(|j| j.effort_limit.is_none()));
    // Without gravity, a torque on joint 1 accelerates it (an effort limit of 0
    // would have cancelled the command).
    let model = robot.model.with_gravity(Vector3::zeros());
    let mut sim = Simulator::new(model, Integrator::Rk4, 1e-3).expect("a simulator");
    sim.set_command(0, Command::Torque(1.0)).expect("joint 0");
    let mut state = SimState::at_rest(DVector::zeros(2));
    for _ in 0..10 {
        sim.step(&mut state).expect("a finite step");
    }
    assert!(state.qd[0] > 0.0, "{}", state.qd);
}

#[test]
fn a_non_unit_axis_is_normalised_with_a_note() {
    let joint = "  <joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/>\n    <axis xyz=\"0 0 2\"/></joint>";
    let robot = import(&arm(joint));
    let w = only(&robot, WarningKind::AxisNormalised, 5, 5);
    assert_eq!(
        w.to_string(),
        "/nowhere/w.urdf:5:5: <axis> in <joint name=\"j\">: the axis \"0 0 2\" has length 2; normalised to (0, 0, 1)"
    );
    assert_eq!(w.kind.severity(), Severity::Note);
    assert_eq!(robot.model.joints()[0].axis, Vector3::z_axis());
    // 1/√2 written to 6 digits is a unit axis: no note.
    let written = joint.replace("0 0 2", "0 0.707107 0.707107");
    assert_eq!(import(&arm(&written)).report.of_kind(WarningKind::AxisNormalised).count(), 0);
    // A fixed joint's axis is ignored.
    assert_eq!(import(&arm(&joint.replace("continuous", "fixed"))).report.warnings.len(), 0);
}

#[test]
fn a_collisions_material_is_ignored_silently_as_urdfdom_does() {
    let text = format!(
        "<robot name=\"r\">\n  <link name=\"a\">{INERTIAL}<collision><geometry><box size=\"1 1 1\"/></geometry><material name=\"grey\"/></collision></link>\n</robot>"
    );
    assert_eq!(import(&text).report.warnings, []);
}

#[test]
fn transmissions_of_several_actuators_or_joints_state_the_rule() {
    let text = format!(
        "<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"b\">{INERTIAL}</link>\n  <link name=\"c\">{INERTIAL}</link>\n\
        \x20 <joint name=\"j1\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/></joint>\n\
        \x20 <joint name=\"j2\" type=\"continuous\"><parent link=\"b\"/><child link=\"c\"/></joint>\n\
        \x20 <transmission name=\"diff\"><actuator name=\"m1\"><mechanicalReduction>-1</mechanicalReduction></actuator>\
        <actuator name=\"m2\"><mechanicalReduction>1</mechanicalReduction></actuator>\
        <joint name=\"j1\"/><joint name=\"j2\"><mechanicalReduction>30</mechanicalReduction></joint></transmission>\n\
        \x20 <transmission name=\"both\"><mechanicalReduction>50</mechanicalReduction><joint name=\"j1\"/>\
        <actuator name=\"m3\"><mechanicalReduction>20</mechanicalReduction></actuator></transmission>\n</robot>"
    );
    let robot = import(&text);
    let warnings: Vec<String> = robot.report.of_kind(WarningKind::Transmission).map(|w| w.to_string()).collect();
    assert_eq!(
        warnings,
        [
            "/nowhere/w.urdf:7:3: <transmission name=\"diff\">: 2 <actuator>s (`m1`, `m2`) and reductions -1 in <actuator name=\"m1\">, 1 in <actuator name=\"m2\">; one actuator per joint is modelled: the reduction -1 (in <actuator name=\"m1\">) is used for the joints without their own",
            "/nowhere/w.urdf:7:3: <transmission name=\"diff\">: drives 2 joints (`j1`, `j2`); each is imported as driven on its own, by its own <mechanicalReduction> or else the transmission's; the coupling between them is not modelled",
            "/nowhere/w.urdf:8:3: <transmission name=\"both\">: reductions 50 directly inside, 20 in <actuator name=\"m3\">; one actuator per joint is modelled: the reduction 50 (directly inside) is used for the joints without their own",
            "/nowhere/w.urdf:8:74: <joint name=\"j1\">: joint `j1` is already driven by transmission `diff` (reduction -1); this reduction 50 replaces it",
        ]
    );
    let got: Vec<(&str, &str, f64)> =
        robot.transmissions.iter().map(|t| (t.name.as_str(), t.joint.as_str(), t.mechanical_reduction)).collect();
    assert_eq!(got, [("diff", "j1", -1.0), ("diff", "j2", 30.0), ("both", "j1", 50.0)]);
}

#[test]
fn a_colour_of_three_numbers_is_ignored_with_a_warning() {
    // urdfdom reads it without a word; the other material values stay.
    let text = "<robot name=\"r\">\n  <material name=\"m\">\n    <color rgba=\"1 1 1\"/><texture filename=\"m.png\"/>\n  </material>\n  <link name=\"a\"/>\n</robot>";
    let robot = import(text);
    let w = only(&robot, WarningKind::Material, 3, 5);
    assert_eq!(
        w.to_string(),
        "/nowhere/w.urdf:3:5: <color> in <material name=\"m\">: rgba \"1 1 1\" has 3 numbers; expected 4 (red, green, blue, alpha); the colour is ignored"
    );
    let m = robot.material("m").expect("defined by its texture");
    assert_eq!((m.color, m.texture.as_deref()), (None, Some("m.png")));
}

#[test]
fn transmissions_and_their_joints_without_names() {
    // urdfdom does not read transmissions: a missing name is no reason to refuse the file.
    let text = format!(
        "<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"b\">{INERTIAL}</link>\n\
        \x20 <joint name=\"j1\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/></joint>\n\
        \x20 <transmission><joint name=\"j1\"/><joint/><mechanicalReduction>9</mechanicalReduction></transmission>\n</robot>"
    );
    let robot = import(&text);
    let warnings: Vec<String> = robot.report.of_kind(WarningKind::Transmission).map(|w| w.to_string()).collect();
    assert_eq!(
        warnings,
        [
            "/nowhere/w.urdf:5:3: <transmission>: no `name`; called `transmission0` (its place in the file)",
            "/nowhere/w.urdf:5:35: <joint>: a <joint> without `name` names no joint; ignored",
        ]
    );
    let got: Vec<(&str, &str, f64)> =
        robot.transmissions.iter().map(|t| (t.name.as_str(), t.joint.as_str(), t.mechanical_reduction)).collect();
    assert_eq!(got, [("transmission0", "j1", 9.0)]);
}

#[test]
fn a_urdf_version_urdfdom_does_not_read_is_warned_about() {
    let robot = import(&format!("<robot name=\"r\" version=\"2.0\">\n  <link name=\"a\">{INERTIAL}</link>\n</robot>"));
    let w = only(&robot, WarningKind::UrdfVersion, 1, 1);
    assert_eq!(w.message, "URDF version `2.0`: urdfdom reads 1.0 to 1.2 and refuses others; read as those are");
    for known in ["1.0", "1.1", "1.2"] {
        let robot =
            import(&format!("<robot name=\"r\" version=\"{known}\"><link name=\"a\">{INERTIAL}</link></robot>"));
        assert_eq!(robot.report.warnings, []);
    }
}
