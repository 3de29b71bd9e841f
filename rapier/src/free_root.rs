//! A free-flyer root as rapier's free multibody root, and back.
//!
//! | | Lagrange (Pinocchio's conventions) | rapier's free root |
//! |---|---|---|
//! | position | `q = [x y z qx qy qz qw]`: the base frame's origin \[m\] and orientation in the world | the root rigid body's pose: the base frame moved to the base's centre of mass `c` \[m, base frame\], same axes |
//! | velocity | `v = [v ω]`: the velocity \[m/s\] of the base frame's origin and the angular velocity \[rad/s\], both in the base's axes | generalized velocities 0..6: the velocity \[m/s\] of the centre of mass and the angular velocity \[rad/s\], both in world axes |
//!
//! With `R` the base's orientation: `ω_world = R ω` and `v_com = R (v + ω × c)`.
//! Rapier integrates its root as `x += v_com dt`, `R ← exp(ω_world dt) R`.

use lagrange::Transform;
use nalgebra::{Quaternion, UnitQuaternion, Vector3};

/// The base's pose `x_world_base` from the free-flyer's 7 coordinates
/// `[x y z qx qy qz qw]` (the quaternion is normalized).
pub(crate) fn base_pose(q: &[f64]) -> Transform {
    let rotation = UnitQuaternion::from_quaternion(Quaternion::new(q[6], q[3], q[4], q[5]));
    Transform::new(rotation.to_rotation_matrix().into_inner(), Vector3::new(q[0], q[1], q[2]))
}

/// The free-flyer's 7 coordinates `[x y z qx qy qz qw]` of the base pose `x_world_base`
/// (the quaternion with `qw ≥ 0`).
pub(crate) fn coordinates(x_world_base: &Transform) -> [f64; 7] {
    let r = UnitQuaternion::from_matrix(&x_world_base.rotation);
    let r = if r.w < 0.0 { UnitQuaternion::new_unchecked(-r.into_inner()) } else { r };
    let t = x_world_base.translation;
    [t.x, t.y, t.z, r.i, r.j, r.k, r.w]
}

/// Rapier's root velocities (\[m/s\] of the centre of mass, \[rad/s\], world axes) of
/// the base velocity `v` \[m/s\] (of its frame's origin) and `omega` \[rad/s\], base
/// axes, for a base of orientation `x_world_base` and centre of mass `com` \[m, base frame\].
pub(crate) fn to_rapier_velocity(
    x_world_base: &Transform,
    com: &Vector3<f64>,
    v: &Vector3<f64>,
    omega: &Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    let r = &x_world_base.rotation;
    (r * (v + omega.cross(com)), r * omega)
}

/// The base velocity `(v, ω)` in base axes (\[m/s\] of its frame's origin, \[rad/s\])
/// of rapier's root velocities `linvel` \[m/s, of the centre of mass\] and `angvel`
/// \[rad/s\], world axes: the inverse of [`to_rapier_velocity`].
pub(crate) fn from_rapier_velocity(
    x_world_base: &Transform,
    com: &Vector3<f64>,
    linvel: &Vector3<f64>,
    angvel: &Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    let rt = x_world_base.rotation.transpose();
    let omega = rt * angvel;
    (rt * linvel - omega.cross(com), omega)
}

/// The base acceleration `(v̇, ω̇)` in base axes (the time derivatives of the
/// base-axes `v` \[m/s²\] and `ω` \[rad/s²\]) of rapier's root accelerations `lin`
/// \[m/s², of the centre of mass\] and `ang` \[rad/s²\], world axes, at the base
/// velocity `(v, omega)` (base axes): differentiating `v_com = R (v + ω × c)` with
/// `Ṙ = R [ω]×` gives `v̇ = Rᵀ a_com − ω × (v + ω × c) − ω̇ × c`, and `ω̇ = Rᵀ α`.
pub(crate) fn from_rapier_acceleration(
    x_world_base: &Transform,
    com: &Vector3<f64>,
    (v, omega): (&Vector3<f64>, &Vector3<f64>),
    lin: &Vector3<f64>,
    ang: &Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    let rt = x_world_base.rotation.transpose();
    let omega_dot = rt * ang;
    (rt * lin - omega.cross(&(v + omega.cross(com))) - omega_dot.cross(com), omega_dot)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn velocities_round_trip_and_move_the_centre_of_mass() {
        let x = Transform::from_xyz_rpy(Vector3::new(0.3, -0.2, 0.5), Vector3::new(0.4, -0.7, 1.9));
        let com = Vector3::new(0.05, -0.02, 0.1);
        let (v, w) = (Vector3::new(0.3, -1.0, 0.2), Vector3::new(1.5, 0.4, -2.0));
        let (lin, ang) = to_rapier_velocity(&x, &com, &v, &w);
        // The centre of mass moves at v + ω × c (base axes), seen in the world.
        assert!((lin - x.rotation * (v + w.cross(&com))).norm() < 1e-14);
        let (v2, w2) = from_rapier_velocity(&x, &com, &lin, &ang);
        assert!((v2 - v).norm() < 1e-14 && (w2 - w).norm() < 1e-14);
        let back = base_pose(&coordinates(&x));
        assert!((back.rotation - x.rotation).norm() < 1e-14 && (back.translation - x.translation).norm() < 1e-14);
    }

    #[test]
    fn the_acceleration_is_the_derivative_of_the_velocity_map() {
        // Finite differences of v_com(t) = R(t) (v(t) + ω(t) × c) along a motion.
        let com = Vector3::new(0.05, -0.02, 0.1);
        let (v0, w0) = (Vector3::new(0.3, -1.0, 0.2), Vector3::new(1.5, 0.4, -2.0));
        let (vd, wd) = (Vector3::new(-2.0, 0.5, 1.0), Vector3::new(0.3, -0.8, 0.6));
        let x0 = Transform::from_xyz_rpy(Vector3::zeros(), Vector3::new(0.4, -0.7, 1.9));
        let at = |t: f64| {
            let turn = nalgebra::Rotation3::new(w0 * t + wd * t * t / 2.0).into_inner();
            let x = Transform::new(x0.rotation * turn, Vector3::zeros());
            to_rapier_velocity(&x, &com, &(v0 + vd * t), &(w0 + wd * t))
        };
        let h = 1e-6;
        let (lin, ang) = ((at(h).0 - at(-h).0) / (2.0 * h), (at(h).1 - at(-h).1) / (2.0 * h));
        let (v_dot, w_dot) = from_rapier_acceleration(&x0, &com, (&v0, &w0), &lin, &ang);
        // Central differences: O(h²) truncation, O(1e-16 / h) round-off.
        assert!((v_dot - vd).norm() < 1e-8, "{v_dot} vs {vd}");
        assert!((w_dot - wd).norm() < 1e-8, "{w_dot} vs {wd}");
    }
}
