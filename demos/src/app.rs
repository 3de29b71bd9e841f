//! The app every demo starts from: a 1280 × 720 window with the stage, orbit
//! camera, panel and keyboard drive, or (with `--headless`) no window and no
//! renderer at all; plus the scripted-run harness.

use bevy::prelude::*;
use bevy::window::WindowResolution;

use crate::args::HarnessArgs;
use crate::bodies::BodyVisualsPlugin;
use crate::camera::{OrbitCamera, OrbitCameraPlugin};
use crate::drive::DrivePlugin;
use crate::harness::HarnessPlugin;
use crate::panel::{PanelPlugin, PanelText};
use crate::scene::StagePlugin;

/// \[pixels\] window size (also the size of every screenshot).
pub const WINDOW_SIZE: (u32, u32) = (1280, 720);

/// \[Hz\] the physics rate of every demo (`Time<Fixed>`): a 2 ms RK4 step.
pub const PHYSICS_HZ: f64 = 500.0;

/// How a demo wants its window laid out.
#[derive(Clone, Debug)]
pub struct DemoSetup {
    /// Window title and the panel's first line.
    pub title: String,
    /// Where the camera starts.
    pub camera: OrbitCamera,
    /// \[m\] side of the ground plate.
    pub ground_size: f32,
}

/// An app for `setup` and `args`, without the Lagrange plugin (each demo adds it
/// with its own settings) and without robots.
pub fn demo_app(setup: &DemoSetup, args: &HarnessArgs) -> App {
    let mut app = App::new();
    if args.headless {
        app.add_plugins((MinimalPlugins, AssetPlugin::default(), TransformPlugin));
    } else {
        let window = Window {
            title: setup.title.clone(),
            resolution: WindowResolution::new(WINDOW_SIZE.0, WINDOW_SIZE.1),
            ..default()
        };
        app.add_plugins(DefaultPlugins.set(WindowPlugin { primary_window: Some(window), ..default() }))
            .add_plugins((
                OrbitCameraPlugin,
                PanelPlugin { visible: !args.no_panel },
                DrivePlugin,
                BodyVisualsPlugin,
                StagePlugin { ground_size: setup.ground_size },
                bevy_lagrange::LagrangeDebugPlugin,
                MeshPickingPlugin,
                bevy_lagrange::LagrangeDragPlugin::default(),
            ))
            .insert_resource(PanelText { title: setup.title.clone(), ..default() })
            .insert_resource(StartCamera(setup.camera))
            .add_systems(Startup, spawn_camera);
    }
    app.insert_resource(Time::<Fixed>::from_hz(PHYSICS_HZ)).add_plugins(HarnessPlugin { args: args.clone() });
    app
}

/// Core steps per fixed step in the demos with contact (1 ms each at [`PHYSICS_HZ`]).
pub const CONTACT_SUBSTEPS: u32 = 2;

/// Adds the Lagrange plugin with a ground at y = 0 ([`CONTACT_SUBSTEPS`] per fixed
/// step) and contact gizmos on: the demos whose robots touch the world.
pub fn add_world(app: &mut App) {
    app.add_plugins(bevy_lagrange::LagrangePlugin::new().with_ground(0.0).with_substeps(CONTACT_SUBSTEPS));
    show_gizmos(app, |gizmos| gizmos.contacts = true);
}

/// Switches on the Lagrange gizmos `change` asks for (only in a window: headless,
/// there is no debug drawing).
pub fn show_gizmos(app: &mut App, change: impl FnOnce(&mut bevy_lagrange::LagrangeGizmos)) {
    if let Some(mut store) = app.world_mut().get_resource_mut::<GizmoConfigStore>() {
        change(store.config_mut::<bevy_lagrange::LagrangeGizmos>().1);
    }
}

/// The camera a demo starts with.
#[derive(Resource, Clone, Copy, Debug)]
struct StartCamera(OrbitCamera);

/// Spawns the 3D camera at its orbit view.
fn spawn_camera(mut commands: Commands, start: Res<StartCamera>) {
    commands.spawn((Camera3d::default(), start.0, start.0.transform()));
}
