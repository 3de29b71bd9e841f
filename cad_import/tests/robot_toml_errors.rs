//! Every robot.toml error names the file, line and column, the table or key, and
//! what was expected.

use std::path::Path;

use lagrange_cad::robot_toml;
use lagrange_cad::urdf::UrdfOptions;

/// A valid one-joint file; what a case appends starts at line 8.
const BASE: &str = "name = \"r\"\n[[dh]]\njoint = \"j\"\nkind = \"revolute\"\na = 1.0\nalpha = 0.0\nmass = 1.0\n";

fn error(text: &str) -> String {
    match robot_toml::parse_str(text, Path::new("/nowhere/r.robot.toml"), &UrdfOptions::default()) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => {
            let location = e.location().expect("located");
            let shown = e.to_string();
            assert!(shown.starts_with(&format!("{location}: ")), "{shown}");
            shown.strip_prefix("/nowhere/r.robot.toml:").unwrap().to_string()
        }
    }
}

fn with(extra: &str) -> String {
    format!("{BASE}{extra}")
}

fn check(cases: &[(String, &str)]) {
    for (text, expected) in cases {
        assert_eq!(&error(text), expected, "for\n{text}");
    }
}

#[test]
fn toml_syntax() {
    check(&[
        ("name = \"r\n".into(), "1:10: TOML: invalid basic string, expected `\"`"),
        (with("mass = 2.0\n"), "8:1: TOML: duplicate key: `mass`"),
    ]);
}

#[test]
fn unknown_keys_name_the_table_and_what_it_may_hold() {
    check(&[
        (
            with("colour = \"red\"\n"),
            "8:1: `dh[0]`: unknown key `colour`; expected one of `joint`, `kind`, `a`, `alpha`, `d`, `theta`, `offset`, `qlim`, `mass`, `com`, `inertia`",
        ),
        (
            "name = \"r\"\nfoo = 1\n".into(),
            "2:1: the top-level table: unknown key `foo`; expected one of `name`, `source`, `gravity`, `floating_base`, `dh_convention`, `dh`, `actuators`, `poses`, `initial`, `collision`, `loop`",
        ),
        (
            with("[actuators.j.dc_motor]\nresistance = 1\ntorque_constant = 1\nback_emf = 1\nbogus = 3\n"),
            "12:1: `actuators.j.dc_motor`: unknown key `bogus`; expected one of `resistance`, `inductance`, `torque_constant`, `back_emf`, `voltage_limit`, `current_limit`",
        ),
        (
            with("[actuators.j]\nratio = 3\n"),
            "9:1: `actuators.j`: unknown key `ratio`; expected one of `gear_ratio`, `rotor_inertia`, `viscous`, `joint_viscous`, `coulomb`, `joint_coulomb`, `stribeck`, `dc_motor`, `motor_mass`, `motor_position`",
        ),
        (
            // After a [[dh]] header, keys belong to the row.
            with("dh_convention = \"modified\"\n"),
            "8:1: `dh[0]`: unknown key `dh_convention`; expected one of `joint`, `kind`, `a`, `alpha`, `d`, `theta`, `offset`, `qlim`, `mass`, `com`, `inertia`",
        ),
    ]);
}

#[test]
fn missing_keys_point_at_the_table() {
    check(&[
        (
            "name = \"r\"\n[[dh]]\njoint = \"j\"\nkind = \"revolute\"\na = 1.0\nalpha = 0.0\n".into(),
            "2:1: `dh[0]`: no `mass`; expected `mass = …` in it",
        ),
        (
            with("[actuators.j.dc_motor]\ntorque_constant = 1\nback_emf = 1\n"),
            "8:1: `actuators.j.dc_motor`: no `resistance`; expected `resistance = …` in it",
        ),
        (BASE.replace("name = \"r\"\n", ""), "1:1: the top-level table: no `name`; expected `name = …` in it"),
    ]);
}

#[test]
fn wrong_types_and_unknown_values() {
    check(&[
        (BASE.replace("a = 1.0", "a = \"one\""), "5:5: `dh[0].a`: found string \"one\"; expected a number"),
        (
            BASE.replace("revolute", "revolut"),
            "4:8: `dh[0].kind`: unknown value \"revolut\"; expected `revolute` or `prismatic`",
        ),
        (with("com = [1, \"x\", 3]\n"), "8:11: `dh[0].com[1]`: found string \"x\"; expected a number"),
        (
            format!("dh_convention = \"craig\"\n{BASE}"),
            "1:17: `dh_convention`: unknown value \"craig\"; expected `standard` or `modified`",
        ),
        (
            with("[actuators.j]\ngear_ratio = \"high\"\n"),
            "9:14: `actuators.j.gear_ratio`: found string \"high\"; expected a number",
        ),
        (with("[actuators]\nj = 3\n"), "9:5: `actuators.j`: found integer `3`; expected a table"),
    ]);
}

