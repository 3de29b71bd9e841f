//! Second-generation Simscape Multibody XML: `<SimMechanicsImportXML version="1.0">`
//! (SimMechanics Link 4.x) and `<SimscapeMultibodyImportXML version="2.0">`
//! (Simscape Multibody Link 5 and later), the files `smimport` reads.
//!
//! What is read, with `smimport`'s meaning:
//!
//! - **Units.** Every number is in `<DataUnits>` (mass and length; inertia is
//!   mass × length²). Without `<DataUnits>` (Creo exports) the assembly's
//!   `<ModelUnits>` are used, with a [`WarningKind::Units`](crate::WarningKind::Units)
//!   note. Long and short spellings are accepted (`kilogram`/`kg`, `millimeter`/`mm`,
//!   `inch`); an unknown unit is an error.
//! - **Instance tree.** Each `<Instance>` is placed in its parent assembly by a
//!   `<Rotation>` (nine numbers, row by row: `R_parent_instance`) and a
//!   `<Translation>`; world poses are their composition from the root assembly,
//!   whose frame is the world. A rotation that is not proper is an error. Every part
//!   instance becomes a body named by its instance names from the root
//!   (`servo-2/bottom cover-1`, `#` and the uid path added where that repeats: uids
//!   are unique only among siblings).
//! - **Sub-assemblies.** The parts of a `rigid="true"` sub-assembly are welded to
//!   its first grounded part (its first part if none is). A flexible
//!   sub-assembly is no body: its parts are bodies of their own.
//! - **Grounded instances** (`grounded="true"`, fixed in the assembly that contains
//!   them) are welded to the ground (the root assembly's frame, a massless body
//!   named after the assembly) at the top level; inside a flexible sub-assembly they
//!   are welded to what it is fixed to (the ground if it is grounded, else its first
//!   grounded part).
//! - **Parts.** `<MassProperties>`: mass, centre of mass in the part frame, and
//!   `Ixx Iyy Izz Iyz Izx Ixy` about the centre of mass in part-frame axes, the
//!   products being the tensor's off-diagonal elements as Simscape defines them
//!   (`Iyz = −∫ y z dm`). A part without them is massless (warned). `<GeometryFile>`
//!   of type STL becomes a mesh, found beside the XML file by its name as written
//!   (spaces included), in the part's own `<ModelUnits>` length (the assembly's when
//!   the part has none): an STL of an inch part has scale 0.0254. Other geometry
//!   (STEP) is not read: warned once per part. Colours are the `<Diffuse>` colour of
//!   the instance's `<VisualProperties>`, else the part's; a `visible="false"`
//!   instance gets no mesh.
//! - **Joints are inferred from the mates** between each pair of bodies
//!   ([`mates`]): concentric + coincident planes → revolute about the concentric
//!   axis, `<Rigid>` or mates that leave nothing free → weld, parallel planes on two
//!   sides → prismatic; what leaves two or more degrees of freedom (a concentric mate
//!   alone: cylindrical; one pair of coincident planes: planar) becomes an unsupported
//!   joint the tree cuts. Each inferred joint is noted
//!   ([`WarningKind::InferredJoint`](crate::WarningKind::InferredJoint)); a
//!   `<ConstraintGeometry>` without `<InstancePath>` is on the root assembly's frame
//!   (the ground). Coincident, Concentric, Parallel, Perpendicular, Angle (the
//!   export-pose angle kept) and Distance between planes and points (the export-pose
//!   distance kept: the file does not give the value) are read; Tangent, Gear,
//!   `UnknownConstraint` (a mate the exporter could not translate) and any other
//!   constraint or geometry pair are not modelled, with a
//!   [`WarningKind::UnsupportedConstraint`](crate::WarningKind::UnsupportedConstraint)
//!   warning, never guessed. Non-unit axes (Creo writes line axes with their
//!   length) are normalised with a note. A mate the export pose does not satisfy
//!   is warned. A dangling `<InstancePath>` is an error.
//! - **Closed loops** (a parallel mechanism) are kept: every joint is in the graph
//!   and the tree cuts the loops.
//! - **Unconnected parts.** `smimport` gives a part that no mate connects a 6-DOF
//!   joint (it floats); a CAD part without mates is almost always bolted on, so the
//!   tree welds such parts to the world at their export pose with a warning naming
//!   them. A model without any ground floats as a whole (a free-flyer root).
//! - **The exporter's log** (`{stem}_error.txt` beside `{stem}.xml`, written when the
//!   exporter could not translate something): each entry becomes a
//!   [`WarningKind::ExporterMessage`](crate::WarningKind::ExporterMessage) warning
//!   located in the log.
//!
//! Not read, without a warning: `<Created>`, `<AssemblyFile>`, `<PartFile>`, the
//! ambient, specular and emissive colours and the shininess, attributes other than
//! those above. Unknown elements are warned about.

