//! The first-generation SimMechanics reader on the two real exports (the iCub legs
//! in the repository, the four-bar when the sample collection is there) and on small
//! hostile inputs.

mod common;

use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};

use lagrange::inertia::principal_moments;
use lagrange::{Data, FrameKind, Transform, forward_kinematics, frame_placement};
use lagrange_cad::simscape::{SimscapeOptions, load, parse_str};
use lagrange_cad::{ImportError, Robot, WarningKind};
use nalgebra::{DVector, Matrix3, Vector3};
use roxmltree::{Document, Node};

/// \[kg\] one avoirdupois pound.
const LBM: f64 = 0.453_592_37;
/// \[m\] one inch.
const INCH: f64 = 0.0254;

const ICUB: &str = "sm1g_icub_heidelberg01_legs_creo/LEGS_MECHANISM.xml";
const FOURBAR: &str = "sm1g_fourbar_proe_lbm_in/fourbar.xml";

fn import(path: &Path) -> Robot {
    load(path, &SimscapeOptions::default()).unwrap_or_else(|e| panic!("{e}"))
}

/// The report's lines with the sample's folder removed, compared to (or, with
/// `UPDATE_GOLDEN=1`, written to) `tests/golden/{name}`.
fn check_golden(name: &str, robot: &Robot, sample: &Path) {
    let folder = sample.parent().map(|p| format!("{}/", p.display())).unwrap_or_default();
    let text: String =
        robot.report.warnings.iter().map(|w| format!("{}\n", w.to_string().replace(&folder, ""))).collect();
    let golden = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden").join(name);
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        std::fs::write(&golden, &text).unwrap_or_else(|e| panic!("{}: {e}", golden.display()));
        return;
    }
    let expected = std::fs::read_to_string(&golden)
        .unwrap_or_else(|e| panic!("{}: {e} (UPDATE_GOLDEN=1 creates it)", golden.display()));
    assert_eq!(text, expected, "the report differs from {} (UPDATE_GOLDEN=1 rewrites it)", golden.display());
}

// ---- the file read independently, by hand ----

fn unquoted<'a>(node: Node<'a, '_>, tag: &str) -> &'a str {
    let child = node.children().find(|c| c.has_tag_name(tag)).unwrap_or_else(|| panic!("no <{tag}>"));
    child.text().unwrap_or("").trim().trim_matches('"')
}

fn numbers(node: Node, tag: &str) -> Vec<f64> {
    unquoted(node, tag).split(',').map(|w| w.trim().parse::<f64>().unwrap_or_else(|e| panic!("{w}: {e}"))).collect()
}

/// SI factors, from the definitions of the units.
fn factor(unit: &str) -> f64 {
    match unit {
        "kg" | "kg*m^2" => 1.0,
        "mm" => 1e-3,
        "lbm" => LBM,
        "in" => INCH,
        "lbm*in^2" => LBM * INCH * INCH,
        other => panic!("unit {other} not in the test's table"),
    }
}

/// A `<Frame>` of the file: \[m\] position and the orientation's columns, WORLD.
fn file_frame(frame: Node) -> (Vector3<f64>, Matrix3<f64>) {
    let p = numbers(frame, "position");
    let position = Vector3::new(p[0], p[1], p[2]) * factor(unquoted(frame, "positionUnits"));
    (position, Matrix3::from_column_slice(&numbers(frame, "orientation")))
}

/// A `<Body>` as the file gives it.
struct FileBody {
    name: String,
    subsystem: Option<String>,
    /// \[kg\]
    mass: f64,
    /// \[kg m²\] about the CG, CG axes.
    inertia_cg: Matrix3<f64>,
    frames: HashMap<String, (Vector3<f64>, Matrix3<f64>)>,
    has_mesh: bool,
}

