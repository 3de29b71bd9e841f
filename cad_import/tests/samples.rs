//! The URDFs and xacros of the CAD samples: every file has a row saying whether it
//! imports (and with how many moving joints) or is refused (and with which located
//! error). A file without a row, or a row whose file is missing from a present
//! collection, fails the test; files not kept in the repository are skipped with a
//! `SKIPPED:` note when the collection is absent.

mod common;

use lagrange_cad::urdf::{UrdfOptions, load};
use lagrange_cad::{ImportError, WarningKind};

/// What a sample file gives.
#[derive(Debug)]
enum Outcome {
    /// Imports, with this many moving joints.
    Imports(usize),
    /// Refused: not well-formed XML (an expected failure: the file is broken on purpose).
    RefusedXml,
    /// Not a robot on its own (a xacro file of materials that only an including file uses).
    Included,
}

/// Every URDF and xacro of the `urdf_*` sample folders.
const SAMPLES: &[(&str, Outcome)] = &[
    ("urdf_fusion360_basic_robot_mm/urdf/Basic_Robot.xacro", Outcome::Imports(2)),
    ("urdf_fusion360_basic_robot_mm/urdf/materials.xacro", Outcome::Included),
    ("urdf_onshape_adjustable_height_arm/robot.urdf", Outcome::Imports(4)),
    ("urdf_panda_pybullet_placeholder_inertia/urdf/panda.urdf", Outcome::Imports(9)),
    ("urdf_puma560_handmade_bad/puma560_malformed_xml.urdf", Outcome::RefusedXml),
    ("urdf_puma560_handmade_bad/puma560_negative_ixx.urdf", Outcome::Imports(6)),
    ("urdf_sw_exporter_robotic_arm/urdf/Robotic_Arm_URDF.urdf", Outcome::Imports(7)),
    ("urdf_ur5_classic/urdf/ur5.urdf", Outcome::Imports(6)),
];

#[test]
fn every_sample_urdf_has_its_outcome() {
    let files = common::sample_files("urdf_", &[".urdf", ".xacro"]);
    let names: Vec<String> = files.iter().map(|f| common::sample_name(f)).collect();
    for name in &names {
        assert!(SAMPLES.iter().any(|(n, _)| n == name), "{name} has no row in SAMPLES");
    }
    for (name, outcome) in SAMPLES {
        let Some(path) = common::sample(name) else { continue };
        match (outcome, load(&path, &UrdfOptions::default())) {
            (Outcome::Imports(dof), Ok(robot)) => assert_eq!(robot.model.nv(), *dof, "{name}"),
            (Outcome::RefusedXml, Err(e)) => {
                assert!(matches!(e, ImportError::Xml { .. }), "{name}: {e}");
                assert!(e.location().is_some_and(|l| l.line > 0), "{name}: {e}");
            }
            (Outcome::Included, Err(e)) => assert!(e.to_string().contains("the robot has no link"), "{name}: {e}"),
            (expected, got) => panic!("{name}: expected {expected:?}, got {:?}", got.map(|r| r.model.nv())),
        }
    }
}

#[test]
fn malformed_puma_gives_a_located_xml_error() {
    let Some(path) = common::sample("urdf_puma560_handmade_bad/puma560_malformed_xml.urdf") else {
        return;
    };
    let e = load(&path, &UrdfOptions::default()).expect_err("not well-formed");
    assert!(matches!(e, ImportError::Xml { .. }));
    let location = e.location().expect("located");
    assert_eq!((location.line, location.column), (106, 5));
    assert!(
        e.to_string().ends_with(":106:5: XML: expected 'link' tag, not 'inertial'; expected well-formed XML"),
        "{e}"
    );
}

#[test]
fn negative_ixx_puma_reports_its_defects() {
    let Some(path) = common::sample("urdf_puma560_handmade_bad/puma560_negative_ixx.urdf") else {
        return;
    };
    let robot = load(&path, &UrdfOptions::default()).expect("imports");
    let defects: Vec<&str> = robot.report.of_kind(WarningKind::InertiaDefect).map(|w| w.element.as_str()).collect();
    assert!(defects.contains(&"<inertial> in <link name=\"Link2\">"), "{defects:?}");
    assert!(defects.contains(&"<inertial> in <link name=\"Link3\">"), "{defects:?}");
    assert!(defects.contains(&"<inertial> in <link name=\"Link1\">"), "{defects:?}");
    assert_eq!(robot.report.of_kind(WarningKind::MasslessMovingLink).count(), 1);
    assert!(robot.report.of_kind(WarningKind::MissingMesh).count() > 0);
}

#[test]
fn solidworks_export_reports_inverted_limits_and_guessed_package() {
    let Some(path) = common::sample("urdf_sw_exporter_robotic_arm/urdf/Robotic_Arm_URDF.urdf") else {
        return;
    };
    let robot = load(&path, &UrdfOptions::default()).expect("imports");
    let inverted: Vec<&str> = robot.report.of_kind(WarningKind::InvertedLimits).map(|w| w.element.as_str()).collect();
    assert_eq!(inverted, ["<limit> in <joint name=\"Joint_4\">"]);
    assert!(robot.report.of_kind(WarningKind::GuessedPackage).count() > 0);
    assert_eq!(robot.report.of_kind(WarningKind::MissingMesh).count(), 0);
}

#[test]
fn ur5_classic_misses_its_visual_meshes_only() {
    let path = common::kept("urdf_ur5_classic/urdf/ur5.urdf");
    let robot = load(&path, &UrdfOptions::default()).expect("imports");
    assert_eq!(robot.model.nv(), 6);
    assert_eq!(robot.report.of_kind(WarningKind::MissingMesh).count(), 7);
    assert!(robot.report.of_kind(WarningKind::MissingMesh).all(|w| w.element.starts_with("<visual>")));
}
