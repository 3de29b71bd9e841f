//! What every reader produces: one robot description, whatever the format.

use std::path::Path;

use lagrange::Model;
use nalgebra::{DVector, Vector3};

use crate::format::Format;
use crate::{Collision, Geometry, ImportReport, LinkGeometry, Robot, Warning};

/// A robot ready to simulate or show: the model (actuators applied) with its geometry,
/// named poses, initial state and import report. [`crate::load`] returns one for every
/// format, and [`Description::builtin`] for the built-in robots, so that the `lagrange`
/// tool, the Bevy plugin and a program read robots one way.
///
/// Meshes are held as references resolved on disk ([`Description::meshes`]), never as
/// bytes: a caller reads them through its own reader (the file system for the tool,
/// Bevy's asset reader for the plugin). Joint vectors are in the model's joint order,
/// in SI units.
#[derive(Clone, Debug)]
pub struct Description {
    /// The robot's name: a robot.toml's `name`, else the file's robot name (also the
    /// model's [`Model::name`]).
    pub name: String,
    /// Where it came from: the file's format, or [`Format::Builtin`].
    pub format: Format,
    /// The model, its visual and collision geometry, materials, transmissions and the
    /// import report (geometry and report empty for a built-in robot).
    pub robot: Robot,
    /// Named poses [rad or m]: a robot.toml's `[poses]` or a built-in's (the first is
    /// its default), then the group states of the SRDF read with it
    /// ([`crate::srdf::Srdf::poses`]); none for a URDF without SRDF or a Simscape file.
    pub poses: Vec<(String, DVector<f64>)>,
    /// [rad or m] the initial positions: a robot.toml's `[initial]`, a built-in's
    /// default pose, else zeros.
    pub initial_q: DVector<f64>,
    /// [rad/s or m/s] the initial velocities: a robot.toml's `[initial] qd`, else zeros.
    pub initial_qd: DVector<f64>,
    /// Which link pairs are never tested for collision and the links' surfaces: from
    /// a robot.toml's `[collision]` and the SRDF read with the description (none and
    /// [`crate::Surface::DEFAULT`] otherwise). The shapes are [`Robot::collisions`].
    pub collision: Collision,
}

/// Whether a mesh is shown or collided with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GeometryRole {
    /// A `<visual>`.
    Visual,
    /// A `<collision>`.
    Collision,
}

/// One mesh file a description refers to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeshReference<'a> {
    /// Shown or collided with.
    pub role: GeometryRole,
    /// Its index in [`Robot::visuals`] or [`Robot::collisions`].
    pub index: usize,
    /// The link that carries it.
    pub link: &'a str,
    /// The URI as written (`package://…`, relative, `file://…`).
    pub uri: &'a str,
    /// The file it resolved to (inside the model's folder or the package paths unless
    /// outside paths were allowed); a mesh that did not resolve is in the report and
    /// not listed.
    pub path: &'a Path,
    /// Scale factors along x, y, z (a negative one mirrors the mesh).
    pub scale: Vector3<f64>,
}

impl Description {
    /// A description of `robot` in `format` at rest at its neutral configuration
    /// (q = 0, identity rotations), named after its model.
    pub(crate) fn at_rest(robot: Robot, format: Format) -> Self {
        let nv = robot.model.nv();
        Self {
            name: robot.model.name().to_string(),
            format,
            initial_q: lagrange::configuration::neutral(&robot.model),
            robot,
            poses: Vec::new(),
            initial_qd: DVector::zeros(nv),
            collision: Collision::default(),
        }
    }

    /// This description with its root link floating (`--floating-base`): a free-flyer
    /// [`lagrange::ROOT_JOINT`] joins it to the world, as Pinocchio's
    /// `JointModelFreeFlyer` root does. Poses and the initial state gain the root block
    /// first: the root link at the world origin, axes aligned, at rest. A model whose
    /// root already floats (a URDF `floating` joint) is returned as it is.
    pub fn with_floating_base(mut self) -> Result<Self, lagrange::BuildError> {
        if self.robot.model.has_floating_base() {
            return Ok(self);
        }
        let model = crate::check::floating_model(&self.robot.model)?;
        let root_q = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0];
        let prepend = |block: &[f64], rest: &DVector<f64>| {
            DVector::from_iterator(block.len() + rest.len(), block.iter().chain(rest.iter()).copied())
        };
        self.initial_q = prepend(&root_q, &self.initial_q);
        self.initial_qd = prepend(&[0.0; 6], &self.initial_qd);
        for (_, q) in &mut self.poses {
            *q = prepend(&root_q, q);
        }
        self.robot.model = model;
        Ok(self)
    }

    /// The built-in robot `name` ([`lagrange::robots::names`]) at its default pose, or
    /// `None` for an unknown name.
    pub fn builtin(name: &str) -> Option<Self> {
        let builtin = lagrange::robots::builtin(name)?;
        let initial_q = builtin.default_pose().clone();
        let robot = Robot::bare(builtin.model);
        let mut description = Self::at_rest(robot, Format::Builtin(builtin.description));
        description.poses = builtin.poses.into_iter().map(|(n, q)| (n.to_string(), q)).collect();
        description.initial_q = initial_q;
        Some(description)
    }

    /// The model that is simulated.
    pub fn model(&self) -> &Model {
        &self.robot.model
    }

    /// Everything suspicious the import noticed, in file order (none for a built-in).
    pub fn warnings(&self) -> &[Warning] {
        &self.robot.report.warnings
    }

    /// The import report.
    pub fn report(&self) -> &ImportReport {
        &self.robot.report
    }

    /// The pose called `name` [rad or m], if there is one.
    pub fn pose(&self, name: &str) -> Option<&DVector<f64>> {
        self.poses.iter().find(|(n, _)| n == name).map(|(_, q)| q)
    }

    /// Every mesh file the visuals and collisions refer to that resolved, visuals first.
    pub fn meshes(&self) -> impl Iterator<Item = MeshReference<'_>> {
        let visuals = references(&self.robot.visuals, GeometryRole::Visual);
        visuals.chain(references(&self.robot.collisions, GeometryRole::Collision))
    }
}

fn references(shapes: &[LinkGeometry], role: GeometryRole) -> impl Iterator<Item = MeshReference<'_>> {
    shapes.iter().enumerate().filter_map(move |(index, shape)| match &shape.geometry {
        Geometry::Mesh { uri, resolved: Some(path), scale } => {
            Some(MeshReference { role, index, link: &shape.link, uri, path, scale: *scale })
        }
        _ => None,
    })
}