fn file_bodies(doc: &Document) -> Vec<FileBody> {
    let bodies = doc.descendants().filter(|n| n.has_tag_name("Body"));
    bodies
        .map(|b| FileBody {
            name: unquoted(b, "name").to_string(),
            subsystem: b.ancestors().find(|a| a.has_tag_name("Subsystem")).map(|s| unquoted(s, "name").to_string()),
            mass: numbers(b, "mass")[0] * factor(unquoted(b, "massUnits")),
            inertia_cg: Matrix3::from_column_slice(&numbers(b, "inertia")) * factor(unquoted(b, "inertiaUnits")),
            frames: b
                .descendants()
                .filter(|f| f.has_tag_name("Frame"))
                .map(|f| (unquoted(f, "name").to_string(), file_frame(f)))
                .collect(),
            has_mesh: !unquoted(b, "geometryFileName").is_empty(),
        })
        .collect()
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn close(a: &Vector3<f64>, b: &Vector3<f64>, tol: f64) -> bool {
    (a - b).norm() <= tol * (1.0 + b.norm())
}

/// World poses of every frame at q = 0.
fn export_pose(robot: &Robot) -> impl Fn(&str, FrameKind) -> Transform + '_ {
    let model = &robot.model;
    let mut data = Data::new(model);
    forward_kinematics(model, &mut data, &DVector::zeros(model.nv()));
    move |name: &str, kind: FrameKind| {
        let id = model.frames().iter().position(|f| f.name == name && f.kind == kind);
        let id = id.unwrap_or_else(|| panic!("no {kind:?} frame {name}"));
        frame_placement(model, &data, id)
    }
}

/// q = 0 reproduces the file: every centre of mass (1e-9), every mesh frame (at the
/// body's CS1: position 1e-9, orientation 1e-5, the file's six digits), and every
/// moving joint's origin and axis.
fn check_export_pose(robot: &Robot, text: &str) {
    let doc = Document::parse(text).unwrap_or_else(|e| panic!("{e}"));
    let pose = export_pose(robot);
    let mut checked = 0;
    for body in file_bodies(&doc).iter().filter(|b| b.mass > 0.0) {
        let x_world_link = pose(&body.name, FrameKind::Link);
        let link = robot.model.frames().iter().find(|f| f.name == body.name && f.kind == FrameKind::Link);
        let com_link = link.map(|f| f.inertia.com()).unwrap_or_else(Vector3::zeros);
        let com_world = x_world_link.transform_point(&com_link);
        let (cg, _) = body.frames["CG"];
        assert!(close(&com_world, &cg, 1e-9), "{}: CoM {com_world:?} vs CG {cg:?}", body.name);
        if body.has_mesh {
            let visual = robot.visuals.iter().find(|v| v.link == body.name).unwrap_or_else(|| panic!("{}", body.name));
            let x_world_mesh = x_world_link * visual.origin;
            let (p_cs1, r_cs1) = body.frames["CS1"];
            assert!(
                close(&x_world_mesh.translation, &p_cs1, 1e-9),
                "{}: mesh at {:?}",
                body.name,
                x_world_mesh.translation
            );
            assert!((x_world_mesh.rotation - r_cs1).abs().max() < 1e-5, "{}: mesh axes", body.name);
        }
        checked += 1;
    }
    assert!(checked > 0);
    // Moving joints: origin at the follower's connection frame, axis along the primitive's.
    let refs: HashMap<&str, Node> = doc
        .descendants()
        .filter(|n| n.has_tag_name("Frame") && n.has_children())
        .filter_map(|n| n.attribute("ref").map(|r| (r, n)))
        .collect();
    for joint in doc.descendants().filter(|n| n.has_tag_name("SimpleJoint")) {
        let name = unquoted(joint, "name");
        let Some(index) = robot.model.joint_index(name) else { continue };
        let follower = joint
            .descendants()
            .find(|n| n.has_tag_name("follower"))
            .and_then(|f| f.descendants().find(|n| n.has_tag_name("Frame")));
        let follower = refs[follower.and_then(|f| f.attribute("ref")).unwrap_or("")];
        let (p_follower, _) = file_frame(follower);
        let x_world_joint = pose(name, FrameKind::Joint);
        assert!(close(&x_world_joint.translation, &p_follower, 1e-9), "{name}: joint origin");
        let primitive = joint.descendants().find(|n| n.has_tag_name("Primitive")).unwrap_or(joint);
        let a = numbers(primitive, "axis");
        let axis_world = x_world_joint.rotation * robot.model.joints()[index].axis.into_inner();
        assert!(axis_world.cross(&Vector3::new(a[0], a[1], a[2]).normalize()).norm() < 1e-9, "{name}: axis");
    }
}

