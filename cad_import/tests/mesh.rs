//! Meshes: reading STL (ASCII, binary), OBJ; scale; mass properties through parry3d
//! against closed forms (a box, and any closed mesh by the divergence theorem written
//! here); located errors; the real sample meshes.
//!
//! Tolerances: parry3d and the files work in single precision, so mass properties
//! match the closed forms to 2e-6 relative; everything computed in double precision
//! (volume, bounding box) to 1e-12.

mod common;

use std::path::{Path, PathBuf};

use lagrange::Transform;
use lagrange::inertia::solid_box;
use lagrange_cad::mesh::{self, Amount, MeshProblem, TriangleMesh, looks_like_millimetres};
use lagrange_cad::{Geometry, LinkGeometry};
use nalgebra::{Matrix3, Vector3};

/// Relative tolerance of single-precision mass properties.
const F32_REL: f64 = 2e-6;

/// The 12 triangles of the box [0, x] × [0, y] × [0, z], facing outwards.
fn box_triangles(size: Vector3<f64>) -> Vec<[Vector3<f64>; 3]> {
    let corner = |i: usize| {
        Vector3::new(
            if i & 1 == 1 { size.x } else { 0.0 },
            if i & 2 == 2 { size.y } else { 0.0 },
            if i & 4 == 4 { size.z } else { 0.0 },
        )
    };
    // Each face as a quad counter-clockwise seen from outside.
    let quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
    quads.iter().flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]]).map(|t| t.map(corner)).collect()
}

fn ascii_stl(triangles: &[[Vector3<f64>; 3]]) -> String {
    let mut text = String::from("solid cube\n");
    for t in triangles {
        let n = (t[1] - t[0]).cross(&(t[2] - t[0])).normalize();
        text += &format!("  facet normal {} {} {}\n    outer loop\n", n.x, n.y, n.z);
        for v in t {
            text += &format!("      vertex {} {} {}\n", v.x, v.y, v.z);
        }
        text += "    endloop\n  endfacet\n";
    }
    text + "endsolid cube\n"
}

fn binary_stl(triangles: &[[Vector3<f64>; 3]]) -> Vec<u8> {
    let mut bytes = vec![0u8; 80];
    bytes.extend_from_slice(&(triangles.len() as u32).to_le_bytes());
    for t in triangles {
        let n = (t[1] - t[0]).cross(&(t[2] - t[0])).normalize();
        for v in std::iter::once(&n).chain(t) {
            for c in v.iter() {
                bytes.extend_from_slice(&(*c as f32).to_le_bytes());
            }
        }
        bytes.extend_from_slice(&[0, 0]);
    }
    bytes
}

/// A file called `name` in this test's scratch folder holding `contents`.
fn scratch(name: &str, contents: impl AsRef<[u8]>) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("lagrange_cad_mesh");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, contents).unwrap();
    path
}

fn read(path: &Path, scale: f64) -> TriangleMesh {
    mesh::read(path, Vector3::repeat(scale)).unwrap_or_else(|e| panic!("{e}"))
}

/// |a − b| ≤ rel · |b| (entry-wise against the largest entry for matrices).
fn assert_close(a: &Matrix3<f64>, b: &Matrix3<f64>, rel: f64) {
    let scale = b.abs().max();
    assert!((a - b).abs().max() <= rel * scale, "\n{a}\nvs\n{b}");
}

/// Volume, centre of mass and inertia about it of a closed mesh at density `rho`, by
/// the divergence theorem: the solid as signed tetrahedra (r, a, b, c) from the first
/// vertex r, each of volume det/6 and second moment about r
/// ∫ p pᵀ dV = det/120 (Σ v vᵀ + (Σ v)(Σ v)ᵀ), v = a − r, b − r, c − r.
fn divergence_theorem(mesh: &TriangleMesh, rho: f64) -> (f64, Vector3<f64>, Matrix3<f64>) {
    let r = mesh.positions()[0];
    let (mut volume, mut first, mut second) = (0.0, Vector3::zeros(), Matrix3::zeros());
    for t in mesh.triangles() {
        let [a, b, c] = t.map(|i| mesh.positions()[i as usize] - r);
        let det = a.dot(&b.cross(&c));
        volume += det / 6.0;
        first += (a + b + c) * det / 24.0;
        let sum = a + b + c;
        second += (a * a.transpose() + b * b.transpose() + c * c.transpose() + sum * sum.transpose()) * det / 120.0;
    }
    let com = first / volume;
    let second_com = second - com * com.transpose() * volume;
    let inertia = (Matrix3::identity() * second_com.trace() - second_com) * rho;
    (volume, com + r, inertia)
}

