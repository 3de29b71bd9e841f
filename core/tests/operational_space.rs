//! The Cartesian-space dynamics of chapter 5.3 (`operational_space`) and the Jacobian
//! derivative it needs (`frame_jacobian_time_variation`): J̇ against J̇ q̇ and against
//! finite differences of J, the RR arm of examples 5.4–5.5 in closed form (C_X as
//! erratum 4 corrects it), and Λ Ẍ + μ + p = F for τ = Jᵀ F with q̈ from `aba`.

mod common;

use common::*;
use lagrange::*;
use nalgebra::{DMatrix, DVector, Matrix2, Unit, Vector2, Vector3};
use rand::Rng;

/// A random serial chain of `n` joints (one in four prismatic, the rest revolute about
/// random axes) with random placements and inertias, and a point mass `tip` welded
/// off the last joint's axis.
fn random_chain(seed: u64, n: usize) -> Model {
    let mut r = rng(seed);
    let mut vector = |scale: f64| Vector3::from_fn(|_, _| r.random_range(-scale..scale));
    let mut b = ModelBuilder::new("chain");
    b.gravity(Vector3::new(0.3, -0.5, -9.81)).add_link("link0", SpatialInertia::zero());
    for k in 1..=n {
        let kind = if k % 4 == 0 { JointKind::Prismatic } else { JointKind::Revolute };
        let turn = Unit::new_normalize(vector(1.0) + Vector3::new(0.0, 0.0, 1e-3));
        let placement = Transform::new(lagrange::spatial::axis_angle_matrix(&turn, 1.0), vector(0.4));
        let axis = vector(1.0) + Vector3::new(0.0, 0.0, 0.1);
        let spec = JointSpec::new(
            format!("joint{k}"),
            JointType::Moving(kind),
            format!("link{}", k - 1),
            format!("link{k}"),
            placement,
            axis,
        );
        b.add_link(format!("link{k}"), random_inertia(&mut rng(seed * 100 + k as u64))).add_joint(spec);
    }
    let at = Transform::from_translation(vector(0.4));
    let inertia = SpatialInertia::from_mass_com_inertia(0.5, Vector3::zeros(), nalgebra::Matrix3::zeros());
    b.add_link("tip", inertia).add_joint(JointSpec::new(
        "weld",
        JointType::Fixed,
        format!("link{n}"),
        "tip",
        at,
        Vector3::z(),
    ));
    b.build().expect("random chains are valid")
}

/// max |a − b| / max(1, |b|∞) over two equally shaped matrices.
fn rel_error(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    assert_eq!(a.shape(), b.shape());
    (a - b).amax() / b.amax().max(1.0)
}

fn jacobian(model: &Model, data: &mut Data, q: &DVector<f64>, frame: usize) -> DMatrix<f64> {
    frame_jacobian(model, data, q, frame, Expressed::World);
    DMatrix::from_column_slice(6, model.nv(), data.jacobian.as_slice())
}