// ---- the iCub legs (in the repository) ----

#[test]
fn icub_report_matches_golden() {
    let path = common::kept(ICUB);
    check_golden("simscape_gen1_icub.txt", &import(&path), &path);
}

#[test]
fn icub_every_left_leg_inertia_is_flagged_and_no_other() {
    let path = common::kept(ICUB);
    let robot = import(&path);
    let doc_text = read(&path);
    let doc = Document::parse(&doc_text).unwrap_or_else(|e| panic!("{e}"));
    let left: HashSet<String> = file_bodies(&doc)
        .into_iter()
        .filter(|b| b.subsystem.as_deref() == Some("SIM_SEA_L_LEG") && b.mass > 0.0)
        .map(|b| format!("<inertia> in <Body name=\"{}\">", b.name))
        .collect();
    assert_eq!(left.len(), 8);
    let flagged: HashSet<String> =
        robot.report.of_kind(WarningKind::InertiaDefect).map(|w| w.element.clone()).collect();
    assert_eq!(flagged, left);
    assert!(
        robot
            .report
            .of_kind(WarningKind::InertiaDefect)
            .all(|w| w.message.contains("not positive definite") || w.message.contains("triangle inequality"))
    );
}

#[test]
fn icub_total_mass_is_the_files() {
    let path = common::kept(ICUB);
    let robot = import(&path);
    let text = read(&path);
    let doc = Document::parse(&text).unwrap_or_else(|e| panic!("{e}"));
    let total: f64 = file_bodies(&doc).iter().map(|b| b.mass).sum();
    assert!((robot.model.total_mass() - total).abs() <= 1e-12 * total, "{} vs {total}", robot.model.total_mass());
    assert!((total - 45.38205).abs() < 1e-9);
}

#[test]
fn icub_q_zero_is_the_export_pose() {
    let path = common::kept(ICUB);
    check_export_pose(&import(&path), &read(&path));
}

#[test]
fn icub_tree_and_loops() {
    let robot = import(&common::kept(ICUB));
    assert_eq!(robot.model.nv(), 14);
    assert_eq!(robot.model.body_name(0), "RootGround");
    let cut: Vec<&str> = robot.report.of_kind(WarningKind::ClosedLoop).map(|w| w.element.as_str()).collect();
    assert_eq!(
        cut,
        [
            "<SimpleJoint name=\"WEIGHT-1KG--WEIGHT-1KG-1\">",
            "<SimpleJoint name=\"WEIGHT-1KG-2--WEIGHT-1KG-3\">",
            "<SimpleJoint name=\"WEIGHT-1KG-4--WEIGHT-1KG-5\">",
            "<SimpleJoint name=\"SIM_SEA_L_THIGH--SIM_SEA_L_SHANK\">",
        ]
    );
    // The weights are welded in triangles: cutting one weld changes nothing.
    let messages: Vec<&str> = robot.report.of_kind(WarningKind::ClosedLoop).map(|w| w.message.as_str()).collect();
    assert!(messages[..3].iter().all(|m| m.contains("every joint of the loop is a weld")));
    assert!(messages[3].contains("closed by a revolute loop-closure constraint"), "{}", messages[3]);
    // The weld triangles are rigid: no closure for them; the leg's loop has one.
    let names: Vec<&str> = robot.model.loops().iter().map(|l| l.name()).collect();
    assert_eq!(names, ["SIM_SEA_L_THIGH--SIM_SEA_L_SHANK"]);
    // The three RootParts (top level and one per leg subsystem) are told apart.
    for name in ["RootPart", "SIM_SEA_R_LEG/RootPart", "SIM_SEA_L_LEG/RootPart"] {
        assert!(robot.model.frame_id(name).is_some(), "{name}");
    }
    // User-added frames are kept, under their display names.
    assert!(robot.model.frame_id("SIM_ROOT_LINK/SCSYS_EMS_ACCEL").is_some());
}

// ---- the four-bar (outside the repository) ----

#[test]
fn fourbar_report_matches_golden() {
    let Some(path) = common::sample(FOURBAR) else { return };
    check_golden("simscape_gen1_fourbar.txt", &import(&path), &path);
}

