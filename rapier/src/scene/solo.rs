//! The bundled Solo-12 quadruped with a floating base, in its crouch.

use std::path::PathBuf;

use lagrange::simulate::{Gains, Integrator, SimState, Simulator};
use lagrange_cad::{Description, Surface};
use nalgebra::DVector;

use super::SceneError;
use super::pd::JointPd;
use crate::collision::MeshMode;
use crate::contact::{Ground, RobotDetector};
use crate::world::World;

/// The bundled Solo-12 URDF (its meshes beside it).
pub fn urdf_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../assets/example-robot-data/robots/solo_description/robots/solo12.urdf")
}

/// The Solo-12 with a free-flyer root.
pub fn load() -> Result<Description, SceneError> {
    Ok(lagrange_cad::load(&urdf_path(), &Default::default())?.with_floating_base()?)
}

/// [rad] each leg's crouch: HAA 0, HFE 0.8, KFE −1.6.
pub const CROUCH: [f64; 3] = [0.0, 0.8, -1.6];

/// The crouch with the base at height `z` \[m\], level: `[0 0 z 0 0 0 1]` then the
/// joints in the model's order (each leg HAA, HFE, KFE).
pub fn crouch(description: &Description, z: f64) -> DVector<f64> {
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

/// A world of `dt` \[s\] with the ground (default surface) and the Solo-12 stepped by
/// `integrator`, dropped from the crouch with its base at `z` \[m\] and held at the
/// crouch by joint PD `gains`; link pairs that overlap in the crouch are not tested.
/// With `feet_only`, only the feet collide, and only with the ground, as
/// `tests/benches/mujoco_quadruped.py` sets MuJoCo up.
pub fn standing_world(
    dt: f64,
    integrator: Integrator,
    z: f64,
    gains: Gains,
    feet_only: bool,
) -> Result<World, SceneError> {
    let description = load()?;
    let model = description.model().clone();
    let q0 = crouch(&description, z);
    let mut simulator = Simulator::new(model.clone(), integrator, dt)?;
    JointPd { target: q0.clone(), gains }.drive(&mut simulator)?;
    let mut detector = RobotDetector::from_robot(&description.robot, &description.collision, MeshMode::ConvexHull)?;
    detector.disable_pairs_touching_at(&model, &q0);
    if feet_only {
        let feet = detector.shapes().iter().filter(|s| s.link.ends_with("_FOOT")).cloned().collect();
        detector = RobotDetector::new(&model, feet, &[])?;
    }
    let mut world = World::new(dt, model.gravity())?;
    world.set_ground(Ground { height: 0.0, surface: Surface::DEFAULT })?;
    world.add_robot(simulator, SimState::new(q0, DVector::zeros(model.nv())), detector)?;
    Ok(world)
}
