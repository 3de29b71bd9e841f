//! Physical checks and repairs: small URDFs written here for every check and every
//! repair, and the samples (the repository's, and the full collection's when present).

mod common;

use std::path::{Path, PathBuf};

use lagrange::inertia::principal_moments;
use lagrange::{JointKind, JointSpec, JointType, ModelBuilder, SpatialInertia, Transform};
use lagrange_cad::check::{self, CheckOptions, CheckReport, Finding, FindingKind, RepairKind, RepairOptions, Severity};
use lagrange_cad::urdf::{UrdfOptions, load, parse_str};
use lagrange_cad::{Geometry, ImportReport, Robot};
use nalgebra::{Matrix3, Vector3};

/// Relative tolerance of single-precision mesh mass properties.
const F32_REL: f64 = 2e-6;

fn import(text: &str, file: &Path) -> Robot {
    parse_str(text, file, &UrdfOptions::default()).unwrap_or_else(|e| panic!("{e}"))
}

fn import_sample(relative: &str) -> Option<Robot> {
    let path = common::sample(relative)?;
    Some(load(&path, &UrdfOptions::default()).unwrap_or_else(|e| panic!("{e}")))
}

fn run(robot: &Robot) -> CheckReport {
    check::check(robot, &CheckOptions::default())
}

fn only(report: &CheckReport, kind: FindingKind) -> Finding {
    let found: Vec<&Finding> = report.of_kind(kind).collect();
    assert_eq!(found.len(), 1, "{kind:?} in\n{}", listing(report));
    found[0].clone()
}

fn listing(report: &CheckReport) -> String {
    report.findings.iter().map(|f| format!("{f}\n")).collect()
}

fn links_with(report: &CheckReport, kind: FindingKind) -> Vec<String> {
    report.of_kind(kind).filter_map(|f| f.link.clone()).collect()
}

fn repair(robot: &Robot, repairs: &[RepairKind]) -> (Robot, Vec<check::Repair>) {
    let options = RepairOptions { repairs: repairs.to_vec(), ..RepairOptions::default() };
    check::repair(robot, &options).unwrap_or_else(|e| panic!("{e}"))
}

/// The own inertia of link `name` in its frame.
fn link_inertia(robot: &Robot, name: &str) -> SpatialInertia {
    let frame = robot.model.frame_id(name).map(|i| &robot.model.frames()[i]).expect("the link");
    frame.inertia
}

/// `<inertial>` with mass `mass` and a diagonal tensor, at `com`.
fn inertial(mass: f64, diagonal: [f64; 3], com: [f64; 3]) -> String {
    format!(
        "<inertial><origin xyz=\"{} {} {}\"/><mass value=\"{mass}\"/><inertia ixx=\"{}\" ixy=\"0\" ixz=\"0\" iyy=\"{}\" iyz=\"0\" izz=\"{}\"/></inertial>",
        com[0], com[1], com[2], diagonal[0], diagonal[1], diagonal[2]
    )
}

/// A fixed base and link `arm` (line 3) on a revolute joint `shoulder` 0.2 m up,
/// `arm` holding `arm_body` (its inertial and shapes).
fn arm(arm_body: &str) -> String {
    format!(
        "<robot name=\"r\">\n  <link name=\"base\">{}</link>\n  <link name=\"arm\">{arm_body}</link>\n  <joint name=\"shoulder\" type=\"revolute\"><origin xyz=\"0 0 0.2\"/><parent link=\"base\"/><child link=\"arm\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n</robot>",
        inertial(1.0, [0.01; 3], [0.0; 3])
    )
}

/// The 12 triangles of a box of side `side` centred on the origin, as binary STL.
fn cube_stl(side: f32) -> Vec<u8> {
    let h = side / 2.0;
    let corner =
        |i: usize| [if i & 1 == 1 { h } else { -h }, if i & 2 == 2 { h } else { -h }, if i & 4 == 4 { h } else { -h }];
    let quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
    let mut bytes = vec![0u8; 80];
    bytes.extend_from_slice(&12u32.to_le_bytes());
    for q in quads {
        for t in [[q[0], q[1], q[2]], [q[0], q[2], q[3]]] {
            bytes.extend_from_slice(&[0u8; 12]);
            for c in t.iter().flat_map(|&i| corner(i)) {
                bytes.extend_from_slice(&c.to_le_bytes());
            }
            bytes.extend_from_slice(&[0, 0]);
        }
    }
    bytes
}

/// The folder of this test's URDFs and meshes.
fn scratch() -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("lagrange_cad_check");
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A URDF path in the scratch folder `test` (one per test: they run in parallel), with
/// a cube STL `cube_{side}.stl` beside it.
fn with_cube(test: &str, side: f32) -> (PathBuf, String) {
    let dir = scratch().join(test);
    std::fs::create_dir_all(&dir).unwrap();
    let name = format!("cube_{side}.stl");
    std::fs::write(dir.join(&name), cube_stl(side)).unwrap();
    (dir.join("r.urdf"), name)
}

