//! The multibody graph → a [`Robot`]: a spanning tree rooted at the ground, cut
//! loop joints, parent-relative placements with `q = 0` at the export pose, and
//! the physical warnings (inertia defects, massless moving bodies, missing meshes).
//!
//! Every link frame has its body's axes. Its origin is the body origin, except
//! behind a revolute joint, where it is the joint frame's origin (a revolute axis
//! must pass through the joint frame's origin). The root link's frame is the world.

use std::collections::{HashSet, VecDeque};

use lagrange::{BuildError, JointKind as ModelJointKind, JointSpec, JointType, Model, ModelBuilder, PositionLimits};
use lagrange::{LoopKind, LoopSpec, SpatialInertia, Transform};
use nalgebra::Vector3;

use super::graph::{Body, Graph, JointKind, Limits, orthonormalised};
use crate::urdf::xml::Site;
use crate::{
    Geometry, GravitySource, ImportError, ImportReport, LinkGeometry, Material, Robot, Warning, WarningKind,
    reader_tail,
};

/// Turns `graph` into a robot under `gravity` [m/s², the file's world frame], which
/// came from `gravity_source`. Errors: two bodies or two joints with one name, a
/// negative mass, a graph without bodies.
pub(crate) fn robot(graph: Graph, gravity: Vector3<f64>, gravity_source: GravitySource) -> Result<Robot, ImportError> {
    check_names(&graph)?;
    check_masses(&graph)?;
    let mut warnings = graph.warnings.clone();
    let tree = spanning_tree(&graph, &mut warnings)?;
    let x_world_link = link_placements(&graph, &tree);

    let mut builder = ModelBuilder::new(&graph.name);
    builder.gravity(gravity).floating_base(tree.floating);
    for (b, body) in graph.bodies.iter().enumerate() {
        let x_link_body = x_world_link[b].inverse().compose(&body.x_world_body);
        builder.add_link(&body.name, body_inertia(body, &x_link_body, &mut warnings));
    }
    for edge in &tree.edges {
        builder.add_joint(joint_spec(&graph, edge, &x_world_link, &mut warnings));
    }
    for &j in &tree.cuts {
        if let Some(closure) = cut_loop(&graph, &tree, &x_world_link, j, &mut warnings) {
            builder.add_loop(closure);
        }
    }
    for (b, body) in graph.bodies.iter().enumerate() {
        let x_link_body = x_world_link[b].inverse().compose(&body.x_world_body);
        for frame in &body.frames {
            let link = format!("{}/{}", body.name, frame.name);
            builder.add_link(&link, SpatialInertia::zero());
            let x_link_frame = orthonormalised(x_link_body.compose(&frame.x_body_frame));
            let name = format!("{}--{}", body.name, frame.name);
            builder.add_joint(JointSpec::new(name, JointType::Fixed, &body.name, link, x_link_frame, Vector3::z()));
        }
    }
    let model = builder.build().map_err(|source| build_error(source, &graph))?;
    warn_massless_bodies(&model, &graph, &mut warnings);

    let (visuals, materials) = visuals(&graph, &x_world_link, &mut warnings);
    // The export's meshes are the parts' CAD surfaces: each collides as it looks.
    let collisions = visuals.iter().map(|v| LinkGeometry { material: None, ..v.clone() }).collect();
    let mut report = ImportReport { warnings };
    // In file order, as a compiler lists its warnings.
    report.warnings.sort_by_key(|w| w.location.as_ref().map_or((u32::MAX, u32::MAX), |l| (l.line, l.column)));
    Ok(Robot { model, visuals, collisions, materials, transmissions: Vec::new(), report, gravity_source })
}

