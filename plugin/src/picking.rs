//! Dragging a link with the mouse: `bevy_picking`'s drag events on a link's meshes
//! become a [`LinkDrag`] spring from the grabbed point to the pointer.

use bevy::app::{App, Plugin};
use bevy::camera::Camera;
use bevy::ecs::entity::Entity;
use bevy::ecs::hierarchy::ChildOf;
use bevy::ecs::observer::On;
use bevy::ecs::reflect::ReflectResource;
use bevy::ecs::resource::Resource;
use bevy::ecs::system::{Commands, Query, Res, ResMut};
use bevy::math::Vec3;
use bevy::math::primitives::InfinitePlane3d;
use bevy::picking::events::{Drag, DragEnd, DragStart, Pointer};
use bevy::picking::pointer::PointerButton;
use bevy::reflect::Reflect;
use bevy::transform::components::GlobalTransform;

use crate::{LinkDrag, RobotLink, RobotSimulation};

/// Lets the user drag a robot's link with the primary mouse button, as MuJoCo's viewer
/// perturbs a body: pressing on a link's mesh grabs that point, and while the button
/// is held a [`LinkDrag`] spring pulls it towards the pointer, on the plane through the
/// grabbed point that faces the camera. Letting go removes the spring. The spring makes
/// the robot's whole mass a critically damped oscillator of `frequency` (k = m ω²,
/// c = 2 m ω). [`crate::LagrangeDebugPlugin`] draws it as a line.
///
/// Needs Bevy's picking (in `DefaultPlugins` with the `bevy_picking` feature) and a
/// backend that hits meshes: add `bevy::picking::mesh_picking::MeshPickingPlugin`.
/// [`LinkGrab`] tells other input systems (an orbit camera) that a link is held.
#[derive(Debug, Clone, Copy)]
pub struct LagrangeDragPlugin {
    /// \[rad/s\] The spring's natural frequency with the robot's whole mass.
    pub frequency: f64,
}

impl Default for LagrangeDragPlugin {
    fn default() -> Self {
        Self { frequency: 10.0 }
    }
}

/// The link being dragged with the mouse, if any ([`LagrangeDragPlugin`]).
#[derive(Resource, Reflect, Clone, Copy, Debug, PartialEq)]
#[reflect(Resource, Debug, PartialEq, Clone)]
pub struct LinkGrab {
    held: Option<Held>,
    /// \[rad/s\] The spring's natural frequency (from the plugin).
    frequency: f64,
}

/// A grabbed link: its robot, the camera it was grabbed through and the plane the
/// pointer drags its point in.
#[derive(Reflect, Clone, Copy, Debug, PartialEq)]
struct Held {
    robot: Entity,
    camera: Entity,
    /// \[m\] A point of the plane (the grabbed point when grabbed), Bevy's world frame.
    plane_point: Vec3,
    /// The plane's normal (the camera's view direction when grabbed).
    plane_normal: Vec3,
}

impl LinkGrab {
    /// The robot whose link is held, if one is.
    pub fn robot(&self) -> Option<Entity> {
        self.held.map(|h| h.robot)
    }
}

impl Plugin for LagrangeDragPlugin {
    fn build(&self, app: &mut App) {
        app.register_type::<LinkGrab>()
            .insert_resource(LinkGrab { held: None, frequency: self.frequency })
            .add_observer(grab_link)
            .add_observer(drag_link)
            .add_observer(release_link);
    }
}

/// A primary-button drag starting on a link's mesh (or the link) grabs the hit point.
fn grab_link(
    mut event: On<Pointer<DragStart>>,
    parents: Query<&ChildOf>,
    links: Query<(&RobotLink, &GlobalTransform)>,
    robots: Query<&RobotSimulation>,
    cameras: Query<&GlobalTransform>,
    mut grab: ResMut<LinkGrab>,
    mut commands: Commands,
) {
    let target = event.entity;
    let Some((link, link_global)) =
        std::iter::once(target).chain(parents.iter_ancestors(target)).find_map(|e| links.get(e).ok())
    else {
        return;
    };
    event.propagate(false);
    let (hit, camera) = (event.event.hit.position, event.event.hit.camera);
    let (Some(hit), PointerButton::Primary, Ok(sim)) = (hit, event.event.button, robots.get(link.robot)) else {
        return;
    };
    if link.body == 0 {
        return;
    }
    let point_in_body = link_global.affine().inverse().transform_point3(hit).as_dvec3();
    let mass = sim.model().total_mass();
    commands.entity(link.robot).insert(LinkDrag::critically_damped(
        link.body,
        point_in_body,
        hit,
        mass,
        grab.frequency,
    ));
    let plane_normal = cameras.get(camera).map_or(Vec3::NEG_Z, |c| c.forward().as_vec3());
    grab.held = Some(Held { robot: link.robot, camera, plane_point: hit, plane_normal });
}

/// While the button is held, the target follows the pointer on the grab's plane.
fn drag_link(
    mut event: On<Pointer<Drag>>,
    grab: Res<LinkGrab>,
    cameras: Query<(&Camera, &GlobalTransform)>,
    mut drags: Query<&mut LinkDrag>,
) {
    let Some(held) = grab.held else { return };
    event.propagate(false);
    let Ok((camera, camera_global)) = cameras.get(held.camera) else { return };
    let Ok(ray) = camera.viewport_to_world(camera_global, event.pointer_location.position) else { return };
    let Some(distance) = ray.intersect_plane(held.plane_point, InfinitePlane3d::new(held.plane_normal)) else {
        return;
    };
    if let Ok(mut drag) = drags.get_mut(held.robot) {
        drag.target = ray.get_point(distance);
    }
}

/// Letting go removes the spring.
fn release_link(mut event: On<Pointer<DragEnd>>, mut grab: ResMut<LinkGrab>, mut commands: Commands) {
    let Some(held) = grab.held.take() else { return };
    event.propagate(false);
    if let Ok(mut robot) = commands.get_entity(held.robot) {
        robot.remove::<LinkDrag>();
    }
}
