//! The orbit camera: left drag turns around the focus point (unless it started on a
//! robot's link, which it then drags: `bevy_lagrange::LagrangeDragPlugin`), right (or
//! middle) drag pans it, the wheel zooms; `Home` goes back to the start view.

use bevy::input::mouse::{AccumulatedMouseMotion, AccumulatedMouseScroll, MouseScrollUnit};
use bevy::prelude::*;

/// A camera that looks at `focus` from `radius` away, at the given yaw and pitch
/// (Bevy's Y-up world).
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct OrbitCamera {
    /// \[m\] the point looked at.
    pub focus: Vec3,
    /// \[m\] distance from the focus.
    pub radius: f32,
    /// \[rad\] turn about the world's Y axis (0: looking along −Z).
    pub yaw: f32,
    /// \[rad\] elevation above the horizontal plane (positive: looking down).
    pub pitch: f32,
    /// The view `Home` returns to.
    pub home: OrbitView,
}

/// The parameters of one view of an [`OrbitCamera`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitView {
    /// \[m\] focus point.
    pub focus: Vec3,
    /// \[m\] distance.
    pub radius: f32,
    /// \[rad\] yaw.
    pub yaw: f32,
    /// \[rad\] pitch.
    pub pitch: f32,
}

impl OrbitCamera {
    /// A camera at this view, which is also its home.
    pub fn new(focus: Vec3, radius: f32, yaw: f32, pitch: f32) -> Self {
        Self { focus, radius, yaw, pitch, home: OrbitView { focus, radius, yaw, pitch } }
    }

    /// The camera's transform: at `radius` from `focus`, looking at it.
    pub fn transform(&self) -> Transform {
        let rotation = Quat::from_euler(EulerRot::YXZ, self.yaw, -self.pitch, 0.0);
        Transform::from_translation(self.focus + rotation * Vec3::Z * self.radius).looking_at(self.focus, Vec3::Y)
    }
}

/// \[rad/pixel\] turn per pixel of mouse drag.
const TURN_PER_PIXEL: f32 = 0.005;
/// Zoom factor per wheel line.
const ZOOM_PER_LINE: f32 = 0.1;

/// Drives every [`OrbitCamera`] from the mouse and keeps its `Transform` in step.
pub struct OrbitCameraPlugin;

impl Plugin for OrbitCameraPlugin {
    fn build(&self, app: &mut App) {
        app.add_systems(Update, orbit);
    }
}

/// Applies this frame's mouse drag and wheel to the cameras.
fn orbit(
    mut cameras: Query<(&mut OrbitCamera, &mut Transform)>,
    buttons: Option<Res<ButtonInput<MouseButton>>>,
    keys: Option<Res<ButtonInput<KeyCode>>>,
    motion: Option<Res<AccumulatedMouseMotion>>,
    scroll: Option<Res<AccumulatedMouseScroll>>,
    grab: Option<Res<bevy_lagrange::LinkGrab>>,
) {
    let dragging_a_link = grab.is_some_and(|g| g.robot().is_some());
    let delta = motion.map_or(Vec2::ZERO, |m| m.delta);
    let lines = scroll.map_or(0.0, |s| match s.unit {
        MouseScrollUnit::Line => s.delta.y,
        MouseScrollUnit::Pixel => s.delta.y / 40.0,
    });
    let pressed = |b| buttons.as_ref().is_some_and(|buttons| buttons.pressed(b));
    let home = keys.is_some_and(|k| k.just_pressed(KeyCode::Home));
    for (mut camera, mut transform) in &mut cameras {
        if home {
            let view = camera.home;
            *camera =
                OrbitCamera { focus: view.focus, radius: view.radius, yaw: view.yaw, pitch: view.pitch, home: view };
        }
        if pressed(MouseButton::Left) && !dragging_a_link {
            camera.yaw -= delta.x * TURN_PER_PIXEL;
            camera.pitch = (camera.pitch + delta.y * TURN_PER_PIXEL).clamp(-1.5, 1.5);
        }
        if pressed(MouseButton::Right) || pressed(MouseButton::Middle) {
            let scale = camera.radius * 0.0015;
            let right = transform.right().as_vec3();
            let up = transform.up().as_vec3();
            camera.focus += (-delta.x * right + delta.y * up) * scale;
        }
        if lines != 0.0 {
            camera.radius = (camera.radius * (1.0 - ZOOM_PER_LINE * lines)).clamp(0.05, 500.0);
        }
        let wanted = camera.transform();
        if *transform != wanted {
            *transform = wanted;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_camera_looks_at_its_focus_from_its_radius() {
        let camera = OrbitCamera::new(Vec3::new(1.0, 0.5, 0.0), 4.0, 0.7, 0.4);
        let t = camera.transform();
        assert!((t.translation.distance(camera.focus) - 4.0).abs() < 1e-5);
        let to_focus = (camera.focus - t.translation).normalize();
        assert!(t.forward().as_vec3().dot(to_focus) > 0.99999);
        assert!(t.translation.y > camera.focus.y, "a positive pitch looks down");
    }
}
