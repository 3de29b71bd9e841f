//! `held-arm-box`: a two-link arm held level by joint PD, a box dropped on its forearm.
//!
//! The arm (written for this scene): a shoulder hinge about y at 0.5 m above the
//! world, a 0.5 m upper arm (2 kg) and, on an elbow hinge about y at its end, a 0.4 m
//! forearm (1 kg), both 0.1 m square boxes along x, level at q = 0 and held there by
//! PD (kp [`KP`], kd [`KD`]). A 0.1 m box of 1 kg is dropped from 0.2 m above the
//! forearm's top, at 0.65 m from the shoulder; after [`DURATION`] it rests on the
//! forearm. Compared: the PD torques that hold arm and box, and the box's rest pose.

use lagrange::Transform;
use lagrange::simulate::{Gains, Integrator, SimState, Simulator};
use nalgebra::{DVector, Vector3};

use super::pd::JointPd;
use super::twin::twin;
use super::{Check, SceneError, SceneReport};
use crate::collision::MeshMode;
use crate::compare::comparison_model;
use crate::contact::RobotDetector;
use crate::world::{FreeBody, World};

/// \[s\] the step of both sides.
pub const DT: f64 = 1e-3;
/// \[s\] simulated time before the comparison.
pub const DURATION: f64 = 2.0;
/// \[s\] the holding torques are averaged over the run's last `WINDOW`.
pub const WINDOW: f64 = 0.5;
/// [N m/rad] PD stiffness of both joints.
pub const KP: f64 = 1000.0;
/// [N m s/rad] PD damping of both joints.
pub const KD: f64 = 20.0;
/// [N m] the holding torques may differ by this much.
///
/// At rest each torque is the static moment of the links and the box about its joint:
/// the links' part is the same model on both sides, the box's is its weight (9.81 N)
/// times its lever arm, so a difference comes from where the box rests along x. The
/// box lands flat and does not slide; what moves it is each solver's contact impulse
/// in the first milliseconds (our velocity-level solve, rapier's soft contact). 1 mm
/// of lever arm is 0.01 N m; rapier's `f32` state adds ~1e-6 relative. The same
/// bound holds each side's torque against the statics of its own rest pose.
///
/// Measured: ours matches its statics to 3e-4 N m (the mean of a chatter, see the
/// notes); rapier's torques fall short of its own statics by 0.022 N m at both joints
/// (a pure moment about y: the box rests, yet rapier's multibody does not carry all of
/// its moment), 0.018 / 0.022 / 0.034 N m with 1 / 4 / 16 substeps at dt = 1e-3 s and
/// changing sign with the forearm's tilt — a rapier deviation this scene reports
/// rather than hides, so its torque rows fail.
pub const TORQUE_TOLERANCE: f64 = 0.01;
/// \[m\] the box's rest position may differ by this much (each component). Height:
/// rapier's soft contact rests with a penetration of up to its allowed linear error
/// (1 mm, `IntegrationParameters::normalized_allowed_linear_error` × length unit;
/// 0.33 mm more than ours seen), ours within the core's 0.1 mm slop. Along the arm:
/// the box lands on a forearm that sags under the impact and slides down it by 1–2 mm
/// before friction holds it, by how much depends on each solver's friction during the
/// impact (ours an exact Coulomb cone at velocity level once per step, rapier's soft,
/// per substep); 0.8 mm apart seen.
pub const POSITION_TOLERANCE: f64 = 1e-3;
/// \[rad\] the box's rest orientations may differ by this much (the angle of
/// R_oursᵀ R_rapier). The tilt is the forearm's under the load, the same on both sides
/// to the torque tolerance over kp (1e-5 rad) plus rapier's penetration across the
/// box's 0.1 m (≤ 1e-2 rad; 2e-4 seen); the yaw is held only by friction, and the four
/// corners' landing impulses turn it by a few mrad (3.7e-3 rad seen: a corner moving
/// 0.2 mm).
pub const ANGLE_TOLERANCE: f64 = 1e-2;

