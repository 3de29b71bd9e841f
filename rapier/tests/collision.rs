//! Collision geometry as parry3d shapes: each primitive's volume, centre and extent
//! against its closed form, a mesh's convex hull against the mesh's own mass
//! properties, shapes on the bodies their links were merged into, world poses from
//! forward kinematics, body radii, and the body pairs tested.
//!
//! Tolerances: placements composed in `f64` match closed forms to 1e-12 m; parry3d
//! computes volumes, bounding boxes and poses in `f32`, so those match to 2e-6
//! relative (1e-6 m for positions of order 1 m).

use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use lagrange::{Data, Transform, forward_kinematics};
use lagrange_cad::mesh::{Amount, TriangleMesh};
use lagrange_cad::{Description, PairSource, Surface};
use lagrange_rapier::collision::{
    BodyShape, CollisionError, Exclusion, MeshMode, body_radii, body_shapes, collision_pairs, world_poses,
};
use nalgebra::{DVector, Rotation3, UnitQuaternion, Vector3};
use parry3d::math::{Pose, Vector};

/// Relative tolerance of what parry3d computes in `f32`.
const F32_REL: f64 = 2e-6;
/// \[m\] tolerance of `f64` compositions.
const F64_ABS: f64 = 1e-12;

const INERTIAL: &str =
    r#"<inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>"#;

/// Four bodies: `base` (the world's), `upper` with `hand` welded to it, `lower`, `finger`.
fn urdf() -> String {
    format!(
        r#"<robot name="collider">
  <link name="base">{INERTIAL}
    <collision><origin xyz="0 0 0.05"/><geometry><box size="0.4 0.3 0.1"/></geometry></collision>
  </link>
  <link name="upper">{INERTIAL}
    <collision><origin xyz="0 0 0.25"/><geometry><cylinder radius="0.05" length="0.5"/></geometry></collision>
  </link>
  <link name="hand">{INERTIAL}
    <collision><origin xyz="0.1 0 0"/><geometry><sphere radius="0.07"/></geometry></collision>
  </link>
  <link name="lower">{INERTIAL}
    <collision><origin xyz="0 0 0.2"/><geometry><mesh filename="octahedron.obj" scale="0.1 0.2 0.3"/></geometry></collision>
  </link>
  <link name="finger">{INERTIAL}
    <collision><geometry><box size="0.02 0.02 0.08"/></geometry></collision>
  </link>
  <joint name="shoulder" type="continuous"><parent link="base"/><child link="upper"/><origin xyz="0 0 0.1"/><axis xyz="0 1 0"/></joint>
  <joint name="wrist" type="fixed"><parent link="upper"/><child link="hand"/><origin xyz="0 0 0.5"/></joint>
  <joint name="elbow" type="continuous"><parent link="upper"/><child link="lower"/><origin xyz="0 0 0.5"/><axis xyz="0 1 0"/></joint>
  <joint name="knuckle" type="continuous"><parent link="lower"/><child link="finger"/><origin xyz="0 0 0.4"/><axis xyz="1 0 0"/></joint>
</robot>"#
    )
}

/// The octahedron with vertices ±1 on each axis, outward faces: volume 4/3 a b c
/// once scaled by (a, b, c).
const OCTAHEDRON: &str = "v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n\
f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n";

/// A folder with the URDF, the mesh and a robot.toml around them with `collision`
/// as its `[collision]` table.
fn folder(name: &str, collision: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("lagrange_collision_{name}_{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp folder");
    std::fs::write(dir.join("collider.urdf"), urdf()).expect("urdf");
    std::fs::write(dir.join("octahedron.obj"), OCTAHEDRON).expect("mesh");
    let toml = format!("name = \"collider\"\nsource = \"collider.urdf\"\n\n[collision]\n{collision}");
    std::fs::write(dir.join("collider.robot.toml"), toml).expect("robot.toml");
    dir
}

fn load(dir: &Path) -> Description {
    lagrange_cad::load(&dir.join("collider.robot.toml"), &Default::default()).expect("loads")
}