#[test]
fn fourbar_mass_properties_are_the_hand_conversion() {
    let Some(path) = common::sample(FOURBAR) else { return };
    let robot = import(&path);
    // The numbers of PRT0001, converted by hand.
    let link = robot.model.frames().iter().find(|f| f.name == "PRT0001" && f.kind == FrameKind::Link);
    let inertia = link.map(|f| f.inertia).unwrap_or_default();
    assert!((inertia.mass - 1595.92 * 0.453_592_37).abs() <= 1e-12 * inertia.mass);
    let i_cg = Matrix3::new(8126.51, 0.0, -0.193068, 0.0, 386552.0, 0.0, -0.193068, 0.0, 385075.0)
        * (0.453_592_37 * 0.0254 * 0.0254);
    // Rotations do not change principal moments; compare those (the CG axes are rounded).
    let (got, want) = (principal_moments(&inertia.inertia_com()), principal_moments(&i_cg));
    for k in 0..3 {
        assert!((got[k] - want[k]).abs() <= 1e-9 * want[2], "{got:?} vs {want:?}");
    }
    // Every body, from the file.
    let text = read(&path);
    let doc = Document::parse(&text).unwrap_or_else(|e| panic!("{e}"));
    for body in file_bodies(&doc).iter().filter(|b| b.mass > 0.0) {
        let f = robot.model.frames().iter().find(|f| f.name == body.name && f.kind == FrameKind::Link);
        let inertia = f.map(|f| f.inertia).unwrap_or_default();
        assert!((inertia.mass - body.mass).abs() <= 1e-12 * body.mass, "{}", body.name);
        let (got, want) = (principal_moments(&inertia.inertia_com()), principal_moments(&body.inertia_cg));
        for k in 0..3 {
            assert!((got[k] - want[k]).abs() <= 1e-9 * want[2], "{}: {got:?} vs {want:?}", body.name);
        }
    }
    let total = (4527.49 + 1595.92 + 2485.02 + 6073.19) * 0.453_592_37;
    assert!((robot.model.total_mass() - total).abs() <= 1e-12 * total);
}

#[test]
fn fourbar_loop_is_cut_once() {
    let Some(path) = common::sample(FOURBAR) else { return };
    let robot = import(&path);
    let loops: Vec<_> = robot.report.of_kind(WarningKind::ClosedLoop).collect();
    assert_eq!(loops.len(), 1);
    assert_eq!(loops[0].element, "<SimpleJoint name=\"PRT0002--PRT0003\">");
    for body in ["PRT0001", "PRT0002", "PRT0003", "PRT0004"] {
        assert!(loops[0].message.contains(body), "{}", loops[0].message);
    }
    assert_eq!(robot.model.nv(), 3);
    assert!(robot.model.joint_index("PRT0002--PRT0003").is_none());
}

#[test]
fn fourbar_q_zero_is_the_export_pose() {
    let Some(path) = common::sample(FOURBAR) else { return };
    let robot = import(&path);
    check_export_pose(&robot, &read(&path));
    // STL in inches.
    for visual in &robot.visuals {
        let lagrange_cad::Geometry::Mesh { scale, .. } = &visual.geometry else { panic!("a mesh") };
        assert_eq!(*scale, Vector3::repeat(0.0254));
    }
}

// ---- small hostile inputs ----

fn frame(name: &str, reference: Option<u32>, position: &str) -> String {
    let r = reference.map(|r| format!(" ref=\"{r}\"")).unwrap_or_default();
    format!(
        "<Frame{r}><name>\"{name}\"</name><position>{position}</position><positionOrigin>\"WORLD\"</positionOrigin>\
         <positionReferenceFrame>\"WORLD\"</positionReferenceFrame><positionUnits>\"mm\"</positionUnits>\
         <orientation>1,0,0,0,1,0,0,0,1</orientation><orientationType>\"3x3 Transform\"</orientationType>\
         <orientationUnits>\"rad\"</orientationUnits><orientationReferenceFrame>\"WORLD\"</orientationReferenceFrame></Frame>\n"
    )
}

