//! The bundled Solo-12 quadruped with a floating base, in its crouch.

use std::path::PathBuf;

use lagrange_cad::Description;
use nalgebra::DVector;

use super::SceneError;

/// The bundled Solo-12 URDF (its meshes beside it).
pub fn urdf_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../assets/example-robot-data/robots/solo_description/robots/solo12.urdf")
}

/// The Solo-12 with a free-flyer root.
pub(crate) fn load() -> Result<Description, SceneError> {
    Ok(lagrange_cad::load(&urdf_path(), &Default::default())?.with_floating_base()?)
}

/// [rad] each leg's crouch: HAA 0, HFE 0.8, KFE −1.6.
pub const CROUCH: [f64; 3] = [0.0, 0.8, -1.6];

/// The crouch with the base at height `z` \[m\], level: `[0 0 z 0 0 0 1]` then the
/// joints in the model's order (each leg HAA, HFE, KFE).
pub(crate) fn crouch(description: &Description, z: f64) -> DVector<f64> {
    let model = description.model();
    let mut q = lagrange::configuration::neutral(model);
    q[2] = z;
    for (k, joint) in model.joints().iter().enumerate() {
        let role = ["HAA", "HFE", "KFE"].iter().position(|r| joint.name.ends_with(r));
        if let Some(role) = role {
            q[model.idx_q(k)] = CROUCH[role];
        }
    }
    q
}
