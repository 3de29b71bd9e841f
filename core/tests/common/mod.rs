//! Seeded random robots and states for the identity tests.
#![allow(dead_code)]

use lagrange::{Actuator, JointKind, JointSpec, JointType, Model, ModelBuilder, SpatialInertia, Transform, inertia};
use nalgebra::{DVector, Matrix3, Unit, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A deterministic generator for seed `seed`.
pub fn rng(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed)
}

fn vec3(rng: &mut ChaCha8Rng, scale: f64) -> Vector3<f64> {
    Vector3::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0)) * scale
}

fn rotation(rng: &mut ChaCha8Rng) -> Matrix3<f64> {
    let axis = Unit::new_normalize(vec3(rng, 1.0) + Vector3::new(1e-3, 0.0, 0.0));
    lagrange::spatial::axis_angle_matrix(&axis, rng.random_range(-3.1..3.1))
}

/// A physically consistent random body: mass in [0.5, 2] kg, a centre of mass
/// within 0.3 m, principal moments satisfying the triangle inequality, rotated.
pub fn random_inertia(rng: &mut ChaCha8Rng) -> SpatialInertia {
    let mass = rng.random_range(0.5..2.0);
    let (a, b, c) = (rng.random_range(0.05..0.4), rng.random_range(0.05..0.4), rng.random_range(0.05..0.4));
    let principal = inertia::solid_box(mass, a, b, c);
    let r = rotation(rng);
    SpatialInertia::from_mass_com_inertia(mass, vec3(rng, 0.3), inertia::rotate(&principal, &r))
}

/// A random tree of `n_moving` moving joints (revolute about random axes,
/// continuous, prismatic), with fixed joints mixed in, random parents (a tree, not
/// only a chain), random placements and inertias, and geared rotors on about half
/// the joints.
pub fn random_tree(seed: u64, n_moving: usize) -> Model {
    tree(seed, n_moving, false)
}

/// A random tree as [`random_tree`] whose root link floats (a free-flyer), with about
/// one joint in five spherical (unactuated).
pub fn random_floating_tree(seed: u64, n_moving: usize) -> Model {
    tree(seed, n_moving, true)
}

fn tree(seed: u64, n_moving: usize, floating: bool) -> Model {
    let mut rng = rng(seed);
    let mut b = ModelBuilder::new(format!("random_{seed}_{n_moving}"));
    b.floating_base(floating);
    b.gravity(Vector3::new(0.3, -0.5, -9.81));
    b.add_link("link0", random_inertia(&mut rng));
    let mut links = 1;
    let mut moving = 0;
    while moving < n_moving {
        let parent = rng.random_range(0..links);
        let fixed = rng.random_bool(0.2);
        let kind = match rng.random_range(0..4) {
            _ if floating && rng.random_bool(0.2) => JointKind::Spherical,
            0 | 1 => JointKind::Revolute,
            2 => JointKind::Continuous,
            _ => JointKind::Prismatic,
        };
        let axis = match rng.random_range(0..3) {
            0 => Vector3::z(),
            1 => Vector3::new(0.0, -1.0, 0.0),
            _ => vec3(&mut rng, 1.0) + Vector3::new(0.0, 0.0, 0.1),
        };
        let placement = Transform::new(rotation(&mut rng), vec3(&mut rng, 0.5));
        let name = format!("link{links}");
        b.add_link(&name, random_inertia(&mut rng));
        let joint_type = if fixed { JointType::Fixed } else { JointType::Moving(kind) };
        let mut spec =
            JointSpec::new(format!("joint{links}"), joint_type, format!("link{parent}"), name, placement, axis);
        if rng.random_bool(0.5) && kind.is_scalar() {
            // A geared rotor: armature r² I_m on D's diagonal.
            spec.actuator = Actuator {
                gear_ratio: rng.random_range(-80.0..80.0),
                rotor_inertia: rng.random_range(1e-5..3e-4),
                ..Actuator::default()
            };
        }
        b.add_joint(spec);
        links += 1;
        if !fixed {
            moving += 1;
        }
    }
    b.build().expect("random trees are valid")
}

/// A random configuration: one-degree-of-freedom joints in [−scale, scale], a
/// free-flyer's origin in [−scale, scale]³, rotations uniform (normalised Gaussian
/// quaternions).
pub fn random_configuration(rng: &mut ChaCha8Rng, model: &Model, scale: f64) -> DVector<f64> {
    let mut q = DVector::from_fn(model.nq(), |_, _| rng.random_range(-scale..scale));
    for (k, joint) in model.joints().iter().enumerate() {
        let iq = model.idx_q(k);
        let start = match joint.kind {
            JointKind::Spherical => iq,
            JointKind::FreeFlyer => iq + 3,
            _ => continue,
        };
        let quaternion: Vec<f64> = (0..4).map(|_| gaussian(rng)).collect();
        let norm = quaternion.iter().map(|x| x * x).sum::<f64>().sqrt();
        for (i, x) in quaternion.iter().enumerate() {
            q[start + i] = x / norm;
        }
    }
    q
}

/// A standard normal sample (Box–Muller).
fn gaussian(rng: &mut ChaCha8Rng) -> f64 {
    let (u, v): (f64, f64) = (rng.random_range(1e-12..1.0), rng.random_range(0.0..1.0));
    (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
}

/// A random joint vector with entries in [−scale, scale].
pub fn random_vector(rng: &mut ChaCha8Rng, n: usize, scale: f64) -> DVector<f64> {
    DVector::from_fn(n, |_, _| rng.random_range(-scale..scale))
}

/// The sizes the identity tests sweep: 1–30 joints.
pub const SIZES: [usize; 8] = [1, 2, 3, 5, 7, 12, 20, 30];

/// Largest absolute entry, at least 1 (for relative tolerances).
pub fn scale_of(v: &[f64]) -> f64 {
    v.iter().fold(1.0_f64, |m, x| m.max(x.abs()))
}

/// Asserts `a ≈ b` entrywise within `tol · max(1, |b|∞)`.
pub fn assert_close(a: &[f64], b: &[f64], tol: f64, what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: lengths differ");
    let scale = scale_of(b);
    let err = a.iter().zip(b).fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()));
    assert!(err <= tol * scale, "{what}: max error {err:.3e} > {tol:.1e} × {scale:.3e}\n  got  {a:?}\n  want {b:?}");
}

/// `q ⊕ v` ([`lagrange::configuration::integrate`]): `q + v` for a scalar model.
pub fn plus(model: &Model, q: &DVector<f64>, v: &DVector<f64>) -> DVector<f64> {
    let mut out = DVector::zeros(model.nq());
    lagrange::configuration::integrate(model, q.as_slice(), v.as_slice(), out.as_mut_slice());
    out
}

/// Sizes of the random floating trees (moving joints besides the free-flyer).
pub const FLOATING_SIZES: [usize; 6] = [0, 1, 3, 6, 12, 24];

/// Runs `check` on three random states (q, q̇, q̈) of each seeded random floating tree.
pub fn for_each_floating_case(mut check: impl FnMut(&Model, &DVector<f64>, &DVector<f64>, &DVector<f64>)) {
    for (s, &n) in FLOATING_SIZES.iter().enumerate() {
        let model = random_floating_tree(100 + s as u64, n);
        let mut r = rng(s as u64 ^ 0xf10a7);
        for _ in 0..3 {
            let q = random_configuration(&mut r, &model, 2.0);
            let qd = random_vector(&mut r, model.nv(), 2.0);
            let qdd = random_vector(&mut r, model.nv(), 2.0);
            check(&model, &q, &qd, &qdd);
        }
    }
}