/// The sample of [`folder`] loaded, and its shapes with convex hulls.
fn loaded(name: &str, collision: &str) -> (PathBuf, Description, Vec<BodyShape>) {
    let dir = folder(name, collision);
    let description = load(&dir);
    let shapes = shapes(&description, MeshMode::ConvexHull);
    (dir, description, shapes)
}

fn shapes(description: &Description, mode: MeshMode) -> Vec<BodyShape> {
    body_shapes(&description.robot, &description.collision, mode).expect("shapes")
}

/// `x` as a parry3d pose (rounded to `f32`).
fn pose(x: &Transform) -> Pose {
    let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(x.rotation));
    let t = x.translation;
    let rotation = parry3d::math::Rot3::from_xyzw(q.i as f32, q.j as f32, q.k as f32, q.w as f32);
    Pose::from_parts(Vector::new(t.x as f32, t.y as f32, t.z as f32), rotation)
}

fn volume(shape: &BodyShape) -> f64 {
    f64::from(shape.shape.mass_properties(1.0).mass())
}

fn rel(got: f64, want: f64) -> f64 {
    (got - want).abs() / want.abs()
}

fn assert_translation(x: &Transform, want: [f64; 3]) {
    let error = (x.translation - Vector3::from(want)).norm();
    assert!(error < F64_ABS, "translation {} ≠ {want:?}", x.translation);
}