#[test]
fn a_unit_cube_in_ascii_and_binary_stl_has_the_mass_and_inertia_of_a_cube() {
    let cube = box_triangles(Vector3::repeat(1.0));
    let rho = 7800.0;
    for path in [scratch("cube_ascii.stl", ascii_stl(&cube)), scratch("cube_binary.stl", binary_stl(&cube))] {
        let mesh = read(&path, 1.0);
        assert_eq!(mesh.triangles().len(), 12);
        assert_eq!(mesh.open_edges(), 0);
        assert!((mesh.signed_volume() - 1.0).abs() < 1e-12);
        let bounds = mesh.bounding_box().unwrap();
        assert_eq!((bounds.min, bounds.max), (Vector3::zeros(), Vector3::repeat(1.0)));
        let solid = mesh.mass_properties(Amount::Density(rho)).unwrap();
        assert!((solid.mass - rho).abs() < 1e-9 * rho, "{}", solid.mass);
        assert!((solid.com - Vector3::repeat(0.5)).norm() < 1e-7);
        assert_close(&solid.inertia_com, &(Matrix3::identity() * rho / 6.0), F32_REL);
        // The same solid by its mass.
        let by_mass = mesh.mass_properties(Amount::Mass(2.0)).unwrap();
        assert_close(&by_mass.inertia_com, &(Matrix3::identity() * 2.0 / 6.0), F32_REL);
        assert!((by_mass.density() - 2.0).abs() < 1e-12);
    }
}

#[test]
fn the_scale_is_applied_and_a_mirroring_scale_keeps_the_triangles_outward() {
    let path = scratch("cube_scaled.stl", binary_stl(&box_triangles(Vector3::repeat(1000.0))));
    // A millimetre cube of 1000 mm read with scale 0.001 is the unit cube.
    let mesh = read(&path, 0.001);
    assert!((mesh.signed_volume() - 1.0).abs() < 1e-12);
    let scale = Vector3::new(0.002, -0.003, 0.0005);
    let mesh = mesh::read(&path, scale).unwrap();
    assert_eq!(mesh.open_edges(), 0);
    assert!((mesh.signed_volume() - 3.0).abs() < 1e-12, "{}", mesh.signed_volume());
    let bounds = mesh.bounding_box().unwrap();
    assert!((bounds.size() - Vector3::new(2.0, 3.0, 0.5)).norm() < 1e-12);
    let solid = mesh.mass_properties(Amount::Mass(6.0)).unwrap();
    assert_close(&solid.inertia_com, &solid_box(6.0, 2.0, 3.0, 0.5), F32_REL);
    assert!((solid.com - Vector3::new(1.0, -1.5, 0.25)).norm() < 1e-6);
}

#[test]
fn a_mirrored_mesh_has_the_mass_properties_of_the_original_reflected() {
    // A cube (STL) and an asymmetric tetrahedron (OBJ), both off the origin, read with
    // the identity scale and with each mirroring scale (one or three negative factors
    // mirror; two are a rotation by half a turn).
    let tetrahedron =
        "v 0.1 0.2 0.3\nv 1.3 0.1 0.2\nv 0.4 1.1 0.1\nv 0.3 0.5 0.9\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n";
    let cube: Vec<_> = box_triangles(Vector3::new(1.0, 2.0, 3.0))
        .into_iter()
        .map(|t| t.map(|p| p + Vector3::new(0.5, 0.25, 1.0)))
        .collect();
    let files = [scratch("mirror_tetra.obj", tetrahedron), scratch("mirror_cube.stl", binary_stl(&cube))];
    let rho = 1000.0;
    for path in &files {
        let original = read(path, 1.0);
        let plain = original.mass_properties(Amount::Density(rho)).unwrap();
        assert!(original.signed_volume() > 0.0);
        for reflection in [Vector3::new(-1.0, 1.0, 1.0), Vector3::new(1.0, -1.0, 1.0), Vector3::new(-1.0, -1.0, -1.0)] {
            let mirrored = mesh::read(path, reflection).unwrap();
            assert_eq!(mirrored.open_edges(), 0);
            // The triangles were turned over: the volume is positive and equal.
            assert!((mirrored.signed_volume() - original.signed_volume()).abs() < 1e-12, "{reflection}");
            let solid = mirrored.mass_properties(Amount::Density(rho)).unwrap();
            assert!((solid.mass - plain.mass).abs() < 1e-9 * plain.mass);
            let r = Matrix3::from_diagonal(&reflection);
            assert!((solid.com - r * plain.com).norm() < 1e-6, "{} vs {}", solid.com, r * plain.com);
            // The tensor of the reflected solid is R I Rᵀ (products with one flipped axis change sign).
            assert_close(&solid.inertia_com, &(r * plain.inertia_com * r.transpose()), F32_REL);
            assert!(solid.inertia_com.symmetric_eigenvalues().min() > 0.0);
        }
    }
}

