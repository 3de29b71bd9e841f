//! Every kind of bad input gives a typed `ImportError` whose text names the file,
//! line, column and element and says what was expected — never a panic.

use std::path::Path;

use lagrange_cad::ImportError;
use lagrange_cad::urdf::{UrdfOptions, load, parse_str};

/// The error of importing `text` as `bad.urdf`.
fn import_error(text: &str) -> ImportError {
    match parse_str(text, Path::new("bad.urdf"), &UrdfOptions::default()) {
        Ok(_) => panic!("expected an error for\n{text}"),
        Err(e) => e,
    }
}

/// Checks that the error of `text` is at `line:column` and its text holds every part.
fn check(text: &str, line: u32, column: u32, parts: &[&str]) -> ImportError {
    let error = import_error(text);
    let message = error.to_string();
    let location = error.location().expect("a location");
    assert_eq!((location.line, location.column), (line, column), "{message}");
    assert_eq!(location.file, Path::new("bad.urdf"));
    assert!(message.starts_with(&format!("bad.urdf:{line}:{column}: ")), "{message}");
    for part in parts {
        assert!(message.contains(part), "`{part}` not in: {message}");
    }
    error
}

/// A one-link robot with `body` after the link (lines 3 onwards).
fn with_link(body: &str) -> String {
    format!("<robot name=\"r\">\n  <link name=\"a\"/>\n{body}\n</robot>\n")
}

/// A two-link robot with `joint` (lines 4 onwards) between `a` and `b`.
fn with_joint(joint: &str) -> String {
    format!("<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"b\"/>\n{joint}\n</robot>\n")
}

#[test]
fn malformed_xml_is_located() {
    let e = check(
        "<robot name=\"r\">\n  <link name=\"a\">\n  </joint>\n</robot>\n",
        3,
        3,
        &["XML: expected 'link' tag, not 'joint'", "expected well-formed XML"],
    );
    assert!(matches!(e, ImportError::Xml { .. }));
}

#[test]
fn unclosed_document_points_at_its_end() {
    let e = check("<robot name=\"r\">\n  <link name=\"a\"/>\n", 3, 1, &["XML:", "expected well-formed XML"]);
    assert!(matches!(e, ImportError::Xml { .. }));
}

#[test]
fn root_must_be_robot() {
    let e = check(
        "<?xml version=\"1.0\"?>\n<sdf version=\"1.7\">\n</sdf>\n",
        2,
        1,
        &["<sdf>: the root element is <sdf>; expected <robot>"],
    );
    assert!(matches!(e, ImportError::WrongRoot { .. }));
}

#[test]
fn link_needs_a_name() {
    let e = check(&with_link("  <link/>"), 3, 3, &["<link>: attribute `name` is missing"]);
    assert!(matches!(e, ImportError::MissingAttribute { ref attribute, .. } if attribute == "name"));
}

#[test]
fn joint_needs_name_and_type() {
    check(
        &with_joint("  <joint type=\"fixed\">\n    <parent link=\"a\"/><child link=\"b\"/>\n  </joint>"),
        4,
        3,
        &["<joint>: attribute `name` is missing"],
    );
    check(
        &with_joint("  <joint name=\"j\">\n    <parent link=\"a\"/><child link=\"b\"/>\n  </joint>"),
        4,
        3,
        &["<joint name=\"j\">: attribute `type` is missing"],
    );
}

#[test]
fn joint_needs_parent_and_child() {
    let e = check(
        &with_joint("  <joint name=\"j\" type=\"fixed\">\n    <child link=\"b\"/>\n  </joint>"),
        4,
        3,
        &["<joint name=\"j\">: no <parent> element; expected a <parent> inside"],
    );
    assert!(matches!(e, ImportError::MissingElement { ref child, .. } if child == "parent"));
    check(
        &with_joint("  <joint name=\"j\" type=\"fixed\">\n    <parent link=\"a\"/>\n  </joint>"),
        4,
        3,
        &["no <child> element"],
    );
    check(
        &with_joint("  <joint name=\"j\" type=\"fixed\">\n    <parent/>\n    <child link=\"b\"/>\n  </joint>"),
        5,
        5,
        &["<parent> in <joint name=\"j\">: attribute `link` is missing"],
    );
}

