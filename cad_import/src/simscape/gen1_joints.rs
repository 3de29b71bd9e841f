//! First-generation joints: a base and a follower frame (by `ref`) and a list of
//! primitives, base to follower.

use std::collections::HashMap;

use nalgebra::{Unit, Vector3};
use roxmltree::Node;

use super::super::graph::{Body, Graph, Joint, JointKind};
use super::frames::expect_string;
use super::xml::Doc;
use super::{FrameRef, required_name};
use crate::ImportError;
use crate::urdf::xml::{Site, children};

/// One moving degree of freedom of a joint.
struct Primitive {
    /// What it is, and its name in chained joint names.
    kind: JointKind,
    /// `revolute`, `prismatic` or `spherical`.
    word: &'static str,
    /// Unit axis in world coordinates.
    axis_world: Unit<Vector3<f64>>,
    /// The `<Primitive>` element.
    site: Site,
}

/// Reads a joint element of `<joints>` into `graph`: one joint, or a chain of
/// joints through massless bodies when it has several moving primitives.
pub(super) fn read<'a>(
    d: &Doc<'a, '_>,
    node: Node<'a, '_>,
    refs: &HashMap<&str, FrameRef>,
    graph: &mut Graph,
) -> Result<(), ImportError> {
    let joint_name = required_name(d, node)?;
    let site = d.site(node);
    let base = side(d, node, "base", refs)?;
    let follower = side(d, node, "follower", refs)?;
    let mut moving = Vec::new();
    for primitive in children(d.required_child(node, "primitives")?, "Primitive") {
        moving.extend(primitives(d, primitive)?);
    }
    let x_world_joint = follower.x_world_frame;
    let p_world_base = base.x_world_frame.translation;
    let joint = |name: String, site: Site, base: usize, follower: usize, kind: JointKind, axis_world| Joint {
        name,
        site,
        base,
        follower,
        kind,
        x_world_joint,
        p_world_base,
        axis_world,
        limits: None,
    };
    let count = moving.len();
    if count == 0 {
        graph.joints.push(joint(
            joint_name.to_string(),
            site,
            base.body,
            follower.body,
            JointKind::Weld,
            Vector3::z_axis(),
        ));
        return Ok(());
    }
    let mut from = base.body;
    for (i, primitive) in moving.into_iter().enumerate() {
        let (name, to) = if count == 1 {
            (joint_name.to_string(), follower.body)
        } else if i + 1 == count {
            (format!("{joint_name}/{}{}", primitive.word, i + 1), follower.body)
        } else {
            let mut body = Body::massless(format!("{joint_name}/{}", i + 1), primitive.site.clone(), x_world_joint);
            body.is_synthetic = true;
            graph.bodies.push(body);
            (format!("{joint_name}/{}{}", primitive.word, i + 1), graph.bodies.len() - 1)
        };
        let site = if count == 1 { site.clone() } else { primitive.site };
        graph.joints.push(joint(name, site, from, to, primitive.kind, primitive.axis_world));
        from = to;
    }
    Ok(())
}

/// The frame `<base>` or `<follower>` connects to: `<JointSide>` → `<connection>` →
/// `<Frame ref="…"/>`, which a body or ground must define.
fn side<'r>(d: &Doc, node: Node, tag: &str, refs: &'r HashMap<&str, FrameRef>) -> Result<&'r FrameRef, ImportError> {
    let side = d.required_child(node, tag)?;
    let connection = d.required_child(d.required_child(side, "JointSide")?, "connection")?;
    let frame = d.required_child(connection, "Frame")?;
    let reference = frame.attribute("ref").ok_or_else(|| ImportError::MissingAttribute {
        location: d.site(frame).location,
        element: d.site(frame).element,
        attribute: "ref".to_string(),
    })?;
    refs.get(reference).ok_or_else(|| ImportError::Unresolved {
        location: d.site(frame).location,
        element: d.site(frame).element,
        kind: "frame ref",
        name: reference.to_string(),
        expected: "the ref of a <Frame> in a <Body> or <Ground> of the file".to_string(),
    })
}

/// The moving degrees of freedom of a `<Primitive>` (none for a weld).
fn primitives(d: &Doc, node: Node) -> Result<Vec<Primitive>, ImportError> {
    let word = d.required_string(node, "name")?;
    let site = d.site(node);
    let one = |kind: JointKind, word: &'static str| -> Result<Vec<Primitive>, ImportError> {
        expect_string(d, node, "referenceFrame", "WORLD", "an axis given in WORLD")?;
        let axis_node = d.required_child(node, "axis")?;
        let axis = Vector3::from(d.numbers::<3>(axis_node)?);
        let axis_world = Unit::try_new(axis, 1e-12).ok_or_else(|| ImportError::ZeroAxis {
            location: d.site(axis_node).location,
            element: d.site(axis_node).element,
            text: axis_node.text().unwrap_or("").trim().to_string(),
        })?;
        Ok(vec![Primitive { kind, word, axis_world, site: site.clone() }])
    };
    match word {
        "weld" => Ok(Vec::new()),
        "revolute" => one(JointKind::Revolute, "revolute"),
        "prismatic" => one(JointKind::Prismatic, "prismatic"),
        // A ball joint: no axis (the file's, if any, is not read).
        "spherical" => {
            Ok(vec![Primitive { kind: JointKind::Spherical, word: "spherical", axis_world: Vector3::z_axis(), site }])
        }
        other => Err(ImportError::Unsupported {
            location: site.location,
            element: site.element,
            construct: format!("the joint primitive \"{other}\""),
            expected: "the primitives weld, revolute, prismatic or spherical".to_string(),
        }),
    }
}