/// A spanning tree of the joint graph.
#[derive(Debug)]
struct Tree {
    /// Index of the root body in [`Graph::bodies`].
    root: usize,
    /// The model has no ground: the root floats (Simscape's six-degree-of-freedom
    /// body), joined to the world by a free-flyer at its export pose.
    floating: bool,
    /// Tree edges in the order they were found (breadth-first from the root).
    edges: Vec<Edge>,
    /// Per body, the index in [`Self::edges`] of the edge that reaches it (`None`
    /// for the root).
    parent_edge: Vec<Option<usize>>,
    /// The graph joints left out because they close loops, in the order found.
    cuts: Vec<usize>,
}

/// One joint of the tree.
#[derive(Debug)]
struct Edge {
    /// The parent body (nearer the root).
    parent: usize,
    /// The child body.
    child: usize,
    /// Which joint connects them.
    joint: EdgeJoint,
}

/// Where a tree joint comes from.
#[derive(Debug)]
enum EdgeJoint {
    /// Joint `index` of the graph; `reversed` when its follower is the parent.
    Graph {
        /// Index in [`Graph::joints`].
        index: usize,
        /// The follower is nearer the root than the base.
        reversed: bool,
    },
    /// A weld the tree adds: another ground, or a body no joint connects to the
    /// root, welded at its export pose.
    Weld {
        /// A name no graph joint has.
        name: String,
    },
}

/// The spanning tree, breadth-first from the root, each body's joints in
/// document order. Joints left out close loops ([`Tree::cuts`], closed by
/// [`cut_loop`]); joints the reader could not map are left out too, with a warning.
fn spanning_tree(graph: &Graph, warnings: &mut Vec<Warning>) -> Result<Tree, ImportError> {
    let n = graph.bodies.len();
    let (root, floating) = match graph.bodies.iter().position(|b| b.is_ground) {
        Some(root) => (root, false),
        None => {
            let first = graph.bodies.first().ok_or_else(|| ImportError::RootCount {
                location: graph.site.location.clone(),
                element: graph.site.element.clone(),
                roots: Vec::new(),
            })?;
            let message = format!(
                "the model has no ground, so it floats: a free-flyer `{}` joins body `{}` to the world at its export pose",
                lagrange::ROOT_JOINT,
                first.name
            );
            warnings.push(first.site.warning(WarningKind::InferredJoint, message));
            (0, true)
        }
    };
    let mut taken: HashSet<String> = graph.joints.iter().map(|j| j.name.clone()).collect();
    let mut parent_edge: Vec<Option<usize>> = vec![None; n];
    let mut visited = vec![false; n];
    let mut used = vec![false; graph.joints.len()];
    let mut edges: Vec<Edge> = Vec::new();
    let mut cuts = Vec::new();
    let mut queue = VecDeque::new();
    visited[root] = true;
    queue.push_back(root);

    for (j, joint) in graph.joints.iter().enumerate() {
        if let JointKind::Unsupported { what } = &joint.kind {
            used[j] = true;
            let message = format!("{what} is not modelled; the joint is left out of the model");
            warnings.push(joint.site.warning(WarningKind::UnsupportedConstraint, message));
        }
    }
    // Further grounds are part of the world: welded to the root before any joint.
    let grounds: Vec<usize> =
        (0..n).filter(|&b| b != root && graph.bodies.get(b).is_some_and(|b| b.is_ground)).collect();
    let mut pending: VecDeque<usize> = grounds.into_iter().collect();
    let mut next_unvisited = 0;
    loop {
        // Grounds first, then the joints reachable so far, then a disconnected body.
        while queue.is_empty() || !pending.is_empty() {
            let next = match pending.pop_front() {
                Some(ground) => Some(ground),
                None => {
                    while next_unvisited < n && visited[next_unvisited] {
                        next_unvisited += 1;
                    }
                    (next_unvisited < n).then_some(next_unvisited)
                }
            };
            let Some(body) = next else { break };
            let (Some(b), Some(r)) = (graph.bodies.get(body), graph.bodies.get(root)) else { break };
            if !b.is_ground {
                let message = format!(
                    "no joint connects body `{}` to the ground; it is welded to `{}` at its export pose (Simscape would let it float; a CAD part without mates is almost always bolted on)",
                    b.name, r.name
                );
                warnings.push(b.site.warning(WarningKind::InferredJoint, message));
            }
            let name = unique_name(&format!("{}--{}", r.name, b.name), &mut taken);
            visited[body] = true;
            parent_edge[body] = Some(edges.len());
            edges.push(Edge { parent: root, child: body, joint: EdgeJoint::Weld { name } });
            queue.push_back(body);
        }
        if queue.is_empty() {
            break;
        }
        while let Some(body) = queue.pop_front() {
            for (j, joint) in graph.joints.iter().enumerate() {
                if used[j] || (joint.base != body && joint.follower != body) {
                    continue;
                }
                used[j] = true;
                let (other, reversed) = if joint.base == body { (joint.follower, false) } else { (joint.base, true) };
                if visited[other] {
                    cuts.push(j);
                    continue;
                }
                visited[other] = true;
                parent_edge[other] = Some(edges.len());
                edges.push(Edge { parent: body, child: other, joint: EdgeJoint::Graph { index: j, reversed } });
                queue.push_back(other);
            }
        }
    }
    Ok(Tree { root, floating, edges, parent_edge, cuts })
}

