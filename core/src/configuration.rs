//! Operations on configurations: the only place that knows quaternions.
//!
//! A configuration `q` (`nq` entries) lives on the product of the joints' groups: ℝ
//! for one-degree-of-freedom joints, SO(3) for spherical joints (a unit quaternion
//! `[x, y, z, w]`), SE(3) for free-flyers (`[x, y, z, qx, qy, qz, qw]`). Velocities and
//! displacements `v` (`nv` entries) are in the joints' tangent spaces, in the moved
//! body's axes (Pinocchio's conventions and `joint-configuration` functions):
//! `q ⊕ v = q · exp(v)` joint by joint. Integrators, the simulator and tests go
//! through these functions and never touch a quaternion themselves. None allocates.

use nalgebra::{Matrix3, UnitQuaternion, Vector3};

use crate::model::{JointKind, Model, quaternion_of};
use crate::spatial::skew;

/// The neutral configuration: zero for one-degree-of-freedom joints, the identity
/// rotation (`w = 1`) and the origin for the others (Pinocchio's `neutral`).
pub fn neutral(model: &Model) -> nalgebra::DVector<f64> {
    let mut q = nalgebra::DVector::zeros(model.nq());
    for (k, joint) in model.joints().iter().enumerate() {
        let iq = model.idx_q(k);
        match joint.kind {
            JointKind::Spherical => q[iq + 3] = 1.0,
            JointKind::FreeFlyer => q[iq + 6] = 1.0,
            _ => {}
        }
    }
    q
}

/// Scales every quaternion of `q` to unit length (the others are left alone).
pub fn normalize(model: &Model, q: &mut [f64]) {
    for (k, joint) in model.joints().iter().enumerate() {
        if let Some(range) = quaternion_range(joint.kind, model.idx_q(k)) {
            let block = &mut q[range];
            let norm = block.iter().map(|x| x * x).sum::<f64>().sqrt();
            block.iter_mut().for_each(|x| *x /= norm);
        }
    }
}

/// `out = q ⊕ v`: `q` moved by the displacement `v` (a velocity times a duration),
/// each joint along its group's exponential map, the displacement in the moved body's
/// axes. `out` may not alias `q`.
pub fn integrate(model: &Model, q: &[f64], v: &[f64], out: &mut [f64]) {
    for (k, joint) in model.joints().iter().enumerate() {
        let (iq, iv) = (model.idx_q(k), model.idx_v(k));
        match joint.kind {
            JointKind::Spherical => {
                let r = quaternion_of(&q[iq..iq + 4]) * exp3(&Vector3::from_column_slice(&v[iv..iv + 3]));
                store_quaternion(&r, &mut out[iq..iq + 4]);
            }
            JointKind::FreeFlyer => {
                let r0 = quaternion_of(&q[iq + 3..iq + 7]);
                let linear = Vector3::from_column_slice(&v[iv..iv + 3]);
                let angular = Vector3::from_column_slice(&v[iv + 3..iv + 6]);
                let p = Vector3::from_column_slice(&q[iq..iq + 3]) + r0 * (left_jacobian(&angular) * linear);
                out[iq..iq + 3].copy_from_slice(p.as_slice());
                store_quaternion(&(r0 * exp3(&angular)), &mut out[iq + 3..iq + 7]);
            }
            _ => out[iq] = q[iq] + v[iv],
        }
    }
}

/// `out = q1 ⊖ q0`: the displacement `v` with `q0 ⊕ v = q1` (the shortest one for
/// rotations; Pinocchio's `difference`).
pub fn difference(model: &Model, q0: &[f64], q1: &[f64], out: &mut [f64]) {
    for (k, joint) in model.joints().iter().enumerate() {
        let (iq, iv) = (model.idx_q(k), model.idx_v(k));
        match joint.kind {
            JointKind::Spherical => {
                let r = quaternion_of(&q0[iq..iq + 4]).inverse() * quaternion_of(&q1[iq..iq + 4]);
                out[iv..iv + 3].copy_from_slice(log3(&r).as_slice());
            }
            JointKind::FreeFlyer => {
                let r0 = quaternion_of(&q0[iq + 3..iq + 7]);
                let r = r0.inverse() * quaternion_of(&q1[iq + 3..iq + 7]);
                let angular = log3(&r);
                let dp = Vector3::from_column_slice(&q1[iq..iq + 3]) - Vector3::from_column_slice(&q0[iq..iq + 3]);
                let linear = left_jacobian_inverse(&angular) * (r0.inverse() * dp);
                out[iv..iv + 3].copy_from_slice(linear.as_slice());
                out[iv + 3..iv + 6].copy_from_slice(angular.as_slice());
            }
            _ => out[iv] = q1[iq] - q0[iq],
        }
    }
}

