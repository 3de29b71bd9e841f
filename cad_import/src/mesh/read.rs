//! Reading mesh files through `mesh-loader`.

use std::path::Path;

use nalgebra::Vector3;

use super::{MeshError, MeshProblem, TriangleMesh};
use crate::{Geometry, LinkGeometry};

/// Formats recognised by their extension but not read, with the name messages use.
const UNSUPPORTED: [(&str, &str); 11] = [
    ("step", "STEP"),
    ("stp", "STEP"),
    ("iges", "IGES"),
    ("igs", "IGES"),
    ("ply", "PLY"),
    ("gltf", "glTF"),
    ("glb", "glTF"),
    ("fbx", "FBX"),
    ("3mf", "3MF"),
    ("wrl", "VRML"),
    ("3ds", "3DS"),
];

/// Reads the mesh file at `path` (STL ASCII or binary, OBJ, Collada DAE; the format
/// from the extension) as one triangle mesh in the shape's frame, every part of the
/// file merged and each vertex multiplied component-wise by `scale` (URDF's
/// `scale`, `0.001` for a file in millimetres). A Collada file's `<unit>` is applied
/// by the reader. A scale with a negative product mirrors the mesh; its triangles
/// are turned over so that they still face outwards.
///
/// Errors name the file: [`MeshProblem::NotFound`], [`MeshProblem::Unreadable`],
/// [`MeshProblem::UnsupportedFormat`], [`MeshProblem::Empty`] and the problems of
/// [`TriangleMesh::new`].
pub fn read(path: &Path, scale: Vector3<f64>) -> Result<TriangleMesh, MeshError> {
    let error = |problem| MeshError { file: path.display().to_string(), link: None, problem };
    let extension = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).unwrap_or_default();
    if let Some((_, format)) = UNSUPPORTED.iter().find(|(e, _)| *e == extension) {
        return Err(error(MeshProblem::UnsupportedFormat { format: format.to_string() }));
    }
    let bytes = std::fs::read(path).map_err(|e| match e.kind() {
        std::io::ErrorKind::NotFound => error(MeshProblem::NotFound),
        _ => error(MeshProblem::Unreadable(e.to_string())),
    })?;
    let loader = mesh_loader::Loader::default();
    let scene = match extension.as_str() {
        "stl" => loader.load_stl_from_slice(&binary_stl_without_solid(bytes), path),
        "obj" => loader.load_obj_from_slice(&bytes, path),
        "dae" => loader.load_collada_from_slice(&bytes, path),
        "" => return Err(error(MeshProblem::UnsupportedFormat { format: "a file without extension".into() })),
        other => return Err(error(MeshProblem::UnsupportedFormat { format: format!(".{other}") })),
    }
    .map_err(|e| error(MeshProblem::Unreadable(e.to_string())))?;
    let mirrored = scale.x * scale.y * scale.z < 0.0;
    let mut positions = Vec::new();
    let mut triangles = Vec::new();
    for part in &scene.meshes {
        let offset =
            u32::try_from(positions.len()).map_err(|_| error(MeshProblem::Unreadable("too many vertices".into())))?;
        positions.extend(
            part.vertices
                .iter()
                .map(|v| Vector3::new(f64::from(v[0]) * scale.x, f64::from(v[1]) * scale.y, f64::from(v[2]) * scale.z)),
        );
        triangles.extend(part.faces.iter().map(|f| {
            let [a, b, c] = f.map(|i| i.saturating_add(offset));
            if mirrored { [a, c, b] } else { [a, b, c] }
        }));
    }
    if triangles.is_empty() {
        return Err(error(MeshProblem::Empty));
    }
    TriangleMesh::new(positions, triangles).map_err(error)
}

/// The mesh of a link's shape, in the shape's frame with its scale applied; `Ok(None)`
/// for a box, cylinder or sphere. Errors name the file (or the URI, when the import
/// could not resolve it) and the link.
pub fn load(shape: &LinkGeometry) -> Result<Option<TriangleMesh>, MeshError> {
    let Geometry::Mesh { uri, resolved, scale } = &shape.geometry else {
        return Ok(None);
    };
    let Some(path) = resolved else {
        return Err(MeshError { file: uri.clone(), link: Some(shape.link.clone()), problem: MeshProblem::Unresolved });
    };
    read(path, *scale).map(Some).map_err(|e| MeshError { link: Some(shape.link.clone()), ..e })
}

/// A binary STL whose 80-byte header begins with `solid` (SolidWorks and others write
/// their ASCII keyword there) with that word changed, so that mesh-loader 0.1 does not
/// take it for ASCII and fail at byte 83. A file is binary when its size is exactly
/// 84 bytes plus 50 per triangle of the count at bytes 80–83.
fn binary_stl_without_solid(mut bytes: Vec<u8>) -> Vec<u8> {
    let count = bytes.get(80..84).map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]) as u64);
    let binary = count.is_some_and(|n| 84 + 50 * n == bytes.len() as u64);
    if binary && bytes.starts_with(b"solid") {
        bytes[..5].copy_from_slice(b"SOLID");
    }
    bytes
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A binary STL of one triangle whose header begins with `solid`, as SolidWorks
    /// writes them (the Solo-12's feet are such files).
    #[test]
    fn a_binary_stl_whose_header_says_solid_is_read_as_binary() {
        let mut bytes = b"solid foot".to_vec();
        bytes.resize(80, b' ');
        bytes.extend_from_slice(&1u32.to_le_bytes());
        for v in [[0.0f32, 0.0, 1.0], [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]] {
            for x in v {
                bytes.extend_from_slice(&x.to_le_bytes());
            }
        }
        bytes.extend_from_slice(&0u16.to_le_bytes());
        let path = std::env::temp_dir().join(format!("lagrange_solid_header_{}.stl", std::process::id()));
        std::fs::write(&path, &bytes).unwrap();
        let mesh = read(&path, Vector3::new(1.0, 1.0, 1.0));
        std::fs::remove_file(&path).ok();
        let mesh = mesh.unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(mesh.triangles().len(), 1);
        // The same bytes with another count are not binary: left alone.
        assert_eq!(binary_stl_without_solid(b"solid x\nendsolid x\n".to_vec()), b"solid x\nendsolid x\n");
    }
}