#[test]
fn impossible_actuator_values() {
    check(&[
        (
            with("[actuators.j.dc_motor]\nresistance = -1.6\ntorque_constant = 1\nback_emf = 1\n"),
            "9:14: `actuators.j.dc_motor.resistance`: the resistance is -1.6 Ω; expected a resistance > 0 Ω",
        ),
        (
            with("[actuators.j.dc_motor]\nresistance = 1\ntorque_constant = 1\nback_emf = 1\nvoltage_limit = 0\n"),
            "12:17: `actuators.j.dc_motor.voltage_limit`: the voltage limit is 0 V; expected a voltage limit > 0 V",
        ),
        (
            with("[actuators.j]\ngear_ratio = 0.0\n"),
            "9:14: `actuators.j.gear_ratio`: the gear ratio is 0; expected a finite, non-zero gear ratio",
        ),
        (
            with("[actuators.j]\ngear_ratio = inf\n"),
            "9:14: `actuators.j.gear_ratio`: the gear ratio is inf; expected a finite, non-zero gear ratio",
        ),
        (
            with("[actuators.j]\nrotor_inertia = -1e-4\n"),
            "9:17: `actuators.j.rotor_inertia`: the rotor inertia is -0.0001 kg m²; expected a rotor inertia ≥ 0 kg m²",
        ),
        (
            with("[actuators.j]\ncoulomb = [0.4, 0.4]\n"),
            "9:11: `actuators.j.coulomb`: the levels are [0.4, 0.4]; expected [level for positive speed ≥ 0, level for negative speed ≤ 0] in N m",
        ),
        (
            with("[actuators.j]\ncoulomb = [0.4]\n"),
            "9:11: `actuators.j.coulomb`: 1 number; expected 2 numbers: [level for positive speed ≥ 0, level for negative speed ≤ 0] in N m",
        ),
        (
            with("[actuators.j]\nstribeck = { static = [1, -1], velocity = 0 }\n"),
            "9:43: `actuators.j.stribeck.velocity`: the Stribeck velocity is 0 rad/s; expected a Stribeck velocity > 0 rad/s",
        ),
    ]);
}

#[test]
fn actuators_for_unknown_joints() {
    check(&[(
        with("[actuators.elbow]\ngear_ratio = 2\n"),
        "8:12: [actuators.elbow]: joint `elbow` does not exist; expected one of the moving joints (j)",
    )]);
}

#[test]
fn impossible_dh_rows() {
    check(&[
        (
            format!("gravity = [0, -9.81]\n{BASE}"),
            "1:11: `gravity`: 2 numbers; expected 3 numbers: [x, y, z] in m/s², world frame",
        ),
        (with("qlim = [1.0, -1.0]\n"), "8:8: `dh[0].qlim`: lower 1 rad ≥ upper -1 rad; expected lower < upper"),
        (
            with("theta = 0.3\n"),
            "8:9: `dh[0].theta`: a revolute row's `theta` is its joint variable, q + offset; expected no `theta` in a revolute row (`offset` [rad] shifts the variable)",
        ),
        (
            BASE.replace("revolute", "prismatic") + "d = 0.3\n",
            "8:5: `dh[0].d`: a prismatic row's `d` is its joint variable, q + offset; expected no `d` in a prismatic row (`offset` [m] shifts the variable)",
        ),
        (BASE.replace("mass = 1.0", "mass = -1.0"), "7:8: `dh[0].mass`: the mass is -1 kg; expected a mass ≥ 0 kg"),
        (
            BASE.replace("a = 1.0", "a = nan"),
            "5:5: `dh[0].a`: the link length a is NaN m; expected a finite link length a",
        ),
        (
            with("[[dh]]\njoint = \"j\"\nkind = \"revolute\"\na = 1.0\nalpha = 0.0\nmass = 1.0\n"),
            "8:1: `dh[1]`: two joints are called `j`",
        ),
    ]);
}

#[test]
fn poses_and_initial_state() {
    check(&[
        (
            with("[initial]\npose = \"home\"\n"),
            "9:8: `initial.pose`: no pose called `home`; expected one of the [poses] (there are none)",
        ),
        (
            with("[poses]\nhome = [0.0]\nup = [1.0]\n[initial]\npose = \"down\"\n"),
            "12:8: `initial.pose`: no pose called `down`; expected one of the [poses] (home, up)",
        ),
        (
            with("[poses]\nhome = [0.0]\n[initial]\npose = \"home\"\nq = [0.0]\n"),
            "12:5: `initial.q`: both `pose` and `q` are given; expected one of them",
        ),
        (
            with("[poses]\nhome = [0.0, 1.0]\n"),
            "9:8: `poses.home`: 2 numbers; expected 1 number: one position per joint (1), in the model's joint order, rad or m",
        ),
        (
            with("[initial]\nqd = [0.0, 1.0]\n"),
            "9:6: `initial.qd`: 2 numbers; expected 1 number: one velocity per joint (1), in the model's joint order, rad/s or m/s",
        ),
    ]);
}

