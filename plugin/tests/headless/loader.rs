//! The asset loader's settings change the loaded model; it claims `.simscape.xml` but
//! not every `.xml`; with the renderer's asset types, mesh parts are sub-assets that a
//! reload replaces in place.

use std::path::{Path, PathBuf};

use bevy::asset::LoadState;
use bevy::prelude::*;
use bevy_lagrange::{LagrangePlugin, RobotAsset, RobotLoaderSettings};
use lagrange_cad::check::RepairKind;

#[cfg(feature = "render")]
use crate::common::app_with;
use crate::common::{app, app_on};

/// A fresh folder under the system's temporary folder, removed when dropped.
struct TempFolder(PathBuf);

impl TempFolder {
    fn new(name: &str) -> Self {
        let path = std::env::temp_dir().join(format!("bevy_lagrange_{name}_{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&path);
        std::fs::create_dir_all(&path).unwrap();
        Self(path)
    }
}

impl Drop for TempFolder {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// An ASCII STL tetrahedron with edges `size` long along the axes.
fn tetrahedron(size: f32) -> String {
    let [o, x, y, z] = [[0.0, 0.0, 0.0], [size, 0.0, 0.0], [0.0, size, 0.0], [0.0, 0.0, size]];
    let mut stl = String::from("solid t\n");
    for [a, b, c] in [[o, y, x], [o, x, z], [o, z, y], [x, y, z]] {
        stl += "facet normal 0 0 0\nouter loop\n";
        for v in [a, b, c] {
            stl += &format!("vertex {} {} {}\n", v[0], v[1], v[2]);
        }
        stl += "endloop\nendfacet\n";
    }
    stl + "endsolid t\n"
}

/// `robots/arm.urdf`: one revolute joint whose limits are the wrong way round, and a
/// visual mesh `package://parts/tetra.stl` that lives in `elsewhere/parts/` (not beside
/// the URDF nor in a folder above it).
fn write_arm(folder: &Path) {
    std::fs::create_dir_all(folder.join("robots")).unwrap();
    std::fs::create_dir_all(folder.join("elsewhere/parts")).unwrap();
    std::fs::write(folder.join("elsewhere/parts/tetra.stl"), tetrahedron(0.1)).unwrap();
    let inertial =
        r#"<inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>"#;
    let urdf = format!(
        r#"<robot name="arm">
  <link name="base">{inertial}</link>
  <link name="arm">{inertial}
    <visual><geometry><mesh filename="package://parts/tetra.stl"/></geometry></visual>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="1" upper="-1" effort="10" velocity="1"/>
  </joint>
</robot>"#
    );
    std::fs::write(folder.join("robots/arm.urdf"), urdf).unwrap();
}

/// Updates `app` until `handle` has loaded or failed; whether it loaded.
fn until_loaded(app: &mut App, handle: &UntypedHandle) -> bool {
    for _ in 0..5000 {
        app.update();
        match app.world().resource::<AssetServer>().load_state(handle.id()) {
            LoadState::Loaded => return true,
            LoadState::Failed(_) => return false,
            _ => std::thread::sleep(std::time::Duration::from_micros(200)),
        }
    }
    panic!("the asset neither loaded nor failed");
}

/// Loads `path` with `settings` in a fresh app on `folder`; the asset.
fn load_with(folder: &Path, path: &str, settings: RobotLoaderSettings) -> RobotAsset {
    let mut app = app_on(folder, LagrangePlugin::new(), 1e-3);
    let handle: Handle<RobotAsset> = app
        .world()
        .resource::<AssetServer>()
        .load_builder()
        .with_settings(move |s: &mut RobotLoaderSettings| *s = settings.clone())
        .load(path.to_string());
    assert!(until_loaded(&mut app, &handle.clone().untyped()), "{path} loads");
    app.world().resource::<Assets<RobotAsset>>().get(&handle).unwrap().clone()
}

#[test]
fn loader_settings_change_the_loaded_model() {
    let folder = TempFolder::new("loader_settings");
    write_arm(&folder.0);
    let plain = load_with(&folder.0, "robots/arm.urdf", RobotLoaderSettings::default());
    let settings = RobotLoaderSettings {
        package_paths: vec!["elsewhere".into()],
        repairs: vec![RepairKind::SwapLimits],
        gravity: Some([0.0, 0.0, -1.62]),
        floating_base: true,
        ..default()
    };
    let set = load_with(&folder.0, "robots/arm.urdf", settings);

    // The package folder: the mesh is found only with it.
    let mesh_found = |asset: &RobotAsset| asset.description.meshes().next().is_some();
    assert!(!mesh_found(&plain), "without the package path the mesh is not found");
    assert!(mesh_found(&set), "with it, it is");
    #[cfg(feature = "render")]
    assert_eq!(set.meshes[0][0].indices.len(), 12, "the tetrahedron's four triangles were read");

    // The floating base: nv 1 → 7, q [x y z qx qy qz qw] in front.
    assert_eq!((plain.model().nv(), plain.model().nq()), (1, 1));
    assert!(!plain.model().has_floating_base());
    assert_eq!((set.model().nv(), set.model().nq()), (7, 8));
    assert!(set.model().has_floating_base());

    // The gravity override.
    assert_eq!(plain.model().gravity(), nalgebra::Vector3::new(0.0, 0.0, -9.81));
    assert_eq!(set.model().gravity(), nalgebra::Vector3::new(0.0, 0.0, -1.62));

    // swap-limits: lower > upper turned round (and then enforced).
    let limits = |asset: &RobotAsset| {
        let model = asset.model();
        let k = model.joints().iter().position(|j| j.name == "shoulder").unwrap();
        model.joints()[k].limits.unwrap()
    };
    assert_eq!((limits(&plain).lower, limits(&plain).upper), (1.0, -1.0));
    let repaired = limits(&set);
    assert_eq!((repaired.lower, repaired.upper, repaired.enforced), (-1.0, 1.0, true));
}

#[test]
fn simscape_xml_is_claimed_by_its_own_extension_or_by_the_asset_type() {
    let mut app = app(LagrangePlugin::new(), 1e-3);
    let server = app.world().resource::<AssetServer>().clone();
    // An untyped load of a plain `.xml` finds no loader: not every XML file is a robot.
    let untyped = server.load_builder().load_untyped("fourbar/fourbar.xml");
    assert!(!until_loaded(&mut app, &untyped.clone().untyped()));
    let LoadState::Failed(error) = server.load_state(untyped.id()) else { unreachable!() };
    assert!(error.to_string().contains("xml"), "{error}");
    // Typed, the same file loads as a robot.
    let typed: Handle<RobotAsset> = server.load("fourbar/fourbar.xml");
    assert!(until_loaded(&mut app, &typed.clone().untyped()));
    assert_eq!(app.world().resource::<Assets<RobotAsset>>().get(&typed).unwrap().model().loops().len(), 1);

    // `.simscape.xml` is the loader's own: an untyped load uses it.
    let folder = TempFolder::new("simscape_extension");
    std::fs::copy(crate::common::assets().join("fourbar/fourbar.xml"), folder.0.join("fourbar.simscape.xml")).unwrap();
    let mut app = app_on(&folder.0, LagrangePlugin::new(), 1e-3);
    let untyped = app.world().resource::<AssetServer>().load_builder().load_untyped("fourbar.simscape.xml");
    assert!(until_loaded(&mut app, &untyped.clone().untyped()));
}

/// The renderer's asset types, as `DefaultPlugins` registers them, before the Lagrange
/// plugin is finished.
#[cfg(feature = "render")]
fn render_assets(app: &mut App) {
    app.init_asset::<Mesh>().init_asset::<StandardMaterial>();
}

#[cfg(feature = "render")]
#[test]
fn mesh_parts_are_sub_assets_that_a_reload_replaces() {
    use bevy_lagrange::{Robot, mesh_label};

    let folder = TempFolder::new("sub_assets");
    write_arm(&folder.0);
    let mut app = app_with(&folder.0, (render_assets, LagrangePlugin::new()), 1e-3);
    let server = app.world().resource::<AssetServer>().clone();
    let robot: Handle<RobotAsset> = server
        .load_builder()
        .with_settings(|s: &mut RobotLoaderSettings| s.package_paths = vec!["elsewhere".into()])
        .load("robots/arm.urdf");
    assert!(until_loaded(&mut app, &robot.clone().untyped()));
    let entity = app.world_mut().spawn(Robot(robot.clone())).id();
    for _ in 0..3 {
        app.update();
    }

    // The robot's one visual (index 0) has one part: `arm.urdf#visual0/mesh0`.
    let label = format!("robots/arm.urdf#{}", mesh_label(0, 0));
    let mesh: Handle<Mesh> = server.get_handle(&label).expect("the mesh is a labelled sub-asset");
    let asset = app.world().resource::<Assets<RobotAsset>>().get(&robot).unwrap();
    assert_eq!(asset.sub_assets[0][0].mesh, mesh);
    let largest = |app: &App| {
        let mesh = app.world().resource::<Assets<Mesh>>().get(&mesh).expect("the mesh is in Assets<Mesh>");
        let positions = mesh.attribute(Mesh::ATTRIBUTE_POSITION).unwrap().as_float3().unwrap();
        positions.iter().flatten().fold(0.0_f32, |m, &c| m.max(c))
    };
    assert!((largest(&app) - 0.1).abs() < 1e-6);
    // The spawned link shows that very mesh.
    let mut shown = app.world_mut().query::<&Mesh3d>();
    assert!(shown.iter(app.world()).any(|m| m.0 == mesh), "a link's child shows the sub-asset");

    // The mesh file changes and the robot is reloaded: the same handle holds the new mesh.
    std::fs::write(folder.0.join("elsewhere/parts/tetra.stl"), tetrahedron(0.3)).unwrap();
    server.reload("robots/arm.urdf");
    let mut reloaded = false;
    for _ in 0..5000 {
        app.update();
        if (largest(&app) - 0.3).abs() < 1e-6 {
            reloaded = true;
            break;
        }
        std::thread::sleep(std::time::Duration::from_micros(200));
    }
    assert!(reloaded, "the sub-asset holds the reloaded mesh");
    assert_eq!(server.get_handle::<Mesh>(&label).as_ref(), Some(&mesh));
    for _ in 0..3 {
        app.update();
    }
    let mut shown = app.world_mut().query::<&Mesh3d>();
    assert!(shown.iter(app.world()).any(|m| m.0 == mesh), "the respawned robot shows it");
    assert!(app.world().get_entity(entity).is_ok());
}
