//! What an import produces: the model and everything around it.

use crate::{GravitySource, ImportReport, LinkGeometry, Material, Transmission};

/// An imported robot: the dynamics model plus what the dynamics do not use.
#[derive(Clone, Debug)]
pub struct Robot {
    /// The validated dynamics model (joints depth-first from the root, siblings in
    /// document order).
    pub model: lagrange::Model,
    /// Visual geometry of every link, in document order.
    pub visuals: Vec<LinkGeometry>,
    /// Collision geometry of every link, in document order.
    pub collisions: Vec<LinkGeometry>,
    /// Named materials: those declared at robot level, then those defined inline
    /// in a visual (see [`LinkGeometry::material`]).
    pub materials: Vec<Material>,
    /// Declared transmissions, one per (transmission, joint) pair.
    pub transmissions: Vec<Transmission>,
    /// Everything suspicious the import noticed.
    pub report: ImportReport,
    /// Where the model's gravity ([`lagrange::Model::gravity`]) came from.
    pub gravity_source: GravitySource,
}

impl Robot {
    /// `model` without geometry, materials, transmissions or warnings (a robot built in
    /// code; its gravity [`GravitySource::Builtin`]).
    pub fn bare(model: lagrange::Model) -> Self {
        Self {
            model,
            visuals: Vec::new(),
            collisions: Vec::new(),
            materials: Vec::new(),
            transmissions: Vec::new(),
            report: ImportReport::default(),
            gravity_source: GravitySource::Builtin,
        }
    }

    /// The material called `name`, if one is declared.
    pub fn material(&self, name: &str) -> Option<&Material> {
        self.materials.iter().find(|m| m.name == name)
    }
}
