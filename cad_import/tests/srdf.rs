//! The SRDF reader on real files of example-robot-data 6.0.0 (`tests/data/srdf/`,
//! read against the corpus's URDFs): counts of disabled pairs and group states, a
//! pose's values, located warnings for names the model lacks; the lookup beside a
//! URDF and `load` reading it; located errors for malformed files.
//!
//! Expected counts were made independently of the reader, with Python's
//! `xml.etree` over the same files (pairs whose two links are `<link>`s of the URDF,
//! state joints that are non-fixed `<joint>`s). Joint values are compared exactly:
//! they are the decimal numbers of the file, parsed.

use std::path::{Path, PathBuf};

use lagrange::Model;
use lagrange_cad::srdf::{self, Srdf};
use lagrange_cad::urdf::{self, UrdfOptions};
use lagrange_cad::{PairSource, WarningKind};

fn data(file: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data").join(file)
}

fn corpus_model(urdf_file: &str) -> Model {
    let path = data(&format!("urdf_corpus/example-robot-data/robots/{urdf_file}"));
    urdf::load(&path, &UrdfOptions::default()).unwrap_or_else(|e| panic!("{e}")).model
}

fn read(srdf_file: &str, urdf_file: &str) -> (Srdf, Model) {
    let model = corpus_model(urdf_file);
    let srdf = srdf::load(&data(&format!("srdf/{srdf_file}")), &model).unwrap_or_else(|e| panic!("{e}"));
    (srdf, model)
}

fn pose_value(srdf: &Srdf, model: &Model, pose: &str, joint: &str) -> f64 {
    let poses = srdf.poses(model);
    let q = &poses.iter().find(|(n, _)| n == pose).unwrap_or_else(|| panic!("no pose {pose}")).1;
    q[model.joint_index(joint).unwrap_or_else(|| panic!("no joint {joint}"))]
}

#[test]
fn panda_has_35_disabled_pairs_and_its_default_pose() {
    let (srdf, model) = read("panda.srdf", "panda_description/urdf/panda.urdf");
    assert_eq!(srdf.disabled.len(), 35);
    assert!(srdf.warnings.is_empty(), "{:?}", srdf.warnings);
    let first = &srdf.disabled[0];
    assert_eq!((first.link1.as_str(), first.link2.as_str()), ("panda_hand", "panda_leftfinger"));
    assert!(matches!(&first.source, PairSource::Srdf { reason, .. } if reason == "Adjacent"));
    assert_eq!(srdf.group_states.len(), 1);
    let state = &srdf.group_states[0];
    assert_eq!((state.name.as_str(), state.group.as_str(), state.joints.len()), ("default", "arm_and_hand", 8));
    assert_eq!(pose_value(&srdf, &model, "default", "panda_joint4"), -2.35619);
    assert_eq!(pose_value(&srdf, &model, "default", "panda_joint1"), 0.0);
    assert_eq!(pose_value(&srdf, &model, "default", "panda_finger_joint1"), 0.001);
    // The second finger is not in the state: 0.
    assert_eq!(pose_value(&srdf, &model, "default", "panda_finger_joint2"), 0.0);
}

#[test]
fn ur5_has_10_pairs_without_reasons_and_no_state() {
    let (srdf, _) = read("ur5.srdf", "ur_description/urdf/ur5_robot.urdf");
    assert_eq!((srdf.disabled.len(), srdf.group_states.len(), srdf.warnings.len()), (10, 0, 0));
    assert!(srdf.disabled.iter().all(|p| matches!(&p.source, PairSource::Srdf { reason, .. } if reason.is_empty())));
}

#[test]
fn talos_reduced_keeps_all_459_pairs_and_half_sitting_without_the_free_flyer() {
    let (srdf, model) = read("talos.srdf", "talos_data/robots/talos_reduced.urdf");
    assert_eq!(srdf.disabled.len(), 459);
    assert_eq!(srdf.group_states.len(), 1);
    assert_eq!(srdf.group_states[0].joints.len(), 30);
    assert_eq!(pose_value(&srdf, &model, "half_sitting", "arm_left_1_joint"), 0.25847);
    // The floating base's `root_joint` is dropped with a warning; `<rotor_params>`,
    // `<specificities>` and HPP's two `<gripper>`s are skipped with one each.
    let warnings: Vec<(u32, WarningKind)> =
        srdf.warnings.iter().map(|w| (w.location.as_ref().map_or(0, |l| l.line), w.kind)).collect();
    let (name, element) = (WarningKind::UnknownName, WarningKind::UnknownElement);
    assert_eq!(warnings, [(104, name), (137, element), (177, element), (652, element), (659, element)]);
    assert!(srdf.warnings[0].message.contains("joint `root_joint` does not exist"), "{}", srdf.warnings[0]);
}