#[test]
fn unknown_parent_and_child_point_at_their_elements() {
    let e = check(
        &with_joint(
            "  <joint name=\"j\" type=\"fixed\">\n    <parent link=\"nope\"/>\n    <child link=\"b\"/>\n  </joint>",
        ),
        5,
        5,
        &["<parent> in <joint name=\"j\">: parent link `nope` does not exist; expected the name of a <link>"],
    );
    assert!(matches!(e, ImportError::UnknownLink { role: "parent", .. }));
    check(
        &with_joint(
            "  <joint name=\"j\" type=\"fixed\">\n    <parent link=\"a\"/>\n    <child link=\"c\"/>\n  </joint>",
        ),
        6,
        5,
        &["<child> in <joint name=\"j\">: child link `c` does not exist"],
    );
}

#[test]
fn duplicate_names_point_at_the_second() {
    let e = check(
        "<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"a\"/>\n</robot>",
        3,
        3,
        &["<link name=\"a\">: a second link called `a` (the first is at line 2); expected unique link names"],
    );
    assert!(matches!(e, ImportError::DuplicateName { kind: "link", first_line: 2, .. }));
    let joint = "  <joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>";
    let other = "  <joint name=\"j\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/></joint>";
    let text = format!(
        "<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"b\"/>\n  <link name=\"c\"/>\n{joint}\n{other}\n</robot>"
    );
    check(&text, 6, 3, &["a second joint called `j` (the first is at line 5)"]);
}

#[test]
fn a_link_with_two_parents_points_at_the_second_child_element() {
    let text = "<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"b\"/>\n  <link name=\"c\"/>\n\
        \x20 <joint name=\"j1\" type=\"fixed\"><parent link=\"a\"/><child link=\"c\"/></joint>\n\
        \x20 <joint name=\"j2\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/></joint>\n</robot>";
    let e = check(
        text,
        6,
        51,
        &[
            "<child> in <joint name=\"j2\">: link `c` is already the child of joint `j1`; expected one parent joint per link",
        ],
    );
    assert!(matches!(e, ImportError::SeveralParents { .. }));
}

#[test]
fn several_roots_point_at_the_second_root() {
    let e = check(
        "<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"b\"/>\n</robot>",
        3,
        3,
        &["<link name=\"b\">: 2 root links (a, b); expected exactly one root link"],
    );
    assert!(matches!(e, ImportError::RootCount { ref roots, .. } if roots.len() == 2));
}

#[test]
fn a_robot_without_links_is_refused() {
    check(
        "<robot name=\"r\">\n</robot>",
        1,
        1,
        &["<robot name=\"r\">: the robot has no link; expected exactly one root link"],
    );
}

#[test]
fn cycles_point_at_a_joint_of_the_loop() {
    let text = "<robot name=\"r\">\n  <link name=\"root\"/>\n  <link name=\"a\"/>\n  <link name=\"b\"/>\n\
        \x20 <joint name=\"ab\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n\
        \x20 <joint name=\"ba\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint>\n</robot>";
    let e = check(
        text,
        6,
        3,
        &["<joint name=\"ba\">: the joints form a closed loop through links a → b → a; expected a tree"],
    );
    assert!(matches!(e, ImportError::Cycle { ref links, .. } if links.len() == 3));
    // Without a root, every link is on a loop.
    let text = "<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"b\"/>\n\
        \x20 <joint name=\"ab\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n\
        \x20 <joint name=\"ba\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint>\n</robot>";
    check(text, 5, 3, &["closed loop through links a → b → a"]);
}

#[test]
fn bad_numbers_name_the_attribute_and_the_text() {
    for (text, attribute) in [("nan", "value"), ("abc", "value"), ("inf", "value"), ("", "value")] {
        let link = format!("  <link name=\"b\"><inertial><mass {attribute}=\"{text}\"/></inertial></link>");
        let e = check(
            &with_link(&link),
            3,
            34,
            &[&format!(
                "<mass> in <link name=\"b\">: attribute `value` is \"{text}\", not a finite number; expected a number"
            )],
        );
        assert!(matches!(e, ImportError::BadNumber { .. }));
    }
    let joint = "  <joint name=\"j\" type=\"revolute\">\n    <origin xyz=\"0 inf 0\"/>\n    <parent link=\"a\"/><child link=\"b\"/>\n  </joint>";
    check(
        &with_joint(joint),
        5,
        13,
        &["<origin> in <joint name=\"j\">: attribute `xyz` is \"0 inf 0\", not a finite number; expected a number"],
    );
    let inertia = "  <link name=\"b\">\n    <inertial>\n      <mass value=\"1\"/>\n      <inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1,5\" iyz=\"0\" izz=\"1\"/>\n    </inertial>\n  </link>";
    check(&with_link(inertia), 6, 40, &["<inertia> in <link name=\"b\">: attribute `iyy` is \"1,5\""]);
    let limit = "  <joint name=\"j\" type=\"revolute\">\n    <parent link=\"a\"/><child link=\"b\"/>\n    <limit lower=\"-1\" upper=\"one\"/>\n  </joint>";
    check(&with_joint(limit), 6, 23, &["<limit> in <joint name=\"j\">: attribute `upper` is \"one\""]);
}