/// `out = dexp⁻¹(u) v`, per joint: the rate of the displacement `u` of
/// `q(t) = q₀ ⊕ u(t)` when the body velocity is `v` (the identity for
/// one-degree-of-freedom joints). Runge–Kutta–Munthe-Kaas integrators need it to keep
/// their order on SO(3) and SE(3): `u̇ = v + ½ [u, v] + 1/12 [u, [u, v]] − …`, here in
/// closed form (exact for rotation angles |u_ω| < 2π). `out` may alias neither `u`
/// nor `v`.
pub fn dexp_inverse(model: &Model, u: &[f64], v: &[f64], out: &mut [f64]) {
    let vector = |x: &[f64], at: usize| Vector3::from_column_slice(&x[at..at + 3]);
    for (k, joint) in model.joints().iter().enumerate() {
        let iv = model.idx_v(k);
        match joint.kind {
            JointKind::Spherical => {
                let rate = RotationRate::new(&vector(u, iv));
                out[iv..iv + 3].copy_from_slice(rate.apply(&vector(v, iv)).as_slice());
            }
            JointKind::FreeFlyer => {
                let (rho, omega) = (vector(u, iv), vector(u, iv + 3));
                let (v_linear, v_angular) = (vector(v, iv), vector(v, iv + 3));
                let rate = RotationRate::new(&omega);
                let linear = rate.apply(&v_linear) + rate.coupling(&rho, &v_angular);
                out[iv..iv + 3].copy_from_slice(linear.as_slice());
                out[iv + 3..iv + 6].copy_from_slice(rate.apply(&v_angular).as_slice());
            }
            _ => out[iv] = v[iv],
        }
    }
}

/// SO(3)'s `dexp⁻¹` at the rotation vector ω, `I + ½ ω̂ + c(θ) ω̂²` with
/// `c = (1 − (θ/2) cot(θ/2))/θ²`, and its derivative along ω (the SE(3) coupling):
/// `ad_u` of SE(3) is block-triangular, `[[ω̂, 0], [ρ̂, ω̂]]`, so its lower block is
/// the derivative of the SO(3) function in the direction ρ.
struct RotationRate {
    omega: Vector3<f64>,
    /// `c(θ)`.
    c: f64,
    /// `c′(θ)/θ`.
    c_prime_over_theta: f64,
}

impl RotationRate {
    fn new(omega: &Vector3<f64>) -> Self {
        let theta2 = omega.norm_squared();
        let (c, c_prime_over_theta) = if theta2 < 1e-2 {
            // Taylor series: the closed forms cancel catastrophically at small angles.
            let t4 = theta2 * theta2;
            (
                1.0 / 12.0 + theta2 / 720.0 + t4 / 30240.0 + t4 * theta2 / 1209600.0,
                1.0 / 360.0 + theta2 / 7560.0 + t4 / 201600.0,
            )
        } else {
            let theta = theta2.sqrt();
            let cot = 1.0 / (0.5 * theta).tan();
            let csc2 = 1.0 + cot * cot;
            let c = 1.0 / theta2 - cot / (2.0 * theta);
            let c_prime = -2.0 / (theta2 * theta) + cot / (2.0 * theta2) + csc2 / (4.0 * theta);
            (c, c_prime / theta)
        };
        Self { omega: *omega, c, c_prime_over_theta }
    }

    /// `(I + ½ ω̂ + c ω̂²) x`.
    fn apply(&self, x: &Vector3<f64>) -> Vector3<f64> {
        let w = &self.omega;
        x + w.cross(x) * 0.5 + w.cross(&w.cross(x)) * self.c
    }

    /// The derivative of [`Self::apply`] along ω in the direction ρ, applied to x:
    /// `½ ρ̂ x + c (ω̂ ρ̂ + ρ̂ ω̂) x + (c′/θ)(ω · ρ) ω̂² x`.
    fn coupling(&self, rho: &Vector3<f64>, x: &Vector3<f64>) -> Vector3<f64> {
        let w = &self.omega;
        rho.cross(x) * 0.5
            + (w.cross(&rho.cross(x)) + rho.cross(&w.cross(x))) * self.c
            + w.cross(&w.cross(x)) * (self.c_prime_over_theta * w.dot(rho))
    }
}

