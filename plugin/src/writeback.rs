//! Results out: joint states, actuator outputs and link poses.

use bevy::ecs::system::Query;
use bevy::transform::components::Transform;

use crate::convert::to_bevy;
use crate::interpolation::StepPoses;
use crate::{Actuators, JointState, RobotLink, RobotSimulation};

/// Copies each robot's state into [`JointState`] and [`Actuators`], in parallel.
pub(crate) fn write_joint_states(mut robots: Query<(&RobotSimulation, &mut JointState, &mut Actuators)>) {
    robots.par_iter_mut().for_each(|(sim, mut joints, mut actuators)| {
        let state = sim.state();
        let joints = &mut *joints;
        copy(&mut joints.q, state.q.as_slice());
        copy(&mut joints.qd, state.qd.as_slice());
        let actuators = &mut *actuators;
        copy(&mut actuators.torque, sim.simulator().applied_torque().as_slice());
        copy(&mut actuators.current, state.current.as_slice());
    });
}

/// Sets each moving link entity's `Transform` to its body's pose in the model's frame
/// and keeps the pose before it for [`crate::interpolation`] (body 0, the base, stays
/// where it was spawned).
pub(crate) fn write_link_transforms(
    robots: Query<&RobotSimulation>,
    mut links: Query<(&RobotLink, &mut Transform, &mut StepPoses)>,
) {
    links.par_iter_mut().for_each(|(link, mut transform, mut poses)| {
        if link.body == 0 {
            return;
        }
        if let Some(pose) = robots.get(link.robot).ok().and_then(|sim| sim.body_pose(link.body)) {
            let pose = to_bevy(pose);
            poses.push(pose);
            *transform = pose;
        }
    });
}

/// `to` = `from`, reusing `to`'s buffer.
fn copy(to: &mut Vec<f64>, from: &[f64]) {
    to.clear();
    to.extend_from_slice(from);
}