#[test]
fn vectors_need_three_numbers() {
    let joint = "  <joint name=\"j\" type=\"fixed\">\n    <origin xyz=\"1 2\" rpy=\"0 0 0\"/>\n    <parent link=\"a\"/><child link=\"b\"/>\n  </joint>";
    let e = check(
        &with_joint(joint),
        5,
        13,
        &["<origin> in <joint name=\"j\">: attribute `xyz` is \"1 2\" (2 numbers); expected 3 numbers"],
    );
    assert!(matches!(e, ImportError::WrongCount { found: 2, expected: 3, .. }));
    let joint = "  <joint name=\"j\" type=\"fixed\">\n    <origin xyz=\"1 2 3\" rpy=\"0 0 0 0\"/>\n    <parent link=\"a\"/><child link=\"b\"/>\n  </joint>";
    check(&with_joint(joint), 5, 25, &["attribute `rpy` is \"0 0 0 0\" (4 numbers); expected 3 numbers"]);
    let link = "  <link name=\"b\">\n    <visual><geometry><box size=\"1 1\"/></geometry></visual>\n  </link>";
    check(
        &with_link(link),
        4,
        28,
        &["<box> in <link name=\"b\">: attribute `size` is \"1 1\" (2 numbers); expected 3 numbers"],
    );
}

#[test]
fn negative_mass_points_at_the_mass() {
    let link = "  <link name=\"b\">\n    <inertial>\n      <mass value=\"-2\"/>\n      <inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/>\n    </inertial>\n  </link>";
    let e = check(&with_link(link), 5, 7, &["<mass> in <link name=\"b\">: the mass is -2 kg; expected a mass ≥ 0"]);
    assert!(matches!(e, ImportError::NegativeMass { mass, .. } if mass == -2.0));
}

#[test]
fn inertial_needs_mass_and_inertia() {
    let link = "  <link name=\"b\">\n    <inertial>\n      <mass value=\"1\"/>\n    </inertial>\n  </link>";
    check(&with_link(link), 4, 5, &["<inertial> in <link name=\"b\">: no <inertia> element"]);
    let link = "  <link name=\"b\">\n    <inertial>\n      <mass value=\"1\"/>\n      <inertia ixx=\"1\" ixy=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/>\n    </inertial>\n  </link>";
    check(&with_link(link), 6, 7, &["<inertia> in <link name=\"b\">: attribute `ixz` is missing"]);
}

#[test]
fn planar_joints_are_not_supported() {
    {
        let kind = "planar";
        let joint =
            format!("  <joint name=\"base\" type=\"{kind}\">\n    <parent link=\"a\"/><child link=\"b\"/>\n  </joint>");
        let e = check(
            &with_joint(&joint),
            4,
            3,
            &[&format!(
                "<joint name=\"base\">: type `{kind}`: {kind} joints are not supported (urdfdom reads them; \
                 Lagrange's core has no {kind} joint: model it as two prismatic joints and a revolute one); \
                 expected revolute, continuous, prismatic, fixed or floating"
            )],
        );
        assert!(matches!(e, ImportError::UnsupportedJoint { .. }));
    }
}

#[test]
fn unknown_joint_types_are_never_mapped() {
    let joint = "  <joint name=\"j\" type=\"ball\">\n    <parent link=\"a\"/><child link=\"b\"/>\n  </joint>";
    let e = check(
        &with_joint(joint),
        4,
        3,
        &["<joint name=\"j\">: unknown joint type `ball`; expected revolute, continuous, prismatic or fixed"],
    );
    assert!(matches!(e, ImportError::UnknownJointType { .. }));
}

