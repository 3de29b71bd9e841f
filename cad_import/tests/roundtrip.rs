//! URDF → Model → URDF → Model gives the same model: every number of the written
//! file is printed in shortest round-trip form, so masses, centres of mass, inertias,
//! axes and translations come back bit for bit; rotations pass through roll, pitch
//! and yaw and come back to 1e-15 (a few ulps) from the nearest rotation — a
//! rotation composed in the importer (Simscape's world poses) is orthonormal only to
//! rounding itself, and roll, pitch and yaw can only say a rotation.

mod common;

use std::path::Path;

use lagrange::Model;
use lagrange_cad::Robot;
use lagrange_cad::urdf::{UrdfOptions, load, parse_str};
use lagrange_cad::write::{UrdfWriteOptions, to_urdf};

/// Largest rotation-entry difference allowed after the rpy round trip.
const ROTATION_TOL: f64 = 1e-15;

fn assert_same_model(a: &Model, b: &Model) {
    assert_eq!(a.name(), b.name());
    assert_eq!(a.nv(), b.nv());
    assert_eq!(a.gravity(), b.gravity());
    for (ja, jb) in a.joints().iter().zip(b.joints()) {
        assert_eq!(ja.name, jb.name);
        assert_eq!(ja.kind, jb.kind);
        assert!((ja.axis.into_inner() - jb.axis.into_inner()).amax() <= 1e-15, "{}", ja.name);
        assert_eq!(ja.limits, jb.limits, "{}", ja.name);
        assert_eq!(ja.effort_limit, jb.effort_limit);
        assert_eq!(ja.velocity_limit, jb.velocity_limit);
        assert_eq!(ja.dynamics, jb.dynamics);
        assert_eq!(ja.actuator.gear_ratio, jb.actuator.gear_ratio, "{}", ja.name);
        let (xa, xb) = (ja.x_parent_joint, jb.x_parent_joint);
        let off_orthonormal = (xa.rotation.transpose() * xa.rotation - nalgebra::Matrix3::identity()).amax();
        let tolerance = ROTATION_TOL + off_orthonormal;
        assert!((xa.rotation - xb.rotation).amax() <= tolerance, "{}: {xa:?} vs {xb:?}", ja.name);
        assert!((xa.translation - xb.translation).amax() <= 1e-15, "{}", ja.name);
    }
    for body in 0..a.n_bodies() {
        assert_eq!(a.body_name(body), b.body_name(body));
        let (ia, ib) = (a.inertia(body), b.inertia(body));
        let scale = ia.inertia_origin.amax().max(1e-300);
        assert!((ia.mass - ib.mass).abs() <= 1e-15 * ia.mass.max(1.0), "{}", a.body_name(body));
        assert!((ia.first_moment - ib.first_moment).amax() <= 1e-14 * ia.mass.max(1.0));
        assert!((ia.inertia_origin - ib.inertia_origin).amax() <= 1e-13 * scale, "{}", a.body_name(body));
    }
    assert_eq!(a.frames().len(), b.frames().len());
    for (fa, fb) in a.frames().iter().zip(b.frames()) {
        assert_eq!((&fa.name, fa.kind, fa.body, fa.parent), (&fb.name, fb.kind, fb.body, fb.parent));
        assert!((fa.x_body_frame.translation - fb.x_body_frame.translation).amax() <= 1e-14, "{}", fa.name);
        let off =
            (fa.x_body_frame.rotation.transpose() * fa.x_body_frame.rotation - nalgebra::Matrix3::identity()).amax();
        assert!(
            (fa.x_body_frame.rotation - fb.x_body_frame.rotation).amax() <= 1e-14 + off,
            "{}: off orthonormal {off:e}, differ {:e}",
            fa.name,
            (fa.x_body_frame.rotation - fb.x_body_frame.rotation).amax()
        );
    }
}

/// Writes `robot` next to `original` (so relative mesh paths stay valid) and reads it
/// back, with the original's gravity (URDF cannot state it: a Simscape export's is its
/// tool's default, not URDF's).
fn round_trip(robot: &Robot, original: &Path) -> Robot {
    let dir = original.parent().expect("a file in a folder");
    let text = to_urdf(robot, &UrdfWriteOptions { output_dir: Some(dir.to_path_buf()) });
    let written = dir.join("lagrange_roundtrip.urdf");
    let options = UrdfOptions { gravity: robot.model.gravity(), ..UrdfOptions::default() };
    parse_str(&text, &written, &options).unwrap_or_else(|e| panic!("{e}\n{text}"))
}

fn check(path: &Path) {
    let first = load(path, &UrdfOptions::default()).expect("the sample imports");
    let second = round_trip(&first, path);
    assert_same_model(&first.model, &second.model);
    // The shapes come back with the same files found.
    assert_eq!(first.visuals.len(), second.visuals.len());
    assert_eq!(first.collisions.len(), second.collisions.len());
    for (a, b) in first.visuals.iter().chain(&first.collisions).zip(second.visuals.iter().chain(&second.collisions)) {
        assert_eq!(a.link, b.link);
        assert_eq!(a.material, b.material);
        match (&a.geometry, &b.geometry) {
            (
                lagrange_cad::Geometry::Mesh { resolved: ra, scale: sa, .. },
                lagrange_cad::Geometry::Mesh { resolved: rb, scale: sb, .. },
            ) => {
                let canon = |p: &Option<std::path::PathBuf>| p.as_ref().and_then(|p| p.canonicalize().ok());
                assert_eq!(canon(ra), canon(rb), "{}", a.link);
                assert_eq!(sa, sb);
            }
            (ga, gb) => assert_eq!(ga, gb),
        }
    }
    // A third pass writes the same text as the second.
    let dir = path.parent().expect("a folder");
    let options = UrdfWriteOptions { output_dir: Some(dir.to_path_buf()) };
    let third = round_trip(&second, path);
    assert_eq!(to_urdf(&second, &options), to_urdf(&third, &options));
}

