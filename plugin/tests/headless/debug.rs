//! The debug plugin draws its gizmo config group's switches, for every robot, and
//! nothing when they are off; the simulation plugin alone draws nothing.

use std::any::TypeId;

use bevy::gizmos::{GizmoAsset, GizmoHandles, GizmoPlugin};
use bevy::mesh::skinning::SkinnedMeshInverseBindposes;
use bevy::prelude::*;
use bevy_lagrange::{BuiltinRobot, LagrangeDebugPlugin, LagrangeGizmos, LagrangePlugin};

use crate::common::{app_with, assets, until_spawned};

/// Line-segment end points the group drew in the last frame.
fn drawn(app: &App) -> usize {
    let handles = app.world().resource::<GizmoHandles>();
    let Some(Some(handle)) = handles.handles().get(&TypeId::of::<LagrangeGizmos>()) else { return 0 };
    app.world().resource::<Assets<GizmoAsset>>().get(handle).map_or(0, |a| a.buffer().list_positions.len())
}

/// Bevy's gizmo plugin (under `MinimalPlugins`, with the mesh asset type its skinned-mesh
/// bounds read, as `DefaultPlugins` registers them).
fn gizmos(app: &mut App) {
    app.init_asset::<Mesh>().init_asset::<SkinnedMeshInverseBindposes>().add_plugins(GizmoPlugin);
}

/// An app with the gizmo and debug plugins, `robots` Puma 560s, `switches` on.
fn app_drawing(robots: usize, switches: LagrangeGizmos) -> App {
    let mut app = app_with(&assets(), (gizmos, LagrangePlugin::new(), LagrangeDebugPlugin), 1e-3);
    app.insert_gizmo_config(switches, GizmoConfig::default());
    for i in 0..robots {
        let robot =
            app.world_mut().spawn((BuiltinRobot("puma560".into()), Transform::from_xyz(i as f32, 0.0, 0.0))).id();
        until_spawned(&mut app, robot);
    }
    for _ in 0..3 {
        app.update();
    }
    app
}

#[test]
fn the_debug_plugin_draws_what_its_config_group_asks_for_every_robot() {
    let frames = LagrangeGizmos { frames: true, ..default() };
    let one = drawn(&app_drawing(1, frames));
    assert!(one > 0, "link frames drawn");
    assert_eq!(drawn(&app_drawing(2, frames)), 2 * one, "two robots, twice the lines");
    let more = LagrangeGizmos { frames: true, joint_axes: true, torques: true, centers_of_mass: true, ..default() };
    assert!(drawn(&app_drawing(1, more)) > one, "axes, torques and centres of mass add lines");
    assert_eq!(drawn(&app_drawing(1, LagrangeGizmos::default())), 0, "all off by default");

    // The group's GizmoConfig switches it all off.
    let mut app = app_drawing(1, frames);
    app.world_mut().resource_mut::<GizmoConfigStore>().config_mut::<LagrangeGizmos>().0.enabled = false;
    app.update();
    assert_eq!(drawn(&app), 0, "the group disabled");
}

#[test]
fn the_simulation_plugin_alone_has_no_debug_drawing() {
    let app = app_with(&assets(), (gizmos, LagrangePlugin::new()), 1e-3);
    assert!(app.world().resource::<GizmoConfigStore>().get_config::<LagrangeGizmos>().is_none());
}