/// A ground and a one-kilogram arm on a revolute joint, one element a line.
fn arm() -> String {
    format!(
        "<PhysicalModelingXMLFile>\n<name>\"arm\"</name>\n<SimMechanics>\n<bodies>\n<Body>\n<name>\"arm\"</name>\n\
         <mass>1</mass>\n<massUnits>\"kg\"</massUnits>\n<inertia>0.1,0,0,0,0.1,0,0,0,0.1</inertia>\n\
         <inertiaUnits>\"kg*m^2\"</inertiaUnits>\n<frames>\n{}{}{}</frames>\n<geometryFileName>\"\"</geometryFileName>\n</Body>\n</bodies>\n\
         <joints>\n<SimpleJoint>\n<name>\"shoulder\"</name>\n\
         <base><JointSide><connection><Frame ref=\"1\"></Frame></connection></JointSide></base>\n\
         <follower><JointSide><connection><Frame ref=\"2\"></Frame></connection></JointSide></follower>\n\
         <primitives>\n<Primitive>\n<name>\"revolute\"</name>\n<referenceFrame>\"WORLD\"</referenceFrame>\n<axis>0,0,1</axis>\n</Primitive>\n</primitives>\n\
         </SimpleJoint>\n</joints>\n<grounds>\n<Ground>\n<name>\"RootGround\"</name>\n<frame>{}</frame>\n</Ground>\n</grounds>\n\
         <subsystems></subsystems>\n</SimMechanics>\n</PhysicalModelingXMLFile>\n",
        frame("CG", None, "100,0,0"),
        frame("CS1", None, "0,0,0"),
        frame("CS2", Some(2), "0,0,0"),
        frame("CS1", Some(1), "0,0,0"),
    )
}

#[allow(clippy::result_large_err)] // ImportError is the crate's public error
fn parse(text: &str) -> Result<Robot, ImportError> {
    parse_str(text, Path::new("arm.xml"), &SimscapeOptions::default())
}

/// The line (from 1) of the first line holding `needle`.
fn line_of(text: &str, needle: &str) -> u32 {
    let index = text.lines().position(|l| l.contains(needle)).unwrap_or_else(|| panic!("{needle} not in the text"));
    u32::try_from(index + 1).unwrap_or(u32::MAX)
}

/// `arm()` with `from` replaced by `to` must fail at the line of `to`.
fn fails(from: &str, to: &str) -> ImportError {
    let base = arm();
    assert!(base.contains(from), "{from}");
    let text = base.replacen(from, to, 1);
    let error = match parse(&text) {
        Ok(_) => panic!("{to}: imported"),
        Err(e) => e,
    };
    let location = error.location().unwrap_or_else(|| panic!("{error}: no location"));
    assert_eq!(location.line, line_of(&text, to), "{error}");
    assert!(error.to_string().starts_with("arm.xml:"), "{error}");
    error
}

