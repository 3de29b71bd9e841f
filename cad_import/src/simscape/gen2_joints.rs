//! `<Constraints>` → joints: each constraint's geometry located on its bodies in
//! the world, the constraints grouped by the pair of rigid clusters they connect,
//! and one joint inferred per pair ([`super::mates`]).

use std::collections::HashSet;

use lagrange::Transform;
use nalgebra::{Unit, Vector3};

use super::DataUnits;
use super::bodies::Bodies;
use super::mates::{self, Feature, Motion, Primitive, Shape};
use super::raw::{RawConstraint, RawDocument, RawGeometry, RawPath};
use crate::simscape::graph::{Graph, Joint, JointKind};
use crate::urdf::xml::Site;
use crate::{ImportError, WarningKind};

/// \[dimensionless\] how far from 1 an axis's length may be without a note.
const UNIT_TOLERANCE: f64 = 1e-9;

/// The mates between one pair of rigid clusters.
struct Pair<'a> {
    /// The base body (of the first mate's first geometry).
    base: usize,
    /// The follower body (of the first mate's second geometry).
    follower: usize,
    /// The mates, in document order.
    mates: Vec<&'a Mate<'a>>,
    /// The motion they leave free.
    motion: Motion,
}

/// One constraint between two bodies, as primitives in the world.
struct Mate<'a> {
    /// The constraint.
    constraint: &'a RawConstraint,
    /// Its position among the constraints (joints keep document order).
    order: usize,
    /// The body of its first geometry.
    base: usize,
    /// The body of its second geometry.
    follower: usize,
    /// What it constrains (`[Weld]` for a `<Rigid>`).
    primitives: Vec<Primitive>,
    /// \[m, world\] its geometry's positions.
    points: Vec<Vector3<f64>>,
    /// The unit direction of its first geometry, if it has one (for an axis's sign).
    direction: Option<Unit<Vector3<f64>>>,
    /// A `<Rigid>` constraint (a weld, not an inference).
    rigid: bool,
}

/// Bodies welded together, as a union-find forest over body indices.
struct Clusters {
    parent: Vec<usize>,
}

impl Clusters {
    /// The cluster of `body` (its root).
    fn find(&self, mut body: usize) -> usize {
        while let Some(&up) = self.parent.get(body) {
            if up == body {
                break;
            }
            body = up;
        }
        body
    }

    /// Joins the clusters of `a` and `b`; `false` if they were one already.
    fn union(&mut self, a: usize, b: usize) -> bool {
        let (ra, rb) = (self.find(a), self.find(b));
        match self.parent.get_mut(rb) {
            Some(slot) if ra != rb => {
                *slot = ra;
                true
            }
            _ => false,
        }
    }
}

/// Adds the joints the constraints define to `graph`. Bodies welded together (a
/// rigid sub-assembly, a `<Rigid>` constraint, grounded parts, mates that leave
/// nothing free) are one rigid cluster, and the joint between two clusters is
/// inferred from all mates between their bodies; clusters that inferred welds join
/// are merged and their pairs inferred again, until no new weld appears.
pub(super) fn read(
    raw: &RawDocument,
    units: &DataUnits,
    bodies: &mut Bodies,
    graph: &mut Graph,
) -> Result<(), ImportError> {
    let mut found = Vec::new();
    for (order, constraint) in raw.constraints.iter().enumerate() {
        found.extend(mate(raw, units, bodies, graph, constraint, order)?);
    }
    let mut clusters = Clusters { parent: (0..graph.bodies.len()).collect() };
    for joint in &graph.joints {
        clusters.union(joint.base, joint.follower);
    }
    let mut joints: Vec<(usize, Joint)> = Vec::new();
    let mut open: Vec<&Mate> = Vec::new();
    for mate in &found {
        if !mate.rigid {
            open.push(mate);
        } else if clusters.union(mate.base, mate.follower) {
            let pair = Pair { base: mate.base, follower: mate.follower, mates: vec![mate], motion: Motion::Weld };
            joints.push((mate.order, joint(&pair, graph)));
        } else {
            redundant(graph, mate);
        }
    }
    loop {
        let pairs = pairs(&open, &clusters, graph);
        let (welds, others): (Vec<Pair>, Vec<Pair>) = pairs.into_iter().partition(|p| p.motion == Motion::Weld);
        if welds.is_empty() {
            for pair in &others {
                joints.push((first_order(pair), joint(pair, graph)));
            }
            break;
        }
        for pair in &welds {
            if clusters.union(pair.base, pair.follower) {
                joints.push((first_order(pair), joint(pair, graph)));
            } else {
                pair.mates.iter().for_each(|m| redundant(graph, m));
            }
        }
        open = others.iter().flat_map(|p| p.mates.iter().copied()).collect();
        open.sort_by_key(|m| m.order);
    }
    joints.sort_by_key(|(order, _)| *order);
    // Constraint names need not be unique; joint names must be.
    let mut taken: HashSet<String> = graph.joints.iter().map(|j| j.name.clone()).collect();
    for (_, mut joint) in joints {
        let mut n = 2;
        let plain = joint.name.clone();
        while taken.contains(&joint.name) {
            joint.name = format!("{plain}#{n}");
            n += 1;
        }
        taken.insert(joint.name.clone());
        graph.joints.push(joint);
    }
    Ok(())
}

