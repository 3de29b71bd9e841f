//! First-generation SimMechanics XML (`<PhysicalModelingXMLFile>`, SimMechanics
//! Link up to 4.x) → the multibody graph.
//!
//! Read: `<Body>` (mass, inertia about the CG in the CG frame's axes, frames,
//! `geometryFileName`, `MaterialProp` colour and transparency), `<Ground>`, the
//! bodies, joints and grounds of nested `<Subsystem>`s, and every joint under
//! `<joints>` (`<SimpleJoint>`) with its `<base>`/`<follower>` frame references and
//! primitives. Frames must be given in WORLD (`positionOrigin`,
//! `positionReferenceFrame`, `orientationReferenceFrame`) as a "3x3 Transform";
//! other references are located [`ImportError::Unsupported`] errors.
//!
//! The body frame is the part's `CS1` (its CAD frame; the `CG` frame if there is no
//! `CS1`); meshes are placed at it, in the length unit of its position (the file
//! does not state the mesh unit: a [`WarningKind::Units`] warning says so once).
//! Frames without `ref` other than `CG` and `CS1` (user-added sensor and IK frames)
//! are kept, named by their `displayName` (their `name` if that is empty or taken).
//! A body or joint name given twice, once or more inside a subsystem, is qualified
//! there as `{subsystem}/{name}`.
//!
//! Primitives: `weld`, `revolute`, `prismatic` (axis in WORLD), `spherical` (a
//! [`lagrange::JointKind::Spherical`] ball joint, a unit quaternion: no gimbal lock).
//! A joint with several moving primitives
//! becomes a chain of joints `{joint}/{primitive}{i}` through massless bodies
//! `{joint}/{i}`, base to follower. Any other primitive is an error. The joint frame
//! is the follower's connection frame. First-generation joints have no limits:
//! revolutes are continuous.

#[path = "gen1_frames.rs"]
mod frames;
#[path = "gen1_joints.rs"]
mod joints;
#[path = "gen1_xml.rs"]
mod xml;

use std::collections::HashMap;
use std::path::Path;

use lagrange::Transform;
use nalgebra::Matrix3;
use roxmltree::Node;

use super::SimscapeOptions;
use super::graph::{Body, BodyFrame, Graph, Mesh, locate_mesh};
use super::units::Quantity;
use crate::urdf::xml::{child, children};
use crate::{ImportError, WarningKind};
use frames::RawFrame;
use xml::{Doc, name, string};

/// A frame a joint can name by its `ref`.
#[derive(Clone, Debug)]
struct FrameRef {
    /// Index of the body (or ground) in [`Graph::bodies`].
    body: usize,
    /// Pose of the frame in the world at the export pose.
    x_world_frame: Transform,
}

/// Reads a `<PhysicalModelingXMLFile>` into a graph.
pub(crate) fn read(doc: &roxmltree::Document, file: &Path, _options: &SimscapeOptions) -> Result<Graph, ImportError> {
    let d = Doc::new(doc, file);
    let root = doc.root_element();
    let model = d.required_child(root, "SimMechanics")?;
    let model_name = name(root).or_else(|| name(model)).unwrap_or("simscape");
    let mut graph = Graph {
        name: model_name.to_string(),
        site: d.site(root),
        bodies: Vec::new(),
        joints: Vec::new(),
        warnings: Vec::new(),
    };
    let mut refs: HashMap<&str, FrameRef> = HashMap::new();
    let mut body_systems = Vec::new();
    let mut mesh_unit_warned = false;
    let listed_in = |node: Node, list: &str| node.parent_element().is_some_and(|p| p.tag_name().name() == list);
    for node in model.descendants().filter(Node::is_element) {
        let tag = node.tag_name().name();
        let index = graph.bodies.len();
        let (body, frames) = if tag == "Body" && listed_in(node, "bodies") {
            body(&d, node, &mut graph, &mut mesh_unit_warned)?
        } else if tag == "Ground" && listed_in(node, "grounds") {
            ground(&d, node)?
        } else {
            continue;
        };
        for frame in frames {
            graph.warnings.extend(frame.orientation_warning.clone());
            let Some(reference) = frame.reference else { continue };
            let value = FrameRef { body: index, x_world_frame: frame.x_world_frame };
            if refs.insert(reference, value).is_some() {
                return Err(ImportError::DuplicateName {
                    location: frame.site.location.clone(),
                    element: frame.site.element.clone(),
                    kind: "frame ref",
                    name: reference.to_string(),
                    first_line: first_ref_line(&d, model, reference),
                });
            }
        }
        graph.bodies.push(body);
        body_systems.push(subsystem(node));
    }
    let mut joint_systems = Vec::new();
    for node in model.descendants().filter(|n| n.is_element() && listed_in(*n, "joints")) {
        joints::read(&d, node, &refs, &mut graph)?;
        joint_systems.resize(graph.joints.len(), subsystem(node));
    }
    qualify(graph.bodies.iter_mut().map(|b| &mut b.name), &body_systems);
    qualify(graph.joints.iter_mut().map(|j| &mut j.name), &joint_systems);
    Ok(graph)
}