#[test]
fn zero_axis_points_at_the_axis() {
    let joint = "  <joint name=\"j\" type=\"revolute\">\n    <parent link=\"a\"/><child link=\"b\"/>\n    <axis xyz=\"0 0 0\"/>\n  </joint>";
    let e = check(
        &with_joint(joint),
        6,
        5,
        &["<axis> in <joint name=\"j\">: the axis \"0 0 0\" has zero length; expected a non-zero axis"],
    );
    assert!(matches!(e, ImportError::ZeroAxis { .. }));
    for kind in ["continuous", "prismatic"] {
        let joint = joint.replace("revolute", kind);
        let e = check(&with_joint(&joint), 6, 5, &["the axis \"0 0 0\" has zero length"]);
        assert!(matches!(e, ImportError::ZeroAxis { .. }));
    }
    // A fixed joint's axis is ignored, as urdfdom does.
    let fixed = "  <joint name=\"j\" type=\"fixed\">\n    <parent link=\"a\"/><child link=\"b\"/>\n    <axis xyz=\"0 0 0\"/>\n  </joint>";
    let robot = parse_str(&with_joint(fixed), Path::new("ok.urdf"), &UrdfOptions::default()).unwrap();
    assert!(robot.report.warnings.iter().all(|w| w.kind != lagrange_cad::WarningKind::AxisNormalised));
}

#[test]
fn negative_damping_and_friction_point_at_the_attribute() {
    let dynamics = |attributes: &str, kind: &str| {
        format!(
            "  <joint name=\"j\" type=\"{kind}\">\n    <parent link=\"a\"/><child link=\"b\"/>\n    <dynamics {attributes}/>\n  </joint>"
        )
    };
    let e = check(
        &with_joint(&dynamics("damping=\"-0.5\" friction=\"0.1\"", "continuous")),
        6,
        15,
        &[
            "bad.urdf:6:15: <dynamics> in <joint name=\"j\">: attribute `damping` is -0.5; expected a value ≥ 0 N m s/rad",
        ],
    );
    assert!(matches!(e, ImportError::OutOfRange { attribute: "damping", .. }));
    check(
        &with_joint(&dynamics("damping=\"0.5\" friction=\"-2\"", "prismatic")),
        6,
        29,
        &["<dynamics> in <joint name=\"j\">: attribute `friction` is -2; expected a value ≥ 0 N"],
    );
    // Zero is no damping: accepted.
    let zero = with_joint(&dynamics("damping=\"0\" friction=\"0\"", "continuous"));
    assert!(parse_str(&zero, Path::new("ok.urdf"), &UrdfOptions::default()).is_ok());
}

#[test]
fn nan_and_infinite_numbers_are_located_errors_everywhere() {
    let joint = |inner: &str| {
        format!(
            "  <joint name=\"j\" type=\"revolute\">\n    <parent link=\"a\"/><child link=\"b\"/>\n    {inner}\n  </joint>"
        )
    };
    for (inner, column, attribute, text) in [
        ("<dynamics damping=\"nan\"/>", 15, "damping", "nan"),
        ("<dynamics friction=\"inf\"/>", 15, "friction", "inf"),
        ("<limit lower=\"-1\" upper=\"1\" effort=\"NaN\" velocity=\"1\"/>", 33, "effort", "NaN"),
        ("<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"-inf\"/>", 44, "velocity", "-inf"),
        ("<limit lower=\"-inf\" upper=\"1\" effort=\"1\" velocity=\"1\"/>", 12, "lower", "-inf"),
        ("<axis xyz=\"0 nan 1\"/>", 11, "xyz", "0 nan 1"),
        ("<origin xyz=\"0 0 1\" rpy=\"0 infinity 0\"/>", 25, "rpy", "0 infinity 0"),
        ("<mimic joint=\"x\" multiplier=\"nan\"/>", 22, "multiplier", "nan"),
    ] {
        let e = check(
            &with_joint(&joint(inner)),
            6,
            column,
            &[&format!("attribute `{attribute}` is \"{text}\", not a finite number; expected a number")],
        );
        assert!(matches!(e, ImportError::BadNumber { .. }), "{e}");
    }
    let link = "  <link name=\"b\">\n    <inertial>\n      <mass value=\"inf\"/>\n      <inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/>\n    </inertial>\n  </link>";
    check(&with_link(link), 5, 13, &["<mass> in <link name=\"b\">: attribute `value` is \"inf\", not a finite number"]);
    let mesh = "  <link name=\"b\">\n    <visual><geometry><mesh filename=\"m.stl\" scale=\"1 NaN 1\"/></geometry></visual>\n  </link>";
    check(
        &with_link(mesh),
        4,
        46,
        &["<mesh> in <link name=\"b\">: attribute `scale` is \"1 NaN 1\", not a finite number"],
    );
}