#[test]
fn a_mirrored_tensor_is_an_error_at_its_inertial_and_is_negated_by_its_repair() {
    let text = arm(&inertial(2.0, [-0.02, -0.03, -0.04], [0.0, 0.0, 0.1]));
    let robot = import(&text, Path::new("/nowhere/r.urdf"));
    let report = run(&robot);
    assert!(!report.can_simulate());
    let f = only(&report, FindingKind::MirroredInertia);
    assert_eq!((f.severity, f.link.as_deref()), (Severity::Error, Some("arm")));
    // The import's warning is wrapped, with its place: the <inertial> at line 3.
    let location = f.location.as_ref().expect("a location");
    assert_eq!((location.line, location.column), (3, 20), "{f}");
    assert!(f.import_warning.as_ref().is_some_and(|w| w.message.contains("not positive definite")));
    assert!(f.message.contains("(-4.000000e-2, -3.000000e-2, -2.000000e-2) kg m²"), "{f}");
    let fix = f.fix.as_ref().unwrap();
    assert_eq!(
        (fix.repair, fix.option.as_deref()),
        (Some(RepairKind::MirroredInertia), Some("--repair mirrored-inertia"))
    );
    // No second finding for the same tensor.
    assert_eq!(report.of_kind(FindingKind::NotPositiveDefinite).count(), 0);

    let (repaired, repairs) = repair(&robot, &[RepairKind::MirroredInertia]);
    assert_eq!(repairs.len(), 1);
    assert_eq!((repairs[0].kind, repairs[0].link.as_deref()), (RepairKind::MirroredInertia, Some("arm")));
    assert_eq!(repairs[0].location, f.location);
    assert!(repairs[0].to_string().contains("→ (2.000000e-2, 3.000000e-2, 4.000000e-2) kg m²"), "{}", repairs[0]);
    let after = link_inertia(&repaired, "arm");
    let expected = Matrix3::from_diagonal(&Vector3::new(0.02, 0.03, 0.04));
    assert!((after.inertia_com() - expected).abs().max() < 1e-15);
    assert_eq!((after.mass, after.com()), (2.0, Vector3::new(0.0, 0.0, 0.1)));
    // The rebuilt model carries it in the body too.
    assert!((repaired.model.inertia(1).inertia_com() - expected).abs().max() < 1e-15);
    assert!(run(&repaired).can_simulate(), "{}", listing(&run(&repaired)));
}

#[test]
fn an_indefinite_tensor_that_is_not_mirrored_is_an_error_without_the_mirror_repair() {
    let robot = import(&arm(&inertial(2.0, [-0.1, 0.2, 0.2], [0.0; 3])), Path::new("/nowhere/r.urdf"));
    let report = run(&robot);
    let f = only(&report, FindingKind::NotPositiveDefinite);
    assert_eq!(f.severity, Severity::Error);
    assert!(f.message.contains("(-1.000000e-1, 2.000000e-1, 2.000000e-1) kg m²"), "{f}");
    // Its triangle inequality is broken too, but says nothing more.
    assert_eq!(report.of_kind(FindingKind::TriangleInequality).count(), 0);
    assert_eq!(report.of_kind(FindingKind::MirroredInertia).count(), 0);
    let (repaired, repairs) = repair(&robot, &RepairKind::ALL);
    assert!(repairs.is_empty(), "{repairs:?}");
    assert_eq!(repaired.model, robot.model);
    // A zero tensor with a mass is a point mass: a warning, not an error.
    let point = import(&arm(&inertial(2.0, [0.0; 3], [0.1, 0.0, 0.0])), Path::new("/nowhere/r.urdf"));
    let f = only(&run(&point), FindingKind::NotPositiveDefinite);
    assert_eq!(f.severity, Severity::Warning);
    assert!(f.message.contains("point mass"), "{f}");
    assert!(run(&point).can_simulate());
}

#[test]
fn a_broken_triangle_inequality_is_balanced_as_mujoco_does() {
    let robot = import(&arm(&inertial(1.0, [0.1, 0.1, 0.5], [0.0; 3])), Path::new("/nowhere/r.urdf"));
    let report = run(&robot);
    let f = only(&report, FindingKind::TriangleInequality);
    assert_eq!(f.severity, Severity::Warning);
    assert!(f.message.contains("by 3.000e-1 kg m²"), "{f}");
    assert_eq!(f.fix.as_ref().and_then(|x| x.repair), Some(RepairKind::BalanceInertia));
    assert!(report.can_simulate());
    // Other repairs leave it alone.
    let (_, repairs) = repair(&robot, &[RepairKind::MirroredInertia, RepairKind::SwapLimits, RepairKind::MeshScale]);
    assert!(repairs.is_empty());
    let (repaired, repairs) = repair(&robot, &[RepairKind::BalanceInertia]);
    assert_eq!(repairs.len(), 1);
    // MuJoCo's balanceinertia: all three set to their mean, 0.7 / 3 kg m².
    let balanced = link_inertia(&repaired, "arm").inertia_com();
    assert!((balanced - Matrix3::identity() * (0.7 / 3.0)).abs().max() < 1e-15, "{balanced}");
    assert_eq!(run(&repaired).of_kind(FindingKind::TriangleInequality).count(), 0);
}

