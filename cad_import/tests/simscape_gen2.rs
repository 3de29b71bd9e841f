//! Second-generation Simscape Multibody XML (`SimMechanicsImportXML` v1.0,
//! `SimscapeMultibodyImportXML` v2.0): the three CAD samples (report snapshots, SI
//! mass properties, inferred joints, poses at q = 0 against an independent reading
//! of the instance tree, the wrist's loops) and located errors for bad input.

mod common;

use std::collections::HashMap;
use std::path::Path;

use lagrange::{Data, FrameKind, Transform, forward_kinematics};
use lagrange_cad::simscape::{SimscapeOptions, load, parse_str};
use lagrange_cad::{Geometry, ImportError, Robot, WarningKind};
use nalgebra::{DVector, Matrix3, Vector3};

const WRIST: &str = "sm2g_v2_icub_wrist_creo/IC_021_G_207_MECH.xml";
const HEXAPOD: &str = "sm2g_v1_hexapod_link1_solidworks/Link1.xml";
const PENDULUM: &str = "sm2g_v2_pendulum_solidworks_step/full assembly.xml";

fn import(path: &Path) -> Robot {
    load(path, &SimscapeOptions::default()).unwrap_or_else(|e| panic!("{e}"))
}

/// The report's lines with the sample's folder left out of the locations.
fn report_lines(robot: &Robot, path: &Path) -> Vec<String> {
    let folder = format!("{}/", path.parent().expect("a folder").display());
    robot.report.warnings.iter().map(|w| w.to_string().replace(&folder, "")).collect()
}

/// Compares the report with `tests/golden/{name}`; `UPDATE_GOLDEN=1` rewrites it.
fn golden(name: &str, lines: &[String]) {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden").join(name);
    let text = lines.iter().map(|l| format!("{l}\n")).collect::<String>();
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        std::fs::create_dir_all(file.parent().expect("a folder")).expect("golden folder");
        std::fs::write(&file, &text).expect("golden file written");
        return;
    }
    let expected = std::fs::read_to_string(&file)
        .unwrap_or_else(|e| panic!("{}: {e} (UPDATE_GOLDEN=1 writes it)", file.display()));
    if expected != text {
        let first = expected.lines().zip(text.lines()).position(|(a, b)| a != b);
        panic!(
            "{} differs (first differing line {first:?}); got:\n{text}\n(UPDATE_GOLDEN=1 rewrites it)",
            file.display()
        );
    }
}

// ---------------------------------------------------------------------------
// An independent reading of the instance tree: row-major rotations composed
// from the root, body names by the documented rule.

/// A part instance: its uid path, body name, world pose and part uid.
struct PartInstance {
    uids: Vec<String>,
    name: String,
    x_world_part: Transform,
    part: String,
}

fn numbers(node: roxmltree::Node, tag: &str) -> Vec<f64> {
    let child = node.children().find(|c| c.tag_name().name() == tag).unwrap_or_else(|| panic!("<{tag}>"));
    child.text().unwrap_or("").split_whitespace().map(|w| w.parse().expect("a number")).collect()
}

fn element<'a, 'i>(node: roxmltree::Node<'a, 'i>, tag: &str) -> Option<roxmltree::Node<'a, 'i>> {
    node.children().find(|c| c.tag_name().name() == tag)
}

/// An instance met walking the tree: uid path, name path, world pose, entity uid,
/// whether the entity is a part.
type Walked = (Vec<String>, Vec<String>, Transform, String, bool);

/// The world line (point \[m\], unit direction) of geometry `index` of constraint
/// `name`, from the file's numbers and the instance tree.
fn mate_line(
    text: &str,
    instances: &[PartInstance],
    name: &str,
    index: usize,
    m_per_unit: f64,
) -> (Vector3<f64>, Vector3<f64>) {
    let doc = roxmltree::Document::parse(text).expect("XML");
    let constraint = doc.descendants().find(|n| n.attribute("name") == Some(name)).expect(name);
    let geometry =
        constraint.children().filter(|c| c.tag_name().name() == "ConstraintGeometry").nth(index).expect("geometry");
    let path = element(geometry, "InstancePath").expect("<InstancePath>");
    let uids: Vec<String> =
        path.children().filter(|c| c.is_element()).map(|c| c.text().expect("uid").to_string()).collect();
    let x = instances.iter().find(|i| i.uids == uids).map(|i| i.x_world_part).expect("instance");
    let p = numbers(geometry, "Position");
    let d = numbers(geometry, "Axis");
    let point = x.transform_point(&(Vector3::new(p[0], p[1], p[2]) * m_per_unit));
    (point, (x.rotation * Vector3::new(d[0], d[1], d[2])).normalize())
}

