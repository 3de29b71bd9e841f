//! A spring that pulls a point of a link towards a target: what dragging a link with
//! the mouse applies (`LagrangeDragPlugin`, feature `picking`), and what a game can
//! apply itself.

use bevy::ecs::change_detection::{DetectChanges, Ref};
use bevy::ecs::component::Component;
use bevy::ecs::reflect::ReflectComponent;
use bevy::ecs::system::Query;
use bevy::log::warn;
use bevy::math::{DVec3, Vec3};
use bevy::reflect::Reflect;
use bevy::transform::components::GlobalTransform;
use nalgebra::Vector3;

use crate::{RobotRoot, RobotSimulation};

/// Pulls a point of one link of this robot towards `target` with a spring and a
/// damper, as MuJoCo's viewer perturbs a body: put it on the robot entity (beside
/// [`crate::Robot`]); remove it to let go. At the start of each fixed step the force
/// on the point is
///
/// F = `stiffness` · (target − p) − `damping` · ṗ
///
/// (p the grabbed point, ṗ its velocity), applied as a wrench on the link for the
/// step's core steps; the joints feel Jᵀ F, J the point's Jacobian.
/// [`RobotSimulation::drag_pull`] reports what was applied.
#[derive(Component, Reflect, Clone, Copy, Debug, PartialEq)]
#[reflect(Component, Debug, PartialEq, Clone)]
pub struct LinkDrag {
    /// The dragged body ([`crate::RobotLink::body`]; 0, the base welded to the world,
    /// cannot be dragged).
    pub body: usize,
    /// \[m\] The grabbed point in the body's frame (the link entity's local frame).
    pub point_in_body: DVec3,
    /// \[m\] Where the point is pulled, in Bevy's world frame.
    pub target: Vec3,
    /// \[N/m\] The spring's stiffness.
    pub stiffness: f64,
    /// \[N s/m\] The damper's coefficient on the point's velocity.
    pub damping: f64,
}

impl LinkDrag {
    /// A spring of `stiffness` and `damping` that makes the robot's whole mass `mass`
    /// \[kg\] a critically damped oscillator of `frequency` \[rad/s\] (k = m ω²,
    /// c = 2 m ω): the mouse drag's spring.
    pub fn critically_damped(body: usize, point_in_body: DVec3, target: Vec3, mass: f64, frequency: f64) -> Self {
        Self { body, point_in_body, target, stiffness: mass * frequency * frequency, damping: 2.0 * mass * frequency }
    }
}

/// The spring force a [`LinkDrag`] applied in the last fixed step, in the model's
/// frame (z up for URDF, below the robot's [`RobotRoot`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DragPull {
    /// The dragged body.
    pub body: usize,
    /// \[m\] The grabbed point at the step's start, model frame.
    pub point: Vector3<f64>,
    /// \[m\] The target, model frame.
    pub target: Vector3<f64>,
    /// \[N\] The force on the point, model frame.
    pub force: Vector3<f64>,
}

/// Gives each spawned robot the pull of its [`LinkDrag`] (or none, once it is
/// removed), computed from its state at the start of this step.
/// A drag on a body the robot cannot be pulled by (the base, or past its last body) is
/// logged when it is added or changed, and pulls nothing.
pub(crate) fn apply_link_drags(
    roots: Query<(&RobotRoot, &GlobalTransform)>,
    mut robots: Query<(&mut RobotSimulation, Option<Ref<LinkDrag>>)>,
) {
    for (root, root_global) in &roots {
        let Ok((mut sim, drag)) = robots.get_mut(root.robot) else { continue };
        let pull = drag.and_then(|drag| {
            let target = root_global.affine().inverse().transform_point3(drag.target).as_dvec3();
            let pull = sim.spring_pull(&drag, Vector3::new(target.x, target.y, target.z));
            if pull.is_none() && drag.is_changed() {
                warn!(
                    "robot `{}` ({}): LinkDrag on body {} ignored: it can pull bodies 1 to {}",
                    sim.model().name(),
                    root.robot,
                    drag.body,
                    sim.model().n_bodies() - 1
                );
            }
            pull
        });
        sim.set_drag_pull(pull);
    }
}