#[test]
fn an_asymmetric_tensor_is_a_warning() {
    let mut skewed = Matrix3::from_diagonal(&Vector3::new(0.2, 0.3, 0.4));
    skewed[(0, 1)] = 0.01;
    let mut builder = ModelBuilder::new("skewed");
    builder.add_link("base", SpatialInertia::zero());
    builder.add_link("arm", SpatialInertia::from_mass_com_inertia(1.0, Vector3::zeros(), skewed));
    let joint = JointType::Moving(JointKind::Continuous);
    builder.add_joint(JointSpec::new("j", joint, "base", "arm", Transform::identity(), Vector3::z()));
    let model = builder.build().unwrap();
    let robot = Robot {
        model,
        visuals: vec![],
        collisions: vec![],
        materials: vec![],
        transmissions: vec![],
        report: ImportReport::default(),
        gravity_source: lagrange_cad::GravitySource::Builtin,
    };
    let f = only(&run(&robot), FindingKind::AsymmetricInertia);
    assert!(f.message.contains("1.000e-2 kg m²") && f.location.is_none(), "{f}");
}

#[test]
fn masses_joints_that_move_nothing_and_tiny_bodies() {
    let file = Path::new("/nowhere/r.urdf");
    // Nothing on the joint: the mass matrix is singular.
    let robot = import(&arm(&inertial(0.0, [0.0; 3], [0.0; 3])), file);
    let report = run(&robot);
    let f = only(&report, FindingKind::NothingMoved);
    assert_eq!((f.severity, f.joint.as_deref(), f.link.as_deref()), (Severity::Error, Some("shoulder"), Some("arm")));
    assert_eq!(f.location.as_ref().map(|l| l.line), Some(3), "{f}");
    assert!(!report.can_simulate());
    // A point mass on the axis moves nothing either.
    let robot = import(&arm(&inertial(1.0, [0.0; 3], [0.0, 0.3, 0.0])), file);
    let f = only(&run(&robot), FindingKind::NothingMoved);
    assert!(
        f.message.contains("mass is 1 kg") && f.message.contains("inertia about the joint axis 0.000e0 kg m²"),
        "{f}"
    );
    // Off the axis it does: m d² = 1 kg × (0.3 m)².
    let robot = import(&arm(&inertial(1.0, [0.0; 3], [0.3, 0.0, 0.0])), file);
    assert_eq!(run(&robot).of_kind(FindingKind::NothingMoved).count(), 0);
    // A massless body whose child carries the joint: a warning.
    let text = arm(&inertial(0.0, [0.0; 3], [0.0; 3])).replace(
        "</robot>",
        &format!("<link name=\"hand\">{}</link><joint name=\"wrist\" type=\"fixed\"><origin xyz=\"0.5 0 0\"/><parent link=\"arm\"/><child link=\"hand\"/></joint></robot>",
            inertial(1.0, [0.01; 3], [0.0; 3])),
    );
    let report = run(&import(&text, file));
    assert_eq!(report.of_kind(FindingKind::NothingMoved).count(), 0);
    // The fixed hand is merged into the arm's body: the body has the hand's mass.
    assert_eq!(report.of_kind(FindingKind::MasslessMovingBody).count(), 0);
    let moving_child = text.replace("type=\"fixed\"", "type=\"continuous\"");
    let f = only(&run(&import(&moving_child, file)), FindingKind::MasslessMovingBody);
    assert!(f.message.contains("give the joint 2.600e-1 kg m²"), "{f}");
    // 1e-6 kg next to 1 kg: tiny.
    let tiny = moving_child
        .replacen(
            "<mass value=\"0\"/><inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\"",
            "<mass value=\"1e-6\"/><inertia ixx=\"1e-9\" ixy=\"0\" ixz=\"0\" iyy=\"1e-9\"",
            1,
        )
        .replacen("izz=\"0\"", "izz=\"1e-9\"", 1);
    let f = only(&run(&import(&tiny, file)), FindingKind::TinyMass);
    assert_eq!((f.link.as_deref(), f.severity), (Some("arm"), Severity::Warning));
    // A massless base welded to the world: a note; with inertia and no mass: a warning.
    let massless_base =
        arm(&inertial(1.0, [0.01; 3], [0.0; 3])).replacen("<mass value=\"1\"/>", "<mass value=\"0\"/>", 1);
    let report = run(&import(&massless_base, file));
    assert_eq!(only(&report, FindingKind::MasslessFixedLink).severity, Severity::Note);
    let f = only(&report, FindingKind::MasslessWithInertia);
    assert_eq!((f.link.as_deref(), f.location.as_ref().map(|l| l.line)), (Some("base"), Some(2)));
}