/// `name`, or `name#2`, `name#3`… if it is taken; the result is taken then.
fn unique_name(name: &str, taken: &mut HashSet<String>) -> String {
    let mut candidate = name.to_string();
    let mut i = 2;
    while taken.contains(&candidate) {
        candidate = format!("{name}#{i}");
        i += 1;
    }
    taken.insert(candidate.clone());
    candidate
}

/// Cut joint `j` as a loop closure, with a [`WarningKind::ClosedLoop`] warning naming
/// the loop's bodies and saying how it is closed. Frame A is on the joint's base
/// body at its base port ([`super::graph::Joint::p_world_base`]), frame B on its
/// follower at the joint frame, both with the joint frame's axes, so that at the
/// export pose (q = 0) they coincide as far as the file's two ports do. `None`, with
/// the warning saying why, when the loop is rigid (every tree joint of it a weld: the
/// cut changes nothing) or the joint is one primitive of a chain through massless
/// bodies (a closure of part of a chain is not supported).
fn cut_loop(
    graph: &Graph,
    tree: &Tree,
    x_world_link: &[Transform],
    j: usize,
    warnings: &mut Vec<Warning>,
) -> Option<LoopSpec> {
    let (edges, parent_edge) = (&tree.edges, &tree.parent_edge);
    let joint = graph.joints.get(j)?;
    // Bodies from `b` up to the root.
    let up = |mut b: usize| {
        let mut path = vec![b];
        while let Some(edge) = parent_edge.get(b).copied().flatten().and_then(|e| edges.get(e)) {
            b = edge.parent;
            path.push(b);
        }
        path
    };
    let from_base = up(joint.base);
    let from_follower = up(joint.follower);
    let mut loop_bodies: Vec<usize> = Vec::new();
    for &b in &from_base {
        loop_bodies.push(b);
        if let Some(k) = from_follower.iter().position(|&f| f == b) {
            loop_bodies.extend(from_follower.iter().take(k).rev());
            break;
        }
    }
    loop_bodies.push(joint.base);
    let names: Vec<&str> = loop_bodies.iter().filter_map(|&b| graph.bodies.get(b)).map(|b| b.name.as_str()).collect();
    // The tree joints of the loop lead to each of its bodies but the topmost.
    let welded = |b: &usize| {
        let edge = parent_edge.get(*b).copied().flatten().and_then(|e| edges.get(e));
        match edge.map(|e| &e.joint) {
            Some(EdgeJoint::Graph { index, .. }) => graph.joints.get(*index).is_some_and(|j| j.kind == JointKind::Weld),
            Some(EdgeJoint::Weld { .. }) => true,
            None => false,
        }
    };
    let top = from_base.iter().find(|b| from_follower.contains(b));
    let rigid = loop_bodies.iter().filter(|b| Some(*b) != top).all(welded);
    let body = |b: usize| graph.bodies.get(b);
    let chained =
        body(joint.base).is_some_and(|b| b.is_synthetic) || body(joint.follower).is_some_and(|b| b.is_synthetic);
    let kind = match joint.kind {
        JointKind::Revolute => LoopKind::Revolute,
        JointKind::Prismatic => LoopKind::Prismatic,
        JointKind::Spherical => LoopKind::Spherical,
        JointKind::Weld | JointKind::Unsupported { .. } => LoopKind::Weld,
    };
    let (consequence, closure) = if rigid && joint.kind == JointKind::Weld {
        ("every joint of the loop is a weld, so the cut changes nothing".to_string(), None)
    } else if rigid {
        ("every other joint of the loop is a weld, so the bodies it joins are one rigid body and the cut changes nothing".to_string(), None)
    } else if chained {
        let chain = chain_primitives(graph, joint);
        (
            format!(
                "it is one primitive of a joint with the primitives {chain}, modelled as a chain through massless bodies; a loop closure of that primitive set is not supported, so its loop-closure constraint is not modelled"
            ),
            None,
        )
    } else {
        let identity = Transform::identity();
        let rotation = joint.x_world_joint.rotation;
        let x_world_a = Transform::new(rotation, joint.p_world_base);
        let in_link =
            |b: usize, x: &Transform| orthonormalised(x_world_link.get(b).unwrap_or(&identity).inverse().compose(x));
        let spec = LoopSpec {
            name: joint.name.clone(),
            link_a: graph.bodies[joint.base].name.clone(),
            x_link_a_frame: in_link(joint.base, &x_world_a),
            link_b: graph.bodies[joint.follower].name.clone(),
            x_link_b_frame: in_link(joint.follower, &joint.x_world_joint),
            kind,
            axis: rotation.tr_mul(&joint.axis_world.into_inner()),
        };
        (format!(" and closed by a {} loop-closure constraint ({} rows)", kind.name(), kind.rows()), Some(spec))
    };
    let consequence = if closure.is_some() { consequence } else { format!(" ({consequence})") };
    let message = format!(
        "joint `{}` closes the kinematic loop {}; it is cut to make a tree{consequence}",
        joint.name,
        names.join(" → ")
    );
    warnings.push(joint.site.warning(WarningKind::ClosedLoop, message));
    closure
}

