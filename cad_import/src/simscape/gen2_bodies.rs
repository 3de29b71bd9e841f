//! The instance tree → bodies: one body per part instance, posed in the world by
//! composing the instances' transforms, its mass properties and mesh in SI units;
//! the parts of a rigid sub-assembly welded together, grounded instances welded to
//! what they are fixed in.

use std::collections::{HashMap, HashSet};
use std::path::Path;

use lagrange::Transform;
use nalgebra::{Matrix3, Vector3};

use super::DataUnits;
use super::raw::{RawDocument, RawInstance, RawPart, RawUnits};
use crate::simscape::graph::{
    Body, Graph, Joint, JointKind, Mesh, RotationTolerance, Snapped, locate_mesh, orthonormality_error,
    snapped_rotation,
};
use crate::simscape::units::{Quantity, to_si};
use crate::urdf::xml::Site;
use crate::{ImportError, WarningKind};

/// How far from orthonormal an instance's rotation may be. The exports write full
/// double precision: the samples' rotations are off by up to 1.1e-15 (max |RᵀR − I|;
/// 1.1e-15 in the iCub wrist, 4.4e-16 in the hexapod and the pendulum), so 1e-12 is
/// rounding; up to 1e-6 a rotation is snapped with a warning, beyond it is refused.
const ROTATION_TOLERANCE: RotationTolerance = RotationTolerance { rounding: 1e-12, refused: 1e-6 };

/// Where an instance is and which body carries it.
#[derive(Clone, Debug)]
pub(super) struct Placed {
    /// The instance frame in the world at the export pose (`x_world_instance`).
    pub(super) x_world_instance: Transform,
    /// The body the instance's frame is fixed on: its own body for a part, the
    /// first part of a rigid sub-assembly; `None` for a flexible sub-assembly.
    pub(super) body: Option<usize>,
}

/// The bodies read so far, and what constraints need to find them.
pub(super) struct Bodies {
    /// Every instance by its uid path from the root.
    pub(super) instances: HashMap<Vec<String>, Placed>,
    /// The ground body (the root assembly's frame), once something is fixed to it.
    ground: Option<usize>,
}

impl Bodies {
    /// The ground body, added to `graph` the first time it is needed.
    pub(super) fn ground(&mut self, raw: &RawDocument, graph: &mut Graph) -> usize {
        if let Some(ground) = self.ground {
            return ground;
        }
        let taken = graph.bodies.iter().any(|b| b.name == raw.name);
        let name = if taken { format!("{} (ground)", raw.name) } else { raw.name.clone() };
        let mut body = Body::massless(name, raw.root_site.clone(), Transform::identity());
        body.is_ground = true;
        graph.bodies.push(body);
        let index = graph.bodies.len() - 1;
        self.ground = Some(index);
        index
    }
}

/// What grounded instances of an assembly are welded to.
#[derive(Clone, Copy, Debug)]
enum Anchor {
    /// The ground (the root assembly, or a grounded sub-assembly in it).
    Ground,
    /// A body (the first grounded part of a flexible sub-assembly that is not grounded).
    Body(usize),
    /// Nothing yet: the first grounded instance becomes the anchor.
    Unset,
}

/// Everything the walk through the instance tree needs.
struct Walk<'a> {
    raw: &'a RawDocument,
    units: &'a DataUnits,
    file: &'a Path,
    graph: &'a mut Graph,
    bodies: Bodies,
    /// Body names by uid path.
    names: HashMap<Vec<String>, String>,
    /// Parts whose geometry file was already warned about.
    warned_geometry: HashSet<String>,
}

/// Adds a body for every part instance of `raw` to `graph`, and the welds of rigid
/// sub-assemblies and grounded instances.
pub(super) fn read(
    raw: &RawDocument,
    units: &DataUnits,
    file: &Path,
    graph: &mut Graph,
) -> Result<Bodies, ImportError> {
    let bodies = Bodies { instances: HashMap::new(), ground: None };
    let names = body_names(&raw.instances)?;
    let mut walk = Walk { raw, units, file, graph, bodies, names, warned_geometry: HashSet::new() };
    let mut anchor = Anchor::Ground;
    walk.instances(&raw.instances, &[], &Transform::identity(), &mut anchor, false)?;
    Ok(walk.bodies)
}