#[test]
fn primitives_have_their_closed_form_volumes_and_places() {
    let (dir, _, shapes) = loaded("primitives", "");
    assert_eq!(
        shapes.iter().map(|s| s.link.as_str()).collect::<Vec<_>>(),
        ["base", "upper", "hand", "lower", "finger"]
    );
    assert_eq!(shapes.iter().map(|s| s.body).collect::<Vec<_>>(), [0, 1, 1, 2, 3]);

    let [base, upper, hand, lower, finger] = &shapes[..] else { panic!("five shapes") };
    assert!(rel(volume(base), 0.4 * 0.3 * 0.1) < F32_REL, "box {}", volume(base));
    assert_translation(&base.x_body_shape, [0.0, 0.0, 0.05]);
    assert!(rel(volume(upper), PI * 0.05_f64.powi(2) * 0.5) < F32_REL, "cylinder {}", volume(upper));
    assert!(rel(volume(hand), 4.0 / 3.0 * PI * 0.07_f64.powi(3)) < F32_REL, "sphere {}", volume(hand));
    // `hand` is welded 0.5 m up `upper`; its sphere is 0.1 m along x from it.
    assert_translation(&hand.x_body_shape, [0.1, 0.0, 0.5]);
    assert!(rel(volume(lower), 4.0 / 3.0 * 0.1 * 0.2 * 0.3) < F32_REL, "octahedron {}", volume(lower));
    assert_translation(&finger.x_body_shape, [0.0, 0.0, 0.0]);

    // Each parry shape's centre of mass, placed in its body, is the closed form's.
    for (shape, centre) in [(base, [0.0, 0.0, 0.05]), (upper, [0.0, 0.0, 0.25]), (lower, [0.0, 0.0, 0.2])] {
        let com = shape.shape.mass_properties(1.0).local_com;
        let com = shape.x_body_shape.transform_point(&Vector3::new(com.x.into(), com.y.into(), com.z.into()));
        assert!((com - Vector3::from(centre)).norm() < 1e-6, "{}: centre {com}", shape.link);
    }
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn a_cylinder_is_turned_from_parrys_y_to_the_descriptions_z() {
    let dir = folder("cylinder", "");
    let description = load(&dir);
    let upper = &shapes(&description, MeshMode::ConvexHull)[1];
    // parry's axis (y) is the link's z, exactly in f64.
    let axis = upper.x_body_shape.rotation * Vector3::y();
    assert!((axis - Vector3::z()).norm() < F64_ABS, "axis {axis}");
    // Its bounding box in the body frame: radius 0.05 across, half-length 0.25 along z,
    // centred at z = 0.25.
    let aabb = upper.shape.compute_aabb(&pose(&upper.x_body_shape));
    let half = aabb.half_extents();
    for (got, want) in [(half.x, 0.05), (half.y, 0.05), (half.z, 0.25)] {
        assert!(rel(f64::from(got), want) < F32_REL, "half extents {half:?}");
    }
    let centre = aabb.center();
    assert!((f64::from(centre.z) - 0.25).abs() < 1e-6 && centre.x.abs() < 1e-6, "centre {centre:?}");
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn a_meshs_convex_hull_has_the_volume_of_the_meshs_mass_properties() {
    let dir = folder("hull", "");
    let description = load(&dir);
    let geometry = &description.robot.collisions[3];
    let mesh = lagrange_cad::mesh::load(geometry).expect("reads").expect("a mesh");
    let solid = mesh.mass_properties(Amount::Density(1.0)).expect("closed");
    let hull = &shapes(&description, MeshMode::ConvexHull)[3];
    assert!(rel(volume(hull), solid.volume) < F32_REL, "hull {} vs mesh {}", volume(hull), solid.volume);
    // The triangle mesh keeps the file's 8 triangles, scaled.
    let trimesh = &shapes(&description, MeshMode::TriMesh)[3];
    let triangles = trimesh.shape.as_trimesh().expect("a triangle mesh");
    assert_eq!(triangles.indices().len(), 8);
    let top = triangles.vertices().iter().map(|v| v.z).fold(f32::MIN, f32::max);
    assert!(rel(f64::from(top), 0.3) < F32_REL, "top vertex {top}");

    // A real, non-convex part: its hull holds more than the mesh, and measuring the
    // hull's own triangles through the crate's mass properties gives parry's volume.
    let part =
        lagrange_test_support::repo_file("assets/cad_samples/urdf_ur5_classic/meshes/ur5/collision/shoulder.stl");
    let part = lagrange_cad::mesh::read(&part, Vector3::repeat(1.0)).expect("shoulder.stl");
    let points: Vec<Vector> =
        part.positions().iter().map(|p| Vector::new(p.x as f32, p.y as f32, p.z as f32)).collect();
    let hull = parry3d::shape::ConvexPolyhedron::from_convex_hull(&points).expect("a solid");
    let (vertices, faces) = hull.to_trimesh();
    let hull_mesh =
        TriangleMesh::new(vertices.iter().map(|v| Vector3::new(v.x.into(), v.y.into(), v.z.into())).collect(), faces)
            .expect("valid");
    let hull_volume = hull_mesh.mass_properties(Amount::Density(1.0)).expect("closed").volume;
    let parry_volume = f64::from(parry3d::shape::Shape::mass_properties(&hull, 1.0).mass());
    assert!(rel(parry_volume, hull_volume) < F32_REL, "parry {parry_volume} vs {hull_volume}");
    let part_volume = part.mass_properties(Amount::Density(1.0)).expect("closed").volume;
    assert!(hull_volume > part_volume, "hull {hull_volume} ≤ part {part_volume}");
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn shapes_are_placed_in_the_world_from_the_body_poses() {
    let (dir, description, shapes) = loaded("poses", "");
    let model = description.model();
    let mut data = Data::new(model);
    let q = DVector::from_vec(vec![0.4, -0.9, 1.3]);
    forward_kinematics(model, &mut data, &q);
    let mut poses = Vec::new();
    world_poses(&shapes, &data.x_world_body, &mut poses);
    assert_eq!(poses.len(), shapes.len());
    // The sphere on `hand`: the shoulder at z = 0.1 turned by 0.4 rad about y, then
    // (0.1, 0, 0.5) in `upper`'s frame.
    let (s, c) = 0.4_f64.sin_cos();
    let want = Vector3::new(0.1 * c + 0.5 * s, 0.0, 0.1 - 0.1 * s + 0.5 * c);
    let got = poses[2].translation;
    let got = Vector3::new(f64::from(got.x), f64::from(got.y), f64::from(got.z));
    assert!((got - want).norm() < 1e-6, "hand sphere at {got}, expected {want}");
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn a_bodys_radius_holds_all_its_shapes() {
    let (dir, description, shapes) = loaded("radii", "");
    let radii = body_radii(description.model().n_bodies(), &shapes);
    // Body 1: the cylinder reaches 0.5 m up its axis (and 0.05 across); the sphere
    // √(0.1² + 0.5²) + 0.07 m from the origin. parry's bounding spheres are about the
    // shapes' centres: the cylinder's reaches √(0.25² + 0.05²) past its centre.
    let cylinder = 0.25 + (0.25_f64.powi(2) + 0.05_f64.powi(2)).sqrt();
    let sphere = (0.1_f64.powi(2) + 0.5_f64.powi(2)).sqrt() + 0.07;
    assert!(rel(radii[1], cylinder.max(sphere)) < F32_REL, "body 1: {}", radii[1]);
    // Body 3: the finger's box about the body origin, half-diagonal of 0.02 × 0.02 × 0.08.
    assert!(rel(radii[3], (0.01_f64.powi(2) * 2.0 + 0.04_f64.powi(2)).sqrt()) < F32_REL, "body 3: {}", radii[3]);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn pairs_joined_by_a_joint_or_wholly_disabled_are_not_tested() {
    let dir = folder("pairs", "disable = [[\"base\", \"lower\"], [\"hand\", \"finger\"]]\n");
    let description = load(&dir);
    let pairs = collision_pairs(description.model(), &description.robot.collisions, &description.collision);
    // Body 1 carries `upper` and `hand`: disabling `hand`–`finger` alone leaves
    // `upper`–`finger` to test.
    assert_eq!(pairs.tested, [[0, 3], [1, 3]]);
    let excluded: Vec<([usize; 2], String)> = pairs
        .excluded
        .iter()
        .map(|p| {
            let why = match &p.why {
                Exclusion::Joined { joint } => format!("joint {joint}"),
                Exclusion::Disabled(pair) => {
                    assert_eq!(pair.source, PairSource::RobotToml);
                    format!("disabled {}-{}", pair.link1, pair.link2)
                }
            };
            (p.bodies, why)
        })
        .collect();
    let want = [
        ([0, 1], "joint shoulder"),
        ([0, 2], "disabled base-lower"),
        ([1, 2], "joint elbow"),
        ([2, 3], "joint knuckle"),
    ];
    assert_eq!(excluded, want.map(|(b, w)| (b, w.to_string())));

    let dir2 = folder("pairs_all", "disable = [[\"hand\", \"finger\"], [\"finger\", \"upper\"]]\n");
    let description = load(&dir2);
    let pairs = collision_pairs(description.model(), &description.robot.collisions, &description.collision);
    assert_eq!(pairs.tested, [[0, 2], [0, 3]]);
    let _ = std::fs::remove_dir_all(dir);
    let _ = std::fs::remove_dir_all(dir2);
}

#[test]
fn surfaces_come_from_the_collision_table() {
    let (dir, _, shapes) = loaded("surfaces", "friction = 0.5\n[collision.link.finger]\nrestitution = 0.25\n");
    assert_eq!(shapes[0].surface, Surface { friction: 0.5, restitution: 0.0 });
    assert_eq!(shapes[4].surface, Surface { friction: 0.5, restitution: 0.25 });
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn a_missing_mesh_is_an_error_naming_the_file_and_the_link() {
    let dir = folder("missing", "");
    std::fs::remove_file(dir.join("octahedron.obj")).expect("removed");
    let description = load(&dir);
    let error = body_shapes(&description.robot, &description.collision, MeshMode::ConvexHull).expect_err("no mesh");
    assert!(matches!(error, CollisionError::Mesh(_)), "{error:?}");
    let message = error.to_string();
    assert!(message.contains("octahedron.obj") && message.contains("link `lower`"), "{message}");
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn a_flat_mesh_has_no_convex_hull_but_is_a_triangle_mesh() {
    let dir = folder("flat", "");
    std::fs::write(dir.join("octahedron.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n").expect("mesh");
    let description = load(&dir);
    let error = body_shapes(&description.robot, &description.collision, MeshMode::ConvexHull).expect_err("flat");
    assert!(matches!(&error, CollisionError::FlatHull { link, .. } if link == "lower"), "{error:?}");
    let shapes = body_shapes(&description.robot, &description.collision, MeshMode::TriMesh).expect("a triangle mesh");
    assert_eq!(shapes[3].shape.as_trimesh().map(|t| t.indices().len()), Some(2));
    let _ = std::fs::remove_dir_all(dir);
}