/// The primitives of the multi-primitive joint `joint` is part of, as `(revolute,
/// prismatic)`: the graph joints named `{joint}/{primitive}{i}`.
fn chain_primitives(graph: &Graph, joint: &super::graph::Joint) -> String {
    let prefix = joint.name.rsplit_once('/').map_or(joint.name.as_str(), |(p, _)| p);
    let words: Vec<&str> = graph
        .joints
        .iter()
        .filter_map(|j| j.name.strip_prefix(prefix)?.strip_prefix('/'))
        .map(|rest| rest.trim_end_matches(|c: char| c.is_ascii_digit()))
        .collect();
    format!("({})", words.join(", "))
}

/// Each body's link frame in the world at the export pose (`x_world_link`).
fn link_placements(graph: &Graph, tree: &Tree) -> Vec<Transform> {
    let mut x_world_link: Vec<Transform> = graph.bodies.iter().map(|b| b.x_world_body).collect();
    if let Some(root) = x_world_link.get_mut(tree.root) {
        *root = Transform::identity();
    }
    for edge in &tree.edges {
        let EdgeJoint::Graph { index, .. } = edge.joint else { continue };
        let (Some(joint), Some(x)) = (graph.joints.get(index), x_world_link.get_mut(edge.child)) else { continue };
        if matches!(joint.kind, JointKind::Revolute | JointKind::Spherical) {
            x.translation = joint.x_world_joint.translation;
        }
    }
    x_world_link
}