#[path = "gen2_bodies.rs"]
mod bodies;
#[path = "gen2_joints.rs"]
mod joints;
#[path = "gen2_log.rs"]
mod log;
#[path = "gen2_mates.rs"]
mod mates;
#[path = "gen2_raw.rs"]
mod raw;

use std::path::Path;

use super::SimscapeOptions;
use super::graph::Graph;
use super::units::{Quantity, to_si};
use crate::urdf::xml::Reader;
use crate::{ImportError, WarningKind};

/// The units the file's numbers are in, as SI factors.
#[derive(Clone, Copy, Debug)]
struct DataUnits {
    /// \[kg\] one data mass unit.
    mass_kg: f64,
    /// \[m\] one data length unit.
    length_m: f64,
}

impl DataUnits {
    /// \[kg m²\] one data inertia unit (mass × length²).
    fn inertia_kg_m2(&self) -> f64 {
        self.mass_kg * self.length_m * self.length_m
    }
}

/// Reads a second-generation file into a graph: a body per part instance, a joint
/// per pair of bodies that mates connect, welds for rigid sub-assemblies and
/// grounded instances.
pub(crate) fn read(doc: &roxmltree::Document, file: &Path, _options: &SimscapeOptions) -> Result<Graph, ImportError> {
    let mut reader = Reader::new(doc, file);
    let raw = raw::read(doc, &mut reader)?;
    let mut graph = Graph {
        name: raw.name.clone(),
        site: raw.site.clone(),
        bodies: Vec::new(),
        joints: Vec::new(),
        warnings: std::mem::take(&mut reader.warnings),
    };
    let units = data_units(&raw, &mut graph)?;
    let mut bodies = bodies::read(&raw, &units, file, &mut graph)?;
    joints::read(&raw, &units, &mut bodies, &mut graph)?;
    if let Some(log) = log::log_file(file) {
        graph.warnings.extend(log::warnings(&log));
    }
    Ok(graph)
}

/// The units of the numbers: `<DataUnits>`, else `<ModelUnits>` (noted).
fn data_units(raw: &raw::RawDocument, graph: &mut Graph) -> Result<DataUnits, ImportError> {
    let units = match (&raw.data_units, &raw.model_units) {
        (Some(data), _) => data,
        (None, Some(model)) => {
            let message = format!(
                "no <DataUnits>: the numbers are read in the model units (mass \"{}\", length \"{}\"), as smimport does",
                model.mass, model.length
            );
            graph.warnings.push(model.site.warning(WarningKind::Units, message));
            model
        }
        (None, None) => {
            return Err(ImportError::MissingElement {
                location: raw.site.location.clone(),
                element: raw.site.element.clone(),
                child: "DataUnits".to_string(),
            });
        }
    };
    Ok(DataUnits {
        mass_kg: to_si(Quantity::Mass, &units.mass, &units.site)?,
        length_m: to_si(Quantity::Length, &units.length, &units.site)?,
    })
}
