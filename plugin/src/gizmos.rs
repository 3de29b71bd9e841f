//! Debug drawing as its own plugin and gizmo config group: link frames, centres of
//! mass, joint axes, joint torques, contacts, loop closures and drag springs.

use bevy::app::{App, Plugin, PostUpdate};
use bevy::color::Color;
use bevy::ecs::schedule::IntoScheduleConfigs;
use bevy::ecs::system::Query;
use bevy::gizmos::config::GizmoConfigGroup;
use bevy::gizmos::gizmos::Gizmos;
use bevy::gizmos::{AppGizmoBuilder, GizmoPlugin};
use bevy::math::{Isometry3d, Vec3};
use bevy::reflect::Reflect;
use bevy::transform::TransformSystems;
use bevy::transform::components::GlobalTransform;

use crate::convert::vec3;
use crate::{Actuators, LinkDrag, RobotContacts, RobotLink, RobotRoot, RobotSimulation};

/// Draws [`LagrangeGizmos`] for every robot, in `PostUpdate` after transform
/// propagation. Needs Bevy's `GizmoPlugin` (part of `DefaultPlugins`), added before it.
///
/// ```no_run
/// # use bevy::prelude::*;
/// # use bevy_lagrange::{LagrangeDebugPlugin, LagrangeGizmos, LagrangePlugin};
/// App::new()
///     .add_plugins((DefaultPlugins, LagrangePlugin::new(), LagrangeDebugPlugin))
///     .insert_gizmo_config(LagrangeGizmos { frames: true, ..default() }, GizmoConfig::default());
/// // At run time: `ResMut<GizmoConfigStore>`, `store.config_mut::<LagrangeGizmos>()`.
/// ```
#[derive(Clone, Copy, Debug, Default)]
pub struct LagrangeDebugPlugin;

impl Plugin for LagrangeDebugPlugin {
    fn build(&self, app: &mut App) {
        if !app.is_plugin_added::<GizmoPlugin>() {
            panic!("LagrangeDebugPlugin needs Bevy's GizmoPlugin: add it (or DefaultPlugins) before it");
        }
        app.register_type::<LagrangeGizmos>().init_gizmo_group::<LagrangeGizmos>().add_systems(
            PostUpdate,
            (draw_robots, draw_contacts, draw_loops, draw_drags).after(TransformSystems::Propagate),
        );
    }
}

/// The gizmo config group of [`LagrangeDebugPlugin`]: which gizmos it draws for every
/// robot (all off by default but the drag springs). Its `GizmoConfig` (in Bevy's
/// `GizmoConfigStore`) switches them all off, sets the line width and the render layers.
#[derive(GizmoConfigGroup, Reflect, Clone, Copy, Debug, PartialEq, Eq)]
pub struct LagrangeGizmos {
    /// Each body's frame: x red, y green, z blue, 0.1 m long (model units, before the
    /// robot entity's scale).
    pub frames: bool,
    /// A 2 cm ball at each moving body's centre of mass (merged links included).
    pub centers_of_mass: bool,
    /// Each joint's axis, a yellow line 0.3 m long through the joint's origin.
    pub joint_axes: bool,
    /// Each joint's actuator torque (or force) of the last step as an arrow along its
    /// axis: green positive, red negative, 0.25 m at the joint's effort limit (or at
    /// the robot's largest torque when the joint has none).
    pub torques: bool,
    /// Each contact of the last step ([`RobotContacts`]): a 1 cm cyan ball at its point
    /// and an arrow of its force on the robot, 1 cm per N.
    pub contacts: bool,
    /// Each loop closure: a 1.5 cm magenta ball where the cut joint closes the loop
    /// (frame B's origin), its axis as a magenta line 8 cm long through frame A, and a
    /// red line from A to B when they are apart.
    pub loops: bool,
    /// Each [`LinkDrag`] spring (a link dragged with the mouse): an orange line from
    /// the grabbed point to the target and a 1 cm ball at the target. On by default.
    pub drags: bool,
}

impl Default for LagrangeGizmos {
    fn default() -> Self {
        Self {
            frames: false,
            centers_of_mass: false,
            joint_axes: false,
            torques: false,
            contacts: false,
            loops: false,
            drags: true,
        }
    }
}

/// \[m\] length of a frame's axes.
const FRAME: f32 = 0.1;
/// \[m\] radius of a centre-of-mass ball.
const COM: f32 = 0.02;
/// \[m\] half length of a joint axis.
const AXIS: f32 = 0.15;
/// \[m\] length of a torque arrow at the reference torque.
const TORQUE: f32 = 0.25;

/// \[m\] radius of a loop closure's ball.
const CLOSURE: f32 = 0.015;
/// \[m\] half length of a loop closure's axis (linkages are often small: a wrist's
/// closures are centimetres apart).
const CLOSURE_AXIS: f32 = 0.04;

/// \[m\] radius of a drag target's ball.
const DRAG_TARGET: f32 = 0.01;

/// \[m\] radius of a contact ball.
const CONTACT: f32 = 0.01;
/// \[m/N\] length of a contact force's arrow per newton.
const CONTACT_FORCE: f32 = 0.01;