/// Re-expresses the velocity `v` after the configuration moved by `displacement`
/// (`q ⊕ displacement`) so that a free-flyer's origin keeps its linear velocity and
/// its angular velocity in world axes, and a spherical joint its angular velocity in
/// the parent's axes: the body-frame coordinates are rotated into the moved axes.
/// One-degree-of-freedom joints are left alone. A position correction of a free body
/// then changes neither its velocity nor, for a body whose centre of mass is its
/// origin, its momentum.
pub fn transport_velocity(model: &Model, displacement: &[f64], v: &mut [f64]) {
    let vector = |x: &[f64], at: usize| Vector3::from_column_slice(&x[at..at + 3]);
    for (k, joint) in model.joints().iter().enumerate() {
        let iv = model.idx_v(k);
        match joint.kind {
            JointKind::Spherical => {
                let r = exp3(&vector(displacement, iv));
                let omega = r.inverse() * vector(v, iv);
                v[iv..iv + 3].copy_from_slice(omega.as_slice());
            }
            JointKind::FreeFlyer => {
                let r = exp3(&vector(displacement, iv + 3)).inverse();
                let (linear, angular) = (r * vector(v, iv), r * vector(v, iv + 3));
                v[iv..iv + 3].copy_from_slice(linear.as_slice());
                v[iv + 3..iv + 6].copy_from_slice(angular.as_slice());
            }
            _ => {}
        }
    }
}

/// The quaternion coordinates of a joint of `kind` whose configuration starts at `iq`
/// (`None` for a joint with one degree of freedom).
pub fn quaternion_range(kind: JointKind, iq: usize) -> Option<std::ops::Range<usize>> {
    match kind {
        JointKind::Spherical => Some(iq..iq + 4),
        JointKind::FreeFlyer => Some(iq + 3..iq + 7),
        _ => None,
    }
}

/// The rotation `exp(ω̂)` of the rotation vector `omega` \[rad\].
fn exp3(omega: &Vector3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_scaled_axis(*omega)
}

/// The rotation vector \[rad\] of `r`, angle in [0, π].
fn log3(r: &UnitQuaternion<f64>) -> Vector3<f64> {
    let (w, xyz) = if r.w < 0.0 { (-r.w, -r.imag()) } else { (r.w, r.imag()) };
    let n = xyz.norm();
    if n < 1e-8 {
        // 2 atan2(n, w) / n = (2 / w)(1 − n² / (3 w²) + …)
        xyz * (2.0 / w) * (1.0 - n * n / (3.0 * w * w))
    } else {
        xyz * (2.0 * n.atan2(w) / n)
    }
}

/// SO(3)'s left Jacobian `V(ω) = I + (1 − cos θ)/θ² ω̂ + (θ − sin θ)/θ³ ω̂²`: the
/// translation of `exp` on SE(3) is `V(ω) ρ`.
///
/// Both coefficients cancel catastrophically as θ → 0 (the direct quotients lose
/// ε/θ² of their value: 1e-8 at θ = 1e-4), so below θ = 0.1 they are Taylor series
/// (truncated below 1e-18 of their value) and above it `1 − cos θ = 2 sin²(θ/2)`.
fn left_jacobian(omega: &Vector3<f64>) -> Matrix3<f64> {
    let theta2 = omega.norm_squared();
    let (a, b) = if theta2 < 1e-2 {
        let t2 = theta2;
        (
            0.5 - t2 / 24.0 * (1.0 - t2 / 30.0 * (1.0 - t2 / 56.0 * (1.0 - t2 / 90.0))),
            1.0 / 6.0 - t2 / 120.0 * (1.0 - t2 / 42.0 * (1.0 - t2 / 72.0 * (1.0 - t2 / 110.0))),
        )
    } else {
        let theta = theta2.sqrt();
        let half_sin = (0.5 * theta).sin();
        (2.0 * half_sin * half_sin / theta2, (theta - theta.sin()) / (theta2 * theta))
    };
    let w = skew(omega);
    Matrix3::identity() + w * a + w * w * b
}

/// `V(ω)⁻¹ = I − ½ ω̂ + c ω̂²`, the same `c(θ)` as SO(3)'s `dexp⁻¹` ([`RotationRate`]).
fn left_jacobian_inverse(omega: &Vector3<f64>) -> Matrix3<f64> {
    let c = RotationRate::new(omega).c;
    let w = skew(omega);
    Matrix3::identity() - w * 0.5 + w * w * c
}

/// Writes `r` as `[x, y, z, w]`.
fn store_quaternion(r: &UnitQuaternion<f64>, out: &mut [f64]) {
    out.copy_from_slice(&[r.i, r.j, r.k, r.w]);
}