#[test]
fn an_inertia_far_off_its_mesh_is_implausible_and_the_mesh_repair_takes_the_mesh_tensor() {
    let (file, stl) = with_cube("t2", 0.1);
    let mass = 2.7;
    let shape = format!("<collision><geometry><mesh filename=\"{stl}\"/></geometry></collision>");
    // A solid 0.1 m cube of 2.7 kg has m a²/6 = 4.5e-3 kg m²; 0.1 is 22 times that.
    let robot = import(&arm(&format!("{}{shape}", inertial(mass, [0.1; 3], [0.01, 0.0, 0.0]))), &file);
    let f = only(&run(&robot), FindingKind::ImplausibleInertia);
    assert!(f.message.contains("is 22.222 times"), "{f}");
    assert!(f.message.contains("density 2700 kg/m³"), "{f}");
    assert_eq!(f.fix.as_ref().and_then(|x| x.repair), Some(RepairKind::MeshInertia));
    let (repaired, repairs) = repair(&robot, &[RepairKind::MeshInertia]);
    assert_eq!(repairs.len(), 1, "{repairs:?}");
    let after = link_inertia(&repaired, "arm");
    let cube = Matrix3::identity() * (mass * 0.01 / 6.0);
    assert!((after.inertia_com() - cube).abs().max() < F32_REL * cube.max(), "{}", after.inertia_com());
    // Mass and centre of mass kept.
    assert_eq!(after.mass, mass);
    assert!((after.com() - Vector3::new(0.01, 0.0, 0.0)).norm() < 1e-15);
    assert_eq!(run(&repaired).of_kind(FindingKind::ImplausibleInertia).count(), 0);
    // Within a factor 10 (3 times the cube's): plausible.
    let plausible = import(&arm(&format!("{}{shape}", inertial(mass, [0.0135; 3], [0.0; 3]))), &file);
    assert_eq!(run(&plausible).of_kind(FindingKind::ImplausibleInertia).count(), 0);
    // Without reading meshes, nothing mesh-based is said.
    let options = CheckOptions { read_meshes: false, ..CheckOptions::default() };
    assert!(check::check(&robot, &options).findings.is_empty());
}

#[test]
fn a_massless_link_on_a_joint_gets_its_meshs_mass_at_a_density() {
    let (file, stl) = with_cube("t3", 0.1);
    let shape = format!("<visual><geometry><mesh filename=\"{stl}\"/></geometry></visual>");
    let robot = import(&arm(&format!("{}{shape}", inertial(0.0, [0.0; 3], [0.0; 3]))), &file);
    let f = only(&run(&robot), FindingKind::NothingMoved);
    assert_eq!(f.fix.as_ref().and_then(|x| x.repair), Some(RepairKind::MeshInertia));
    // Without a density the link is left alone.
    let (_, repairs) = repair(&robot, &[RepairKind::MeshInertia]);
    assert!(repairs.is_empty());
    let options =
        RepairOptions { repairs: vec![RepairKind::MeshInertia], density: Some(1000.0), ..RepairOptions::default() };
    let (repaired, repairs) = check::repair(&robot, &options).unwrap();
    assert_eq!(repairs.len(), 1);
    let after = link_inertia(&repaired, "arm");
    // [kg] 1000 kg/m³ times the cube whose 0.1 m side the file holds in single precision.
    let side = f64::from(0.1f32);
    assert!((after.mass - 1000.0 * side.powi(3)).abs() < 1e-12, "{}", after.mass);
    assert!(after.com().norm() < 1e-9);
    assert!((after.inertia_com() - Matrix3::identity() * (0.01 / 6.0)).abs().max() < F32_REL * 0.01 / 6.0);
    assert!(run(&repaired).can_simulate());
}

#[test]
fn a_centre_of_mass_outside_the_mesh_is_flagged_with_its_distance() {
    let (file, stl) = with_cube("t4", 0.1);
    let shape = format!("<collision><geometry><mesh filename=\"{stl}\"/></geometry></collision>");
    // The box spans ±0.05 m; with the margin (0.1 of its 0.173 m diagonal) up to 0.0673 m.
    let outside = import(&arm(&format!("{}{shape}", inertial(2.7, [0.0045; 3], [0.0, 0.0, 0.25]))), &file);
    let f = only(&run(&outside), FindingKind::ComOutsideMesh);
    assert!(f.message.contains("lies 0.2000 m outside"), "{f}");
    let inside = import(&arm(&format!("{}{shape}", inertial(2.7, [0.0045; 3], [0.0, 0.0, 0.065]))), &file);
    assert_eq!(run(&inside).of_kind(FindingKind::ComOutsideMesh).count(), 0);
    // The shape's origin moves the box in the link frame.
    let moved = shape.replace("<geometry>", "<origin xyz=\"0 0 0.25\"/><geometry>");
    let robot = import(&arm(&format!("{}{moved}", inertial(2.7, [0.0045; 3], [0.0, 0.0, 0.25]))), &file);
    assert_eq!(run(&robot).of_kind(FindingKind::ComOutsideMesh).count(), 0, "{}", listing(&run(&robot)));
}