const URDF: &str = r#"<robot name="held_arm">
  <link name="base"/>
  <link name="upper">
    <inertial><origin xyz="0.25 0 0"/><mass value="2"/><inertia ixx="0.00333" ixy="0" ixz="0" iyy="0.0433" iyz="0" izz="0.0433"/></inertial>
    <collision><origin xyz="0.25 0 0"/><geometry><box size="0.5 0.1 0.1"/></geometry></collision></link>
  <link name="fore">
    <inertial><origin xyz="0.2 0 0"/><mass value="1"/><inertia ixx="0.00167" ixy="0" ixz="0" iyy="0.0142" iyz="0" izz="0.0142"/></inertial>
    <collision><origin xyz="0.2 0 0"/><geometry><box size="0.4 0.1 0.1"/></geometry></collision></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/><origin xyz="0 0 0.5"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="1000" velocity="10"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/><origin xyz="0.5 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="1000" velocity="10"/></joint>
</robot>"#;

/// \[m\] the box's side.
const BOX_SIDE: f64 = 0.1;
/// \[kg/m³\] the box's density (1 kg).
const BOX_DENSITY: f64 = 1000.0;

/// Runs the scene on both sides.
pub fn run() -> Result<SceneReport, SceneError> {
    let description = lagrange_cad::parse_str(URDF, std::path::Path::new("held_arm.urdf"), &Default::default())?;
    let model = comparison_model(description.model());
    let pd = JointPd { target: DVector::zeros(2), gains: Gains { kp: KP, kd: KD } };
    let drop = Transform::from_translation(Vector3::new(0.65, 0.0, 0.55 + BOX_SIDE / 2.0 + 0.2));
    let body = FreeBody::cuboid(Vector3::from_element(BOX_SIDE), BOX_DENSITY, drop);
    let (q0, qd0) = (DVector::zeros(2), DVector::zeros(2));

    // Ours: the world, the box a rapier body whose contact with the arm the core solves.
    let mut world = World::new(DT, model.gravity())?;
    let mut simulator = Simulator::new(model.clone(), Integrator::SemiImplicitEuler, DT)?;
    pd.drive(&mut simulator)?;
    let detector = RobotDetector::from_robot(&description.robot, &description.collision, MeshMode::ConvexHull)?;
    world.add_robot(simulator, SimState::new(q0.clone(), qd0.clone()), detector)?;
    world.add_body(body.clone())?;

    // Rapier's: the twin with colliders, the same box, rapier's contact.
    let (mut robot, _) = twin(&description, &model, DT, &q0, &qd0)?;
    let box_handle = body.insert_into(robot.world_mut());

    let steps = (DURATION / DT).round() as usize;
    let window = steps - (WINDOW / DT).round() as usize;
    let (mut samples_ours, mut samples_rapier) = (Vec::new(), Vec::new());
    for step in 0..steps {
        let (simulator, state) = world.robot_mut(0).expect("added").parts_mut();
        simulator.evaluate(state);
        let tau_ours = simulator.applied_torque().clone();
        world.step()?;
        let tau = pd.torques(&model, &robot.q(), &robot.qd())?;
        robot.set_torques(&tau)?;
        robot.step()?;
        if step >= window {
            samples_ours.push(tau_ours);
            samples_rapier.push(tau);
        }
    }
    let (tau_ours, spread_ours) = mean_and_spread(&samples_ours);
    let (tau_rapier, spread_rapier) = mean_and_spread(&samples_rapier);
    let box_ours = world.body_pose(0).expect("added");
    let box_speed_ours = world.body_velocity(0).expect("added").0.norm();
    let box_speed_rapier = crate::convert::from_vector(robot.world().bodies[box_handle].linvel()).norm();
    let box_rapier = crate::convert::from_pose(robot.world().bodies[box_handle].position());

    let statics_ours =
        statics(&model, &world.robots()[0].state().q, &box_ours.translation, world.body_mass(0).expect("added"));
    let box_mass_rapier = crate::convert::from_real(robot.world().bodies[box_handle].mass());
    let statics_rapier = statics(&model, &robot.q(), &box_rapier.translation, box_mass_rapier);
    let mut checks = Vec::new();
    for (k, name) in ["shoulder", "elbow"].iter().enumerate() {
        checks.push(Check::difference(
            format!("holding torque, {name}: mean over the last {WINDOW} s"),
            "N m",
            tau_ours[k],
            tau_rapier[k],
            TORQUE_TOLERANCE,
            "|Δτ|; the box's weight times 1 mm of lever arm",
        ));
    }
    for (side, tau, statics) in [("ours", &tau_ours, &statics_ours), ("rapier", &tau_rapier, &statics_rapier)] {
        for (k, name) in ["shoulder", "elbow"].iter().enumerate() {
            checks.push(Check {
                quantity: format!("{side}: holding torque − statics (arm's gravity + box's weight × lever), {name}"),
                unit: "N m",
                ours: tau_ours[k] - statics_ours[k],
                rapier: tau_rapier[k] - statics_rapier[k],
                error: (tau[k] - statics[k]).abs(),
                tolerance: TORQUE_TOLERANCE,
                judged: "|residual| of this side, against the statics of its own pose",
            });
        }
    }
    for (axis, name) in ["x", "y", "z"].iter().enumerate() {
        checks.push(Check::difference(
            format!("box at rest, {name} (world)"),
            "m",
            box_ours.translation[axis],
            box_rapier.translation[axis],
            POSITION_TOLERANCE,
            if axis == 2 { "|Δz|; rapier's allowed penetration (1 mm)" } else { "|Δ|; the slide while landing" },
        ));
    }
    let turn = nalgebra::Rotation3::from_matrix_unchecked(box_ours.rotation.transpose() * box_rapier.rotation).angle();
    let tilt = |r: &nalgebra::Matrix3<f64>| r[(2, 2)].clamp(-1.0, 1.0).acos();
    checks.push(Check {
        quantity: "box at rest, angle between the two orientations (tilts shown)".into(),
        unit: "rad",
        ours: tilt(&box_ours.rotation),
        rapier: tilt(&box_rapier.rotation),
        error: turn,
        tolerance: ANGLE_TOLERANCE,
        judged: "the angle of R_oursᵀ R_rapier; the yaw, held only by friction",
    });
    Ok(SceneReport {
        scene: "held-arm-box",
        setup: format!(
            "a two-link arm (0.5 m, 2 kg and 0.4 m, 1 kg) held level by PD kp {KP} N m/rad, kd {KD} N m s/rad, \
             a 0.1 m box of 1 kg dropped on its forearm; {DURATION} s at dt = {DT} s (rapier: 4 substeps)"
        ),
        checks,
        notes: vec![
            format!(
                "largest deviation of the holding torques from their mean over the last {WINDOW} s: ours [{:.3}, {:.3}] N m, \
             rapier [{:.3}, {:.3}] N m (ours chatters: the arm and the box exchange impulses in a 3-step cycle)",
                spread_ours[0], spread_ours[1], spread_rapier[0], spread_rapier[1]
            ),
            format!("the box's speed at the end: ours {box_speed_ours:.2e} m/s, rapier {box_speed_rapier:.2e} m/s"),
        ],
    })
}