#[test]
fn an_obj_tetrahedron_matches_the_divergence_theorem_and_moves_with_its_origin() {
    let text = "# a tetrahedron\nv 0.1 0.2 0.3\nv 1.3 0.1 0.2\nv 0.4 1.1 0.1\nv 0.3 0.5 0.9\n\
                f 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n";
    let mesh = read(&scratch("tetra.obj", text), 1.0);
    assert_eq!((mesh.triangles().len(), mesh.open_edges()), (4, 0));
    let rho = 1200.0;
    let (volume, com, inertia) = divergence_theorem(&mesh, rho);
    assert!((mesh.signed_volume() - volume).abs() < 1e-15);
    let solid = mesh.mass_properties(Amount::Density(rho)).unwrap();
    assert!((solid.mass - rho * volume).abs() < 1e-12 * rho * volume);
    assert!((solid.com - com).norm() < 1e-6, "{} vs {com}", solid.com);
    assert_close(&solid.inertia_com, &inertia, F32_REL);
    // The tetrahedron is no box: its products of inertia are not zero.
    assert!(inertia[(0, 1)].abs() > 1e-3 * inertia.abs().max());
    // In a link frame where the shape sits at an origin: the centre of mass moves and
    // the tensor turns with the axes, I_link = R I Rᵀ.
    let origin = Transform::from_xyz_rpy(Vector3::new(0.5, -0.2, 1.0), Vector3::new(0.3, -0.7, 1.9));
    let moved = mesh.transformed(&origin).mass_properties(Amount::Density(rho)).unwrap();
    assert!((moved.com - origin.transform_point(&com)).norm() < 1e-6);
    assert_close(&moved.inertia_com, &(origin.rotation * inertia * origin.rotation.transpose()), F32_REL);
}

#[test]
fn the_box_closed_form_and_the_divergence_theorem_agree_with_parry_off_the_origin() {
    let size = Vector3::new(0.3, 0.05, 0.12);
    let triangles = box_triangles(size);
    let path = scratch("box.stl", ascii_stl(&triangles));
    // Far from the origin: single precision keeps its digits because the vertices are
    // centred before parry3d sees them.
    let far = Transform::from_translation(Vector3::new(40.0, -25.0, 12.0));
    let mesh = read(&path, 1.0).transformed(&far);
    let solid = mesh.mass_properties(Amount::Mass(3.5)).unwrap();
    assert_close(&solid.inertia_com, &solid_box(3.5, size.x, size.y, size.z), F32_REL);
    let (_, com, inertia) = divergence_theorem(&mesh, 3.5 / (size.x * size.y * size.z));
    assert_close(&inertia, &solid_box(3.5, size.x, size.y, size.z), F32_REL);
    assert_close(&solid.inertia_com, &inertia, F32_REL);
    // [m] the file holds the sides in single precision.
    assert!((solid.com - com).norm() < 1e-6 && (com - (far.translation + size / 2.0)).norm() < 1e-7);
}