#[test]
fn jacobian_time_variation_is_the_drift_and_the_derivative_of_j() {
    let (mut worst_drift, mut worst_fd) = (0.0_f64, 0.0_f64);
    let mut check = |model: &Model, q: &DVector<f64>, qd: &DVector<f64>| {
        let mut data = Data::new(model);
        let frame = model.frames().len() - 1;
        let j_dot = DMatrix::from_column_slice(
            6,
            model.nv(),
            frame_jacobian_time_variation(model, &mut data, q, qd, frame).as_slice(),
        );
        let drift = frame_jacobian_derivative_times_velocity(model, &mut data, q, qd, frame, Expressed::World);
        let want = DMatrix::from_iterator(6, 1, drift.linear.iter().chain(drift.angular.iter()).copied());
        worst_drift = worst_drift.max(rel_error(&to_dmatrix(&(&j_dot * qd)), &want));
        // Central differences of J along q(t) = q ⊕ t q̇, Richardson-extrapolated (error O(h⁴)).
        let mut central = |h: f64| {
            let forward = jacobian(model, &mut data, &plus(model, q, &(qd * h)), frame);
            let backward = jacobian(model, &mut data, &plus(model, q, &(qd * -h)), frame);
            (forward - backward) / (2.0 * h)
        };
        let h = 1e-3;
        let fd = (central(h / 2.0) * 4.0 - central(h)) / 3.0;
        worst_fd = worst_fd.max(rel_error(&j_dot, &fd));
    };
    for (s, &n) in SIZES.iter().enumerate() {
        let model = random_tree(40 + s as u64, n);
        let mut r = rng(s as u64);
        let (q, qd) = (random_vector(&mut r, n, 2.0), random_vector(&mut r, n, 2.0));
        check(&model, &q, &qd);
    }
    for_each_floating_case(|model, q, qd, _| check(model, q, qd));
    println!("J̇ q̇ against the drift: {worst_drift:.2e}; J̇ against finite differences of J: {worst_fd:.2e}");
    assert!(worst_drift < 1e-12, "J̇ q̇ differs from the drift by {worst_drift:.2e}");
    assert!(worst_fd < 1e-9, "J̇ differs from the finite differences by {worst_fd:.2e}");
}

/// The RR arm with its payload (examples 5.4, 5.5), the planar x, y task of the tip,
/// by the chapter's Jacobian route (5.17)–(5.21): D = Σ m Jᵥᵀ Jᵥ + Σ I J_ωᵀ J_ω and
/// φ = ∂P/∂q from the Jacobians of the centres of mass, gravity along −y.
mod rr_closed_form {
    use super::*;
    use lagrange::robots::rr_payload::*;

    /// The x, y Jacobian of the point a·(c₁, s₁) + b·(c₁₂, s₁₂): a point of link 1 at a
    /// from joint 1 (b = 0), or of link 2 at b from joint 2 (a = l₁).
    pub fn point(a: f64, b: f64, q1: f64, q2: f64) -> Matrix2<f64> {
        let (s1, c1, s12, c12) = (q1.sin(), q1.cos(), (q1 + q2).sin(), (q1 + q2).cos());
        Matrix2::new(-a * s1 - b * s12, -b * s12, a * c1 + b * c12, b * c12)
    }

    /// Its time derivative.
    pub fn point_dot(a: f64, b: f64, q1: f64, q2: f64, qd: &Vector2<f64>) -> Matrix2<f64> {
        let (s1, c1, s12, c12) = (q1.sin(), q1.cos(), (q1 + q2).sin(), (q1 + q2).cos());
        let w12 = qd[0] + qd[1];
        Matrix2::new(-a * c1 * qd[0] - b * c12 * w12, -b * c12 * w12, -a * s1 * qd[0] - b * s12 * w12, -b * s12 * w12)
    }

    /// (mass, a, b) of the link 1 and link 2 centres of mass and the payload.
    const MASSES: [(f64, f64, f64); 3] = [(M1, LC1, 0.0), (M2, L1, LC2), (PAYLOAD, L1, L2)];

    /// D(q) (5.17): the rods' inertias turn with ω₁ = q̇₁ and ω₂ = q̇₁ + q̇₂.
    pub fn d(q1: f64, q2: f64) -> Matrix2<f64> {
        let rotation = Matrix2::new(I1 + I2, I2, I2, I2);
        MASSES.iter().fold(rotation, |d, &(m, a, b)| {
            let jv = point(a, b, q1, q2);
            d + jv.transpose() * jv * m
        })
    }

    /// φ = ∂P/∂q with P = Σ m g y_c (5.21).
    pub fn phi(q1: f64, q2: f64) -> Vector2<f64> {
        MASSES.iter().map(|&(m, a, b)| point(a, b, q1, q2).row(1).transpose() * m * G).sum()
    }

