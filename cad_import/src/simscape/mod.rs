//! The Simscape Multibody (SimMechanics) XML reader: the files SimMechanics Link /
//! Simscape Multibody Link exports from SolidWorks, Creo (Pro/E) and Inventor.
//!
//! Two generations exist, told apart by the root element:
//!
//! | root | generation | reader |
//! |---|---|---|
//! | `<PhysicalModelingXMLFile>` | first (SimMechanics 1G, Link ≤ 4.x) | `gen1` |
//! | `<SimMechanicsImportXML>` (v1.0), `<SimscapeMultibodyImportXML>` (v2.0) | second | `gen2` |
//!
//! Both are read into one multibody graph (bodies, joints, SI units, world
//! coordinates at the export pose), which is then turned into a tree:
//!
//! - the root is the ground (several grounds are welded together); without one the
//!   model floats: a free-flyer `root_joint` joins the first body to the world at its
//!   export pose, with a warning;
//! - a spanning tree is chosen breadth-first from the root, joints in document
//!   order; every joint left out closes a loop and is cut, with a
//!   [`WarningKind::ClosedLoop`](crate::WarningKind::ClosedLoop) warning naming the
//!   loop, and kept as a loop closure ([`lagrange::LoopSpec`], named as the joint):
//!   frame A on the joint's base body at its base port, frame B on its follower at
//!   the joint frame, both with the joint frame's axes (they coincide at the export
//!   pose); a revolute primitive is a revolute closure about its axis, a prismatic
//!   one prismatic, a spherical one spherical, a weld a weld. A loop whose other
//!   joints are all welds is rigid and gets no closure (the cut changes nothing), nor
//!   does one primitive of a joint with several (a chain through massless bodies: a
//!   closure of part of it is not supported), each said in the warning;
//! - gravity: the file states none, so the exporting tool's default applies
//!   ([`crate::gravity`]): first generation (0, −9.81, 0) m/s² (SimMechanics' Machine
//!   Environment block), second (0, 0, −9.80665) m/s² (Simscape Multibody's Mechanism
//!   Configuration block), in the file's own world frame (never re-oriented);
//! - bodies that no joint connects to the root are welded to the world at their
//!   export pose, with a [`WarningKind::InferredJoint`](crate::WarningKind::InferredJoint) warning;
//! - `q = 0` is the export pose. A link's frame has its body's axes; its origin is
//!   the body origin, except behind a revolute joint, where it is the joint's
//!   origin (on the axis). Joints are ordered depth-first from the root, siblings
//!   in document order;
//! - inertia tensors are checked ([`lagrange::inertia::physical_defects`]), massless
//!   moving bodies warned, as the URDF reader does;
//! - meshes become visuals, [`Geometry::Mesh`](crate::Geometry::Mesh) whose `scale`
//!   turns the file's units into metres (`0.0254` for an STL in inches); they are
//!   located beside the XML file but not loaded; a missing one is warned. Each is
//!   a collision shape too (the same mesh, placement and scale: an export's meshes
//!   are the parts' CAD surfaces, the only geometry it has).
//!
//! First generation (`gen1`): `<Body>` (mass, inertia about the CG in the CG
//! frame's axes, frames, `geometryFileName`, `MaterialProp` colour), `<Ground>`,
//! nested `<Subsystem>`s, `<SimpleJoint>` with `revolute`, `prismatic` and `weld`
//! primitives, `<base>`/`<follower>` frame references. Each quantity carries its
//! unit (`"lbm"`, `"mm"`, `"lbm*in^2"`); an unknown unit is an error. Frames are
//! given in WORLD; the body frame is its `CS1` (the part's CAD frame), the CG frame
//! places the inertia. User-added frames (`(USERADDED)`, sensor frames) are kept
//! as model frames named `{body}/{displayName}`. Ignored without a warning: volume,
//! surface area, `status`, `nodeID`, `connectionPorts`, the file's header.
//!
//! Second generation (`gen2`): see that module.

mod gen1;
mod gen2;
pub(crate) mod graph;
mod tree;
pub(crate) mod units;

use std::path::Path;

use nalgebra::Vector3;

use crate::gravity::{SIMMECHANICS_GRAVITY, SIMSCAPE_MULTIBODY_GRAVITY};
use crate::{GravitySource, ImportError, Location, Robot};

/// How to read a Simscape Multibody XML file.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct SimscapeOptions {
    /// [m/s², the file's world frame] gravitational acceleration to use instead of
    /// the exporting tool's default. `None` (the default): the file states no gravity,
    /// so the tool's default applies, first-generation SimMechanics' (0, −9.81, 0)
    /// ([`crate::gravity::SIMMECHANICS_GRAVITY`]) or Simscape Multibody's
    /// (0, 0, −9.80665) ([`crate::gravity::SIMSCAPE_MULTIBODY_GRAVITY`]).
    pub gravity: Option<Vector3<f64>>,
}

/// The root elements this reader accepts, as [`ImportError::WrongRoot`] lists them.
const ROOTS: &str = "PhysicalModelingXMLFile, SimMechanicsImportXML or SimscapeMultibodyImportXML";

/// Reads the Simscape Multibody XML file at `path`.
///
/// Errors: [`ImportError::Io`] if the file cannot be read, otherwise as
/// [`parse_str`].
pub fn load(path: &Path, options: &SimscapeOptions) -> Result<Robot, ImportError> {
    let text = crate::xml_document::read_text(path, crate::xml_document::DEFAULT_MAX_FILE_SIZE)?;
    parse_str(&text, path, options)
}

/// Reads Simscape Multibody XML `text`, of either generation. `file` names the text
/// in messages, and mesh files are looked for in its folder (the file itself need
/// not exist).
///
/// Errors: [`ImportError::Xml`] for malformed XML, [`ImportError::WrongRoot`] for
/// another root element, and the located errors of the readers (missing or
/// malformed values, unknown units, undefined frame references, unsupported joint
/// primitives).
pub fn parse_str(text: &str, file: &Path, options: &SimscapeOptions) -> Result<Robot, ImportError> {
    let doc = crate::xml_document::parse(text, file)?;
    let root = doc.root_element();
    let (graph, default, source) = match root.tag_name().name() {
        "PhysicalModelingXMLFile" => {
            (gen1::read(&doc, file, options)?, SIMMECHANICS_GRAVITY, GravitySource::simmechanics())
        }
        "SimMechanicsImportXML" | "SimscapeMultibodyImportXML" => {
            (gen2::read(&doc, file, options)?, SIMSCAPE_MULTIBODY_GRAVITY, GravitySource::simscape_multibody())
        }
        found => {
            let p = doc.text_pos_at(root.range().start);
            return Err(ImportError::WrongRoot {
                location: Location { file: file.to_path_buf(), line: p.row, column: p.col },
                found: found.to_string(),
                expected: ROOTS,
            });
        }
    };
    match options.gravity {
        Some(g) => tree::robot(graph, g, GravitySource::Override { by: "the reader's options".to_string() }),
        None => tree::robot(graph, crate::gravity::vector(default), source),
    }
}