/// Every part instance of the file, posed with lengths times `metres_per_unit`.
fn part_instances(text: &str, metres_per_unit: f64) -> Vec<PartInstance> {
    let doc = roxmltree::Document::parse(text).expect("XML");
    let parts: Vec<String> = doc
        .descendants()
        .filter(|n| n.tag_name().name() == "Part")
        .map(|n| n.attribute("uid").expect("uid").to_string())
        .collect();
    let mut all: Vec<Walked> = Vec::new();
    fn walk(
        node: roxmltree::Node,
        uids: &[String],
        names: &[String],
        x_world_parent: &Transform,
        scale: f64,
        parts: &[String],
        all: &mut Vec<Walked>,
    ) {
        for instance in node.children().filter(|c| c.tag_name().name() == "Instance") {
            let transform = element(instance, "Transform").expect("<Transform>");
            let r = numbers(transform, "Rotation");
            let t = numbers(transform, "Translation");
            // Row-major: the first three numbers are the first row.
            let rotation = Matrix3::new(r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8]);
            let x_parent_instance = Transform::new(rotation, Vector3::new(t[0], t[1], t[2]) * scale);
            let x_world_instance = x_world_parent.compose(&x_parent_instance);
            let mut uids = uids.to_vec();
            uids.push(instance.attribute("uid").expect("uid").to_string());
            let mut names = names.to_vec();
            names.push(instance.attribute("name").expect("name").to_string());
            walk(instance, &uids, &names, &x_world_instance, scale, parts, all);
            let entity = instance.attribute("entityUid").expect("entityUid").to_string();
            let is_part = parts.contains(&entity);
            all.push((uids, names, x_world_instance, entity, is_part));
        }
    }
    let tree = doc.descendants().find(|n| n.tag_name().name() == "InstanceTree").expect("<InstanceTree>");
    walk(tree, &[], &[], &Transform::identity(), metres_per_unit, &parts, &mut all);
    let joined: Vec<String> = all.iter().map(|(_, names, ..)| names.join("/")).collect();
    all.iter()
        .zip(&joined)
        .filter(|((.., is_part), _)| *is_part)
        .map(|((uids, _, x, entity, _), plain)| {
            let repeated = joined.iter().filter(|j| *j == plain).count() > 1;
            let name = if repeated { format!("{plain}#{}", uids.join("/")) } else { plain.clone() };
            PartInstance { uids: uids.clone(), name, x_world_part: *x, part: entity.clone() }
        })
        .collect()
}

/// Mass, centre of mass and inertia tensor of each part uid, in the file's units.
fn mass_properties(text: &str) -> HashMap<String, (f64, Vector3<f64>, Matrix3<f64>)> {
    let doc = roxmltree::Document::parse(text).expect("XML");
    doc.descendants()
        .filter(|n| n.tag_name().name() == "Part")
        .map(|part| {
            let props = element(part, "MassProperties").expect("<MassProperties>");
            let m = numbers(props, "Mass")[0];
            let c = numbers(props, "CenterOfMass");
            // Ixx Iyy Izz Iyz Izx Ixy: the products are the tensor's off-diagonal elements.
            let i = numbers(props, "Inertia");
            let tensor = Matrix3::new(i[0], i[5], i[4], i[5], i[1], i[3], i[4], i[3], i[2]);
            (part.attribute("uid").expect("uid").to_string(), (m, Vector3::new(c[0], c[1], c[2]), tensor))
        })
        .collect()
}

/// World poses of every link frame at q = 0.
fn link_poses(robot: &Robot) -> HashMap<String, Transform> {
    let model = &robot.model;
    let mut data = Data::new(model);
    forward_kinematics(model, &mut data, &DVector::zeros(model.nv()));
    model
        .frames()
        .iter()
        .filter(|f| f.kind == FrameKind::Link)
        .map(|f| (f.name.clone(), data.x_world_body[f.body].compose(&f.x_body_frame)))
        .collect()
}

fn close(a: f64, b: f64, tolerance: f64) -> bool {
    (a - b).abs() <= tolerance
}