/// A `<Body>` and its frames.
fn body<'a>(
    d: &Doc<'a, '_>,
    node: Node<'a, '_>,
    graph: &mut Graph,
    mesh_unit_warned: &mut bool,
) -> Result<(Body, Vec<RawFrame<'a>>), ImportError> {
    let body_name = required_name(d, node)?;
    let mass = d.number(node, "mass")? * d.unit(node, "massUnits", Quantity::Mass)?;
    if mass < 0.0 {
        let site = d.site(d.required_child(node, "mass")?);
        return Err(ImportError::NegativeMass { location: site.location, element: site.element, mass });
    }
    let inertia_node = d.required_child(node, "inertia")?;
    let inertia_cg =
        Matrix3::from_column_slice(&d.numbers::<9>(inertia_node)?) * d.unit(node, "inertiaUnits", Quantity::Inertia)?;
    let frames = d.required_child(node, "frames")?;
    let frames = children(frames, "Frame").map(|f| frames::frame(d, f)).collect::<Result<Vec<_>, _>>()?;
    let cg = frames.iter().find(|f| f.name == "CG").ok_or_else(|| ImportError::Unresolved {
        location: d.site(node).location,
        element: d.site(node).element,
        kind: "frame",
        name: "CG".to_string(),
        expected: "a <Frame> named \"CG\" in the body's <frames> (it places the inertia)".to_string(),
    })?;
    let body_frame = frames.iter().find(|f| f.name == "CS1").unwrap_or(cg);
    let x_world_body = body_frame.x_world_frame;
    let r_body_cg = x_world_body.rotation.tr_mul(&cg.x_world_frame.rotation);

    let mut body = Body::massless(body_name, d.site(node), x_world_body);
    body.mass = mass;
    body.com_body = x_world_body.inverse_transform_point(&cg.x_world_frame.translation);
    body.inertia_com_body = r_body_cg * inertia_cg * r_body_cg.transpose();
    body.inertia_site = d.site(inertia_node);
    body.frames = extra_frames(&frames, &x_world_body);

    if let Some(file_node) = child(node, "geometryFileName").filter(|n| !string(*n).is_empty()) {
        let file = string(file_node);
        let site = d.site(file_node);
        if !*mesh_unit_warned {
            *mesh_unit_warned = true;
            let message = format!(
                "the file does not state the unit of its meshes; \"{file}\" and the others are taken to be in their body frame's position unit ({})",
                body_frame.position_unit
            );
            graph.warnings.push(site.warning(WarningKind::Units, message));
        }
        body.meshes.push(Mesh {
            file: file.to_string(),
            resolved: locate_mesh(file, d.file()),
            scale: body_frame.metre,
            x_body_mesh: Transform::identity(),
            color: color(d, node)?,
            site,
        });
    }
    Ok((body, frames))
}

/// The frames kept on the body: those without `ref` other than `CG` and `CS1`.
fn extra_frames(frames: &[RawFrame], x_world_body: &Transform) -> Vec<BodyFrame> {
    let mut kept: Vec<BodyFrame> = Vec::new();
    for frame in frames.iter().filter(|f| f.reference.is_none() && f.name != "CG" && f.name != "CS1") {
        let taken = |name: &str| kept.iter().any(|k| k.name == name) || frames.iter().any(|f| f.name == name);
        let name =
            if frame.display_name.is_empty() || taken(frame.display_name) { frame.name } else { frame.display_name };
        kept.push(BodyFrame {
            name: name.to_string(),
            x_body_frame: x_world_body.inverse().compose(&frame.x_world_frame),
        });
    }
    kept
}

/// The body's `<MaterialProp>` colour with alpha `1 − transparency`, if given.
fn color(d: &Doc, node: Node) -> Result<Option<[f64; 4]>, ImportError> {
    let Some(material) = child(node, "MaterialProp") else { return Ok(None) };
    let Some(color) = child(material, "color") else { return Ok(None) };
    let [r, g, b] = d.numbers::<3>(color)?;
    let transparency = match child(material, "transparency") {
        Some(t) => d.numbers::<1>(t)?[0],
        None => 0.0,
    };
    Ok(Some([r, g, b, 1.0 - transparency]))
}

/// A `<Ground>`: a massless body fixed in the world at its frame.
fn ground<'a>(d: &Doc<'a, '_>, node: Node<'a, '_>) -> Result<(Body, Vec<RawFrame<'a>>), ImportError> {
    let ground_name = required_name(d, node)?;
    let frame = d.required_child(d.required_child(node, "frame")?, "Frame")?;
    let frame = frames::frame(d, frame)?;
    let mut body = Body::massless(ground_name, d.site(node), frame.x_world_frame);
    body.is_ground = true;
    Ok((body, vec![frame]))
}

/// The element's `<name>`, which must be there and not be empty.
fn required_name<'a>(d: &Doc<'a, '_>, node: Node<'a, '_>) -> Result<&'a str, ImportError> {
    match name(node) {
        Some(name) => Ok(name),
        None => {
            let site = d.site(child(node, "name").unwrap_or(node));
            Err(ImportError::MissingElement {
                location: site.location,
                element: site.element,
                child: "name".to_string(),
            })
        }
    }
}

/// The line of the first frame defining `reference`.
fn first_ref_line(d: &Doc, model: Node, reference: &str) -> u32 {
    model
        .descendants()
        .find(|n| n.has_tag_name("Frame") && n.attribute("ref") == Some(reference) && child(*n, "name").is_some())
        .map_or(0, |n| d.site(n).location.line)
}

/// The name of the innermost `<Subsystem>` holding `node`, if any.
fn subsystem(node: Node) -> Option<String> {
    node.ancestors().find(|a| a.has_tag_name("Subsystem")).and_then(name).map(str::to_string)
}

/// Names given more than once are qualified by their subsystem (`{subsystem}/{name}`)
/// where they are inside one.
fn qualify<'g>(names: impl Iterator<Item = &'g mut String>, systems: &[Option<String>]) {
    let mut names: Vec<&mut String> = names.collect();
    let mut count: HashMap<String, usize> = HashMap::new();
    for name in &names {
        *count.entry((*name).clone()).or_default() += 1;
    }
    for (name, system) in names.iter_mut().zip(systems) {
        if let Some(system) = system
            && count.get(name.as_str()).copied().unwrap_or(0) > 1
        {
            **name = format!("{system}/{name}");
        }
    }
}
