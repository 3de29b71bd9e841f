//! The model's `f64` poses as Bevy's `f32` transforms (every conversion is here).

use bevy::math::{DMat3, DQuat, DVec3, Quat, Vec3};
use bevy::transform::components::Transform;
use nalgebra::Vector3;

/// A pose `x_a_b` (rotation and translation \[m\]) as the `Transform` of b in a.
pub(crate) fn to_bevy(x: &lagrange::Transform) -> Transform {
    let m = DMat3::from_cols_slice(x.rotation.as_slice());
    Transform { translation: vec3(&x.translation), rotation: DQuat::from_mat3(&m).as_quat(), scale: Vec3::ONE }
}

/// A Bevy transform (its scale ignored) as the pose `x_a_b` of the frame it places.
pub(crate) fn from_bevy(t: &Transform) -> lagrange::Transform {
    let m = DMat3::from_quat(t.rotation.as_dquat());
    let translation = t.translation.as_dvec3();
    lagrange::Transform::new(
        nalgebra::Matrix3::from_column_slice(&m.to_cols_array()),
        Vector3::new(translation.x, translation.y, translation.z),
    )
}

/// A model vector as a Bevy vector.
pub(crate) fn vec3(v: &Vector3<f64>) -> Vec3 {
    DVec3::new(v.x, v.y, v.z).as_vec3()
}

/// The rotation that shows a model in Bevy's Y-up world: the model's up (against
/// `gravity` [m/s²]; +z when there is none) onto +Y. For the usual z-up model, −90°
/// about x.
pub(crate) fn up_rotation(gravity: &Vector3<f64>) -> Quat {
    let up = if gravity.norm() > 0.0 { -vec3(gravity).normalize() } else { Vec3::Z };
    Quat::from_rotation_arc(up, Vec3::Y)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn z_up_becomes_y_up_and_poses_keep_their_axes() {
        let r = up_rotation(&Vector3::new(0.0, 0.0, -9.81));
        assert!((r * Vec3::Z - Vec3::Y).length() < 1e-6);
        assert!((r * Vec3::X - Vec3::X).length() < 1e-6);
        assert_eq!(up_rotation(&Vector3::new(0.0, -9.81, 0.0)), Quat::IDENTITY);
        let x = lagrange::Transform::from_xyz_rpy(Vector3::new(1.0, 2.0, 3.0), Vector3::new(0.3, -0.2, 1.1));
        let t = to_bevy(&x);
        let p = Vector3::new(0.5, -0.25, 2.0);
        let expected = vec3(&x.transform_point(&p));
        assert!((t.transform_point(vec3(&p)) - expected).length() < 1e-5);
        let back = from_bevy(&t);
        assert!((back.rotation - x.rotation).norm() < 1e-6 && (back.translation - x.translation).norm() < 1e-6);
    }
}