/// At q = 0 each part's centre of mass and inertia tensor, seen from the world,
/// are where the instance tree and the file's mass properties put them (in SI:
/// lengths × `m_per_unit`, masses × `kg_per_unit`). Returns how many parts were checked.
fn check_mass_properties_in_world(robot: &Robot, text: &str, m_per_unit: f64, kg_per_unit: f64) -> usize {
    let poses = link_poses(robot);
    let props = mass_properties(text);
    let frames = robot.model.frames();
    let instances = part_instances(text, m_per_unit);
    for instance in &instances {
        let name = &instance.name;
        let x_world_link = poses.get(name).unwrap_or_else(|| panic!("link `{name}`"));
        let frame = frames.iter().find(|f| f.kind == FrameKind::Link && &f.name == name).expect("frame");
        let (mass, com, tensor) = &props[&instance.part];
        // A hand conversion of the file's numbers.
        let mass_kg = mass * kg_per_unit;
        let com_m = com * m_per_unit;
        let inertia_kg_m2 = tensor * (kg_per_unit * m_per_unit * m_per_unit);
        assert!(close(frame.inertia.mass, mass_kg, 1e-12 * mass_kg), "{name}: {} kg", frame.inertia.mass);
        let com_world = x_world_link.transform_point(&frame.inertia.com());
        let expected_com = instance.x_world_part.transform_point(&com_m);
        assert!((com_world - expected_com).norm() <= 1e-12, "{name}: CoM {com_world} vs {expected_com}");
        let r = x_world_link.rotation;
        let inertia_world = r * frame.inertia.inertia_com() * r.transpose();
        let rp = instance.x_world_part.rotation;
        let expected = rp * inertia_kg_m2 * rp.transpose();
        let scale = expected.norm();
        assert!((inertia_world - expected).norm() <= 1e-9 * scale, "{name}: {inertia_world} vs {expected}");
    }
    instances.len()
}

/// Moving joints of the model: name → (unit axis in the world, a point of it) at q = 0.
fn moving_joints(robot: &Robot) -> HashMap<String, (Vector3<f64>, Vector3<f64>)> {
    let model = &robot.model;
    let mut data = Data::new(model);
    forward_kinematics(model, &mut data, &DVector::zeros(model.nv()));
    (1..model.n_bodies())
        .map(|i| {
            let joint = model.joint(i);
            let x = data.x_world_body[i];
            (joint.name.clone(), (x.rotation * joint.axis.into_inner(), x.translation))
        })
        .collect()
}

// ---------------------------------------------------------------------------
// The wrist (kept in the repository).

#[test]
fn wrist_report_snapshot() {
    let path = common::kept(WRIST);
    let robot = import(&path);
    golden("simscape_gen2_wrist.txt", &report_lines(&robot, &path));
}

#[test]
fn wrist_mass_properties_are_si_and_poses_follow_the_instance_tree() {
    let path = common::kept(WRIST);
    let robot = import(&path);
    let text = std::fs::read_to_string(&path).expect("sample");
    // No <DataUnits>: kg and mm (inertia kg mm²).
    let parts = check_mass_properties_in_world(&robot, &text, 1e-3, 1.0);
    assert_eq!(parts, 43);
    let total: f64 = mass_properties(&text).len() as f64;
    assert_eq!(total, 12.0);
    let warning = robot.report.of_kind(WarningKind::Units).next().expect("a units note");
    assert!(warning.message.contains("no <DataUnits>"), "{warning}");
}

#[test]
fn wrist_joints_are_nine_revolutes_in_two_closed_loops() {
    let path = common::kept(WRIST);
    let robot = import(&path);
    let text = std::fs::read_to_string(&path).expect("sample");
    let revolutes = [
        "Coincident_5795_0 + Coincident_5795_1",
        "Concentric_5796_0 + Coincident_5796_1",
        "Coincident_5803_0 + Distance_5803_1",
        "Concentric_5930_0 + Coincident_5930_1",
        "Coincident_5931_0 + Distance_5931_1",
        "Concentric_5932_0 + Coincident_5932_1",
        "Concentric_185_0 + Coincident_185_1",
        "Concentric_185_2 + Distance_185_3",
        "Concentric_185_4 + Distance_185_5",
    ];
    let moving = moving_joints(&robot);
    let cut: Vec<String> = robot.report.of_kind(WarningKind::ClosedLoop).map(|w| w.message.clone()).collect();
    // 7 bodies move (3 motors, 3 legs, the platform); 9 revolutes close 2 loops.
    assert_eq!(robot.model.nv(), 7, "{:?}", moving.keys());
    assert_eq!(cut.len(), 2, "{cut:?}");
    for name in revolutes {
        let is_cut = cut.iter().any(|m| m.contains(&format!("joint `{name}` closes")));
        assert!(moving.contains_key(name) != is_cut, "{name}: moving or cut, not both");
    }
    for message in &cut {
        assert!(message.contains("IC_021_P_181"), "the loops close at the platform: {message}");
    }
    // Axes: the motors turn about the world's z axis through the origin; each leg
    // about the axis of its concentric mate, computed here from the instance tree.
    let instances = part_instances(&text, 1e-3);
    let on_z = (Vector3::zeros(), Vector3::z());
    let mate = |name: &str| mate_line(&text, &instances, name, 0, 1e-3);
    let platform = |name: &str| mate_line(&text, &instances, name, 1, 1e-3);
    let expected = [
        ("Coincident_5795_0 + Coincident_5795_1", on_z, 1e-9),
        ("Coincident_5803_0 + Distance_5803_1", on_z, 1e-9),
        ("Coincident_5931_0 + Distance_5931_1", on_z, 1e-9),
        ("Concentric_5796_0 + Coincident_5796_1", mate("Concentric_5796_0"), 1e-9),
        ("Concentric_5930_0 + Coincident_5930_1", mate("Concentric_5930_0"), 1e-9),
        ("Concentric_5932_0 + Coincident_5932_1", mate("Concentric_5932_0"), 1e-9),
        // The platform's mates: the export pose misses two of them by 6e-5 rad (the
        // report says so), so their axes agree with the platform's only to 1e-4.
        ("Concentric_185_0 + Coincident_185_1", platform("Concentric_185_0"), 1e-9),
        ("Concentric_185_2 + Distance_185_3", platform("Concentric_185_2"), 1e-4),
        ("Concentric_185_4 + Distance_185_5", platform("Concentric_185_4"), 1e-4),
    ];
    for (name, (p_line, d_line), tolerance) in expected {
        let Some((axis, origin)) = moving.get(name) else { continue }; // cut
        assert!(axis.cross(&d_line).norm() <= tolerance, "{name}: axis {axis} vs {d_line}");
        let off_axis = (origin - p_line).cross(&d_line).norm();
        assert!(off_axis <= tolerance * 0.05, "{name}: joint origin {off_axis} m off the mate's axis");
    }
    // Non-unit line axes were normalised, each with a note.
    let notes = robot.report.of_kind(WarningKind::InferredJoint).filter(|w| w.message.contains("normalised")).count();
    assert_eq!(notes, 6);
}