/// The position of the pair's first constraint.
fn first_order(pair: &Pair) -> usize {
    pair.mates.first().map_or(0, |m| m.order)
}

/// The open mates grouped by the pair of clusters they connect, each pair's free
/// motion inferred; mates inside one cluster are redundant (noted).
fn pairs<'a>(open: &[&'a Mate<'a>], clusters: &Clusters, graph: &mut Graph) -> Vec<Pair<'a>> {
    let mut grouped: Vec<((usize, usize), Vec<&'a Mate<'a>>)> = Vec::new();
    for &mate in open {
        let (ca, cb) = (clusters.find(mate.base), clusters.find(mate.follower));
        if ca == cb {
            redundant(graph, mate);
            continue;
        }
        match grouped.iter_mut().find(|(key, _)| *key == (ca, cb) || *key == (cb, ca)) {
            Some((_, mates)) => mates.push(mate),
            None => grouped.push(((ca, cb), vec![mate])),
        }
    }
    grouped
        .into_iter()
        .filter_map(|(_, mates)| {
            let first = mates.first()?;
            let primitives: Vec<Primitive> = mates.iter().flat_map(|m| m.primitives.iter().cloned()).collect();
            let points: Vec<Vector3<f64>> = mates.iter().flat_map(|m| m.points.iter().copied()).collect();
            let motion = mates::free_motion(&primitives, &points);
            Some(Pair { base: first.base, follower: first.follower, mates, motion })
        })
        .collect()
}

/// Notes a mate between bodies that are welded together already.
fn redundant(graph: &mut Graph, mate: &Mate) {
    let message = format!(
        "`{}` and `{}` are rigidly connected already (through other constraints or a rigid sub-assembly); this constraint is redundant and not modelled",
        body_name(graph, mate.base),
        body_name(graph, mate.follower)
    );
    graph.warnings.push(mate.constraint.site.warning(WarningKind::InferredJoint, message));
}