/// The joint of a tree edge, placed in its parent's link frame.
fn joint_spec(graph: &Graph, edge: &Edge, x_world_link: &[Transform], warnings: &mut Vec<Warning>) -> JointSpec {
    let name = |b: usize| graph.bodies.get(b).map_or("", |b| b.name.as_str());
    let identity = Transform::identity();
    let x_world_parent = x_world_link.get(edge.parent).unwrap_or(&identity);
    let x_world_child = x_world_link.get(edge.child).unwrap_or(&identity);
    let x_parent_joint = orthonormalised(x_world_parent.inverse().compose(x_world_child));
    let (parent, child) = (name(edge.parent), name(edge.child));
    let (index, reversed) = match &edge.joint {
        EdgeJoint::Weld { name } => {
            return JointSpec::new(name, JointType::Fixed, parent, child, x_parent_joint, Vector3::z());
        }
        EdgeJoint::Graph { index, reversed } => (*index, *reversed),
    };
    let Some(joint) = graph.joints.get(index) else {
        return JointSpec::new("", JointType::Fixed, parent, child, x_parent_joint, Vector3::z());
    };
    // Reversed, the base moves relative to the follower: the same q about −axis.
    let sign = if reversed { -1.0 } else { 1.0 };
    let axis = x_world_child.rotation.tr_mul(&(joint.axis_world.into_inner() * sign));
    let kind = match joint.kind {
        JointKind::Revolute if joint.limits.is_none() => ModelJointKind::Continuous,
        JointKind::Revolute => ModelJointKind::Revolute,
        JointKind::Prismatic => ModelJointKind::Prismatic,
        JointKind::Spherical => {
            return JointSpec::new(
                &joint.name,
                JointType::Moving(ModelJointKind::Spherical),
                parent,
                child,
                x_parent_joint,
                axis,
            );
        }
        JointKind::Weld | JointKind::Unsupported { .. } => {
            return JointSpec::new(&joint.name, JointType::Fixed, parent, child, x_parent_joint, axis);
        }
    };
    let mut spec = JointSpec::new(&joint.name, JointType::Moving(kind), parent, child, x_parent_joint, axis);
    if let Some(limits) = joint.limits {
        let limits = if reversed { Limits { lower: -limits.upper, upper: -limits.lower } } else { limits };
        spec.limits = Some(position_limits(&limits, kind, &joint.site, warnings));
    }
    spec
}

/// Limits kept, and enforced only when `lower < upper` ([`reader_tail::position_limits`]).
fn position_limits(limits: &Limits, kind: ModelJointKind, site: &Site, warnings: &mut Vec<Warning>) -> PositionLimits {
    let (limits, warning) = reader_tail::position_limits(limits.lower, limits.upper, kind.is_rotational());
    if let Some((kind, message)) = warning {
        warnings.push(site.warning(kind, message));
    }
    limits
}

/// The body's spatial inertia in its link frame, with its defects warned about.
fn body_inertia(body: &Body, x_link_body: &Transform, warnings: &mut Vec<Warning>) -> SpatialInertia {
    for message in reader_tail::inertia_defects(body.mass, &body.inertia_com_body) {
        warnings.push(body.inertia_site.warning(WarningKind::InertiaDefect, message));
    }
    let r = x_link_body.rotation;
    let inertia_link = r * body.inertia_com_body * r.transpose();
    SpatialInertia::from_mass_com_inertia(body.mass, x_link_body.transform_point(&body.com_body), inertia_link)
}