    /// (5.33): C = [[h q̇₂, h (q̇₁ + q̇₂)], [−h q̇₁, 0]], h = −(m₂ l₁ l_c2 + m l₁ l₂) sin q₂.
    pub fn c(q2: f64, qd: &Vector2<f64>) -> Matrix2<f64> {
        let h = -(M2 * L1 * LC2 + PAYLOAD * L1 * L2) * q2.sin();
        Matrix2::new(h * qd[1], h * (qd[0] + qd[1]), -h * qd[0], 0.0)
    }

    /// J⁻¹ of the tip, [[l₂c₁₂, l₂s₁₂], [−l₁c₁ − l₂c₁₂, −l₁s₁ − l₂s₁₂]] / (l₁ l₂ sin q₂).
    pub fn j_inv(q1: f64, q2: f64) -> Matrix2<f64> {
        let (s1, c1, s12, c12) = (q1.sin(), q1.cos(), (q1 + q2).sin(), (q1 + q2).cos());
        Matrix2::new(L2 * c12, L2 * s12, -L1 * c1 - L2 * c12, -L1 * s1 - L2 * s12) / (L1 * L2 * q2.sin())
    }
}

fn to_dmatrix<R: nalgebra::Dim, C: nalgebra::Dim, S: nalgebra::RawStorage<f64, R, C>>(
    m: &nalgebra::Matrix<f64, R, C, S>,
) -> DMatrix<f64> {
    DMatrix::from_fn(m.nrows(), m.ncols(), |r, c| m[(r, c)])
}

#[test]
fn rr_arm_cartesian_dynamics_in_closed_form() {
    use lagrange::robots::rr_payload::{L1, L2};
    use rr_closed_form::*;
    let model = lagrange::robots::builtin("rr_payload").unwrap().model;
    let mut data = Data::new(&model);
    let task = Task::new(model.frame_id("payload").unwrap(), &[0, 1]).unwrap();
    let mut worst = 0.0_f64;
    for [q1, q2, qd1, qd2] in [[0.3, -1.1, 0.7, -0.4], [-2.0, 2.5, -1.5, 2.0], [1.4, 0.6, 3.0, 1.0]] {
        let (q, qd) = (DVector::from_vec(vec![q1, q2]), Vector2::new(qd1, qd2));
        let os = operational_space(&model, &mut data, &q, &DVector::from_column_slice(qd.as_slice()), &task).unwrap();
        let (jac, jd, ji) = (point(L1, L2, q1, q2), point_dot(L1, L2, q1, q2, &qd), j_inv(q1, q2));
        assert!((jac * ji - Matrix2::identity()).amax() < 1e-14, "J⁻¹ by hand");
        let d_x = ji.transpose() * d(q1, q2) * ji;
        // Erratum 4: C_X = J⁻ᵀ C J⁻¹ − D_X J̇ J⁻¹.
        let c_x = ji.transpose() * c(q2, &qd) * ji - d_x * jd * ji;
        let phi_x = ji.transpose() * phi(q1, q2);
        for (what, got, want) in [
            ("J", to_dmatrix(&os.jacobian()), to_dmatrix(&jac)),
            ("J̇", to_dmatrix(&os.jacobian_dot()), to_dmatrix(&jd)),
            ("D_X", to_dmatrix(&os.d_x().unwrap()), to_dmatrix(&d_x)),
            ("C_X", to_dmatrix(&os.c_x().unwrap()), to_dmatrix(&c_x)),
            ("φ_X", to_dmatrix(&os.phi_x().unwrap()), to_dmatrix(&phi_x)),
            ("Λ = D_X", to_dmatrix(&os.lambda()), to_dmatrix(&d_x)),
            ("p = φ_X", to_dmatrix(&os.p()), to_dmatrix(&phi_x)),
            ("μ = C_X Ẋ", to_dmatrix(&os.mu()), to_dmatrix(&(c_x * jac * qd))),
        ] {
            let error = rel_error(&got, &want);
            assert!(error < 1e-12, "{what} at q = ({q1}, {q2}): error {error:.2e}\n got {got}\nwant {want}");
            worst = worst.max(error);
        }
        // The C_X printed in (5.46), J⁻ᵀ C J⁻¹ − J⁻¹ J̇ J⁻¹, does not balance the forces.
        let printed = ji.transpose() * c(q2, &qd) * ji - ji * jd * ji;
        let x_dot = jac * qd;
        let off = ((printed - c_x) * x_dot).amax() / (c_x * x_dot).amax();
        println!("the printed C_X misses C_X Ẋ by {off:.2} of it");
        assert!(off > 0.1, "the printed C_X is off by only {off:.2e} of C_X Ẋ");
    }
    println!("RR arm against the closed forms: {worst:.2e}");
}