impl Walk<'_> {
    /// Reads `instances` (children of the assembly at `path`, posed at
    /// `x_world_parent`), welding grounded ones to `anchor` unless `in_rigid` (the
    /// caller welds a rigid sub-assembly's parts). Returns the bodies made, with
    /// whether their instance is grounded.
    fn instances(
        &mut self,
        instances: &[RawInstance],
        path: &[String],
        x_world_parent: &Transform,
        anchor: &mut Anchor,
        in_rigid: bool,
    ) -> Result<Vec<(usize, bool)>, ImportError> {
        let mut made = Vec::new();
        for instance in instances {
            let mut instance_path = path.to_vec();
            instance_path.push(instance.uid.clone());
            let x_world_instance = x_world_parent.compose(&self.x_parent_instance(instance)?);
            let part = self.raw.parts.iter().find(|p| p.uid == instance.entity_uid);
            let placed_body = if let Some(part) = part {
                if let Some(nested) = instance.children.first() {
                    let message = format!(
                        "an instance of part `{}` holds nested <Instance> elements; they are ignored",
                        part.name
                    );
                    self.graph.warnings.push(nested.site.warning(WarningKind::UnknownElement, message));
                }
                let body = self.part_body(instance, part, &instance_path, x_world_instance)?;
                made.push((body, instance.grounded));
                if instance.grounded && !in_rigid {
                    self.attach(body, anchor, &instance.site);
                }
                Some(body)
            } else if instance.children.is_empty() && !self.raw.assemblies.iter().any(|a| a.uid == instance.entity_uid)
            {
                return Err(ImportError::Unresolved {
                    location: instance.site.location.clone(),
                    element: instance.site.element.clone(),
                    kind: "part or assembly",
                    name: instance.entity_uid.clone(),
                    expected: "the uid of a <Part> in <Parts> or of an <Assembly> in <Assemblies>".to_string(),
                });
            } else if instance.rigid || in_rigid {
                let inner = self.instances(&instance.children, &instance_path, &x_world_instance, anchor, true)?;
                // A rigid sub-assembly inside another is welded with the outer one's parts.
                let first =
                    if in_rigid { inner.first().map(|(body, _)| *body) } else { self.weld_rigid(&inner, instance) };
                if let Some(first) = first
                    && instance.grounded
                    && !in_rigid
                {
                    self.attach(first, anchor, &instance.site);
                }
                made.extend(inner);
                first
            } else {
                // Grounded instances of a flexible sub-assembly are fixed in it: in
                // whatever it is fixed to if it is grounded, else to each other.
                let mut inner_anchor = if instance.grounded { *anchor } else { Anchor::Unset };
                let inner =
                    self.instances(&instance.children, &instance_path, &x_world_instance, &mut inner_anchor, false)?;
                made.extend(inner);
                None
            };
            self.bodies.instances.insert(instance_path, Placed { x_world_instance, body: placed_body });
        }
        Ok(made)
    }

    /// Welds the bodies of a rigid sub-assembly to its first grounded body (its
    /// first body if none is grounded); returns that body.
    fn weld_rigid(&mut self, inner: &[(usize, bool)], sub: &RawInstance) -> Option<usize> {
        let first = inner.iter().find(|(_, grounded)| *grounded).or(inner.first()).map(|(body, _)| *body)?;
        for &(body, _) in inner {
            if body != first {
                let name = format!("rigid {}: {}", sub.name, self.graph_name(body));
                self.weld(first, body, name, &sub.site);
            }
        }
        Some(first)
    }

    /// Fixes grounded `body` to `anchor`.
    fn attach(&mut self, body: usize, anchor: &mut Anchor, site: &Site) {
        let base = match *anchor {
            Anchor::Ground => self.bodies.ground(self.raw, self.graph),
            Anchor::Body(base) => base,
            Anchor::Unset => {
                *anchor = Anchor::Body(body);
                return;
            }
        };
        let name = format!("grounded {}", self.graph_name(body));
        self.weld(base, body, name, site);
    }

    fn graph_name(&self, body: usize) -> String {
        self.graph.bodies.get(body).map_or_else(String::new, |b| b.name.clone())
    }

    /// A weld from `base` to `follower` at the follower's frame.
    fn weld(&mut self, base: usize, follower: usize, name: String, site: &Site) {
        let x_world_joint = self.graph.bodies.get(follower).map_or_else(Transform::identity, |b| b.x_world_body);
        self.graph.joints.push(Joint {
            name,
            site: site.clone(),
            base,
            follower,
            kind: JointKind::Weld,
            p_world_base: x_world_joint.translation,
            x_world_joint,
            axis_world: Vector3::z_axis(),
            limits: None,
        });
    }

    /// The instance's pose in its parent, in metres; its rotation must be proper (it is
    /// snapped to the nearest rotation, with a warning beyond rounding).
    fn x_parent_instance(&mut self, instance: &RawInstance) -> Result<Transform, ImportError> {
        let r = instance.r_parent_instance;
        let site = &instance.rotation_site;
        let Some(Snapped { rotation, warning }) = snapped_rotation(&r, ROTATION_TOLERANCE, site) else {
            return Err(ImportError::Unsupported {
                location: site.location.clone(),
                element: site.element.clone(),
                construct: format!(
                    "a rotation matrix that is not a proper rotation (|RᵀR − I| = {:.3e}, det R = {:.6})",
                    orthonormality_error(&r),
                    r.determinant()
                ),
                expected: "nine numbers, row by row, of an orthonormal matrix with determinant +1".to_string(),
            });
        };
        self.graph.warnings.extend(warning);
        Ok(Transform::new(rotation, instance.p_parent_instance * self.units.length_m))
    }

    /// The body of a part instance.
    fn part_body(
        &mut self,
        instance: &RawInstance,
        part: &RawPart,
        path: &[String],
        x_world_body: Transform,
    ) -> Result<usize, ImportError> {
        let name = self.names.get(path).cloned().unwrap_or_else(|| instance.name.clone());
        let mut body = Body::massless(name, instance.site.clone(), x_world_body);
        match &part.mass {
            Some(mass) => {
                let kg = mass.mass * self.units.mass_kg;
                if kg < 0.0 {
                    return Err(ImportError::NegativeMass {
                        location: mass.site.location.clone(),
                        element: mass.site.element.clone(),
                        mass: kg,
                    });
                }
                let [ixx, iyy, izz, iyz, izx, ixy] = mass.inertia.map(|v| v * self.units.inertia_kg_m2());
                body.mass = kg;
                body.com_body = mass.com_part * self.units.length_m;
                body.inertia_com_body = Matrix3::new(ixx, ixy, izx, ixy, iyy, iyz, izx, iyz, izz);
                body.inertia_site = mass.site.clone();
            }
            None => {
                let message = format!("part `{}` has no <MassProperties>; imported massless", part.name);
                self.graph.warnings.push(part.site.warning(WarningKind::NoInertial, message));
            }
        }
        if instance.visible {
            body.meshes.extend(self.mesh(instance, part)?);
        }
        self.graph.bodies.push(body);
        Ok(self.graph.bodies.len() - 1)
    }

    /// The part's STL file, in the part's own length unit; other geometry is warned
    /// about once per part.
    fn mesh(&mut self, instance: &RawInstance, part: &RawPart) -> Result<Option<Mesh>, ImportError> {
        let Some(geometry) = &part.geometry else { return Ok(None) };
        if !geometry.file_type.eq_ignore_ascii_case("STL") {
            if self.warned_geometry.insert(part.uid.clone()) {
                let message = format!(
                    "geometry file \"{}\" is of type {}, which Lagrange does not read (only STL); part `{}` has no visual",
                    geometry.name,
                    if geometry.file_type.is_empty() { "(none)" } else { &geometry.file_type },
                    part.name
                );
                self.graph.warnings.push(geometry.site.warning(WarningKind::Geometry, message));
            }
            return Ok(None);
        }
        let scale = match (&part.model_units, &self.raw.model_units) {
            (Some(units), _) => length_unit(units)?,
            (None, Some(assembly)) => {
                if self.warned_geometry.insert(part.uid.clone()) {
                    let message = format!(
                        "part `{}` has no <ModelUnits>; its STL is read in the assembly's length unit \"{}\"",
                        part.name, assembly.length
                    );
                    self.graph.warnings.push(part.site.warning(WarningKind::Units, message));
                }
                length_unit(assembly)?
            }
            (None, None) => self.units.length_m,
        };
        let color = instance.visual.as_ref().or(part.visual.as_ref()).map(|v| v.diffuse);
        Ok(Some(Mesh {
            file: geometry.name.clone(),
            resolved: locate_mesh(&geometry.name, self.file),
            scale,
            x_body_mesh: Transform::identity(),
            color,
            site: geometry.site.clone(),
        }))
    }
}