#[test]
fn exactly_one_model_source() {
    let expected = "expected exactly one of `source = \"robot.urdf\"` or [[dh]] rows";
    check(&[
        (
            format!("name = \"r\"\nsource = \"r.urdf\"\n{}", BASE.replace("name = \"r\"\n", "")),
            &format!("2:1: both `source` and [[dh]] rows are given; {expected}"),
        ),
        ("name = \"r\"\n".into(), &format!("1:1: neither `source` nor [[dh]] rows are given; {expected}")),
        (
            "name = \"r\"\nsource = \"other.robot.toml\"\n".into(),
            "2:10: `source`: \"other.robot.toml\" is a robot.toml itself; expected a URDF, xacro or Simscape XML file, relative to this file",
        ),
        (
            "name = \"r\"\nsource = \"r.urdf\"\ndh_convention = \"modified\"\n".into(),
            "3:17: `dh_convention`: the model comes from `source`, which has no DH rows; expected `dh_convention` only with [[dh]] rows",
        ),
    ]);
}

#[test]
fn an_unreadable_file_names_it() {
    let error = robot_toml::load(Path::new("/nowhere/missing.robot.toml"), &UrdfOptions::default()).unwrap_err();
    assert!(error.location().is_none());
    assert!(error.to_string().starts_with("/nowhere/missing.robot.toml: cannot read the file"), "{error}");
}

#[test]
fn impossible_collision_values() {
    let links = "expected one of the model's links (link0, link1_proximal, link1)";
    check(&[
        (
            with("[collision]\ndisable = [[\"link0\", \"elbow\"]]\n"),
            &format!("9:22: `collision.disable[0][1]`: the model has no link `elbow`; {links}"),
        ),
        (
            with("[collision]\ndisable = [[\"link0\"]]\n"),
            "9:12: `collision.disable[0]`: 1 link names; expected two link names, [\"link_a\", \"link_b\"]",
        ),
        (
            with("[collision.link.hand]\nfriction = 0.5\n"),
            &format!("8:1: `collision.link.hand`: the model has no link `hand`; {links}"),
        ),
        (
            with("[collision]\nfriction = -0.1\n"),
            "9:12: `collision.friction`: the friction coefficient is -0.1; expected a friction coefficient ≥ 0",
        ),
        (
            with("[collision.link.link1]\nrestitution = 1.5\n"),
            "9:15: `collision.link.link1.restitution`: the coefficient of restitution is 1.5; expected a coefficient of restitution in [0, 1]",
        ),
        (
            with("[collision]\nrestitution = -0.5\n"),
            "9:15: `collision.restitution`: the coefficient of restitution is -0.5; expected a coefficient of restitution in [0, 1]",
        ),
        (
            with("[collision]\nstiffness = 1e6\n"),
            "9:1: `collision`: unknown key `stiffness`; expected one of `disable`, `friction`, `restitution`, `link`",
        ),
    ]);
}

#[test]
fn loop_closures_name_the_link_kind_or_axis_that_is_wrong() {
    let two = "name = \"r\"\n[[dh]]\njoint = \"j1\"\nkind = \"revolute\"\na = 1.0\nalpha = 0.0\nmass = 1.0\n\
               [[dh]]\njoint = \"j2\"\nkind = \"revolute\"\na = 1.0\nalpha = 0.0\nmass = 1.0\n";
    let case = |extra: &str| format!("{two}{extra}");
    let unknown_link = case("[[loop]]\nname = \"c\"\nlink_a = \"link0\"\nlink_b = \"hand\"\nkind = \"revolute\"\n");
    assert_eq!(
        error(&unknown_link),
        "17:10: `loop[0].link_b`: the model has no link `hand`; expected one of the model's links (link0, link1_proximal, link1, link2_proximal, link2)"
    );
    let kind = case("[[loop]]\nname = \"c\"\nlink_a = \"link0\"\nlink_b = \"link2\"\nkind = \"hinge\"\n");
    assert_eq!(
        error(&kind),
        "18:8: `loop[0].kind`: no loop kind is called `hinge`; expected one of revolute, prismatic, cylindrical, spherical, planar, weld"
    );
    let axis =
        case("[[loop]]\nname = \"c\"\nlink_a = \"link0\"\nlink_b = \"link2\"\nkind = \"revolute\"\naxis = [0, 0, 0]\n");
    assert_eq!(
        error(&axis),
        "19:8: `loop[0].axis`: the axis [0, 0, 0] is zero; expected a non-zero direction [x, y, z] in frame A's axes"
    );
}