#[test]
fn solo_on_the_8_dof_solo_drops_what_names_its_missing_links_and_joints_with_located_warnings() {
    let (srdf, model) = read("solo.srdf", "solo_description/robots/solo.urdf");
    // solo.urdf has no shoulders and no HAA joints (solo.srdf is solo12's).
    assert_eq!(srdf.disabled.len(), 4);
    assert_eq!(srdf.group_states.len(), 2);
    assert!(srdf.group_states.iter().all(|s| s.joints.len() == 8));
    assert_eq!(srdf.warnings.len(), 8 + 10);
    assert!(srdf.warnings.iter().all(|w| w.kind == WarningKind::UnknownName));
    let first = srdf.warnings[0].to_string();
    let want = "solo.srdf:69:9: <joint name=\"root_joint\">: joint `root_joint` does not exist in the model; \
                its value \"0. 0. 0.235 0. 0. 0. 1.\" is dropped from state `standing`";
    assert!(first.ends_with(want), "{first}");
    let joint = srdf.warnings.iter().find(|w| w.message.contains("FL_HAA")).expect("FL_HAA warned");
    assert_eq!(joint.location.as_ref().map(|l| (l.line, l.column)), Some((70, 9)));
    let pair = srdf.warnings.iter().find(|w| w.message.contains("FL_SHOULDER")).expect("pair warned").to_string();
    assert!(
        pair.ends_with(
            "solo.srdf:100:5: <disable_collisions>: the model has no link `FL_SHOULDER`; the pair is dropped"
        ),
        "{pair}"
    );
    assert_eq!(pose_value(&srdf, &model, "standing", "HL_KFE"), 1.6);
    assert_eq!(pose_value(&srdf, &model, "straight_standing", "FR_HFE"), 0.8);
}

/// A folder under the temp directory, emptied, with the `subfolders`.
fn temp(name: &str, subfolders: &[&str]) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("lagrange_srdf_{name}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    for sub in subfolders {
        std::fs::create_dir_all(dir.join(sub)).expect("temp folder");
    }
    std::fs::create_dir_all(&dir).expect("temp folder");
    dir
}