// ---------------------------------------------------------------------------
// The hexapod link (SolidWorks, v1.0, STL in inches; not in the repository).

#[test]
fn hexapod_report_snapshot() {
    let Some(path) = common::sample(HEXAPOD) else { return };
    let robot = import(&path);
    golden("simscape_gen2_hexapod.txt", &report_lines(&robot, &path));
}

#[test]
fn hexapod_mates_weld_everything_and_meshes_are_in_inches() {
    let Some(path) = common::sample(HEXAPOD) else { return };
    let robot = import(&path);
    let text = std::fs::read_to_string(&path).expect("sample");
    // DataUnits kg and m.
    assert_eq!(check_mass_properties_in_world(&robot, &text, 1.0, 1.0), 19);
    // Concentric + coincident + parallel (and two concentric axes + a plane) leave
    // nothing free: the whole link is one rigid body.
    assert_eq!(robot.model.nv(), 0);
    let welds = robot.report.of_kind(WarningKind::InferredJoint).filter(|w| w.message.starts_with("a weld")).count();
    assert_eq!(welds, 4);
    // Every part's STL is in the part's ModelUnits (inch), found by its name with spaces.
    let poses = link_poses(&robot);
    let instances = part_instances(&text, 1.0);
    assert_eq!(robot.visuals.len(), 19);
    for visual in &robot.visuals {
        let Geometry::Mesh { uri, resolved, scale } = &visual.geometry else { panic!("a mesh") };
        assert_eq!(*scale, Vector3::repeat(0.0254), "{uri}");
        let present = [
            "asb-04_Default_sldprt.STL",
            "asb-06_Default_sldprt.STL",
            "bottom cover_Default_sldprt.STL",
            "spline output_Default_sldprt.STL",
        ];
        assert_eq!(resolved.is_some(), present.contains(&uri.as_str()), "{uri}");
        if let Some(file) = resolved {
            assert_eq!(file, &path.with_file_name(uri));
        }
        // The mesh sits where the instance tree puts its part.
        let instance = instances.iter().find(|i| i.name == visual.link).expect("instance");
        let x_world_mesh = poses[&visual.link].compose(&visual.origin);
        assert!((x_world_mesh.rotation - instance.x_world_part.rotation).norm() <= 1e-12, "{}", visual.link);
        assert!((x_world_mesh.translation - instance.x_world_part.translation).norm() <= 1e-12, "{}", visual.link);
    }
    let missing = robot.report.of_kind(WarningKind::MissingMesh).count();
    assert_eq!(missing, 4 * 2 + 2 + 2, "the long screws, servo cases and servo covers of both servos");
    // Colours are the parts' diffuse colours.
    let spline = robot.visuals.iter().find(|v| v.link == "servo-2/spline output-1").expect("spline");
    let color = spline.material.as_deref().and_then(|m| robot.material(m)).and_then(|m| m.color);
    let doc = roxmltree::Document::parse(&text).expect("XML");
    let part = doc.descendants().find(|n| n.attribute("name") == Some("spline output")).expect("part");
    let diffuse = part.descendants().find(|n| n.tag_name().name() == "Diffuse").expect("<Diffuse>");
    let rgba = ["r", "g", "b", "a"].map(|c| diffuse.attribute(c).and_then(|v| v.parse::<f64>().ok()).expect(c));
    assert_eq!(color, Some(rgba));
}