#[test]
fn the_arm_imports() {
    let robot = parse(&arm()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(robot.model.nv(), 1);
    assert!(robot.report.warnings.is_empty(), "{:?}", robot.report.warnings);
    // The CG 100 mm along x.
    let com = robot.model.inertia(1).com();
    assert!((com - Vector3::new(0.1, 0.0, 0.0)).norm() < 1e-15);
}

#[test]
fn malformed_numbers_are_located() {
    for bad in ["<mass>abc</mass>", "<mass>nan</mass>", "<mass>inf</mass>", "<mass></mass>", "<mass>1,2</mass>"] {
        let e = fails("<mass>1</mass>", bad);
        assert!(matches!(e, ImportError::BadNumber { .. } | ImportError::WrongTextCount { .. }), "{e}");
        assert!(e.to_string().contains("<mass> in <Body name=\"arm\">"), "{e}");
    }
    let e = fails("<inertia>0.1,0,0,0,0.1,0,0,0,0.1</inertia>", "<inertia>0.1,0,0,0,0.1,0,0,0</inertia>");
    assert!(matches!(e, ImportError::WrongTextCount { found: 8, expected: 9, .. }), "{e}");
    let e = fails("<axis>0,0,1</axis>", "<axis>0,0,x</axis>");
    assert!(matches!(e, ImportError::BadNumber { .. }), "{e}");
    let e = fails("<axis>0,0,1</axis>", "<axis>0,0,0</axis>");
    assert!(matches!(e, ImportError::ZeroAxis { .. }), "{e}");
}

#[test]
fn unknown_and_missing_units_are_located() {
    let e = fails("<massUnits>\"kg\"</massUnits>", "<massUnits>\"stone\"</massUnits>");
    assert!(matches!(&e, ImportError::UnknownUnit { unit, .. } if unit == "stone"), "{e}");
    let e = fails("<inertiaUnits>\"kg*m^2\"</inertiaUnits>", "<inertiaUnits>\"kg*m\"</inertiaUnits>");
    assert!(matches!(&e, ImportError::UnknownUnit { unit, .. } if unit == "kg*m"), "{e}");
    // A missing unit: located at the body.
    let text = arm().replacen("<massUnits>\"kg\"</massUnits>", "", 1);
    let e = parse(&text).err().unwrap_or_else(|| panic!("imported"));
    assert!(matches!(&e, ImportError::UnknownUnit { unit, .. } if unit.is_empty()), "{e}");
    assert_eq!(e.location().map(|l| l.line), Some(line_of(&text, "<Body>")));
}

#[test]
fn missing_references_are_located() {
    let e = fails("<Frame ref=\"2\"></Frame>", "<Frame ref=\"99\"></Frame>");
    assert!(matches!(&e, ImportError::Unresolved { name, .. } if name == "99"), "{e}");
    let e = fails("<Frame ref=\"2\"></Frame>", "<Frame></Frame>");
    assert!(matches!(e, ImportError::MissingAttribute { .. }), "{e}");
    let e = fails("<Frame ref=\"1\"><name>\"CS1\"</name>", "<Frame ref=\"2\"><name>\"CS1\"</name>");
    assert!(matches!(e, ImportError::DuplicateName { .. }), "{e}");
    // No CG frame: located at the body.
    let text = arm().replacen("<name>\"CG\"</name>", "<name>\"CG0\"</name>", 1);
    let e = parse(&text).err().unwrap_or_else(|| panic!("imported"));
    assert!(matches!(&e, ImportError::Unresolved { name, .. } if name == "CG"), "{e}");
    assert_eq!(e.location().map(|l| l.line), Some(line_of(&text, "<Body>")));
}

#[test]
fn unsupported_constructs_are_located() {
    let e = fails("<Primitive>\n<name>\"revolute\"</name>", "<Primitive><name>\"bushing\"</name>");
    assert!(matches!(&e, ImportError::Unsupported { construct, .. } if construct.contains("bushing")), "{e}");
    let e = fails(
        "<positionReferenceFrame>\"WORLD\"</positionReferenceFrame>",
        "<positionReferenceFrame>\"CS1\"</positionReferenceFrame>",
    );
    assert!(matches!(e, ImportError::Unsupported { .. }), "{e}");
    let e = fails(
        "<orientationType>\"3x3 Transform\"</orientationType>",
        "<orientationType>\"Quaternion\"</orientationType>",
    );
    assert!(matches!(e, ImportError::Unsupported { .. }), "{e}");
    let e = fails("<orientation>1,0,0,0,1,0,0,0,1</orientation>", "<orientation>1,0,0,0,1,0,0,0,-1</orientation>");
    assert!(matches!(&e, ImportError::Unsupported { construct, .. } if construct.contains("not a rotation")), "{e}");
    let e = fails("<referenceFrame>\"WORLD\"</referenceFrame>", "<referenceFrame>\"BASE\"</referenceFrame>");
    assert!(matches!(e, ImportError::Unsupported { .. }), "{e}");
    let e = fails("<mass>1</mass>", "<mass>-1</mass>");
    assert!(matches!(e, ImportError::NegativeMass { .. }), "{e}");
}

#[test]
fn wrong_roots_and_broken_xml_are_errors() {
    let e = parse("<robot name=\"x\"/>").err().unwrap_or_else(|| panic!("imported"));
    assert!(matches!(&e, ImportError::WrongRoot { found, .. } if found == "robot"), "{e}");
    let e = parse(&arm().replace("</PhysicalModelingXMLFile>", "")).err().unwrap_or_else(|| panic!("imported"));
    assert!(matches!(e, ImportError::Xml { .. }), "{e}");
    let e = parse("<PhysicalModelingXMLFile/>").err().unwrap_or_else(|| panic!("imported"));
    assert!(matches!(e, ImportError::MissingElement { .. }), "{e}");
    // Every prefix of a valid file: an error or a model, never a panic.
    let text = arm();
    for end in (0..text.len()).filter(|&i| text.is_char_boundary(i)).step_by(7) {
        let _ = parse(&text[..end]);
    }
}

#[test]
fn several_primitives_become_a_chain() {
    let universal = "<Primitive>\n<name>\"revolute\"</name>\n<referenceFrame>\"WORLD\"</referenceFrame>\n<axis>1,0,0</axis>\n</Primitive>\n\
                     <Primitive>\n<name>\"weld\"</name>\n<referenceFrame>\"WORLD\"</referenceFrame>\n<axis>1,0,0</axis>\n</Primitive>\n\
                     <Primitive>\n<name>\"revolute\"</name>\n<referenceFrame>\"WORLD\"</referenceFrame>\n<axis>0,1,0</axis>\n</Primitive>\n";
    let text = arm().replace("<primitives>\n", &format!("<primitives>\n{universal}"));
    let robot = parse(&text).unwrap_or_else(|e| panic!("{e}"));
    let names: Vec<&str> = robot.model.joints().iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, ["shoulder/revolute1", "shoulder/revolute2", "shoulder/revolute3"]);
    // The intermediate bodies are massless by construction: no warning.
    assert!(robot.report.warnings.is_empty(), "{:?}", robot.report.warnings);
}