/// The bodies `constraint` connects and its primitives; `None` (with a warning) for
/// a constraint that is not modelled.
fn mate<'a>(
    raw: &RawDocument,
    units: &DataUnits,
    bodies: &mut Bodies,
    graph: &mut Graph,
    constraint: &'a RawConstraint,
    order: usize,
) -> Result<Option<Mate<'a>>, ImportError> {
    let site = &constraint.site;
    if constraint.tag == "Rigid" {
        let [a, b] = constraint.paths.as_slice() else {
            let message =
                format!("a <Rigid> constraint names {} instances; expected 2; not modelled", constraint.paths.len());
            graph.warnings.push(site.warning(WarningKind::UnsupportedConstraint, message));
            return Ok(None);
        };
        let (a, _) = body_of(raw, bodies, graph, Some(a), site)?;
        let (b, _) = body_of(raw, bodies, graph, Some(b), site)?;
        let mate = Mate {
            constraint,
            order,
            base: a,
            follower: b,
            primitives: vec![Primitive::Weld],
            points: Vec::new(),
            direction: None,
            rigid: true,
        };
        return Ok(distinct(graph, site, a, b).then_some(mate));
    }
    let [ga, gb] = constraint.geometries.as_slice() else {
        let message = format!(
            "a <{}> constraint with {} <ConstraintGeometry>; expected 2; not modelled",
            constraint.tag,
            constraint.geometries.len()
        );
        graph.warnings.push(site.warning(WarningKind::UnsupportedConstraint, message));
        return Ok(None);
    };
    // References are resolved first: a dangling one is an error for any constraint.
    let (a, x_world_a) = body_of(raw, bodies, graph, ga.path.as_ref(), &ga.site)?;
    let (b, x_world_b) = body_of(raw, bodies, graph, gb.path.as_ref(), &gb.site)?;
    let between = format!("between `{}` and `{}`", body_name(graph, a), body_name(graph, b));
    let known = ["Coincident", "Concentric", "Parallel", "Perpendicular", "Distance", "Angle"];
    if !known.contains(&constraint.tag.as_str()) {
        let what = if constraint.tag == "UnknownConstraint" {
            "a constraint the CAD exporter could not translate (exported as unknown)".to_string()
        } else {
            format!("a <{}> constraint", constraint.tag)
        };
        let message = format!(
            "{what} {between} is not supported; not modelled (the joint is inferred from the other constraints)"
        );
        graph.warnings.push(site.warning(WarningKind::UnsupportedConstraint, message));
        return Ok(None);
    }
    let (Some(shape_a), Some(shape_b)) = (Shape::parse(&ga.geom_type), Shape::parse(&gb.geom_type)) else {
        let message = format!(
            "geometry types \"{}\" and \"{}\" {between}: a type Lagrange does not know; not modelled",
            ga.geom_type, gb.geom_type
        );
        graph.warnings.push(site.warning(WarningKind::UnsupportedConstraint, message));
        return Ok(None);
    };
    let fa = feature(units, graph, ga, shape_a, &x_world_a)?;
    let fb = feature(units, graph, gb, shape_b, &x_world_b)?;
    if !distinct(graph, site, a, b) {
        return Ok(None);
    }
    match mates::primitives(&constraint.tag, &fa, &fb) {
        Ok((primitives, residual)) => {
            if !residual.holds() {
                let mut off = Vec::new();
                if residual.distance > mates::POSE_TOLERANCE {
                    off.push(format!("{:.1e} m", residual.distance));
                }
                if residual.angle > mates::POSE_TOLERANCE {
                    off.push(format!("{:.1e} rad", residual.angle));
                }
                let message = format!(
                    "the export pose does not satisfy this {} mate {between} (off by {}); the joint is inferred as if it did",
                    constraint.tag,
                    off.join(" and ")
                );
                graph.warnings.push(site.warning(WarningKind::InferredJoint, message));
            }
            let direction = (!shape_a.is_point()).then_some(fa.d_world);
            let points = vec![fa.p_world, fb.p_world];
            Ok(Some(Mate { constraint, order, base: a, follower: b, primitives, points, direction, rigid: false }))
        }
        Err(what) => {
            let message = format!("{what} {between} is not supported; not modelled");
            graph.warnings.push(site.warning(WarningKind::UnsupportedConstraint, message));
            Ok(None)
        }
    }
}

/// Whether `a` and `b` are different bodies; warns otherwise.
fn distinct(graph: &mut Graph, site: &Site, a: usize, b: usize) -> bool {
    if a != b {
        return true;
    }
    let message = format!("constrains `{}` to itself; ignored", body_name(graph, a));
    graph.warnings.push(site.warning(WarningKind::InferredJoint, message));
    false
}

/// The body an instance path names, and the instance frame in the world (the
/// ground and the world frame without a path).
fn body_of(
    raw: &RawDocument,
    bodies: &mut Bodies,
    graph: &mut Graph,
    path: Option<&RawPath>,
    site: &Site,
) -> Result<(usize, Transform), ImportError> {
    let Some(path) = path else { return Ok((bodies.ground(raw, graph), Transform::identity())) };
    let unresolved = |expected: String| ImportError::Unresolved {
        location: path.site.location.clone(),
        element: site.element.clone(),
        kind: "instance",
        name: path.uids.join("/"),
        expected,
    };
    let placed = bodies
        .instances
        .get(&path.uids)
        .ok_or_else(|| unresolved("the uids of nested <Instance> elements, from the root assembly down".to_string()))?;
    match placed.body {
        Some(body) => Ok((body, placed.x_world_instance)),
        None => Err(unresolved(
            "a part, or a rigid sub-assembly (this is a flexible sub-assembly, which is no body)".to_string(),
        )),
    }
}