// ---------------------------------------------------------------------------
// The rotary pendulum (SolidWorks, v2.0, STEP geometry; not in the repository).

#[test]
fn pendulum_report_snapshot() {
    let Some(path) = common::sample(PENDULUM) else { return };
    let robot = import(&path);
    golden("simscape_gen2_pendulum.txt", &report_lines(&robot, &path));
}

#[test]
fn pendulum_joints_unknown_constraint_and_exporter_log() {
    let Some(path) = common::sample(PENDULUM) else { return };
    let robot = import(&path);
    let text = std::fs::read_to_string(&path).expect("sample");
    assert_eq!(check_mass_properties_in_world(&robot, &text, 1.0, 1.0), 11);
    let moving = moving_joints(&robot);
    let mut names: Vec<&str> = moving.keys().map(String::as_str).collect();
    names.sort_unstable();
    assert_eq!(
        names,
        [
            "Coincident21 + Concentric20",
            "Coincident25 + Concentric27",
            "Coincident26 + Concentric28 + Concentric29",
            "Concentric6 + Coincident4",
        ]
    );
    // The pendulum's own axis: the concentric mate's, link 2's x axis in the world.
    let instances = part_instances(&text, 1.0);
    let (axis, origin) = moving["Coincident26 + Concentric28 + Concentric29"];
    let (p, d) = mate_line(&text, &instances, "Concentric28", 1, 1.0);
    assert!(axis.cross(&d).norm() <= 1e-9, "{axis} vs {d}");
    assert!((origin - p).cross(&d).norm() <= 1e-12, "{origin} off the axis through {p}");
    // Cylindrical and planar combinations are named and left out; the Lock mate the
    // exporter could not translate is reported, as are the exporter's own messages.
    let unsupported: Vec<String> =
        robot.report.of_kind(WarningKind::UnsupportedConstraint).map(|w| w.to_string()).collect();
    assert_eq!(unsupported.iter().filter(|m| m.contains("a cylindrical joint")).count(), 3, "{unsupported:#?}");
    assert_eq!(unsupported.iter().filter(|m| m.contains("a planar joint")).count(), 1, "{unsupported:#?}");
    assert_eq!(unsupported.iter().filter(|m| m.contains("<UnknownConstraint name=\"Lock3\">")).count(), 1);
    let log: Vec<_> = robot.report.of_kind(WarningKind::ExporterMessage).collect();
    assert_eq!(log.len(), 3);
    assert!(log.iter().all(|w| w.location.as_ref().is_some_and(|l| l.file.ends_with("full assembly_error.txt"))));
    // STEP is not read: one note per part shown (the hidden cross holder has none).
    let step = robot.report.of_kind(WarningKind::Geometry).count();
    assert_eq!(step, 9);
    assert!(robot.visuals.is_empty());
}

// ---------------------------------------------------------------------------
// Small inline files.

/// A v2.0 file with `units`, `instances`, `constraints` and `parts` (the first
/// instance starts on line 6).
fn file(units: &str, instances: &str, constraints: &str, parts: &str) -> String {
    format!(
        "<?xml version=\"1.0\"?>\n<SimscapeMultibodyImportXML version=\"2.0\" xmlns=\"urn:mathworks:SimscapeMultibody:import\">\n{units}\n<RootAssembly name=\"a\" uid=\"a\">\n<InstanceTree>\n{instances}\n</InstanceTree>\n<Constraints>\n{constraints}\n</Constraints>\n</RootAssembly>\n<Parts>\n{parts}\n</Parts>\n</SimscapeMultibodyImportXML>\n"
    )
}

const UNITS: &str =
    "<ModelUnits mass=\"kilogram\" length=\"millimeter\"/><DataUnits mass=\"kilogram\" length=\"meter\"/>";
const PART: &str = "<Part name=\"p\" uid=\"p\"><MassProperties><Mass>1</Mass><CenterOfMass>0 0 0</CenterOfMass><Inertia>1 1 1 0 0 0</Inertia></MassProperties></Part>";

fn instance(uid: &str, grounded: bool, rotation: &str, translation: &str) -> String {
    let grounded = if grounded { " grounded=\"true\"" } else { "" };
    format!(
        "<Instance name=\"{uid}\" uid=\"{uid}\" entityUid=\"p\"{grounded}><Transform><Rotation>{rotation}</Rotation><Translation>{translation}</Translation></Transform></Instance>"
    )
}

fn geometry(kind: &str, uid: &str, position: &str, axis: &str) -> String {
    format!(
        "<ConstraintGeometry geomType=\"{kind}\"><InstancePath><Uid>{uid}</Uid></InstancePath><Position>{position}</Position><Axis>{axis}</Axis></ConstraintGeometry>"
    )
}

const IDENTITY: &str = "1 0 0 0 1 0 0 0 1";

