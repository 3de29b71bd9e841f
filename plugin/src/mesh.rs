//! Mesh files (STL, OBJ, Collada DAE through `mesh-loader`) as triangle meshes with
//! normals, and their Bevy meshes.

use std::path::Path;

use bevy::asset::RenderAssetUsages;
use bevy::mesh::{Indices, Mesh, PrimitiveTopology};

/// One part of a mesh file: triangles in the visual's frame, \[m\], the URDF `scale`
/// applied.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TriangleMesh {
    /// \[m\] vertex positions.
    pub positions: Vec<[f32; 3]>,
    /// Unit vertex normals (one per position).
    pub normals: Vec<[f32; 3]>,
    /// Three indices into `positions` per triangle, counter-clockwise seen from outside.
    pub indices: Vec<u32>,
    /// The file's diffuse colour for this part, RGBA in [0, 1] (read as sRGB), if it gives one.
    pub color: Option<[f32; 4]>,
}

impl TriangleMesh {
    /// The Bevy mesh (positions, normals, indices).
    pub fn to_mesh(&self) -> Mesh {
        Mesh::new(PrimitiveTopology::TriangleList, RenderAssetUsages::default())
            .with_inserted_attribute(Mesh::ATTRIBUTE_POSITION, self.positions.clone())
            .with_inserted_attribute(Mesh::ATTRIBUTE_NORMAL, self.normals.clone())
            .with_inserted_indices(Indices::U32(self.indices.clone()))
    }
}

/// Reads a mesh file's `bytes` (`path` names it and its extension the format: STL,
/// OBJ or Collada DAE): each part scaled by `scale`, with flat normals for STL (whose
/// triangles share no vertices) and the file's normals, or smooth ones computed when
/// it has none, otherwise.
pub(crate) fn parse(bytes: &[u8], path: &Path, scale: [f32; 3]) -> std::io::Result<Vec<TriangleMesh>> {
    let scene = mesh_loader::Loader::default().load_from_slice(bytes, path)?;
    let is_stl = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("stl"));
    let parts = scene.meshes.iter().enumerate().map(|(i, part)| {
        let color = scene.materials.get(i).and_then(|m| m.color.diffuse);
        let mut mesh = if is_stl { flat(&part.vertices, &part.faces) } else { shared(part) };
        mesh.color = color;
        apply_scale(&mut mesh, scale);
        mesh
    });
    Ok(parts.filter(|m| !m.indices.is_empty()).collect())
}

/// Every triangle with its own three vertices and its face normal.
fn flat(vertices: &[[f32; 3]], faces: &[[u32; 3]]) -> TriangleMesh {
    let mut mesh = TriangleMesh::default();
    for face in faces {
        let Some(corners) = corners(vertices, face) else { continue };
        let normal = unit(cross(sub(corners[1], corners[0]), sub(corners[2], corners[0])));
        for corner in corners {
            mesh.indices.push(mesh.positions.len() as u32);
            mesh.positions.push(corner);
            mesh.normals.push(normal);
        }
    }
    mesh
}

/// The part's vertices and faces, with its normals when it has one per vertex, else
/// area-weighted averages of the faces' normals.
fn shared(part: &mesh_loader::Mesh) -> TriangleMesh {
    let n = part.vertices.len() as u32;
    let faces: Vec<[u32; 3]> = part.faces.iter().copied().filter(|f| f.iter().all(|&i| i < n)).collect();
    let normals = if part.normals.len() == part.vertices.len() && part.normals.iter().any(|v| *v != [0.0; 3]) {
        part.normals.iter().map(|&v| unit(v)).collect()
    } else {
        let mut sum = vec![[0.0_f32; 3]; part.vertices.len()];
        for face in &faces {
            let [a, b, c] = face.map(|i| part.vertices[i as usize]);
            let weighted = cross(sub(b, a), sub(c, a));
            for &i in face {
                sum[i as usize] = add(sum[i as usize], weighted);
            }
        }
        sum.into_iter().map(unit).collect()
    };
    TriangleMesh { positions: part.vertices.clone(), normals, indices: faces.concat(), color: None }
}

fn corners(vertices: &[[f32; 3]], face: &[u32; 3]) -> Option<[[f32; 3]; 3]> {
    Some([*vertices.get(face[0] as usize)?, *vertices.get(face[1] as usize)?, *vertices.get(face[2] as usize)?])
}

/// Scales positions by `s` and normals by its inverse (then normalised), and turns the
/// triangles over when the scale mirrors.
fn apply_scale(mesh: &mut TriangleMesh, s: [f32; 3]) {
    for p in &mut mesh.positions {
        *p = [p[0] * s[0], p[1] * s[1], p[2] * s[2]];
    }
    let inverse = s.map(|c| if c == 0.0 { 0.0 } else { 1.0 / c });
    for v in &mut mesh.normals {
        *v = unit([v[0] * inverse[0], v[1] * inverse[1], v[2] * inverse[2]]);
    }
    if s[0] * s[1] * s[2] < 0.0 {
        for triangle in mesh.indices.chunks_exact_mut(3) {
            triangle.swap(1, 2);
        }
    }
}

fn sub(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn add(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn cross(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// `v` normalised; +z for a zero vector (a degenerate triangle).
fn unit(v: [f32; 3]) -> [f32; 3] {
    let length = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if length > 0.0 && length.is_finite() { v.map(|c| c / length) } else { [0.0, 0.0, 1.0] }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flat_normals_face_out_of_counter_clockwise_triangles() {
        let vertices = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        let mesh = flat(&vertices, &[[0, 1, 2]]);
        assert_eq!(mesh.normals, vec![[0.0, 0.0, 1.0]; 3]);
        assert_eq!(mesh.indices, vec![0, 1, 2]);
    }

    #[test]
    fn a_mirroring_scale_turns_triangles_over() {
        let mut mesh = flat(&[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]], &[[0, 1, 2]]);
        apply_scale(&mut mesh, [1.0, 1.0, -2.0]);
        assert_eq!(mesh.indices, vec![0, 2, 1]);
        assert_eq!(mesh.normals[0], [0.0, 0.0, -1.0]);
    }
}
