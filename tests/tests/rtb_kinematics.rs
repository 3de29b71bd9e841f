//! Inverse kinematics and trajectories against the Robotics Toolbox for Python 1.5.0
//! (`tests/data/reference/rtb_puma560_kinematics.json`, `tools/generate_rtb_kinematics.py`):
//! the Puma 560's closed form equals `ikine_a` in all eight configurations to 1e-9 rad
//! (modulo 2π); `jtraj`, `trapezoidal`, `quintic` and `ctraj` equal the Toolbox's to
//! 1e-12 (relative to each quantity's magnitude, at least 1); every `ctraj` pose lies on
//! the straight segment to 1e-12 m with its orientation on the SO(3) geodesic.

use std::f64::consts::PI;

use lagrange::Transform;
use lagrange::kinematics::*;
use nalgebra::{DVector, Matrix3, Vector3};
use serde::Deserialize;

const TOL_IKINE: f64 = 1e-9;
const TOL_TRAJ: f64 = 1e-12;

#[derive(Deserialize)]
struct Reference {
    configurations: Vec<String>,
    ikine_a: Vec<IkinePose>,
    jtraj: Vec<Jtraj>,
    ctraj: Vec<Ctraj>,
    trapezoidal: Scalar,
    quintic: Scalar,
}

#[derive(Deserialize)]
struct IkinePose {
    from_q: String,
    pose: Vec<Vec<f64>>,
    solutions: std::collections::BTreeMap<String, Vec<f64>>,
}

#[derive(Deserialize)]
struct Jtraj {
    call: String,
    q0: Vec<f64>,
    q1: Vec<f64>,
    qd0: Vec<f64>,
    qd1: Vec<f64>,
    q: Vec<Vec<f64>>,
    qd: Vec<Vec<f64>>,
    qdd: Vec<Vec<f64>>,
}

#[derive(Deserialize)]
struct Ctraj {
    name: String,
    #[serde(rename = "T0")]
    t0: Vec<Vec<f64>>,
    #[serde(rename = "T1")]
    t1: Vec<Vec<f64>>,
    poses: Vec<Vec<Vec<f64>>>,
}

#[derive(Deserialize)]
struct Scalar {
    s: Vec<f64>,
    sd: Vec<f64>,
    sdd: Vec<f64>,
}

fn reference() -> Reference {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/reference/rtb_puma560_kinematics.json");
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// A 4 × 4 homogeneous matrix (row-major lists) as a transform.
fn transform(m: &[Vec<f64>]) -> Transform {
    Transform::new(Matrix3::from_fn(|r, c| m[r][c]), Vector3::new(m[0][3], m[1][3], m[2][3]))
}

fn assert_close(what: &str, got: f64, want: f64, tol: f64) {
    assert!((got - want).abs() <= tol * want.abs().max(1.0), "{what}: {got} vs {want}");
}

#[test]
fn closed_form_equals_ikine_a_in_all_eight_configurations() {
    let reference = reference();
    let geometry = PumaGeometry::puma560();
    let names: Vec<String> = PumaConfiguration::all().iter().map(PumaConfiguration::name).collect();
    assert_eq!(names, reference.configurations);
    for pose in &reference.ikine_a {
        let solutions = puma_ikine_all(&geometry, &transform(&pose.pose)).unwrap();
        for (configuration, q) in solutions {
            let want = &pose.solutions[&configuration.name()];
            for (j, (got, want)) in q.iter().zip(want).enumerate() {
                let gap = ((got - want + PI).rem_euclid(2.0 * PI) - PI).abs();
                assert!(gap < TOL_IKINE, "{} {} q{}: {got} vs {want}", pose.from_q, configuration.name(), j + 1);
            }
        }
    }
}

#[test]
fn jtraj_equals_the_toolbox() {
    for case in reference().jtraj {
        let v = |x: &[f64]| DVector::from_row_slice(x);
        // The integer form runs over normalised time [0, 1]; the other over 0…2 s.
        let duration = if case.call.contains("linspace(0, 2") { 2.0 } else { 1.0 };
        let time = linspace(duration, case.q.len());
        let path = jtraj(&v(&case.q0), &v(&case.q1), &v(&case.qd0), &v(&case.qd1), &time);
        for k in 0..time.len() {
            for j in 0..case.q0.len() {
                assert_close(&format!("{} q[{k}][{j}]", case.call), path.q[k][j], case.q[k][j], TOL_TRAJ);
                assert_close(&format!("{} qd[{k}][{j}]", case.call), path.qd[k][j], case.qd[k][j], TOL_TRAJ);
                assert_close(&format!("{} qdd[{k}][{j}]", case.call), path.qdd[k][j], case.qdd[k][j], TOL_TRAJ);
            }
        }
    }
}

#[test]
fn time_scalings_equal_the_toolbox() {
    let reference = reference();
    // `trapezoidal(0, 1, 50)` and `quintic(0, 1, 50)` run over steps 0 … 49.
    let n = reference.trapezoidal.s.len();
    let steps = (n - 1) as f64;
    let trapezoidal = Trapezoidal::new(0.0, 1.0, steps);
    let quintic = Quintic::new(0.0, 1.0, 0.0, 0.0, steps);
    for (name, profile, want) in [
        ("trapezoidal", &|t| trapezoidal.at(t) as ScalarSample, &reference.trapezoidal),
        ("quintic", &|t| quintic.at(t), &reference.quintic),
    ] as [(&str, &dyn Fn(f64) -> ScalarSample, &Scalar); 2]
    {
        for (k, t) in linspace(steps, n).into_iter().enumerate() {
            let got = profile(t);
            assert_close(&format!("{name} s[{k}]"), got.s, want.s[k], TOL_TRAJ);
            assert_close(&format!("{name} sd[{k}]"), got.sd, want.sd[k], TOL_TRAJ);
            assert_close(&format!("{name} sdd[{k}]"), got.sdd, want.sdd[k], TOL_TRAJ);
        }
    }
}

#[test]
fn ctraj_equals_the_toolbox_on_a_straight_line_and_the_geodesic() {
    for case in reference().ctraj {
        let (x0, x1) = (transform(&case.t0), transform(&case.t1));
        let poses = ctraj(&x0, &x1, case.poses.len());
        let (segment, omega) =
            (x1.translation - x0.translation, rotation_log(&(x0.rotation.transpose() * x1.rotation)));
        for (k, (got, want)) in poses.iter().zip(&case.poses).enumerate() {
            let want = transform(want);
            assert!((got.translation - want.translation).amax() < TOL_TRAJ, "{} pose {k} position", case.name);
            assert!((got.rotation - want.rotation).amax() < TOL_TRAJ, "{} pose {k} rotation", case.name);
            // On the segment: the fraction along it, then no distance off it.
            let s = (got.translation - x0.translation).dot(&segment) / segment.norm_squared();
            let off = (got.translation - (x0.translation + segment * s)).norm();
            assert!(
                off < TOL_TRAJ && (-TOL_TRAJ..=1.0 + TOL_TRAJ).contains(&s),
                "{} pose {k}: {off:e} m off",
                case.name
            );
            // On the geodesic, at the same fraction: R = R₀ exp(s ω₀).
            let along = rotation_log(&(x0.rotation.transpose() * got.rotation));
            assert!((along - omega * s).norm() < TOL_TRAJ, "{} pose {k} off the geodesic", case.name);
        }
    }
}