fn parse(text: &str) -> Robot {
    parse_str(text, Path::new("/nowhere/m.xml"), &SimscapeOptions::default()).unwrap_or_else(|e| panic!("{e}"))
}

/// A grounded part `g` and a part `m` 0.1 m above it, joined by `constraints`.
fn pair(constraints: &str) -> String {
    let instances =
        format!("{}\n{}", instance("g", true, IDENTITY, "0 0 0"), instance("m", false, IDENTITY, "0 0 0.1"));
    file(UNITS, &instances, constraints, PART)
}

#[test]
fn concentric_and_coincident_planes_infer_a_revolute_joint_about_the_axis() {
    let constraints = format!(
        "<Concentric name=\"c\">{}{}</Concentric>\n<Coincident name=\"p\">{}{}</Coincident>",
        geometry("cylinder", "g", "0.02 0 0", "0 0 1"),
        geometry("cylinder", "m", "0.02 0 0.5", "0 0 -3"),
        geometry("plane", "g", "0 0 0.1", "0 0 1"),
        geometry("plane", "m", "0 0 0", "0 0 -1"),
    );
    let robot = parse(&pair(&constraints));
    assert_eq!(robot.model.nv(), 1);
    let (axis, origin) = moving_joints(&robot)["c + p"];
    assert!(axis.cross(&Vector3::z()).norm() <= 1e-12, "{axis}");
    assert!(((origin - Vector3::new(0.02, 0.0, 0.0)).xy()).norm() <= 1e-12, "{origin}");
    let notes: Vec<String> = robot.report.of_kind(WarningKind::InferredJoint).map(|w| w.message.clone()).collect();
    assert_eq!(
        notes,
        [
            "a revolute joint about (0 0 1) through (0.02 0 0.2) m between `g` and `m`, inferred from c, p",
            "the cylinder axis (0 0 -3) has length 3; normalised to a unit vector",
        ]
    );
    // Concentric alone leaves a cylindrical joint, which is reported and left out.
    let only = format!(
        "<Concentric name=\"c\">{}{}</Concentric>",
        geometry("cylinder", "g", "0 0 0", "0 0 1"),
        geometry("cylinder", "m", "0 0 0", "0 0 1")
    );
    let robot = parse(&pair(&only));
    assert_eq!(robot.model.nv(), 0);
    let w = robot.report.of_kind(WarningKind::UnsupportedConstraint).next().expect("reported");
    assert!(
        w.message.starts_with(
            "a cylindrical joint (2 degrees of freedom: 1 rotational, 1 translational) between `g` and `m`"
        ),
        "{w}"
    );
    let welded =
        robot.report.of_kind(WarningKind::InferredJoint).any(|w| w.message.contains("no joint connects body `m`"));
    assert!(welded, "{:#?}", robot.report.warnings);
}

#[test]
fn rigid_and_unknown_constraints() {
    let rigid = "<Rigid name=\"r\"><InstancePath><Uid>g</Uid></InstancePath><InstancePath><Uid>m</Uid></InstancePath></Rigid>\n<UnknownConstraint name=\"Lock1\"><ConstraintGeometry geomType=\"Unknown\"><InstancePath><Uid>g</Uid></InstancePath></ConstraintGeometry><ConstraintGeometry geomType=\"Unknown\"><InstancePath><Uid>m</Uid></InstancePath></ConstraintGeometry></UnknownConstraint>";
    let robot = parse(&pair(rigid));
    assert_eq!(robot.model.nv(), 0);
    assert!(robot.model.frames().iter().any(|f| f.kind == FrameKind::FixedJoint && f.name == "r"));
    let lines: Vec<String> = robot.report.warnings.iter().map(ToString::to_string).collect();
    assert_eq!(
        lines,
        [
            "/nowhere/m.xml:11:1: <UnknownConstraint name=\"Lock1\">: a constraint the CAD exporter could not translate (exported as unknown) between `g` and `m` is not supported; not modelled (the joint is inferred from the other constraints)"
        ]
    );
}

#[test]
fn repeated_constraint_names_give_unique_joint_names() {
    let instances = format!(
        "{}\n{}\n{}",
        instance("g", true, IDENTITY, "0 0 0"),
        instance("m", false, IDENTITY, "0 0 0.1"),
        instance("n", false, IDENTITY, "0 0 0.2")
    );
    let rigid = |a: &str, b: &str| {
        format!(
            "<Rigid name=\"r\"><InstancePath><Uid>{a}</Uid></InstancePath><InstancePath><Uid>{b}</Uid></InstancePath></Rigid>"
        )
    };
    let constraints = format!("{}\n{}", rigid("g", "m"), rigid("m", "n"));
    let robot = parse(&file(UNITS, &instances, &constraints, PART));
    let mut welds: Vec<&str> =
        robot.model.frames().iter().filter(|f| f.kind == FrameKind::FixedJoint).map(|f| f.name.as_str()).collect();
    welds.sort_unstable();
    assert_eq!(welds, ["grounded g", "r", "r#2"]);
}

