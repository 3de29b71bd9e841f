//! The bundled Solo-12 quadruped with a floating base, and its crouched pose.

use std::path::Path;

use bevy::app::AppExit;
use bevy_lagrange::RobotAsset;
use lagrange_cad::urdf::UrdfOptions;

/// The Solo-12's URDF (with its meshes), from the repository's `assets/`.
pub const SOLO12_URDF: &str =
    concat!(env!("CARGO_MANIFEST_DIR"), "/../assets/example-robot-data/robots/solo_description/robots/solo12.urdf");

/// \[rad\] the crouched pose of each leg: hip abduction, hip flexion, knee (the legs in
/// the model's order FL, FR, HL, HR).
pub const CROUCH: [f64; 3] = [0.0, 0.8, -1.6];

/// The Solo-12 with a floating base, or (the import error printed) the status to exit
/// with.
pub fn solo12() -> Result<RobotAsset, AppExit> {
    let floating = lagrange_cad::load(Path::new(SOLO12_URDF), &UrdfOptions::default())
        .map_err(|e| format!("cannot open {SOLO12_URDF}: {e}"))
        .and_then(|d| d.with_floating_base().map_err(|e| format!("{SOLO12_URDF}: {e}")));
    match floating {
        Ok(description) => Ok(RobotAsset::new(description)),
        Err(e) => {
            eprintln!("error: {e}");
            Err(AppExit::error())
        }
    }
}

/// The configuration \[m, rad\]: the base at `position` with orientation quaternion
/// `orientation` (`[qx, qy, qz, qw]`), every leg crouched.
pub fn crouched(position: [f64; 3], orientation: [f64; 4]) -> Vec<f64> {
    let mut q = position.to_vec();
    q.extend(orientation);
    for _ in 0..4 {
        q.extend(CROUCH);
    }
    q
}