#[test]
fn a_mesh_scale_with_a_zero_factor_points_at_the_scale() {
    let mesh = "  <link name=\"b\">\n    <visual><geometry><mesh filename=\"m.stl\" scale=\"1 0 1\"/></geometry></visual>\n  </link>";
    let e = check(
        &with_link(mesh),
        4,
        46,
        &[
            "<mesh> in <link name=\"b\">: attribute `scale` is \"1 0 1\"; expected three non-zero factors (a negative one mirrors the mesh)",
        ],
    );
    assert!(matches!(e, ImportError::OutOfRange { attribute: "scale", .. }));
    let collision = mesh.replace("visual", "collision").replace("1 0 1", "0.001 0.001 -0.0");
    check(&with_link(&collision), 4, 49, &["attribute `scale` is \"0.001 0.001 -0.0\"; expected three non-zero"]);
    // A negative factor mirrors the mesh: accepted.
    let weld = "\n  <joint name=\"w\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>";
    let mirrored = with_link(&(mesh.replace("1 0 1", "1 -1 1") + weld));
    assert!(parse_str(&mirrored, Path::new("ok.urdf"), &UrdfOptions::default()).is_ok());
}

#[test]
fn shapes_need_their_attributes() {
    let link = "  <link name=\"b\">\n    <visual><geometry><mesh scale=\"1 1 1\"/></geometry></visual>\n  </link>";
    check(&with_link(link), 4, 23, &["<mesh> in <link name=\"b\">: attribute `filename` is missing"]);
    let link =
        "  <link name=\"b\">\n    <collision><geometry><cylinder radius=\"0.1\"/></geometry></collision>\n  </link>";
    check(&with_link(link), 4, 26, &["<cylinder> in <link name=\"b\">: attribute `length` is missing"]);
    let link = "  <link name=\"b\">\n    <visual>\n    </visual>\n  </link>";
    check(&with_link(link), 4, 5, &["<visual> in <link name=\"b\">: no <geometry> element"]);
}

#[test]
fn transmission_reductions_must_be_numbers() {
    let transmission = "  <transmission name=\"t\">\n    <joint name=\"j\"/>\n    <actuator name=\"m\">\n      <mechanicalReduction>fifty</mechanicalReduction>\n    </actuator>\n  </transmission>";
    check(
        &with_link(transmission),
        6,
        7,
        &[
            "<mechanicalReduction> in <actuator name=\"m\">: the text is \"fifty\", not a finite number; expected a number",
        ],
    );
}

#[test]
fn builder_errors_point_at_the_element_they_name() {
    // Each number is finite, but the first moment m c overflows.
    let link = "  <link name=\"b\">\n    <inertial>\n      <origin xyz=\"10 0 0\"/>\n      <mass value=\"1e308\"/>\n      <inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/>\n    </inertial>\n  </link>";
    let joint = "  <joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/></joint>";
    let e = check(&with_link(&format!("{link}\n{joint}")), 3, 3, &["<link name=\"b\">:", "expected a finite number"]);
    assert!(matches!(e, ImportError::Build { .. }));
}

#[test]
fn unreadable_files_name_the_path() {
    let path = Path::new("/nonexistent/robot.urdf");
    let e = load(path, &UrdfOptions::default()).expect_err("no such file");
    assert!(matches!(e, ImportError::Io { .. }));
    assert!(e.location().is_none());
    assert!(e.to_string().starts_with("/nonexistent/robot.urdf: cannot read the file"), "{e}");
}

#[test]
fn truncated_and_mangled_files_never_panic() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/data/reference/ur5_robot.urdf");
    let text = std::fs::read_to_string(&path).expect("test data");
    let options = UrdfOptions::default();
    for end in (0..text.len()).step_by(13).filter(|&i| text.is_char_boundary(i)) {
        if let Err(e) = parse_str(&text[..end], &path, &options) {
            assert!(e.location().is_some(), "{e}");
        }
    }
    // Digits turned into letters one at a time: a located error or a robot.
    for (i, c) in text.char_indices().filter(|(_, c)| c.is_ascii_digit()).step_by(11) {
        let mangled = format!("{}x{}", &text[..i], &text[i + c.len_utf8()..]);
        if let Err(e) = parse_str(&mangled, &path, &options) {
            assert!(e.location().is_some(), "{e}");
        }
    }
}