#[test]
fn the_ur5_round_trips() {
    check(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/ur5/ur5_robot.urdf"));
}

#[test]
fn the_panda_with_fixed_joints_mimic_fingers_and_meshes_round_trips() {
    check(&common::kept("urdf_panda_pybullet_placeholder_inertia/urdf/panda.urdf"));
}

#[test]
fn the_classic_ur5_with_missing_visual_meshes_round_trips() {
    check(&common::kept("urdf_ur5_classic/urdf/ur5.urdf"));
}

#[test]
fn gear_ratios_come_back_as_transmissions() {
    let text = r#"<robot name="geared">
      <link name="base"/>
      <link name="arm"><inertial><origin xyz="0.1 0 0" rpy="0.3 -0.2 1.1"/><mass value="2"/>
        <inertia ixx="0.1" ixy="0.01" ixz="0" iyy="0.2" iyz="0" izz="0.25"/></inertial></link>
      <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/>
        <origin xyz="0 0 0.5" rpy="1.5707963267948966 0 0"/><axis xyz="0 1 1"/>
        <limit lower="-1" upper="2" effort="30" velocity="3"/><dynamics damping="0.5" friction="0.1"/></joint>
      <transmission name="t"><joint name="shoulder"/><actuator name="m"><mechanicalReduction>-50</mechanicalReduction></actuator></transmission>
    </robot>"#;
    let file = Path::new("geared.urdf");
    let first = parse_str(text, file, &UrdfOptions::default()).expect("valid");
    assert_eq!(first.model.joint(1).actuator.gear_ratio, -50.0);
    let written = to_urdf(&first, &UrdfWriteOptions::default());
    let second = parse_str(&written, file, &UrdfOptions::default()).expect("valid");
    assert_same_model(&first.model, &second.model);
    assert_eq!(second.transmissions.len(), 1);
}

#[test]
fn names_with_xml_characters_are_escaped() {
    let text = r#"<robot name="a&amp;b &quot;c&quot;"><link name="l&lt;1&gt;"/></robot>"#;
    let robot = parse_str(text, Path::new("x.urdf"), &UrdfOptions::default()).expect("valid");
    let written = to_urdf(&robot, &UrdfWriteOptions::default());
    let back = parse_str(&written, Path::new("x.urdf"), &UrdfOptions::default()).expect("valid");
    assert_eq!(back.model.name(), "a&b \"c\"");
    assert_eq!(back.model.frames()[0].name, "l<1>");
}

/// A robot.toml with DH rows and geared DC motors → URDF + robot.toml → the same
/// model, actuators included.
#[test]
fn a_robot_toml_with_motors_round_trips_through_urdf_and_robot_toml() {
    use lagrange_cad::robot_toml;
    use lagrange_cad::write::to_robot_toml;
    let original = Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/rr_arm.robot.toml");
    let first = robot_toml::load(&original, &UrdfOptions::default()).expect("the asset reads");
    let dir = std::env::temp_dir().join(format!("lagrange_roundtrip_{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let urdf = to_urdf(&first.robot, &UrdfWriteOptions { output_dir: Some(dir.clone()) });
    std::fs::write(dir.join("rr_arm.urdf"), urdf).expect("write");
    std::fs::write(dir.join("rr_arm.robot.toml"), to_robot_toml(&first.robot.model, "rr_arm.urdf")).expect("write");
    let second = robot_toml::load(&dir.join("rr_arm.robot.toml"), &UrdfOptions::default()).expect("reads back");
    assert_same_model(&first.robot.model, &second.robot.model);
    for (a, b) in first.robot.model.joints().iter().zip(second.robot.model.joints()) {
        assert_eq!(a.actuator, b.actuator, "{}", a.name);
    }
    assert!(first.robot.model.joints().iter().any(|j| j.actuator.motor.is_some()), "the asset has a DC motor");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Simscape → URDF → Model equals Simscape → Model, for every Simscape export of the
/// samples (the collection when present, else those the repository keeps, with a
/// `SKIPPED:` note).
#[test]
fn simscape_exports_convert_to_urdfs_that_read_back_as_the_same_model() {
    use lagrange_cad::simscape::{SimscapeOptions, load as load_simscape};
    let files = common::sample_files("sm", &[".xml"]);
    assert!(files.len() >= 2, "at least the two kept exports: {files:?}");
    for path in files {
        let first = load_simscape(&path, &SimscapeOptions::default()).expect("the sample imports");
        let second = round_trip(&first, &path);
        assert_same_model(&first.model, &second.model);
        assert_eq!(first.visuals.len(), second.visuals.len(), "{}", path.display());
    }
}