/// [N m] the torques that hold the arm at `q` with the box of `mass` \[kg\] resting
/// with its centre at `box_centre` \[m, world\]: the arm's gravity torques (RNEA at
/// rest) plus the box's weight times its lever about each joint's axis (both hinges
/// are about y and gravity is along −z, so the lever is the box centre's x minus the
/// joint's).
fn statics(model: &lagrange::Model, q: &DVector<f64>, box_centre: &Vector3<f64>, mass: f64) -> DVector<f64> {
    let mut data = lagrange::Data::new(model);
    let zero = DVector::zeros(model.nv());
    let mut tau = lagrange::rnea(model, &mut data, q, &zero, &zero).clone();
    lagrange::forward_kinematics(model, &mut data, q);
    let weight = -model.gravity().z * mass;
    for k in 0..model.nv() {
        tau[k] -= weight * (box_centre.x - data.x_world_body[k + 1].translation.x);
    }
    tau
}

/// [N m] the mean of `samples` and the largest deviation from it, per joint.
fn mean_and_spread(samples: &[DVector<f64>]) -> (DVector<f64>, DVector<f64>) {
    let n = samples.len() as f64;
    let mean = samples.iter().fold(DVector::zeros(2), |m, s| m + s) / n;
    let spread =
        samples.iter().fold(DVector::zeros(2), |m: DVector<f64>, s| m.zip_map(&(s - &mean), |a, d| a.max(d.abs())));
    (mean, spread)
}