/// Moved bodies (a body plus the bodies welded to it) without mass; the massless
/// bodies a reader inserted inside one joint are not warned about.
fn warn_massless_bodies(model: &Model, graph: &Graph, warnings: &mut Vec<Warning>) {
    for (name, joint) in reader_tail::massless_moving_bodies(model) {
        let Some(body) = graph.bodies.iter().find(|b| b.name == name) else { continue };
        if !body.is_synthetic {
            let message = reader_tail::massless_message("body", name, joint);
            warnings.push(body.site.warning(WarningKind::MasslessMovingLink, message));
        }
    }
}

/// The meshes as visuals in their link frames, and a material for each colour.
fn visuals(
    graph: &Graph,
    x_world_link: &[Transform],
    warnings: &mut Vec<Warning>,
) -> (Vec<LinkGeometry>, Vec<Material>) {
    let mut visuals = Vec::new();
    let mut materials = Vec::new();
    for (body, x_world_link) in graph.bodies.iter().zip(x_world_link) {
        let x_link_body = x_world_link.inverse().compose(&body.x_world_body);
        for (i, mesh) in body.meshes.iter().enumerate() {
            if mesh.resolved.is_none() {
                let message = format!("mesh file \"{}\" not found beside the XML file; the visual is kept", mesh.file);
                warnings.push(mesh.site.warning(WarningKind::MissingMesh, message));
            }
            let material = mesh.color.map(|color| {
                let name = format!("{}:visual{i}", body.name);
                materials.push(Material { name: name.clone(), color: Some(color), texture: None });
                name
            });
            visuals.push(LinkGeometry {
                link: body.name.clone(),
                origin: x_link_body.compose(&mesh.x_body_mesh),
                geometry: Geometry::Mesh {
                    uri: mesh.file.clone(),
                    resolved: mesh.resolved.clone(),
                    scale: Vector3::repeat(mesh.scale),
                },
                material,
            });
        }
    }
    (visuals, materials)
}

/// Two bodies or two joints with one name, or a joint between bodies that do not exist.
fn check_names(graph: &Graph) -> Result<(), ImportError> {
    let duplicate = |kind: &'static str, names: Vec<(&str, &Site)>| -> Result<(), ImportError> {
        for (i, (name, site)) in names.iter().enumerate() {
            if let Some((_, first)) = names.iter().take(i).find(|(n, _)| n == name) {
                return Err(ImportError::DuplicateName {
                    location: site.location.clone(),
                    element: site.element.clone(),
                    kind,
                    name: name.to_string(),
                    first_line: first.location.line,
                });
            }
        }
        Ok(())
    };
    duplicate("body", graph.bodies.iter().map(|b| (b.name.as_str(), &b.site)).collect())?;
    duplicate("joint", graph.joints.iter().map(|j| (j.name.as_str(), &j.site)).collect())?;
    let n = graph.bodies.len();
    match graph.joints.iter().find(|j| j.base >= n || j.follower >= n) {
        Some(joint) => Err(ImportError::Unresolved {
            location: joint.site.location.clone(),
            element: joint.site.element.clone(),
            kind: "body",
            name: format!("#{}", joint.base.max(joint.follower)),
            expected: format!("one of the {n} bodies"),
        }),
        None => Ok(()),
    }
}

/// A negative mass is an error.
fn check_masses(graph: &Graph) -> Result<(), ImportError> {
    match graph.bodies.iter().find(|b| b.mass < 0.0) {
        Some(body) => Err(ImportError::NegativeMass {
            location: body.inertia_site.location.clone(),
            element: body.inertia_site.element.clone(),
            mass: body.mass,
        }),
        None => Ok(()),
    }
}

/// The builder's error, located at the body or joint it names (the model if none).
fn build_error(source: BuildError, graph: &Graph) -> ImportError {
    let bodies = graph.bodies.iter().map(|b| (b.name.as_str(), &b.site));
    let joints = graph.joints.iter().map(|j| (j.name.as_str(), &j.site));
    let site = reader_tail::locate(&source, bodies, joints).unwrap_or(&graph.site);
    ImportError::Build { location: site.location.clone(), element: site.element.clone(), source: Box::new(source) }
}