#[test]
fn bad_meshes_are_errors_that_name_the_file_and_the_link() {
    let shape = |uri: &str, resolved: Option<PathBuf>| LinkGeometry {
        link: "forearm".into(),
        origin: Transform::identity(),
        geometry: Geometry::Mesh { uri: uri.into(), resolved, scale: Vector3::repeat(1.0) },
        material: None,
    };
    let missing = Path::new(env!("CARGO_TARGET_TMPDIR")).join("no_such_mesh.stl");
    let e = mesh::load(&shape("package://arm/no_such_mesh.stl", Some(missing.clone()))).unwrap_err();
    assert_eq!(e.problem, MeshProblem::NotFound);
    assert_eq!(
        e.to_string(),
        format!("mesh {} (link `forearm`): the file does not exist; expected an existing mesh file", missing.display())
    );
    let e = mesh::load(&shape("package://gone/a.stl", None)).unwrap_err();
    assert_eq!((e.file.as_str(), e.problem.clone()), ("package://gone/a.stl", MeshProblem::Unresolved));
    assert!(e.to_string().contains("(link `forearm`)"), "{e}");
    let step = scratch("part.STEP", "ISO-10303-21;");
    let e = mesh::load(&shape("part.STEP", Some(step))).unwrap_err();
    assert_eq!(e.problem, MeshProblem::UnsupportedFormat { format: "STEP".into() });
    assert!(e.to_string().contains("STEP files are not read; expected STL, OBJ or Collada DAE"), "{e}");
    let garbage = scratch("garbage.stl", [0xffu8; 200]);
    let e = mesh::load(&shape("garbage.stl", Some(garbage))).unwrap_err();
    assert!(matches!(e.problem, MeshProblem::Unreadable(_) | MeshProblem::Empty), "{e}");
    let e = mesh::read(&scratch("empty.obj", "# nothing\n"), Vector3::repeat(1.0)).unwrap_err();
    assert_eq!(e.problem, MeshProblem::Empty);
    // A primitive is no mesh.
    let sphere = LinkGeometry { geometry: Geometry::Sphere { radius: 0.1 }, ..shape("", None) };
    assert_eq!(mesh::load(&sphere), Ok(None));
}

#[test]
fn meshes_that_enclose_nothing_are_refused() {
    let v = vec![Vector3::zeros(), Vector3::x(), Vector3::y(), Vector3::z()];
    assert_eq!(
        TriangleMesh::new(v.clone(), vec![[0, 1, 7]]),
        Err(MeshProblem::BadIndex { triangle: 0, index: 7, vertices: 4 })
    );
    let nan = vec![Vector3::zeros(), Vector3::new(f64::NAN, 0.0, 0.0)];
    assert_eq!(TriangleMesh::new(nan, vec![]), Err(MeshProblem::NonFinite { vertex: 1 }));
    // One face missing: three open edges.
    let open = TriangleMesh::new(v.clone(), vec![[0, 2, 1], [0, 1, 3], [1, 2, 3]]).unwrap();
    assert_eq!(open.open_edges(), 3);
    assert_eq!(open.mass_properties(Amount::Mass(1.0)), Err(MeshProblem::NotClosed { open_edges: 3 }));
    // A face turned over: its three edges and their neighbours' do not match.
    let flipped = TriangleMesh::new(v.clone(), vec![[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 2, 3]]).unwrap();
    assert_eq!(flipped.open_edges(), 6);
    // Closed but flat: two triangles back to back.
    let flat = TriangleMesh::new(v.clone(), vec![[0, 1, 2], [0, 2, 1]]).unwrap();
    assert_eq!(flat.open_edges(), 0);
    assert_eq!(flat.mass_properties(Amount::Mass(1.0)), Err(MeshProblem::ZeroVolume));
    let closed = TriangleMesh::new(v, vec![[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]]).unwrap();
    assert_eq!(
        closed.mass_properties(Amount::Density(-1.0)),
        Err(MeshProblem::BadAmount { what: "density", value: -1.0 })
    );
    assert!((closed.mass_properties(Amount::Density(6.0)).unwrap().mass - 1.0).abs() < 1e-12);
}

#[test]
fn the_fusion360_millimetre_meshes_have_sensible_sizes_with_their_scale() {
    // [m] bounding-box sizes with scale 0.001, read off the files (single precision).
    let expected = [
        ("base_link.stl", [0.099956, 0.02, 0.06]),
        ("left_wheel_1.stl", [0.029984, 0.029992, 0.003]),
        ("right_wheel_1.stl", [0.029984, 0.029992, 0.003]),
    ];
    for (file, size) in expected {
        let path = common::kept(&format!("urdf_fusion360_basic_robot_mm/meshes/{file}"));
        let mesh = read(&path, 0.001);
        let bounds = mesh.bounding_box().unwrap();
        assert!((bounds.size() - Vector3::from(size)).abs().max() < 1e-6, "{file}: {}", bounds.size());
        assert_eq!(mesh.open_edges(), 0, "{file}");
        // The robot spans about 0.1 m: right with its scale, millimetres without.
        assert!(!looks_like_millimetres(bounds.diagonal(), 0.1));
        assert!(looks_like_millimetres(read(&path, 1.0).bounding_box().unwrap().diagonal(), 0.1), "{file}");
    }
}