#[test]
fn grounded_parts_are_welded_and_model_units_stand_in_for_data_units() {
    let instances = instance("g", true, IDENTITY, "10 20 30");
    let robot = parse(&file("<ModelUnits mass=\"kg\" length=\"mm\"/>", &instances, "", PART));
    assert_eq!(robot.model.nv(), 0);
    let pose = link_poses(&robot)["g"];
    assert!((pose.translation - Vector3::new(0.01, 0.02, 0.03)).norm() <= 1e-15);
    let frame = robot.model.frames().iter().find(|f| f.name == "g").expect("g");
    // Inertia 1 kg mm² = 1e-6 kg m².
    assert!((frame.inertia.inertia_com() - Matrix3::identity() * 1e-6).norm() <= 1e-21);
    let units: Vec<String> = robot.report.of_kind(WarningKind::Units).map(ToString::to_string).collect();
    assert_eq!(
        units,
        [
            "/nowhere/m.xml:3:1: <ModelUnits>: no <DataUnits>: the numbers are read in the model units (mass \"kg\", length \"mm\"), as smimport does"
        ]
    );
}

/// The error of importing `text`, which must be located at `line`.
fn error(text: &str, line: u32) -> String {
    let error: ImportError = match parse_str(text, Path::new("/nowhere/m.xml"), &SimscapeOptions::default()) {
        Ok(_) => panic!("imported"),
        Err(e) => e,
    };
    assert_eq!(error.location().map(|l| l.line), Some(line), "{error}");
    error.to_string()
}

#[test]
fn bad_input_gives_located_errors() {
    let good = instance("g", true, IDENTITY, "0 0 0");
    let bad_number = file(UNITS, &instance("g", true, IDENTITY, "0 zero 0"), "", PART);
    assert_eq!(
        error(&bad_number, 6),
        "/nowhere/m.xml:6:107: <Translation> in <Instance name=\"g\">: the text is \"0 zero 0\", not a finite number; expected a number"
    );
    let nan = file(UNITS, &good, "", &PART.replace("<Mass>1</Mass>", "<Mass>NaN</Mass>"));
    assert!(error(&nan, 13).contains("<Mass> in <Part name=\"p\">: the text is \"NaN\", not a finite number"));
    let short = file(UNITS, &instance("g", true, "1 0 0 0 1 0", "0 0 0"), "", PART);
    assert!(
        error(&short, 6).contains(
            "<Rotation> in <Instance name=\"g\">: the text is \"1 0 0 0 1 0\" (6 numbers); expected 9 numbers"
        )
    );
    let skew = file(UNITS, &instance("g", true, "1 0 0 0 2 0 0 0 1", "0 0 0"), "", PART);
    assert!(error(&skew, 6).contains("not a proper rotation"));
    let unit = file(
        "<ModelUnits mass=\"kg\" length=\"mm\"/><DataUnits mass=\"kilogram\" length=\"furlong\"/>",
        &good,
        "",
        PART,
    );
    assert_eq!(
        error(&unit, 3),
        "/nowhere/m.xml:3:36: <DataUnits>: unit \"furlong\" is not known; expected one of a length unit (m, dm, cm, mm, um, in, ft, yd)"
    );
    let dangling = pair(&format!(
        "<Concentric name=\"c\">{}{}</Concentric>",
        geometry("cylinder", "g", "0 0 0", "0 0 1"),
        geometry("cylinder", "nope", "0 0 0", "0 0 1")
    ));
    assert!(
        error(&dangling, 10)
            .contains("instance `nope` is not defined; expected the uids of nested <Instance> elements")
    );
    let rigid = pair(
        "<Rigid name=\"r\"><InstancePath><Uid>g</Uid></InstancePath><InstancePath><Uid>g</Uid><Uid>x</Uid></InstancePath></Rigid>",
    );
    assert!(error(&rigid, 10).contains("instance `g/x` is not defined"));
    let entity = file(UNITS, &good.replace("entityUid=\"p\"", "entityUid=\"q\""), "", PART);
    assert!(error(&entity, 6).contains("part or assembly `q` is not defined"));
    let zero = pair(&format!(
        "<Concentric name=\"c\">{}{}</Concentric>",
        geometry("cylinder", "g", "0 0 0", "0 0 0"),
        geometry("cylinder", "m", "0 0 0", "0 0 1")
    ));
    assert!(error(&zero, 10).contains("the axis \"0 0 0\" has zero length"));
    let no_position = pair(
        "<Coincident name=\"c\"><ConstraintGeometry geomType=\"plane\"><InstancePath><Uid>g</Uid></InstancePath><Axis>0 0 1</Axis></ConstraintGeometry><ConstraintGeometry geomType=\"plane\"/></Coincident>",
    );
    assert!(error(&no_position, 10).contains("no <Position> element"));
    let negative = file(UNITS, &good, "", &PART.replace("<Mass>1</Mass>", "<Mass>-1</Mass>"));
    assert!(error(&negative, 13).contains("the mass is -1 kg"));
    let no_units = file("", &good, "", PART);
    assert!(error(&no_units, 2).contains("no <DataUnits> element"));
    let no_transform = file(UNITS, "<Instance name=\"g\" uid=\"g\" entityUid=\"p\"/>", "", PART);
    assert!(error(&no_transform, 6).contains("no <Transform> element"));
}