/// \[m\] one length unit of `units`.
fn length_unit(units: &RawUnits) -> Result<f64, ImportError> {
    to_si(Quantity::Length, &units.length, &units.site)
}

/// Unique body names by uid path: the instance names from the root joined by `/`
/// (`servo-2/bottom cover-1`), followed by `#` and the uid path where that name is
/// not unique.
fn body_names(instances: &[RawInstance]) -> Result<HashMap<Vec<String>, String>, ImportError> {
    let mut found: Vec<(Vec<String>, Vec<String>, &RawInstance)> = Vec::new();
    collect(instances, &[], &[], &mut found);
    let mut names = HashMap::new();
    let mut seen: HashMap<&Vec<String>, &RawInstance> = HashMap::new();
    for (uids, _, instance) in &found {
        if let Some(first) = seen.insert(uids, instance) {
            return Err(ImportError::DuplicateName {
                location: instance.site.location.clone(),
                element: instance.site.element.clone(),
                kind: "instance uid",
                name: uids.join("/"),
                first_line: first.site.location.line,
            });
        }
    }
    let mut counts: HashMap<String, usize> = HashMap::new();
    for (_, path_names, _) in &found {
        *counts.entry(path_names.join("/")).or_default() += 1;
    }
    for (uids, path_names, _) in &found {
        let plain = path_names.join("/");
        let repeated = counts.get(&plain).is_some_and(|&n| n > 1);
        let name = if repeated { format!("{plain}#{}", uids.join("/")) } else { plain };
        names.insert(uids.clone(), name);
    }
    Ok(names)
}

/// Every instance below `instances` with its uid path and name path.
fn collect<'a>(
    instances: &'a [RawInstance],
    uids: &[String],
    names: &[String],
    found: &mut Vec<(Vec<String>, Vec<String>, &'a RawInstance)>,
) {
    for instance in instances {
        let mut uids = uids.to_vec();
        uids.push(instance.uid.clone());
        let mut names = names.to_vec();
        names.push(instance.name.clone());
        collect(&instance.children, &uids, &names, found);
        found.push((uids, names, instance));
    }
}