#[test]
fn a_millimetre_mesh_is_flagged_and_rescaled() {
    // A 100 mm cube written in millimetres, read with scale 1: 173 m across on a 0.2 m robot.
    let (file, stl) = with_cube("t5", 100.0);
    let shape = format!("<collision><geometry><mesh filename=\"{stl}\"/></geometry></collision>");
    let robot = import(&arm(&format!("{}{shape}", inertial(2.7, [0.0045; 3], [0.0; 3]))), &file);
    let report = run(&robot);
    let f = only(&report, FindingKind::MillimetreMesh);
    assert!(f.message.contains("spans 173.2 m, 866 times the robot's 0.200 m"), "{f}");
    assert_eq!(f.fix.as_ref().and_then(|x| x.repair), Some(RepairKind::MeshScale));
    // A millimetre mesh is not compared with the inertia.
    assert_eq!(report.of_kind(FindingKind::ImplausibleInertia).count(), 0);
    let (repaired, repairs) = repair(&robot, &[RepairKind::MeshScale]);
    assert_eq!(repairs.len(), 1);
    assert_eq!(repairs[0].before, "(1, 1, 1)");
    let Geometry::Mesh { scale, .. } = &repaired.collisions[0].geometry else { panic!("a mesh") };
    assert_eq!(*scale, Vector3::repeat(0.001));
    let report = run(&repaired);
    assert!(report.findings.is_empty(), "{}", listing(&report));
}

#[test]
fn inverted_limits_are_swapped_and_enforced() {
    let text =
        arm(&inertial(1.0, [0.01; 3], [0.0; 3])).replace("lower=\"-1\" upper=\"1\"", "lower=\"0.5\" upper=\"-0.5\"");
    let robot = import(&text, Path::new("/nowhere/r.urdf"));
    let f = only(&run(&robot), FindingKind::InvertedLimits);
    assert_eq!((f.joint.as_deref(), f.location.as_ref().map(|l| l.line)), (Some("shoulder"), Some(4)));
    assert!(f.message.contains("lower 0.5 rad > upper -0.5 rad"), "{f}");
    let (repaired, repairs) = repair(&robot, &[RepairKind::SwapLimits]);
    assert_eq!(repairs.len(), 1);
    assert_eq!(repairs[0].after, "lower -0.5 rad, upper 0.5 rad (enforced)");
    let limits = repaired.model.joints()[0].limits.unwrap();
    assert_eq!((limits.lower, limits.upper, limits.enforced), (-0.5, 0.5, true));
    assert!(run(&repaired).findings.is_empty());
}

#[test]
fn missing_and_unreadable_meshes_are_warnings_at_the_shape() {
    let step = scratch().join("part.step");
    std::fs::write(&step, "ISO-10303-21;").unwrap();
    let shapes = "<visual><geometry><mesh filename=\"gone.stl\"/></geometry></visual><collision><geometry><mesh filename=\"part.step\"/></geometry></collision>";
    let robot = import(&arm(&format!("{}{shapes}", inertial(1.0, [0.01; 3], [0.0; 3]))), &scratch().join("r.urdf"));
    let report = run(&robot);
    let f = only(&report, FindingKind::MissingMesh);
    assert_eq!(f.link.as_deref(), Some("arm"));
    assert!(f.import_warning.is_some() && f.location.as_ref().is_some_and(|l| l.line == 3), "{f}");
    let f = only(&report, FindingKind::UnreadableMesh);
    assert!(f.message.contains("STEP files are not read"), "{f}");
    assert!(report.can_simulate());
}

#[test]
fn the_report_serialises_for_json() {
    let robot = import(&arm(&inertial(2.0, [-0.02, -0.03, -0.04], [0.0; 3])), Path::new("/nowhere/r.urdf"));
    let json = serde_json::to_value(run(&robot)).unwrap();
    let first = &json["findings"][0];
    assert_eq!(first["severity"], "error");
    assert_eq!(first["kind"], "mirrored_inertia");
    assert_eq!(first["location"], "/nowhere/r.urdf:3:20");
    assert_eq!(first["fix"]["option"], "--repair mirrored-inertia");
    assert_eq!(first["fix"]["repair"], "mirrored-inertia");
    let (_, repairs) = repair(&robot, &[RepairKind::MirroredInertia]);
    assert_eq!(serde_json::to_value(&repairs).unwrap()[0]["kind"], "mirrored-inertia");
    assert_eq!(RepairKind::ALL.map(|k| RepairKind::from_name(k.name())), RepairKind::ALL.map(Some));
}

#[test]
fn repairs_apply_only_what_is_asked_and_leave_the_rest_of_the_model() {
    let Some(robot) = import_sample("urdf_panda_pybullet_placeholder_inertia/urdf/panda.urdf") else { return };
    let (repaired, repairs) = repair(&robot, &[RepairKind::MeshInertia]);
    let changed: Vec<&str> = repairs.iter().filter_map(|r| r.link.as_deref()).collect();
    assert_eq!(changed, ["panda_link3", "panda_link4", "panda_link7", "panda_hand", "panda_rightfinger"]);
    assert_eq!(repaired.model.nv(), robot.model.nv());
    for (before, after) in robot.model.frames().iter().zip(repaired.model.frames()) {
        assert_eq!(
            (&before.name, before.kind, before.body, before.parent),
            (&after.name, after.kind, after.body, after.parent)
        );
        assert!((before.x_body_frame.translation - after.x_body_frame.translation).norm() < 1e-15, "{}", before.name);
        assert!((before.x_body_frame.rotation - after.x_body_frame.rotation).norm() < 1e-15, "{}", before.name);
        if !changed.contains(&before.name.as_str()) {
            assert_eq!(before.inertia, after.inertia, "{}", before.name);
        }
    }
    assert_eq!(robot.model.joints(), repaired.model.joints());
    assert_eq!(run(&repaired).of_kind(FindingKind::ImplausibleInertia).count(), 0);
}

