//! Why a collision shape could not be made.

use thiserror::Error;

/// A collision shape that could not be turned into a parry3d shape.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum CollisionError {
    /// The mesh file could not be read (the error names the file and the link).
    #[error(transparent)]
    Mesh(#[from] lagrange_cad::mesh::MeshError),
    /// The shape's link is not a link of the model.
    #[error("collision shape {index} is on link `{link}`, which the model does not have; expected one of its links")]
    UnknownLink {
        /// The shape's index in the robot's collisions.
        index: usize,
        /// The link it names.
        link: String,
    },
    /// A mesh whose vertices span no volume (flat or a line) has no convex hull.
    #[error(
        "mesh {file} (link `{link}`): its vertices span no volume, so it has no convex hull; expected a solid, or the triangle-mesh mode"
    )]
    FlatHull {
        /// The mesh file.
        file: String,
        /// The link that carries it.
        link: String,
    },
    /// parry3d refused the triangle mesh.
    #[error("mesh {file} (link `{link}`): parry3d refused the triangle mesh: {message}")]
    TriMesh {
        /// The mesh file.
        file: String,
        /// The link that carries it.
        link: String,
        /// parry3d's reason.
        message: String,
    },
}