/// The geometry in the world; a non-unit axis is normalised with a note.
fn feature(
    units: &DataUnits,
    graph: &mut Graph,
    geometry: &RawGeometry,
    shape: Shape,
    x_world_instance: &Transform,
) -> Result<Feature, ImportError> {
    let site = &geometry.site;
    let missing = |child: &str| ImportError::MissingElement {
        location: site.location.clone(),
        element: site.element.clone(),
        child: child.to_string(),
    };
    let position = geometry.position.ok_or_else(|| missing("Position"))?;
    let d_instance = match (geometry.axis, &geometry.axis_site) {
        (Some(axis), Some(axis_site)) => {
            let unit = Unit::try_new(axis, 0.0).ok_or_else(|| ImportError::ZeroAxis {
                location: axis_site.location.clone(),
                element: axis_site.element.clone(),
                text: format!("{} {} {}", axis.x, axis.y, axis.z),
            })?;
            let length = axis.norm();
            if (length - 1.0).abs() > UNIT_TOLERANCE {
                let message = format!(
                    "the {} axis ({} {} {}) has length {length}; normalised to a unit vector",
                    geometry.geom_type, axis.x, axis.y, axis.z
                );
                graph.warnings.push(axis_site.warning(WarningKind::InferredJoint, message));
            }
            unit
        }
        _ if matches!(shape, Shape::Point | Shape::Sphere) => Vector3::z_axis(),
        _ => return Err(missing("Axis")),
    };
    Ok(Feature {
        shape,
        p_world: x_world_instance.transform_point(&(position * units.length_m)),
        d_world: Unit::new_normalize(x_world_instance.rotation * d_instance.into_inner()),
    })
}

fn body_name(graph: &Graph, body: usize) -> &str {
    graph.bodies.get(body).map_or("", |b| b.name.as_str())
}

/// The joint of a pair, with a note saying what was inferred (none for `<Rigid>` welds).
fn joint(pair: &Pair, graph: &mut Graph) -> Joint {
    let names: Vec<&str> = pair.mates.iter().map(|m| m.constraint.name.as_str()).collect();
    let site = pair.mates.first().map_or_else(|| graph.site.clone(), |m| m.constraint.site.clone());
    let x_world_follower = graph.bodies.get(pair.follower).map_or_else(Transform::identity, |b| b.x_world_body);
    let between = format!("`{}` and `{}`", body_name(graph, pair.base), body_name(graph, pair.follower));
    let (kind, p_world, axis_world) = match &pair.motion {
        Motion::Weld => (JointKind::Weld, None, Vector3::z_axis()),
        Motion::Revolute { p_world, axis_world } => (JointKind::Revolute, Some(*p_world), signed(*axis_world, pair)),
        Motion::Prismatic { axis_world } => (JointKind::Prismatic, None, signed(*axis_world, pair)),
        Motion::Other { what, p_world, axis_world } => {
            // The tree cuts it with a warning that quotes `what`.
            let what = format!("{what} between {between} (inferred from {})", names.join(", "));
            let axis = axis_world.map_or(Vector3::z_axis(), |a| signed(a, pair));
            (JointKind::Unsupported { what }, *p_world, axis)
        }
    };
    let x_world_joint = p_world.map_or(x_world_follower, Transform::from_translation);
    let inferred = match &kind {
        _ if pair.mates.iter().all(|m| m.rigid) => None,
        JointKind::Weld => Some("a weld (the mates leave no relative motion)".to_string()),
        JointKind::Revolute => Some(format!(
            "a revolute joint about {} through {} m",
            vector(&axis_world),
            vector(&x_world_joint.translation)
        )),
        JointKind::Prismatic => Some(format!("a prismatic joint along {}", vector(&axis_world))),
        JointKind::Spherical => Some(format!("a spherical joint about {} m", vector(&x_world_joint.translation))),
        JointKind::Unsupported { .. } => None,
    };
    if let Some(what) = inferred {
        let message = format!("{what} between {between}, inferred from {}", names.join(", "));
        graph.warnings.push(site.warning(WarningKind::InferredJoint, message));
    }
    Joint {
        name: names.join(" + "),
        site,
        base: pair.base,
        follower: pair.follower,
        kind,
        p_world_base: x_world_joint.translation,
        x_world_joint,
        axis_world,
        limits: None,
    }
}

/// `axis` pointing along the first mated direction not perpendicular to it.
fn signed(axis: Unit<Vector3<f64>>, pair: &Pair) -> Unit<Vector3<f64>> {
    let reference = pair.mates.iter().filter_map(|m| m.direction).map(|d| d.dot(&axis)).find(|dot| dot.abs() > 1e-3);
    match reference {
        Some(dot) if dot < 0.0 => -axis,
        _ => axis,
    }
}

/// A vector as messages write it, rounded to 6 decimals (no negative zeros).
fn vector(v: &Vector3<f64>) -> String {
    let round = |x: f64| (x * 1e6).round() / 1e6 + 0.0;
    format!("({} {} {})", round(v.x), round(v.y), round(v.z))
}