/// F → τ = Jᵀ F → q̈ = aba(τ) → Ẍ = J q̈ + J̇ q̇ satisfies Λ Ẍ + μ + p = F (and, for a
/// square J, D_X Ẍ + C_X Ẋ + φ_X = F); the condition number is the SVD's. Returns the largest residual relative to the
/// largest term.
fn balance(model: &Model, q: &DVector<f64>, qd: &DVector<f64>, task: &Task, seed: u64) -> f64 {
    let mut data = Data::new(model);
    let os = operational_space(model, &mut data, q, qd, task)
        .unwrap_or_else(|e| panic!("{} {:?}: {e}", model.name(), task.rows()))
        .clone();
    let m = os.rows();
    // The condition number is that of nalgebra's SVD of J.
    let sigma = to_dmatrix(&os.jacobian()).singular_values();
    let condition = sigma.max() / sigma.min();
    assert!((os.condition_number() - condition).abs() < 1e-9 * condition, "κ {} ≠ {condition}", os.condition_number());
    let f = random_vector(&mut rng(seed), m, 50.0);
    let tau = os.jacobian().transpose() * &f;
    let qdd = aba(model, &mut data, q, qd, &tau).clone();
    let x_ddot = os.jacobian() * qdd + os.jacobian_dot() * qd;
    let inertial = os.lambda() * &x_ddot;
    let scale = [f.amax(), inertial.amax(), os.mu().amax(), os.p().amax()].into_iter().fold(1.0, f64::max);
    let mut worst = (inertial + os.mu() + os.p() - &f).amax() / scale;
    if let (Some(d_x), Some(c_x), Some(phi_x)) = (os.d_x(), os.c_x(), os.phi_x()) {
        let x_dot = os.jacobian() * qd;
        let chapter = d_x * &x_ddot + c_x * &x_dot + phi_x;
        worst = worst.max((chapter - &f).amax() / scale);
        for (got, want) in [(to_dmatrix(&os.lambda()), to_dmatrix(&d_x)), (to_dmatrix(&os.p()), to_dmatrix(&phi_x))] {
            worst = worst.max(rel_error(&got, &want));
        }
        worst = worst.max(rel_error(&to_dmatrix(&os.mu()), &to_dmatrix(&(c_x * x_dot))));
    }
    worst
}

#[test]
fn forces_balance_on_the_puma_and_on_redundant_and_floating_robots() {
    let puma = lagrange::robots::builtin("puma560").unwrap();
    let (model, tool) = (&puma.model, puma.model.frames().len() - 1);
    let mut r = rng(5);
    let mut worst_square =
        balance(model, puma.pose("qn").unwrap(), &random_vector(&mut r, 6, 1.0), &Task::full(tool), 1);
    for seed in 0..4 {
        let q = random_vector(&mut r, 6, 2.0);
        worst_square = worst_square.max(balance(model, &q, &random_vector(&mut r, 6, 2.0), &Task::full(tool), seed));
    }
    // A 3-joint chain's position task is square too.
    let three = random_chain(11, 3);
    let (q, qd) = (random_vector(&mut r, 3, 2.0), random_vector(&mut r, 3, 2.0));
    worst_square = worst_square.max(balance(&three, &q, &qd, &Task::position(three.frame_id("tip").unwrap()), 2));
    let mut worst_redundant = 0.0_f64;
    for (s, n) in [7, 9, 12, 20].into_iter().enumerate() {
        let model = random_chain(60 + s as u64, n);
        let frame = model.frame_id("tip").unwrap();
        let (q, qd) = (random_vector(&mut r, n, 2.0), random_vector(&mut r, n, 2.0));
        for task in [Task::full(frame), Task::position(frame), Task::new(frame, &[5, 0]).unwrap()] {
            worst_redundant = worst_redundant.max(balance(&model, &q, &qd, &task, s as u64));
        }
    }
    // A floating base moves any frame in all six directions.
    let mut seed = 0;
    for_each_floating_case(|model, q, qd, _| {
        seed += 1;
        worst_redundant = worst_redundant.max(balance(model, q, qd, &Task::full(model.frames().len() - 1), seed));
    });
    println!("Λ Ẍ + μ + p = F: square (Puma, D_X = Λ …) {worst_square:.2e}, redundant {worst_redundant:.2e}");
    assert!(worst_square < 1e-9, "square tasks: {worst_square:.2e}");
    assert!(worst_redundant < 1e-9, "redundant tasks: {worst_redundant:.2e}");
}