#[test]
fn the_ur5_wrists_are_implausible_and_their_centres_of_mass_outside_their_meshes() {
    let Some(robot) = import_sample("urdf_ur5_classic/urdf/ur5.urdf") else { return };
    let report = run(&robot);
    let wrists = ["wrist_1_link", "wrist_2_link", "wrist_3_link"];
    assert_eq!(links_with(&report, FindingKind::ImplausibleInertia), wrists);
    assert_eq!(links_with(&report, FindingKind::ComOutsideMesh), wrists);
    // 110, 111 and 235 times their meshes' inertia.
    let f = report.of_kind(FindingKind::ImplausibleInertia).next().unwrap();
    assert!(f.message.contains("is 110.7"), "{f}");
    // The seven visual .dae files are not in the sample.
    assert_eq!(report.of_kind(FindingKind::MissingMesh).count(), 7);
    assert!(report.can_simulate());
}

#[test]
fn the_panda_placeholder_inertias_and_its_open_mesh() {
    let Some(robot) = import_sample("urdf_panda_pybullet_placeholder_inertia/urdf/panda.urdf") else { return };
    let report = run(&robot);
    let implausible = links_with(&report, FindingKind::ImplausibleInertia);
    assert_eq!(implausible, ["panda_link3", "panda_link4", "panda_link7", "panda_hand", "panda_rightfinger"]);
    assert_eq!(links_with(&report, FindingKind::MasslessWithInertia), ["panda_link8", "panda_grasptarget"]);
    assert_eq!(links_with(&report, FindingKind::OpenMesh), ["panda_link6"]);
    assert!(report.can_simulate());
}

#[test]
fn the_puma560_with_a_negative_ixx_cannot_be_simulated() {
    let Some(robot) = import_sample("urdf_puma560_handmade_bad/puma560_negative_ixx.urdf") else { return };
    let report = run(&robot);
    assert!(!report.can_simulate());
    let f = only(&report, FindingKind::NotPositiveDefinite);
    assert_eq!((f.link.as_deref(), f.location.as_ref().map(|l| (l.line, l.column))), (Some("Link2"), Some((84, 5))));
    assert_eq!(links_with(&report, FindingKind::TriangleInequality), ["Link3"]);
    assert_eq!(links_with(&report, FindingKind::MasslessWithInertia), ["Link1"]);
    assert_eq!(only(&report, FindingKind::MasslessMovingBody).joint.as_deref(), Some("J1"));
    let (repaired, repairs) = repair(&robot, &[RepairKind::BalanceInertia]);
    assert_eq!(repairs.iter().filter_map(|r| r.link.as_deref()).collect::<Vec<_>>(), ["Link3"]);
    assert_eq!(run(&repaired).of_kind(FindingKind::TriangleInequality).count(), 0);
}

#[test]
fn the_solidworks_arms_inverted_joint_4_is_swapped() {
    let Some(robot) = import_sample("urdf_sw_exporter_robotic_arm/urdf/Robotic_Arm_URDF.urdf") else { return };
    let report = run(&robot);
    let f = only(&report, FindingKind::InvertedLimits);
    assert_eq!((f.joint.as_deref(), f.location.as_ref().map(|l| l.line)), (Some("Joint_4"), Some(273)));
    assert!(report.can_simulate());
    let (repaired, _) = repair(&robot, &[RepairKind::SwapLimits]);
    let joint = &repaired.model.joints()[repaired.model.joint_index("Joint_4").unwrap()];
    let limits = joint.limits.unwrap();
    // The file's rounded π.
    let upper = "-3.142".parse::<f64>().unwrap();
    assert_eq!((limits.lower, limits.upper, limits.enforced), (upper, 0.0, true));
}

#[test]
fn the_onshape_arms_massless_base_is_only_a_note() {
    let Some(robot) = import_sample("urdf_onshape_adjustable_height_arm/robot.urdf") else { return };
    let report = run(&robot);
    assert!(report.can_simulate(), "{}", listing(&report));
    assert_eq!(only(&report, FindingKind::MasslessFixedLink).link.as_deref(), Some("base"));
    // The dummy `tip` (1e-9 kg, zero tensor) is a point mass.
    let f = only(&report, FindingKind::NotPositiveDefinite);
    assert_eq!((f.link.as_deref(), f.severity), (Some("tip"), Severity::Warning));
    assert_eq!(report.findings.len(), 2, "{}", listing(&report));
}

