//! The robot.toml reader: the bundled sample, DH rows, a URDF source with
//! transmissions, actuators, poses, and warnings.

use std::path::{Path, PathBuf};

use lagrange::{Data, crba, gravity_vector};
use lagrange_cad::Description;
use lagrange_cad::WarningKind;
use lagrange_cad::robot_toml;
use lagrange_cad::urdf::UrdfOptions;
use nalgebra::{DVector, Vector3};

fn sample() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../assets/rr_arm.robot.toml")
}

fn parse(text: &str) -> Description {
    robot_toml::parse_str(text, Path::new("/nowhere/r.robot.toml"), &UrdfOptions::default())
        .unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn the_sample_is_the_chapters_rr_arm_with_a_geared_motor() {
    let d = robot_toml::load(&sample(), &UrdfOptions::default()).unwrap();
    assert_eq!(d.name, "rr_arm");
    assert!(d.robot.report.warnings.is_empty(), "{:?}", d.robot.report.warnings);
    let model = &d.robot.model;
    let names: Vec<&str> = model.joints().iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, ["joint1", "joint2"]);
    assert_eq!(model.gravity(), Vector3::new(0.0, -9.81, 0.0));
    let a1 = model.joints()[0].actuator;
    assert_eq!(a1.gear_ratio, 100.0);
    assert!((a1.armature() - 2.0).abs() < 1e-12);
    assert!((a1.viscous() - 45.0).abs() < 1e-12);
    assert!((a1.coulomb().positive - 39.5).abs() < 1e-12 && (a1.coulomb().negative + 43.5).abs() < 1e-12);
    let motor = a1.motor.expect("joint1 has a DC motor");
    assert_eq!(
        (motor.resistance, motor.inductance, motor.voltage_limit, motor.current_limit),
        (1.6, 0.0, Some(40.0), None)
    );
    let a2 = model.joints()[1].actuator;
    assert_eq!((a2.gear_ratio, a2.armature(), a2.viscous()), (1.0, 0.0, 30.0));
    let poses: Vec<&str> = d.poses.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(poses, ["horizontal", "hanging", "elbow"]);
    assert_eq!(d.poses[2].1, DVector::from_vec(vec![0.5, 1.0]));
    assert_eq!(d.initial_q, DVector::zeros(2));
    assert_eq!(d.initial_qd, DVector::zeros(2));
    let limits = model.joints()[0].limits.unwrap();
    assert_eq!((limits.lower, limits.upper, limits.enforced), (-2.9, 2.9, true));
}

/// D(q) and φ(q) of example 5.4 (the chapter's closed form), plus the rotor's r² I_m.
#[test]
fn the_sample_has_the_closed_form_dynamics_of_example_5_4() {
    let d = robot_toml::load(&sample(), &UrdfOptions::default()).unwrap();
    let model = &d.robot.model;
    let mut data = Data::new(model);
    let (m1, m2, l1, lc1, lc2, i1, i2, g) = (10.0, 5.0, 1.0, 0.5, 0.5, 0.8, 0.4, 9.81);
    for (q1, q2) in [(0.0, 0.0), (0.3, -1.1), (2.0, 0.7)] {
        let q = DVector::from_vec(vec![q1, q2]);
        let c2 = f64::cos(q2);
        let d11 = m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * c2) + i1 + i2 + 2.0;
        let d12 = m2 * (lc2 * lc2 + l1 * lc2 * c2) + i2;
        let d22 = m2 * lc2 * lc2 + i2;
        let dm = crba(model, &mut data, &q).clone();
        for (got, want) in [(dm[(0, 0)], d11), (dm[(0, 1)], d12), (dm[(1, 0)], d12), (dm[(1, 1)], d22)] {
            assert!((got - want).abs() < 1e-12, "D at {q1}, {q2}: {got} vs {want}");
        }
        let phi = gravity_vector(model, &mut data, &q).clone();
        let phi2 = m2 * lc2 * g * f64::cos(q1 + q2);
        let phi1 = (m1 * lc1 + m2 * l1) * g * f64::cos(q1) + phi2;
        assert!((phi[0] - phi1).abs() < 1e-12 && (phi[1] - phi2).abs() < 1e-12, "φ at {q1}, {q2}");
    }
}

