//! Transform interpolation: link poses blended between the last two fixed steps, so that
//! motion is smooth when the frame rate and the physics rate differ.
//!
//! Each [`crate::LagrangeSystems::Writeback`] sets a link's `Transform` to its new pose
//! (exact inside the fixed schedule) and keeps the pose before it; after the fixed main
//! loop, every frame, the link's `Transform` is the pose between them at
//! `Time<Fixed>::overstep_fraction()` (the previous pose at a step instant, the new one
//! a whole step later): what is drawn lags the physics by one step, as avian's
//! transform interpolation does.

use bevy::ecs::change_detection::DetectChangesMut;
use bevy::ecs::component::Component;
use bevy::ecs::query::With;
use bevy::ecs::reflect::ReflectComponent;
use bevy::ecs::resource::Resource;
use bevy::ecs::system::{Query, Res};
use bevy::reflect::Reflect;
use bevy::time::{Fixed, Time};
use bevy::transform::components::Transform;

use crate::RobotLink;

/// On a robot entity: its links show each fixed step's pose as it is, not blended
/// between steps (see [`crate::LagrangePlugin::with_interpolation`]).
#[derive(Component, Reflect, Clone, Copy, Debug, Default, PartialEq, Eq)]
#[reflect(Component, Debug, PartialEq, Clone)]
pub struct NoInterpolation;

/// Whether link transforms are blended between fixed steps (the plugin's choice:
/// [`crate::LagrangePlugin::with_interpolation`]).
#[derive(Resource, Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Interpolation(pub(crate) bool);

/// A link's poses at the last two fixed steps (model frame, as its `Transform`).
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub(crate) struct StepPoses {
    pub(crate) previous: Transform,
    pub(crate) current: Transform,
}

impl StepPoses {
    /// Both poses at `pose` (a link just spawned).
    pub(crate) fn at(pose: Transform) -> Self {
        Self { previous: pose, current: pose }
    }

    /// A new step's `pose`: the current one becomes the previous.
    pub(crate) fn push(&mut self, pose: Transform) {
        self.previous = self.current;
        self.current = pose;
    }

    /// The pose a fraction `s` ∈ [0, 1] of a step after the previous one: positions
    /// linear, rotations along the shortest arc (`slerp`); the step poses themselves, bit
    /// for bit, at 0 and 1.
    pub(crate) fn at_fraction(&self, s: f32) -> Transform {
        if s <= 0.0 {
            return self.previous;
        }
        if s >= 1.0 {
            return self.current;
        }
        Transform {
            translation: self.previous.translation.lerp(self.current.translation, s),
            rotation: self.previous.rotation.slerp(self.current.rotation, s),
            scale: self.current.scale,
        }
    }
}

/// Sets each link's `Transform` between its last two step poses, at the fixed clock's
/// overstep fraction (robots with [`NoInterpolation`] keep the step's pose).
pub(crate) fn interpolate_links(
    enabled: Res<Interpolation>,
    time: Res<Time<Fixed>>,
    opted_out: Query<(), With<NoInterpolation>>,
    mut links: Query<(&RobotLink, &StepPoses, &mut Transform)>,
) {
    if !enabled.0 {
        return;
    }
    let s = time.overstep_fraction().clamp(0.0, 1.0);
    links.par_iter_mut().for_each(|(link, poses, mut transform)| {
        let pose = if opted_out.contains(link.robot) { poses.current } else { poses.at_fraction(s) };
        transform.set_if_neq(pose);
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use bevy::math::{Quat, Vec3};

    #[test]
    fn fractions_run_from_the_previous_pose_to_the_current_one() {
        let a = Transform::from_xyz(0.0, 1.0, 2.0).with_rotation(Quat::from_rotation_z(0.2));
        let b = Transform::from_xyz(1.0, 1.0, 0.0).with_rotation(Quat::from_rotation_z(0.8));
        let mut poses = StepPoses::at(a);
        poses.push(b);
        assert_eq!(poses.at_fraction(0.0), a);
        assert_eq!(poses.at_fraction(1.0), b);
        let half = poses.at_fraction(0.5);
        assert!((half.translation - Vec3::new(0.5, 1.0, 1.0)).length() < 1e-6);
        assert!(half.rotation.angle_between(Quat::from_rotation_z(0.5)) < 1e-6);
    }
}