/// A fixed base with `arm_L` and `arm_R` on revolute joints at `left_origin` and
/// `right_origin` (`xyz` and `rpy` attributes), holding `left` and `right` (their
/// `<inertial>`).
fn twins(left_origin: &str, left: &str, right_origin: &str, right: &str) -> String {
    let joint = |name: &str, child: &str, origin: &str| {
        format!(
            "<joint name=\"{name}\" type=\"revolute\"><origin {origin}/><parent link=\"base\"/><child link=\"{child}\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"
        )
    };
    format!(
        "<robot name=\"twins\">\n  <link name=\"base\">{}</link>\n  <link name=\"arm_L\">{left}</link>\n  <link name=\"arm_R\">{right}</link>\n  {}\n  {}\n</robot>",
        inertial(1.0, [0.01; 3], [0.0; 3]),
        joint("shoulder_L", "arm_L", left_origin),
        joint("shoulder_R", "arm_R", right_origin),
    )
}

/// `<inertial>` with mass `mass` at `com` and the full tensor
/// `[ixx, iyy, izz, ixy, ixz, iyz]`.
fn inertial_full(mass: f64, tensor: [f64; 6], com: [f64; 3]) -> String {
    let [ixx, iyy, izz, ixy, ixz, iyz] = tensor;
    format!(
        "<inertial><origin xyz=\"{} {} {}\"/><mass value=\"{mass}\"/><inertia ixx=\"{ixx}\" ixy=\"{ixy}\" ixz=\"{ixz}\" iyy=\"{iyy}\" iyz=\"{iyz}\" izz=\"{izz}\"/></inertial>",
        com[0], com[1], com[2]
    )
}

#[test]
fn an_impossible_tensor_takes_its_mirror_twins_reflected_through_the_plane_between_them() {
    let file = Path::new("/nowhere/twins.urdf");
    // [kg m²] arm_R's tensor in its frame, whose axes are the world's at q = 0.
    let (a, b, c, d, e, f) = (0.02, 0.03, 0.04, 0.001, 0.002, 0.003);
    let right = inertial_full(1.5, [a, b, c, d, e, f], [0.1, 0.0, 0.0]);
    // arm_L is turned 90° about z: its centre of mass (0, -0.1, 0) in its frame is
    // (0.1, 0.3, 0) m in the world, arm_R's (0.1, -0.3, 0) m mirrored through y = 0.
    let corrupted = inertial(5.0, [-0.01, -0.01, 0.001], [0.0, -0.1, 0.0]);
    let (left_origin, right_origin) = ("xyz=\"0 0.3 0\" rpy=\"0 0 1.5707963267948966\"", "xyz=\"0 -0.3 0\"");
    let robot = import(&twins(left_origin, &corrupted, right_origin, &right), file);
    let report = run(&robot);
    let finding = only(&report, FindingKind::NotPositiveDefinite);
    assert_eq!((finding.link.as_deref(), finding.severity), (Some("arm_L"), Severity::Error));
    let fix = finding.fix.as_ref().expect("a fix");
    assert_eq!((fix.repair, fix.option.as_deref()), (Some(RepairKind::MirrorTwin), Some("--repair mirror-twin")));
    assert!(fix.text.contains("mirror twin `arm_R`") && fix.text.contains("1.5 kg"), "{finding}");

    let (repaired, repairs) = repair(&robot, &[RepairKind::MirrorTwin]);
    assert_eq!(repairs.len(), 1, "{repairs:?}");
    assert_eq!((repairs[0].kind, repairs[0].link.as_deref()), (RepairKind::MirrorTwin, Some("arm_L")));
    assert_eq!(repairs[0].location, finding.location);
    let text = repairs[0].to_string();
    assert!(text.contains("mirror twin `arm_R`") && text.contains("5 kg,") && text.contains("→ 1.5 kg,"), "{text}");
    // (x is −6e-17 from the turned frame: cos(π/2) in double precision.)
    assert!(text.contains(", 1.000000, 0.000000) at q = 0"), "{text}");
    // P = diag(1, -1, 1) in the world flips the products with y; the link's axes are the
    // world's turned 90° about z (x_link = y_world, y_link = −x_world).
    let expected = Matrix3::new(b, d, -f, d, a, -e, -f, -e, c);
    let after = link_inertia(&repaired, "arm_L");
    assert!((after.inertia_com() - expected).abs().max() < 1e-16, "{}", after.inertia_com());
    assert_eq!(after.mass, 1.5);
    assert!((after.com() - Vector3::new(0.0, -0.1, 0.0)).norm() < 1e-16, "{}", after.com());
    assert_eq!(link_inertia(&repaired, "arm_R"), link_inertia(&robot, "arm_R"));
    assert!(run(&repaired).findings.is_empty(), "{}", listing(&run(&repaired)));

    // Centres of mass that coincide give no plane: no fix by the twin, nothing repaired.
    let same_place = twins("xyz=\"0 0 0\"", &corrupted, "xyz=\"0 0 0\"", &right.replace("0.1 0 0", "0 -0.1 0"));
    let robot = import(&same_place, file);
    let finding = only(&run(&robot), FindingKind::NotPositiveDefinite);
    assert_eq!(finding.fix.as_ref().and_then(|x| x.repair), None, "{finding}");
    let (repaired, repairs) = repair(&robot, &[RepairKind::MirrorTwin]);
    assert!(repairs.is_empty(), "{repairs:?}");
    assert_eq!(repaired.model, robot.model);

    // A mirrored (negative-definite) tensor: mirrored-inertia first when both are asked.
    let mirrored = inertial(5.0, [-0.02, -0.03, -0.04], [0.0, -0.1, 0.0]);
    let robot = import(&twins(left_origin, &mirrored, right_origin, &right), file);
    let (_, repairs) = repair(&robot, &[RepairKind::MirrorTwin, RepairKind::MirroredInertia]);
    assert_eq!(repairs.iter().map(|r| r.kind).collect::<Vec<_>>(), [RepairKind::MirroredInertia]);
    let (repaired, repairs) = repair(&robot, &[RepairKind::MirrorTwin]);
    assert_eq!(repairs.iter().map(|r| r.kind).collect::<Vec<_>>(), [RepairKind::MirrorTwin]);
    assert!((link_inertia(&repaired, "arm_L").inertia_com() - expected).abs().max() < 1e-16);
}