#[test]
fn stl_meshes_use_the_parts_length_unit_and_the_instances_colour() {
    let geometry = "<GeometryFile name=\"my part.STL\" type=\"STL\"/>";
    let part = |units: &str| {
        PART.replace("</MassProperties>", &format!("</MassProperties>{units}{geometry}<VisualProperties><Diffuse r=\"1\" g=\"0\" b=\"0\" a=\"1\"/></VisualProperties>"))
    };
    let blue = "<VisualProperties><Diffuse r=\"0\" g=\"0\" b=\"1\" a=\"0.5\"/></VisualProperties>";
    let coloured = instance("g", true, IDENTITY, "0 0 0").replace("</Instance>", &format!("{blue}</Instance>"));
    let hidden = instance("h", true, IDENTITY, "0 0 0").replace("<Instance ", "<Instance visible=\"false\" ");
    let plain = instance("k", true, IDENTITY, "0 0 0");
    let instances = format!("{coloured}\n{hidden}\n{plain}");
    let robot = parse(&file(UNITS, &instances, "", &part("<ModelUnits mass=\"kilogram\" length=\"inch\"/>")));
    let links: Vec<&str> = robot.visuals.iter().map(|v| v.link.as_str()).collect();
    assert_eq!(links, ["g", "k"], "the hidden instance has no visual");
    for visual in &robot.visuals {
        let Geometry::Mesh { uri, resolved, scale } = &visual.geometry else { panic!("a mesh") };
        assert_eq!((uri.as_str(), resolved, *scale), ("my part.STL", &None, Vector3::repeat(0.0254)));
    }
    let colour = |i: usize| robot.visuals[i].material.as_deref().and_then(|m| robot.material(m)).and_then(|m| m.color);
    assert_eq!(colour(0), Some([0.0, 0.0, 1.0, 0.5]), "the instance's colour");
    assert_eq!(colour(1), Some([1.0, 0.0, 0.0, 1.0]), "the part's colour");
    assert_eq!(robot.report.of_kind(WarningKind::MissingMesh).count(), 2);
    // Without the part's ModelUnits the assembly's length unit (mm here) is used, with a note.
    let robot = parse(&file(UNITS, &plain, "", &part("")));
    let Geometry::Mesh { scale, .. } = &robot.visuals[0].geometry else { panic!("a mesh") };
    assert_eq!(*scale, Vector3::repeat(1e-3));
    let note = robot.report.of_kind(WarningKind::Units).next().expect("a units note");
    assert!(note.message.contains("its STL is read in the assembly's length unit \"millimeter\""), "{note}");
}

#[test]
fn a_rotation_off_orthonormal_beyond_rounding_is_snapped_with_a_located_warning() {
    // The exports write full precision (the samples are off by 1.1e-15 at most): a
    // rotation off by 6.7e-8 (max |RᵀR − I|) is kept, snapped and warned at its
    // <Rotation> (line 6, the first instance's).
    let rough = "0.99999998 0 0 0 1 0 0 0 0.99999995";
    let instances = format!("{}\n{}", instance("g", true, rough, "0 0 0"), instance("m", false, IDENTITY, "0 0 0.1"));
    let robot = parse(&file(UNITS, &instances, "", PART));
    let warnings: Vec<String> = robot.report.warnings.iter().map(|w| w.to_string()).collect();
    let rotation: Vec<&String> = warnings.iter().filter(|w| w.contains("off orthonormal")).collect();
    assert_eq!(rotation.len(), 1, "{warnings:?}");
    assert!(rotation[0].starts_with("/nowhere/m.xml:6:"), "{rotation:?}");
    assert!(rotation[0].contains("the orientation is off orthonormal by 1.00e-7"), "{rotation:?}");
    // Beyond 1e-6 it is refused.
    let instances = format!(
        "{}\n{}",
        instance("g", true, "0.9999 0 0 0 1 0 0 0 1", "0 0 0"),
        instance("m", false, IDENTITY, "0 0 0.1")
    );
    let error = parse_str(&file(UNITS, &instances, "", PART), Path::new("/nowhere/m.xml"), &SimscapeOptions::default());
    assert!(error.is_err());
}