#[test]
fn a_spherical_primitive_is_a_ball_joint_about_the_joint_point() {
    let spherical = arm().replace("<name>\"revolute\"</name>", "<name>\"spherical\"</name>");
    let robot = parse(&spherical).unwrap_or_else(|e| panic!("{e}"));
    let model = &robot.model;
    assert_eq!((model.nq(), model.nv()), (4, 3));
    assert_eq!(model.joints()[0].kind, lagrange::JointKind::Spherical);
    // The export pose is the identity quaternion; the arm's centre of mass (100 mm along
    // x) swings about the joint point under gravity like a spherical pendulum: at rest
    // the gravity torque is m g × 0.1 m about the horizontal axis.
    let q = lagrange::configuration::neutral(model);
    let mut data = lagrange::Data::new(model);
    let phi = lagrange::gravity_vector(model, &mut data, &q);
    assert!((phi.norm() - 9.81 * 0.1).abs() < 1e-12, "{phi:?}");
}

#[test]
fn an_orientation_off_orthonormal_beyond_rounding_is_snapped_with_a_located_warning() {
    // Four digits, off by 3.3e-5 (max |RᵀR − I|; six digits leave under 1e-6): kept,
    // snapped to the nearest rotation, and warned at the <orientation>.
    let rough = "<orientation>-0.32,0.9474,0,0,0,1,0.9474,0.32,0</orientation>";
    let text = arm().replacen("<orientation>1,0,0,0,1,0,0,0,1</orientation>", rough, 1);
    let robot = parse(&text).unwrap_or_else(|e| panic!("{e}"));
    let warnings: Vec<String> = robot.report.warnings.iter().map(|w| w.to_string()).collect();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert_eq!(robot.report.warnings[0].location.as_ref().map(|l| l.line), Some(line_of(&text, rough)));
    assert!(warnings[0].contains("the orientation is off orthonormal by 3.32e-5"), "{warnings:?}");
    // Six digits, as the exports write them: silent.
    let rounded = "<orientation>-0.319989,0.947421,0,0,0,1,0.947421,0.319989,0</orientation>";
    let text = arm().replacen("<orientation>1,0,0,0,1,0,0,0,1</orientation>", rounded, 1);
    let robot = parse(&text).unwrap_or_else(|e| panic!("{e}"));
    assert!(robot.report.warnings.is_empty(), "{:?}", robot.report.warnings);
}

#[test]
fn every_mesh_is_a_collision_shape_as_well_as_a_visual() {
    let robot = import(&common::kept(ICUB));
    assert!(!robot.visuals.is_empty());
    assert_eq!(robot.collisions.len(), robot.visuals.len());
    for (collision, visual) in robot.collisions.iter().zip(&robot.visuals) {
        assert_eq!(
            (&collision.link, &collision.origin, &collision.geometry),
            (&visual.link, &visual.origin, &visual.geometry)
        );
        assert_eq!(collision.material, None);
    }
}