#[test]
fn prismatic_rows_modified_convention_and_initial_state() {
    let d = parse(
        "name = \"rp\"\ndh_convention = \"modified\"\n\
         [[dh]]\njoint = \"turn\"\nkind = \"revolute\"\na = 0.0\nalpha = 0.0\nmass = 1.0\n\
         [[dh]]\njoint = \"slide\"\nkind = \"prismatic\"\na = 0.5\nalpha = 1.5707963267948966\ntheta = 0.25\noffset = 0.1\nqlim = [0.0, 0.8]\nmass = 2.0\ncom = [0.0, 0.0, -0.1]\n\
         [poses]\nout = [0.0, 0.7]\nin = [1.0, 0.1]\n\
         [initial]\nq = [0.2, 0.3]\nqd = [1.0, -1.0]\n",
    );
    let model = &d.robot.model;
    assert_eq!(model.nv(), 2);
    assert_eq!(model.joints()[1].kind, lagrange::JointKind::Prismatic);
    assert_eq!(model.gravity(), Vector3::new(0.0, 0.0, -9.81));
    assert_eq!(d.initial_q, DVector::from_vec(vec![0.2, 0.3]));
    assert_eq!(d.initial_qd, DVector::from_vec(vec![1.0, -1.0]));
    let poses: Vec<&str> = d.poses.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(poses, ["out", "in"], "file order, not alphabetical");
    // Both rows give a mass but no inertia: point masses, each warned at its row.
    let warnings: Vec<String> = d.robot.report.warnings.iter().map(|w| w.to_string()).collect();
    assert_eq!(
        warnings,
        [
            "/nowhere/r.robot.toml:8:8: `dh[0]`: no `inertia`: the link is imported as a point mass of 1 kg at its centre of mass, with no rotational inertia about it",
            "/nowhere/r.robot.toml:17:8: `dh[1]`: no `inertia`: the link is imported as a point mass of 2 kg at its centre of mass, with no rotational inertia about it",
        ]
    );
    assert!(d.robot.report.warnings.iter().all(|w| w.kind == WarningKind::NoInertial));
}

#[test]
fn a_massless_row_without_inertia_is_warned_massless() {
    let d = parse("name = \"r\"\n[[dh]]\njoint = \"j\"\nkind = \"revolute\"\na = 1\nalpha = 0\nmass = 0\n");
    let warnings: Vec<String> = d.robot.report.of_kind(WarningKind::NoInertial).map(|w| w.to_string()).collect();
    assert_eq!(
        warnings,
        ["/nowhere/r.robot.toml:7:8: `dh[0]`: no `inertia` and mass 0 kg: the link is imported massless"]
    );
}

#[test]
fn initial_pose_names_a_pose() {
    let d = parse(
        "name = \"r\"\n[[dh]]\njoint = \"j\"\nkind = \"revolute\"\na = 1\nalpha = 0\nmass = 1\n\
         [poses]\nup = [1.5]\n[initial]\npose = \"up\"\n",
    );
    assert_eq!(d.initial_q, DVector::from_vec(vec![1.5]));
}

#[test]
fn stribeck_and_joint_coulomb() {
    let d = parse(
        "name = \"r\"\n[[dh]]\njoint = \"j\"\nkind = \"revolute\"\na = 1\nalpha = 0\nmass = 1\n\
         [actuators.j]\njoint_coulomb = [1.0, -0.5]\nstribeck = { static = [1.5, -1.0], velocity = 0.1 }\n",
    );
    let a = d.robot.model.joints()[0].actuator;
    assert_eq!((a.joint_coulomb.positive, a.joint_coulomb.negative), (1.0, -0.5));
    let s = a.stribeck.unwrap();
    assert_eq!((s.static_levels.positive, s.static_levels.negative, s.velocity), (1.5, -1.0, 0.1));
    assert!((a.friction_torque(1e-9) - 1.5).abs() < 1e-9);
}

