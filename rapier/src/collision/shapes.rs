//! A robot's collision geometry → parry3d shapes placed on the model's bodies.

use std::f64::consts::FRAC_PI_2;

use lagrange::{Frame, FrameKind, Model, Transform};
use lagrange_cad::mesh::{MeshError, MeshProblem};
use lagrange_cad::{Collision, Geometry, LinkGeometry, Robot, Surface};
use nalgebra::Vector3;
use parry3d::shape::SharedShape;

use super::CollisionError;
use crate::convert::{from_real, to_real, to_vector};

/// How a mesh becomes a parry3d shape.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum MeshMode {
    /// The convex hull of the mesh's vertices (fast and robust contact; fills the
    /// mesh's hollows).
    #[default]
    ConvexHull,
    /// The triangle mesh itself (exact surface, no inside: thin features may tunnel).
    TriMesh,
}

impl MeshMode {
    /// The mode's name in messages (`convex hull`, `triangle mesh`).
    pub fn name(self) -> &'static str {
        match self {
            MeshMode::ConvexHull => "convex hull",
            MeshMode::TriMesh => "triangle mesh",
        }
    }
}

/// One collision shape on a body of the model.
#[derive(Clone)]
pub struct BodyShape {
    /// The link whose `<collision>` it is.
    pub link: String,
    /// Its index in [`Robot::collisions`].
    pub index: usize,
    /// The model body that carries the link (0 is the world and what is welded to it).
    pub body: usize,
    /// Placement of the parry3d shape's frame in the body's frame (for a cylinder,
    /// with parry's y axis along the description's z axis).
    pub x_body_shape: Transform,
    /// The shape, in its own frame \[m\].
    pub shape: SharedShape,
    /// Friction and restitution of the link's surface.
    pub surface: Surface,
}

impl std::fmt::Debug for BodyShape {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BodyShape")
            .field("link", &self.link)
            .field("index", &self.index)
            .field("body", &self.body)
            .field("x_body_shape", &self.x_body_shape)
            .field("shape", &self.shape.shape_type())
            .field("surface", &self.surface)
            .finish()
    }
}

/// Every collision shape of `robot` as a parry3d shape on its body, in the order of
/// [`Robot::collisions`], with the surfaces `collision` gives; meshes are read from
/// their resolved files and turned into shapes as `mode` says.
///
/// Errors: a mesh that cannot be read or did not resolve ([`CollisionError::Mesh`]),
/// a flat mesh as a convex hull ([`CollisionError::FlatHull`]), a triangle mesh parry3d
/// refuses ([`CollisionError::TriMesh`]), a shape on a link the model lacks
/// ([`CollisionError::UnknownLink`]).
pub fn body_shapes(robot: &Robot, collision: &Collision, mode: MeshMode) -> Result<Vec<BodyShape>, CollisionError> {
    robot
        .collisions
        .iter()
        .enumerate()
        .map(|(index, geometry)| body_shape(robot, collision, index, geometry, mode))
        .collect()
}

fn body_shape(
    robot: &Robot,
    collision: &Collision,
    index: usize,
    geometry: &LinkGeometry,
    mode: MeshMode,
) -> Result<BodyShape, CollisionError> {
    let frame = link_frame(&robot.model, &geometry.link)
        .ok_or_else(|| CollisionError::UnknownLink { index, link: geometry.link.clone() })?;
    let x_body_geometry = frame.x_body_frame.compose(&geometry.origin);
    let (shape, x_geometry_shape) = parry_shape(geometry, mode)?;
    Ok(BodyShape {
        link: geometry.link.clone(),
        index,
        body: frame.body,
        x_body_shape: x_body_geometry.compose(&x_geometry_shape),
        shape,
        surface: collision.surface(&geometry.link),
    })
}

/// The frame of link `link` of `model` (its body and its place on it), if it has one.
pub(super) fn link_frame<'m>(model: &'m Model, link: &str) -> Option<&'m Frame> {
    model.frame_id(link).map(|id| &model.frames()[id]).filter(|f| f.kind == FrameKind::Link)
}

/// The parry3d shape of `geometry` and its placement in the geometry's frame.
fn parry_shape(geometry: &LinkGeometry, mode: MeshMode) -> Result<(SharedShape, Transform), CollisionError> {
    let shape = match &geometry.geometry {
        Geometry::Box { size } => {
            let half = size * 0.5;
            SharedShape::cuboid(to_real(half.x), to_real(half.y), to_real(half.z))
        }
        Geometry::Cylinder { radius, length } => {
            // parry's cylinder is along y; +90° about x takes y to z.
            let y_to_z = Transform::from_axis_angle(&Vector3::x_axis(), FRAC_PI_2);
            return Ok((SharedShape::cylinder(to_real(length * 0.5), to_real(*radius)), y_to_z));
        }
        Geometry::Sphere { radius } => SharedShape::ball(to_real(*radius)),
        Geometry::Mesh { uri, .. } => {
            let file = || uri.clone();
            let link = || geometry.link.clone();
            // `mesh::load` reads every mesh shape; `None` cannot come back for one.
            let unresolved = || MeshError { file: file(), link: Some(link()), problem: MeshProblem::Unresolved };
            let mesh = lagrange_cad::mesh::load(geometry)?.ok_or_else(unresolved)?;
            let points: Vec<_> = mesh.positions().iter().map(to_vector).collect();
            match mode {
                MeshMode::ConvexHull => {
                    // parry3d returns a flat polyhedron for coplanar points.
                    let solid = |hull: &SharedShape| {
                        let volume = from_real(hull.mass_properties(1.0).mass());
                        mesh.bounding_box().is_some_and(|b| b.resolves_volume(volume))
                    };
                    SharedShape::convex_hull(&points)
                        .filter(solid)
                        .ok_or_else(|| CollisionError::FlatHull { file: file(), link: link() })?
                }
                MeshMode::TriMesh => SharedShape::trimesh(points, mesh.triangles().to_vec())
                    .map_err(|e| CollisionError::TriMesh { file: file(), link: link(), message: e.to_string() })?,
            }
        }
    };
    Ok((shape, Transform::identity()))
}