#[test]
fn singular_poses_and_impossible_tasks_are_refused() {
    let puma = lagrange::robots::builtin("puma560").unwrap();
    let model = &puma.model;
    let mut data = Data::new(model);
    let tool = model.frames().len() - 1;
    let qz = puma.pose("qz").unwrap();
    let zero = DVector::zeros(6);
    match operational_space(model, &mut data, qz, &zero, &Task::full(tool)) {
        Err(OperationalSpaceError::Singular { condition, max_condition }) => {
            println!("Puma at qz: condition number {condition:.3e}");
            assert!(condition > 1e12 && max_condition == DEFAULT_MAX_CONDITION);
        }
        other => panic!("the Puma at qz is singular, got {other:?}"),
    }
    // The RR arm stretched out (q₂ = 0) cannot move its tip along the arm.
    let rr = lagrange::robots::builtin("rr_payload").unwrap().model;
    let payload = rr.frame_id("payload").unwrap();
    let mut rr_data = Data::new(&rr);
    let at_rest = DVector::zeros(2);
    let planar = Task::new(payload, &[0, 1]).unwrap();
    let stretched = operational_space(&rr, &mut rr_data, &DVector::from_vec(vec![0.4, 0.0]), &at_rest, &planar);
    assert!(matches!(stretched, Err(OperationalSpaceError::Singular { condition, .. }) if condition > 1e12));
    // Nearly stretched: accepted by default, refused with a lower bound.
    let q = DVector::from_vec(vec![0.4, 1e-6]);
    let os = operational_space(&rr, &mut rr_data, &q, &at_rest, &planar).unwrap();
    let condition = os.condition_number();
    assert!(condition > 1e5 && condition < 1e8, "{condition}");
    let strict = planar.with_max_condition(1e4);
    let refused = operational_space(&rr, &mut rr_data, &q, &at_rest, &strict);
    assert_eq!(refused.unwrap_err(), OperationalSpaceError::Singular { condition, max_condition: 1e4 });
    // Six rows on two joints; rows out of range, repeated, none; a frame that is not there.
    let full = operational_space(&rr, &mut rr_data, &q, &at_rest, &Task::full(payload));
    assert_eq!(full.unwrap_err(), OperationalSpaceError::TooManyRows { rows: 6, dof: 2 });
    assert_eq!(Task::new(payload, &[0, 6]).unwrap_err(), OperationalSpaceError::RowOutOfRange { row: 6 });
    assert_eq!(Task::new(payload, &[1, 1]).unwrap_err(), OperationalSpaceError::RepeatedRow { row: 1 });
    assert_eq!(Task::new(payload, &[]).unwrap_err(), OperationalSpaceError::NoRows);
    let nowhere = operational_space(&rr, &mut rr_data, &q, &at_rest, &Task::position(99));
    assert_eq!(nowhere.unwrap_err(), OperationalSpaceError::UnknownFrame { frame: 99, frames: rr.frames().len() });
}