#[test]
fn an_srdf_is_found_beside_its_urdf_or_in_the_packages_srdf_folder() {
    let dir = temp("beside", &["robots", "srdf"]);
    let urdf = dir.join("robots/arm.urdf");
    assert_eq!(srdf::beside(&urdf), None);
    std::fs::write(dir.join("srdf/arm.srdf"), "<robot/>").expect("write");
    assert_eq!(srdf::beside(&urdf), Some(dir.join("srdf/arm.srdf")));
    // The same folder comes first; a xacro's stem is up to the first dot.
    std::fs::write(dir.join("robots/arm.srdf"), "<robot/>").expect("write");
    assert_eq!(srdf::beside(&urdf), Some(dir.join("robots/arm.srdf")));
    assert_eq!(srdf::beside(&dir.join("robots/arm.urdf.xacro")), Some(dir.join("robots/arm.srdf")));
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn load_reads_the_srdf_beside_a_urdf_and_says_so() {
    let dir = temp("load", &["urdf", "srdf"]);
    let urdf = dir.join("urdf/panda.urdf");
    std::fs::copy(data("urdf_corpus/example-robot-data/robots/panda_description/urdf/panda.urdf"), &urdf)
        .expect("copy");
    let without = lagrange_cad::load(&urdf, &UrdfOptions::default()).expect("loads");
    assert!(without.collision.disabled.is_empty() && without.poses.is_empty());
    assert_eq!(without.report().of_kind(WarningKind::SrdfRead).count(), 0);

    std::fs::copy(data("srdf/panda.srdf"), dir.join("srdf/panda.srdf")).expect("copy");
    let with = lagrange_cad::load(&urdf, &UrdfOptions::default()).expect("loads");
    assert_eq!(with.collision.disabled.len(), 35);
    assert_eq!(with.poses.len(), 1);
    assert_eq!(with.pose("default").map(|q| q[3]), Some(-2.35619));
    let notes: Vec<String> = with.report().of_kind(WarningKind::SrdfRead).map(|w| w.to_string()).collect();
    let srdf_path = dir.join("srdf/panda.srdf");
    assert_eq!(notes, [format!("SRDF {}: read: 35 disabled collision pairs, 1 group states", srdf_path.display())]);
    assert_eq!(with.warnings().len(), without.warnings().len() + 1);

    // An explicit SRDF replaces the one beside.
    let ur5 = data("srdf/ur5.srdf");
    let explicit = lagrange_cad::load_with_srdf(&urdf, &UrdfOptions::default(), &ur5).expect("loads");
    assert!(explicit.poses.is_empty());
    assert_eq!(explicit.collision.disabled.len(), 0, "ur5's links are not panda's");
    assert_eq!(explicit.report().of_kind(WarningKind::UnknownName).count(), 10);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn a_robot_toml_reads_its_source_urdfs_srdf_after_its_own_poses() {
    let dir = temp("toml", &[]);
    std::fs::copy(
        data("urdf_corpus/example-robot-data/robots/panda_description/urdf/panda.urdf"),
        dir.join("panda.urdf"),
    )
    .expect("copy");
    std::fs::copy(data("srdf/panda.srdf"), dir.join("panda.srdf")).expect("copy");
    let toml = "name = \"panda\"\nsource = \"panda.urdf\"\n\n[poses]\ndefault = [0, 0, 0, 0, 0, 0, 0, 0, 0]\n\
                \n[collision]\ndisable = [[\"panda_link0\", \"panda_link7\"]]\n";
    std::fs::write(dir.join("panda.robot.toml"), toml).expect("write");
    let d = lagrange_cad::load(&dir.join("panda.robot.toml"), &UrdfOptions::default()).expect("loads");
    assert_eq!(d.collision.disabled.len(), 36);
    assert_eq!(d.collision.disabled[0].source, PairSource::RobotToml);
    // The robot.toml's `default` stays; the SRDF's is dropped with a warning.
    assert_eq!(d.poses.len(), 1);
    assert_eq!(d.pose("default").map(|q| q[3]), Some(0.0));
    let overridden: Vec<&str> = d.report().of_kind(WarningKind::Overridden).map(|w| w.message.as_str()).collect();
    assert_eq!(overridden, ["group state `default` is dropped: a pose of that name is given already"]);
    let _ = std::fs::remove_dir_all(dir);
}

const ARM: &str = r#"<robot name="arm">
  <link name="base"/><link name="arm"/>
  <joint name="shoulder" type="continuous"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/></joint>
</robot>"#;

fn arm() -> Model {
    urdf::parse_str(ARM, Path::new("arm.urdf"), &UrdfOptions::default()).expect("arm").model
}

fn error(text: &str) -> String {
    match srdf::parse_str(text, Path::new("arm.srdf"), &arm()) {
        Ok(s) => panic!("accepted: {s:?}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn malformed_srdf_is_a_located_error() {
    let cases = [
        (
            "<robot>\n  <disable_collisions link1=\"base\"",
            "arm.srdf:2:35: XML: the root node was opened but never closed",
        ),
        ("<robot/>", ""),
        ("<srdf/>", "arm.srdf:1:1: <srdf>: the root element is <srdf>; expected <robot>"),
        (
            "<robot>\n  <disable_collisions link2=\"arm\"/>\n</robot>",
            "arm.srdf:2:3: <disable_collisions>: attribute `link1` is missing; expected link1=\"…\"",
        ),
        (
            "<robot>\n  <group_state name=\"up\">\n  </group_state>\n</robot>",
            "arm.srdf:2:3: <group_state name=\"up\">: attribute `group` is missing; expected group=\"…\"",
        ),
        (
            "<robot>\n <group_state name=\"up\" group=\"g\">\n  <joint name=\"shoulder\" value=\"0 1\"/>\n </group_state>\n</robot>",
            "arm.srdf:3:26: <joint name=\"shoulder\">: attribute `value` is \"0 1\", not a finite number; expected a number",
        ),
    ];
    for (text, want) in cases {
        if want.is_empty() {
            assert!(srdf::parse_str(text, Path::new("arm.srdf"), &arm()).is_ok(), "{text}");
            continue;
        }
        let got = error(text);
        assert!(got.starts_with(want), "for\n{text}\ngot  {got}\nwant {want}");
    }
}

#[test]
fn known_elements_are_skipped_silently_and_unknown_ones_warned() {
    let text = "<robot name=\"arm\">\n  <group name=\"g\"><joint name=\"shoulder\"/></group>\n  \
                <end_effector name=\"e\" parent_link=\"arm\" group=\"g\"/>\n  \
                <virtual_joint name=\"v\" type=\"fixed\" parent_frame=\"world\" child_link=\"base\"/>\n  \
                <passive_joint name=\"shoulder\"/>\n  <enable_collisions link1=\"base\" link2=\"arm\"/>\n  \
                <teleport/>\n  <disable_collisions link1=\"base\" link2=\"arm\" reason=\"Adjacent\" extra=\"1\"/>\n</robot>";
    let srdf = srdf::parse_str(text, Path::new("arm.srdf"), &arm()).expect("reads");
    assert_eq!(srdf.disabled.len(), 1);
    let warnings: Vec<String> = srdf.warnings.iter().map(|w| w.to_string()).collect();
    assert_eq!(
        warnings,
        [
            "arm.srdf:6:3: <enable_collisions>: skipped: re-enabled pairs are not read; the pair stays as the other entries say",
            "arm.srdf:7:3: <teleport>: unknown element <teleport> ignored",
            "arm.srdf:8:66: <disable_collisions>: unknown attribute `extra` ignored",
        ]
    );
}