/// Draws each robot's contacts, in the model's frame shown by its root, when
/// [`LagrangeGizmos::contacts`] is on.
fn draw_contacts(
    mut gizmos: Gizmos<LagrangeGizmos>,
    roots: Query<(&RobotRoot, &GlobalTransform)>,
    robots: Query<&RobotContacts>,
) {
    if !gizmos.config_ext.contacts {
        return;
    }
    let color = Color::srgb(0.1, 0.9, 0.95);
    for (root, global) in &roots {
        let Ok(contacts) = robots.get(root.robot) else { continue };
        for contact in &contacts.0 {
            let point = global.transform_point(vec3(&contact.point));
            let tip = global.transform_point(vec3(&contact.point) + CONTACT_FORCE * vec3(&contact.force));
            gizmos.sphere(Isometry3d::from_translation(point), CONTACT, color);
            gizmos.arrow(point, tip, color);
        }
    }
}

/// Draws each robot's loop closures, in the model's frame shown by its root, when
/// [`LagrangeGizmos::loops`] is on.
fn draw_loops(
    mut gizmos: Gizmos<LagrangeGizmos>,
    roots: Query<(&RobotRoot, &GlobalTransform)>,
    robots: Query<&RobotSimulation>,
) {
    if !gizmos.config_ext.loops {
        return;
    }
    let color = Color::srgb(0.95, 0.2, 0.85);
    for (root, global) in &roots {
        let Ok(sim) = robots.get(root.robot) else { continue };
        for (l, (a, b)) in sim.model().loops().iter().zip(sim.loop_frames()) {
            let (p_a, p_b) =
                (global.transform_point(vec3(&a.translation)), global.transform_point(vec3(&b.translation)));
            gizmos.sphere(Isometry3d::from_translation(p_b), CLOSURE, color);
            if !matches!(l.kind(), lagrange::LoopKind::Spherical | lagrange::LoopKind::Weld) {
                let axis = vec3(&(a.rotation * l.axis.into_inner()));
                let through = |s: f32| global.transform_point(vec3(&a.translation) + s * axis);
                gizmos.line(through(-CLOSURE_AXIS), through(CLOSURE_AXIS), color);
            }
            if p_a.distance(p_b) > 1e-4 {
                gizmos.line(p_a, p_b, Color::srgb(1.0, 0.1, 0.1));
            }
        }
    }
}

/// Draws each [`LinkDrag`] spring, from the grabbed point on its link to its target,
/// when [`LagrangeGizmos::drags`] is on.
fn draw_drags(
    mut gizmos: Gizmos<LagrangeGizmos>,
    links: Query<(&RobotLink, &GlobalTransform)>,
    drags: Query<&LinkDrag>,
) {
    if !gizmos.config_ext.drags || drags.is_empty() {
        return;
    }
    let color = Color::srgb(1.0, 0.55, 0.0);
    for (link, global) in &links {
        let Ok(drag) = drags.get(link.robot) else { continue };
        if drag.body == link.body {
            gizmos.line(global.transform_point(drag.point_in_body.as_vec3()), drag.target, color);
            gizmos.sphere(Isometry3d::from_translation(drag.target), DRAG_TARGET, color);
        }
    }
}

/// Draws the link frames, centres of mass, joint axes and torques [`LagrangeGizmos`]
/// asks for.
fn draw_robots(
    mut gizmos: Gizmos<LagrangeGizmos>,
    links: Query<(&RobotLink, &GlobalTransform)>,
    robots: Query<(&RobotSimulation, &Actuators)>,
) {
    let settings = *gizmos.config_ext;
    if !(settings.frames || settings.centers_of_mass || settings.joint_axes || settings.torques) {
        return;
    }
    for (link, global) in &links {
        let Ok((sim, actuators)) = robots.get(link.robot) else { continue };
        let model = sim.model();
        let at = |p: Vec3| global.transform_point(p);
        if settings.frames {
            gizmos.axes(*global, FRAME);
        }
        let inertia = model.inertia(link.body);
        if settings.centers_of_mass && link.body > 0 && inertia.mass > 0.0 {
            gizmos.sphere(Isometry3d::from_translation(at(vec3(&inertia.com()))), COM, Color::srgb(0.9, 0.2, 0.9));
        }
        if link.body == 0 {
            continue;
        }
        let joint = model.joint(link.body);
        if !joint.kind.is_scalar() {
            // A spherical joint or a floating base has no axis and no actuator.
            continue;
        }
        let axis = vec3(&joint.axis.into_inner());
        if settings.joint_axes {
            gizmos.line(at(-AXIS * axis), at(AXIS * axis), Color::srgb(1.0, 0.85, 0.1));
        }
        let k = model.idx_v(link.body - 1);
        let torque = actuators.torque.get(k).copied().unwrap_or(0.0);
        if settings.torques && torque != 0.0 {
            let largest = actuators.torque.iter().fold(0.0_f64, |m, t| m.max(t.abs()));
            let reference = joint.effort_limit.filter(|l| *l > 0.0).unwrap_or(largest);
            let length = TORQUE * (torque / reference) as f32;
            let color = if torque > 0.0 { Color::srgb(0.1, 0.8, 0.2) } else { Color::srgb(0.9, 0.15, 0.1) };
            gizmos.arrow(at(Vec3::ZERO), at(length * axis), color);
        }
    }
}
