//! `quadruped-stand`: the Solo-12 dropped in its crouch on the ground, standing under
//! joint PD; its base height and orientation after [`DURATION`].
//!
//! The crouch (HAA 0, HFE 0.8, KFE −1.6 on every leg) from base height [`DROP_HEIGHT`],
//! level, at rest; PD kp [`KP`], kd [`KD`] towards the crouch; the ground z = 0 with the
//! default surface. Self-collision: the core tests the pairs that do not touch in the
//! crouch ([`RobotDetector::disable_pairs_touching_at`]); rapier's twin tests none
//! ([`crate::ROBOT_GROUP`]); neither side's legs meet in this scene.

use lagrange::simulate::{Gains, Integrator, SimState, Simulator};
use lagrange_cad::Surface;
use nalgebra::{DVector, Rotation3, UnitQuaternion};

use super::pd::JointPd;
use super::twin::{add_ground, twin};
use super::{Check, SceneError, SceneReport, solo};
use crate::collision::MeshMode;
use crate::compare::comparison_model;
use crate::contact::{Ground, RobotDetector};
use crate::free_root;
use crate::world::World;

/// \[s\] the step of both sides.
pub const DT: f64 = 1e-3;
/// \[s\] simulated time before the comparison.
pub const DURATION: f64 = 2.0;
/// \[m\] the base's height at the start.
pub const DROP_HEIGHT: f64 = 0.25;
/// [N m/rad] PD stiffness of every joint.
pub const KP: f64 = 5.0;
/// [N m s/rad] PD damping of every joint.
pub const KD: f64 = 0.1;
/// \[m\] the base heights may differ by this much.
///
/// Rapier's soft contact settles each foot with a penetration of up to its allowed
/// linear error (1 mm, `normalized_allowed_linear_error` × length unit; 0.76 mm seen),
/// ours within the core's 0.1 mm slop (0.08 mm seen). The second millimetre is the feet's
/// slide while the soft legs (kp 5 N m/rad) take the load at the landing: our friction is
/// an exact Coulomb cone solved at velocity level once per step, rapier's a soft
/// constraint solved per substep, so the feet end up to 1.6 mm apart horizontally (the
/// scene's note) and the crouched legs turn a foot's slide into about as much height.
pub const HEIGHT_TOLERANCE: f64 = 2e-3;
/// \[rad\] the base orientations may differ by this much (the angle of R_oursᵀ R_rapier):
/// a 1 mm difference between a front and a hind foot's penetration over the 0.38 m
/// between them tilts the base by 2.6e-3 rad; the yaw is free on both sides and only
/// friction holds it.
pub const ANGLE_TOLERANCE: f64 = 1e-2;

/// \[m\] the largest horizontal distance between a leaf body's origin at `a` and at `b`
/// (the lower legs, which carry the feet).
fn feet_apart(model: &lagrange::Model, a: &DVector<f64>, b: &DVector<f64>) -> f64 {
    let (mut da, mut db) = (lagrange::Data::new(model), lagrange::Data::new(model));
    lagrange::forward_kinematics(model, &mut da, a);
    lagrange::forward_kinematics(model, &mut db, b);
    (1..model.n_bodies())
        .filter(|&i| model.subtree_end(i) == i + 1)
        .map(|i| (da.x_world_body[i].translation - db.x_world_body[i].translation).xy().norm())
        .fold(0.0, f64::max)
}

/// Runs the scene on both sides.
pub fn run() -> Result<SceneReport, SceneError> {
    let description = solo::load()?;
    let model = comparison_model(description.model());
    let q0 = solo::crouch(&description, DROP_HEIGHT);
    let qd0 = DVector::zeros(model.nv());
    let pd = JointPd { target: q0.clone(), gains: Gains { kp: KP, kd: KD } };
    let ground = Ground { height: 0.0, surface: Surface::DEFAULT };

    let mut world = World::new(DT, model.gravity())?;
    world.set_ground(ground)?;
    let mut simulator = Simulator::new(model.clone(), Integrator::SemiImplicitEuler, DT)?;
    pd.drive(&mut simulator)?;
    let mut detector = RobotDetector::from_robot(&description.robot, &description.collision, MeshMode::ConvexHull)?;
    detector.disable_pairs_touching_at(&model, &q0);
    world.add_robot(simulator, SimState::new(q0.clone(), qd0.clone()), detector)?;

    let (mut robot, colliders) = twin(&description, &model, DT, &q0, &qd0)?;
    add_ground(&mut robot, &ground);

    let steps = (DURATION / DT).round() as usize;
    for _ in 0..steps {
        world.step()?;
        let tau = pd.torques(&model, &robot.q(), &robot.qd())?;
        robot.set_torques(&tau)?;
        robot.step()?;
    }
    let q_ours = world.robots()[0].state().q.clone();
    let depth_ours = world.robots()[0].contacts().iter().map(|c| -c.contact.distance).fold(0.0, f64::max);
    let lowest = colliders
        .iter()
        .map(|h| crate::convert::from_real(robot.world().colliders[*h].compute_aabb().mins.z))
        .fold(f64::INFINITY, f64::min);
    let q_rapier = robot.q();
    let base_ours = free_root::base_pose(&q_ours.as_slice()[..7]);
    let base_rapier = free_root::base_pose(&q_rapier.as_slice()[..7]);
    let angles = |r: &nalgebra::Matrix3<f64>| {
        let (roll, pitch, yaw) = Rotation3::from_matrix_unchecked(*r).euler_angles();
        [roll, pitch, yaw]
    };
    let (a_ours, a_rapier) = (angles(&base_ours.rotation), angles(&base_rapier.rotation));
    let turn = UnitQuaternion::from_matrix(&(base_ours.rotation.transpose() * base_rapier.rotation)).angle();
    let mut checks = vec![Check::difference(
        "base height z (world)",
        "m",
        base_ours.translation.z,
        base_rapier.translation.z,
        HEIGHT_TOLERANCE,
        "|Δz|; rapier's allowed penetration (1 mm) under each foot",
    )];
    checks.push(Check {
        quantity: format!(
            "base orientation: angle between the two (roll, pitch, yaw ours [{:.4}, {:.4}, {:.4}], rapier [{:.4}, {:.4}, {:.4}])",
            a_ours[0], a_ours[1], a_ours[2], a_rapier[0], a_rapier[1], a_rapier[2]
        ),
        unit: "rad",
        ours: a_ours[1],
        rapier: a_rapier[1],
        error: turn,
        tolerance: ANGLE_TOLERANCE,
        judged: "the angle of R_oursᵀ R_rapier (pitch shown); 1 mm of penetration over the feet's spacing",
    });
    Ok(SceneReport {
        scene: "quadruped-stand",
        setup: format!(
            "Solo-12 (floating base, convex hulls of its meshes) dropped level in its crouch from z = {DROP_HEIGHT} m \
             onto the ground, PD kp {KP} N m/rad, kd {KD} N m s/rad towards the crouch; {DURATION} s at dt = {DT} s \
             (rapier: 4 substeps)"
        ),
        checks,
        notes: vec![
            format!(
                "deepest foot penetration at the end: ours {:.2} mm (the core's contacts), rapier {:.2} mm (the lowest point of its colliders)",
                depth_ours * 1e3,
                -lowest * 1e3
            ),
            format!(
                "the lower legs' frames (the feet's bodies) are up to {:.2} mm apart horizontally between the two sides: \
                 the feet slid differently while the legs took the load",
                feet_apart(&model, &q_ours, &q_rapier) * 1e3
            ),
        ],
    })
}