/// [kg] the mass of every body of `robot`.
fn total_mass(robot: &Robot) -> f64 {
    (0..robot.model.n_bodies()).map(|body| robot.model.inertia(body).mass).sum()
}

#[test]
fn the_icub_left_leg_takes_the_mass_and_reflected_inertia_of_the_right_leg() {
    use lagrange_cad::simscape::{SimscapeOptions, load};
    let path = common::kept("sm1g_icub_heidelberg01_legs_creo/LEGS_MECHANISM.xml");
    let robot = load(&path, &SimscapeOptions::default()).unwrap_or_else(|e| panic!("{e}"));
    let report = run(&robot);
    assert!(!report.can_simulate());
    // SimMechanics Link's mirrored parts from Creo: indefinite tensors at each body's
    // <inertia> (not negative definite, so not a sign flip), and volume × a default density.
    let left = [
        ("SIM_SEA_L_HIP_1", 2744),
        ("SIM_SEA_L_ANKLE", 3412),
        ("SIM_SEA_L_SHANK", 3266),
        ("SIM_SEA_L_FOOT", 3494),
        ("SIM_SEA_L_SOLE", 3575),
        ("SIM_SEA_L_HIP_2", 2893),
        ("SIM_SEA_L_UPPER_THIGH", 2974),
        ("SIM_SEA_L_THIGH", 3042),
    ];
    let flagged: Vec<&Finding> = report.of_kind(FindingKind::NotPositiveDefinite).collect();
    let places: Vec<(&str, u32, u32)> = flagged
        .iter()
        .filter_map(|f| Some((f.link.as_deref()?, f.location.as_ref()?.line, f.location.as_ref()?.column)))
        .collect();
    assert_eq!(places, left.map(|(name, line)| (name, line, 13)), "{}", listing(&report));
    for f in &flagged {
        assert_eq!(f.severity, Severity::Error, "{f}");
        assert!(f.location.as_ref().is_some_and(|l| l.file == path), "{f}");
        let fix = f.fix.as_ref().expect("a fix");
        assert_eq!(fix.option.as_deref(), Some("--repair mirror-twin"), "{f}");
        let twin = f.link.as_deref().map(|l| l.replace("_L_", "_R_")).unwrap_or_default();
        assert!(fix.text.contains(&format!("`{twin}`")), "{f}");
    }
    assert_eq!(report.of_kind(FindingKind::MirroredInertia).count(), 0);
    let hip = link_inertia(&robot, "SIM_SEA_L_HIP_1");
    assert_eq!((hip.mass, link_inertia(&robot, "SIM_SEA_R_HIP_1").mass), (1.88034, 0.9279));

    let (repaired, repairs) = repair(&robot, &[RepairKind::MirrorTwin]);
    assert_eq!(repairs.len(), 8, "{repairs:?}");
    let after = run(&repaired);
    let inertia_kinds =
        [FindingKind::NotPositiveDefinite, FindingKind::TriangleInequality, FindingKind::MirroredInertia];
    assert!(inertia_kinds.iter().all(|&k| after.of_kind(k).count() == 0), "{}", listing(&after));
    let mut mass_change = 0.0;
    for (name, _) in left {
        let twin = name.replace("_L_", "_R_");
        let (before, repaired_left, right) =
            (link_inertia(&robot, name), link_inertia(&repaired, name), link_inertia(&robot, &twin));
        assert_eq!(repaired_left.mass, right.mass, "{name}");
        mass_change += right.mass - before.mass;
        assert!((repaired_left.com() - before.com()).norm() < 1e-15, "{name}");
        let (moments, twin_moments) =
            (principal_moments(&repaired_left.inertia_com()), principal_moments(&right.inertia_com()));
        for (m, t) in moments.iter().zip(&twin_moments) {
            assert!((m - t).abs() <= 1e-12 * t.abs(), "{name}: {moments:?} vs {twin_moments:?}");
        }
    }
    let (mass_before, mass_after) = (total_mass(&robot), total_mass(&repaired));
    assert!((mass_after - (mass_before + mass_change)).abs() < 1e-12 * mass_before, "{mass_before} {mass_after}");
    assert!(after.can_simulate(), "{}", listing(&after));
}