#[test]
fn a_urdf_source_with_transmissions_and_overriding_actuators() {
    let dir = std::env::temp_dir().join(format!("lagrange_robot_toml_{}", std::process::id()));
    std::fs::create_dir_all(dir.join("urdf")).unwrap();
    let urdf = "<robot name=\"two\">\n\
        \x20 <link name=\"base\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n\
        \x20 <link name=\"a\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n\
        \x20 <link name=\"b\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n\
        \x20 <link name=\"tool\"/>\n\
        \x20 <joint name=\"j1\" type=\"continuous\"><parent link=\"base\"/><child link=\"a\"/><axis xyz=\"0 0 1\"/><dynamics damping=\"0.5\"/></joint>\n\
        \x20 <joint name=\"j2\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/><origin xyz=\"1 0 0\"/><axis xyz=\"0 1 0\"/></joint>\n\
        \x20 <joint name=\"weld\" type=\"fixed\"><parent link=\"b\"/><child link=\"tool\"/></joint>\n\
        \x20 <transmission name=\"t1\"><joint name=\"j1\"/><actuator name=\"m1\"><mechanicalReduction>50</mechanicalReduction></actuator></transmission>\n\
        \x20 <transmission name=\"t2\"><joint name=\"j2\"/><actuator name=\"m2\"><mechanicalReduction>-20</mechanicalReduction></actuator></transmission>\n\
        </robot>\n";
    std::fs::write(dir.join("urdf/two.urdf"), urdf).unwrap();
    let toml = dir.join("two.robot.toml");
    std::fs::write(
        &toml,
        "name = \"two_geared\"\nsource = \"urdf/two.urdf\"\ngravity = [0, 0, -9.80665]\n\n\
         [actuators.j1]\nrotor_inertia = 1e-4\n\n[actuators.j2]\ngear_ratio = -30.0\nrotor_inertia = 2e-4\n",
    )
    .unwrap();
    let d = robot_toml::load(&toml, &UrdfOptions::default()).unwrap();
    let model = &d.robot.model;
    assert_eq!(d.name, "two_geared");
    assert_eq!(model.name(), "two_geared", "the model takes the robot.toml's name");
    assert_eq!(model.gravity(), Vector3::new(0.0, 0.0, -9.80665));
    // j1 keeps the transmission's 50 and gains a rotor; j2's ratio is replaced, with a warning.
    assert_eq!(model.joints()[0].actuator.gear_ratio, 50.0);
    assert!((model.joints()[0].actuator.armature() - 0.25).abs() < 1e-12);
    assert_eq!(model.joints()[1].actuator.gear_ratio, -30.0);
    assert_eq!(model.joints()[0].dynamics.damping, 0.5, "URDF <dynamics> stays in JointDynamics");
    assert_eq!(d.robot.transmissions.len(), 2);
    let warnings: Vec<String> = d.robot.report.of_kind(WarningKind::Overridden).map(|w| w.to_string()).collect();
    assert_eq!(
        warnings,
        [format!(
            "{}:9:14: `actuators.j2.gear_ratio`: gear_ratio -30 replaces the mechanicalReduction -20 of the source's transmission `t2`",
            toml.display()
        )]
    );
    // An actuator table for the welded joint is refused.
    std::fs::write(&toml, "name = \"x\"\nsource = \"urdf/two.urdf\"\n[actuators.weld]\ngear_ratio = 2\n").unwrap();
    let error = robot_toml::load(&toml, &UrdfOptions::default()).unwrap_err().to_string();
    assert_eq!(
        error,
        format!(
            "{}:3:12: [actuators.weld]: joint `weld` is fixed; expected one of the moving joints (j1, j2)",
            toml.display()
        )
    );
    // A missing source is the URDF reader's I/O error, naming the file it looked for.
    std::fs::write(&toml, "name = \"x\"\nsource = \"none.urdf\"\n").unwrap();
    let error = robot_toml::load(&toml, &UrdfOptions::default()).unwrap_err().to_string();
    assert!(error.contains(&dir.join("none.urdf").display().to_string()), "{error}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_motor_whose_constants_disagree_is_kept_with_a_warning() {
    let d = parse(
        "name = \"r\"\n[[dh]]\njoint = \"j\"\nkind = \"revolute\"\na = 1\nalpha = 0\nmass = 1\n\
         [actuators.j.dc_motor]\nresistance = 2.0\ntorque_constant = 0.1\nback_emf = 0.12\n",
    );
    assert!(d.robot.model.joints()[0].actuator.motor.is_some());
    // Besides the point-mass row's `NoInertial`.
    let warnings: Vec<String> = d.robot.report.of_kind(WarningKind::MotorConstants).map(|w| w.to_string()).collect();
    assert_eq!(
        warnings,
        ["/nowhere/r.robot.toml:11:12: `actuators.j.dc_motor`: torque_constant 0.1 N m/A ≠ back_emf 0.12 V s/rad: \
          such a motor creates or destroys energy (in SI units a real motor has k_t = k_e); both kept as given"]
    );
    assert_eq!(d.robot.report.warnings.len(), 2);
}

#[test]
fn impossible_inertias_are_reported_at_the_row() {
    let d = parse(
        "name = \"r\"\n[[dh]]\njoint = \"j\"\nkind = \"revolute\"\na = 1\nalpha = 0\nmass = 1\ninertia = { ixx = 0, iyy = 0, izz = 0.8 }\n",
    );
    let warnings: Vec<String> = d.robot.report.of_kind(WarningKind::InertiaDefect).map(|w| w.to_string()).collect();
    assert!(!warnings.is_empty());
    assert!(warnings[0].starts_with("/nowhere/r.robot.toml:8:11: `dh[0].inertia`: impossible inertia"), "{warnings:?}");
}

#[test]
fn a_motor_carried_by_a_link_adds_its_mass_there() {
    // 5.2.2: the motor of joint 2 rides on link 1, at joint 2 (1 m from joint 1) or
    // 0.2 m back towards joint 1 (motor_position in joint 2's frame).
    let rows = r#"
name = "rr"
gravity = [0.0, -9.81, 0.0]
[[dh]]
joint = "j1"
kind = "revolute"
a = 1.0
alpha = 0.0
mass = 2.0
com = [-0.5, 0.0, 0.0]
[[dh]]
joint = "j2"
kind = "revolute"
a = 1.0
alpha = 0.0
mass = 1.0
com = [-0.5, 0.0, 0.0]
"#;
    let plain = parse(rows);
    let carried = parse(&format!("{rows}\n[actuators.j2]\nmotor_mass = 0.5\n"));
    let offset = parse(&format!("{rows}\n[actuators.j2]\nmotor_mass = 0.5\nmotor_position = [-0.2, 0.0, 0.0]\n"));
    let d = |m: &lagrange::Model, q2: f64| crba(m, &mut Data::new(m), &DVector::from_vec(vec![0.3, q2])).clone();
    for q2 in [0.0, 1.1, -2.0] {
        let extra = d(&carried.robot.model, q2) - d(&plain.robot.model, q2);
        assert!((extra[(0, 0)] - 0.5).abs() < 1e-12, "m a₁² on D₁₁: {extra}");
        assert!(extra[(0, 1)].abs() < 1e-12 && extra[(1, 1)].abs() < 1e-12, "{extra}");
        let extra = d(&offset.robot.model, q2) - d(&plain.robot.model, q2);
        assert!((extra[(0, 0)] - 0.5 * 0.8 * 0.8).abs() < 1e-12, "{extra}");
    }
    let bad = robot_toml::parse_str(
        &format!("{rows}\n[actuators.j2]\nmotor_mass = -1.0\n"),
        Path::new("r.robot.toml"),
        &UrdfOptions::default(),
    )
    .unwrap_err();
    assert!(bad.to_string().contains("motor_mass"), "{bad}");
}

#[test]
fn the_collision_table_gives_disabled_pairs_and_surfaces_with_documented_defaults() {
    let base = "name = \"r\"\n[[dh]]\njoint = \"j1\"\nkind = \"revolute\"\na = 1.0\nalpha = 0.0\nmass = 1.0\n\
                [[dh]]\njoint = \"j2\"\nkind = \"revolute\"\na = 1.0\nalpha = 0.0\nmass = 1.0\n";
    let plain = parse(base);
    assert!(plain.collision.disabled.is_empty());
    assert_eq!(plain.collision.surface("link2"), lagrange_cad::Surface { friction: 0.8, restitution: 0.0 });
    let d = parse(&format!(
        "{base}[collision]\ndisable = [[\"link0\", \"link2\"]]\nrestitution = 0.2\n[collision.link.link2]\nfriction = 0.3\n"
    ));
    let pair = &d.collision.disabled[0];
    assert_eq!(
        (pair.link1.as_str(), pair.link2.as_str(), &pair.source),
        ("link0", "link2", &lagrange_cad::PairSource::RobotToml)
    );
    assert_eq!(d.collision.surface("link1"), lagrange_cad::Surface { friction: 0.8, restitution: 0.2 });
    assert_eq!(d.collision.surface("link2"), lagrange_cad::Surface { friction: 0.3, restitution: 0.2 });
}

#[test]
fn floating_base_true_lets_the_root_float_with_the_poses_and_initial_state_extended() {
    let d = parse(
        "name = \"r\"\nfloating_base = true\n[[dh]]\njoint = \"j\"\nkind = \"revolute\"\na = 1\nalpha = 0\nmass = 1\n\
         [poses]\nup = [1.5]\n[initial]\npose = \"up\"\nqd = [0.25]\n",
    );
    let model = d.model();
    assert!(model.has_floating_base());
    assert_eq!((model.nq(), model.nv()), (8, 7));
    assert_eq!(d.initial_q.as_slice(), [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.5]);
    assert_eq!(d.initial_qd.as_slice(), [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.25]);
    assert_eq!(d.pose("up").unwrap().as_slice(), [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.5]);
    let fixed = parse("name = \"r\"\n[[dh]]\njoint = \"j\"\nkind = \"revolute\"\na = 1\nalpha = 0\nmass = 1\n");
    assert!(!fixed.model().has_floating_base());
}

#[test]
fn a_loop_closes_a_dh_chain_and_round_trips_with_gravity() {
    use lagrange::{Data, LoopKind, constraint_rank, constraint_residual};
    // A planar three-link chain whose tip is pinned back to the world at (1, 1): a
    // four-bar (links 1 m, 1 m, 1 m; ground 1 m) at q = (90°, −90°, −90°).
    let text = "name = \"fourbar\"\ngravity = [0.0, -9.81, 0.0]\n\
        [[dh]]\njoint = \"j1\"\nkind = \"revolute\"\na = 1.0\nalpha = 0.0\nmass = 1.0\ncom = [-0.5, 0.0, 0.0]\n\
        [[dh]]\njoint = \"j2\"\nkind = \"revolute\"\na = 1.0\nalpha = 0.0\nmass = 1.0\ncom = [-0.5, 0.0, 0.0]\n\
        [[dh]]\njoint = \"j3\"\nkind = \"revolute\"\na = 1.0\nalpha = 0.0\nmass = 1.0\ncom = [-0.5, 0.0, 0.0]\n\
        [initial]\nq = [1.5707963267948966, -1.5707963267948966, -1.5707963267948966]\n\
        [[loop]]\nname = \"pin\"\nlink_a = \"link0\"\nlink_b = \"link3\"\nkind = \"revolute\"\nxyz_a = [1.0, 0.0, 0.0]\n";
    let d = robot_toml::parse_str(text, std::path::Path::new("/nowhere/f.robot.toml"), &UrdfOptions::default())
        .unwrap_or_else(|e| panic!("{e}"));
    let model = d.model();
    let [closure] = model.loops() else { panic!("one loop") };
    assert_eq!((closure.name(), closure.kind()), ("pin", LoopKind::Revolute));
    let mut data = Data::new(model);
    let residual = constraint_residual(model, &mut data, &d.initial_q).amax();
    assert!(residual <= 1e-15, "{residual:e}");
    assert_eq!(constraint_rank(model, &mut data, &d.initial_q), Some(2));
    assert_eq!(d.robot.gravity_source, lagrange_cad::GravitySource::File);
    // Written and read back: the same closure and gravity.
    let written = lagrange_cad::write::to_robot_toml(model, "unused.urdf");
    assert!(written.contains("[[loop]]") && written.contains("gravity = [0.0, -9.81, 0.0]"), "{written}");
}

#[test]
fn the_wrist_and_our_fourbar_round_trip_through_robot_toml() {
    use lagrange_cad::write::{UrdfWriteOptions, to_robot_toml, to_urdf};
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let files = [
        root.join("assets/fourbar/fourbar.xml"),
        lagrange_test_support::kept("sm2g_v2_icub_wrist_creo/IC_021_G_207_MECH.xml"),
    ];
    for file in files {
        let first = lagrange_cad::load(&file, &UrdfOptions::default()).unwrap_or_else(|e| panic!("{e}"));
        let dir = std::env::temp_dir().join(format!("lagrange_loops_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let urdf = to_urdf(&first.robot, &UrdfWriteOptions { output_dir: Some(dir.clone()) });
        std::fs::write(dir.join("m.urdf"), urdf).unwrap();
        let toml = to_robot_toml(first.model(), "m.urdf");
        let path = dir.join("m.robot.toml");
        std::fs::write(&path, &toml).unwrap();
        let second = lagrange_cad::load(&path, &UrdfOptions::default()).unwrap_or_else(|e| panic!("{e}\n{toml}"));
        let (a, b) = (first.model(), second.model());
        assert_eq!(a.gravity(), b.gravity(), "{}", file.display());
        assert_eq!(a.loops().len(), b.loops().len());
        for (la, lb) in a.loops().iter().zip(b.loops()) {
            let (sa, sb) = (&la.spec, &lb.spec);
            assert_eq!((&sa.name, &sa.link_a, &sa.link_b, sa.kind), (&sb.name, &sb.link_a, &sb.link_b, sb.kind));
            assert!((sa.axis - sb.axis).amax() <= 1e-15);
            for (xa, xb) in [(sa.x_link_a_frame, sb.x_link_a_frame), (sa.x_link_b_frame, sb.x_link_b_frame)] {
                assert!((xa.translation - xb.translation).amax() <= 1e-15, "{}", sa.name);
                assert!((xa.rotation - xb.rotation).amax() <= 1e-14, "{}", sa.name);
            }
        }
        // The closure still closes at the export pose, read back.
        let mut data = lagrange::Data::new(b);
        let q = lagrange::configuration::neutral(b);
        assert!(lagrange::constraint_residual(b, &mut data, &q).amax() <= 1e-12);
        let _ = std::fs::remove_dir_all(&dir);
    }
}

#[test]
fn check_reports_a_loop_that_cannot_close_as_an_error() {
    use lagrange_cad::check::{CheckOptions, FindingKind, Severity, check};
    // Two 1 m links cannot reach a pin 5 m away.
    let text = "name = \"r\"\n\
        [[dh]]\njoint = \"j1\"\nkind = \"revolute\"\na = 1.0\nalpha = 0.0\nmass = 1.0\ncom = [-0.5, 0.0, 0.0]\n\
        [[dh]]\njoint = \"j2\"\nkind = \"revolute\"\na = 1.0\nalpha = 0.0\nmass = 1.0\ncom = [-0.5, 0.0, 0.0]\n\
        [[loop]]\nname = \"far\"\nlink_a = \"link0\"\nlink_b = \"link2\"\nkind = \"spherical\"\nxyz_a = [5.0, 0.0, 0.0]\n";
    let d = robot_toml::parse_str(text, Path::new("/nowhere/r.robot.toml"), &UrdfOptions::default())
        .unwrap_or_else(|e| panic!("{e}"));
    let report = check(&d.robot, &CheckOptions::default());
    let f = report.findings.iter().find(|f| f.kind == FindingKind::LoopCannotClose).expect("a finding");
    assert_eq!(f.severity, Severity::Error);
    assert!(f.message.contains("loop closure `far` cannot close"), "{}", f.message);
    assert!(!report.can_simulate());
    // Reachable but open at q = 0 (a pin at (1.5, 0.5) m, the tip at (2, 0)): a note,
    // the state is projected.
    let reachable = text.replace("xyz_a = [5.0, 0.0", "xyz_a = [1.5, 0.5");
    let d = robot_toml::parse_str(&reachable, Path::new("/nowhere/r.robot.toml"), &UrdfOptions::default()).unwrap();
    let report = check(&d.robot, &CheckOptions::default());
    let f = report.findings.iter().find(|f| f.kind == FindingKind::LoopOpenAtExport).expect("a note");
    assert!(
        f.message.contains("open by 5.000e-1 m or rad at the export pose; the initial state is projected"),
        "{}",
        f.message
    );
}