/// The Fusion 360 meshes are in millimetres: read with their URDF scale 0.001 they
/// give the SI mass properties a hand conversion of the millimetre numbers gives
/// (volume × 10⁻⁹, centre of mass × 10⁻³, inertia × 10⁻¹⁵ at the same density).
#[test]
fn the_fusion360_millimetre_meshes_give_the_hand_converted_si_mass_properties() {
    let density = 2700.0; // [kg/m³], aluminium
    for file in ["base_link.stl", "left_wheel_1.stl", "right_wheel_1.stl"] {
        let path = common::kept(&format!("urdf_fusion360_basic_robot_mm/meshes/{file}"));
        let si = read(&path, 0.001).mass_properties(Amount::Density(density)).unwrap();
        // The same file taken as metres: every length 1000 times too large.
        let mm = read(&path, 1.0).mass_properties(Amount::Density(density)).unwrap();
        assert!((si.volume - mm.volume * 1e-9).abs() <= F32_REL * si.volume, "{file}: {} m³", si.volume);
        assert!((si.mass - density * si.volume).abs() <= 1e-12 * si.mass, "{file}");
        assert!((si.com - mm.com * 1e-3).norm() <= F32_REL * (mm.com * 1e-3).norm().max(1e-3), "{file}");
        assert_close(&si.inertia_com, &(mm.inertia_com * 1e-15), F32_REL);
    }
}

#[test]
fn the_ur5_collision_meshes_are_closed_and_metre_sized() {
    // [m] the longest side of each mesh (upper arm 0.425 m between joints plus the
    // joint housings), and the volume [m³] at 1e-3 relative, read off the files.
    let expected = [
        ("base.stl", 0.18355, 3.475e-4),
        ("shoulder.stl", 0.13366, 1.548e-3),
        ("upperarm.stl", 0.54464, 5.361e-3),
        ("forearm.stl", 0.48926, 2.491e-3),
        ("wrist1.stl", 0.10468, 5.139e-4),
        ("wrist2.stl", 0.10469, 5.137e-4),
        ("wrist3.stl", 0.08052, 1.383e-4),
    ];
    for (file, longest, volume) in expected {
        let mesh = read(&common::kept(&format!("urdf_ur5_classic/meshes/ur5/collision/{file}")), 1.0);
        let size = mesh.bounding_box().unwrap().size();
        assert!((size.max() - longest).abs() < 1e-5, "{file}: {size}");
        assert!((mesh.signed_volume() / volume - 1.0).abs() < 1e-3, "{file}: {}", mesh.signed_volume());
        assert_eq!(mesh.open_edges(), 0, "{file}");
        let solid = mesh.mass_properties(Amount::Density(1000.0)).unwrap();
        let (_, com, inertia) = divergence_theorem(&mesh, 1000.0);
        assert!((solid.com - com).norm() < 1e-6, "{file}");
        // Nearly equal moments (wrist3) keep their axes.
        assert_close(&solid.inertia_com, &inertia, F32_REL);
    }
}

#[test]
fn the_panda_collision_objs_load_and_link6_is_not_closed() {
    let dir = common::kept("urdf_panda_pybullet_placeholder_inertia/meshes/panda/collision");
    for name in ["link0", "link1", "link2", "link3", "link4", "link5", "link6", "link7", "hand", "finger-high-quality"]
    {
        let mesh = read(&dir.join(format!("{name}.obj")), 1.0);
        let size = mesh.bounding_box().unwrap().size();
        assert!(size.max() > 0.05 && size.max() < 0.35, "{name}: {size}");
        if name == "link6" {
            // The file's surface has holes: no volume to speak of.
            assert!(mesh.open_edges() > 100, "{}", mesh.open_edges());
            assert!(matches!(mesh.mass_properties(Amount::Mass(1.0)), Err(MeshProblem::NotClosed { .. })));
        } else {
            assert_eq!(mesh.open_edges(), 0, "{name}");
            assert!(mesh.signed_volume() > 1e-5, "{name}");
        }
    }
}
