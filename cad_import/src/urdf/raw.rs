//! The raw layer: URDF XML read into structures that mirror the file, with the
//! spec's defaults applied and the place of every element kept for messages.
//!
//! Element-level checks happen here (required attributes, finite numbers, joint
//! types, zero axes, negative masses, dampings and frictions, zero mesh scales);
//! tree checks are in [`super::validate`].
//!
//! What urdfdom (the C++ reader of ROS, Pinocchio and Gazebo) accepts is read;
//! what it refuses though the meaning is clear (a `<robot>` without `name`, a
//! `<limit>` without `effort`) is read with a warning.
//!
//! Ignored on purpose, without a warning: `<gazebo>` and `<sensor>` under
//! `<robot>`, `<calibration>` and `<safety_controller>` under `<joint>` (they do not
//! affect the dynamics), and `<material>` under `<collision>` (urdfdom ignores it
//! too). Every other element or attribute the reader does not know gives an
//! [`WarningKind::UnknownElement`] or [`WarningKind::UnknownAttribute`] warning.

use std::path::Path;

use lagrange::{JointDynamics, JointKind, JointType, Transform};
use nalgebra::{Matrix3, Vector3};
use roxmltree::{Document, Node};

use super::xml::{Reader, Site, child, children};
use crate::xacro::Origins;
use crate::{Geometry, ImportError, Warning, WarningKind};

/// Children of `<robot>` that are ignored without a warning: simulator extensions and
/// sensors (urdfdom's model reader skips both; neither affects the dynamics).
const IGNORED_ROBOT_CHILDREN: [&str; 2] = ["gazebo", "sensor"];
/// Children of `<joint>` that are ignored without a warning.
const IGNORED_JOINT_CHILDREN: [&str; 2] = ["calibration", "safety_controller"];

/// A `<robot>`.
#[derive(Debug)]
pub(crate) struct RawRobot {
    pub(crate) name: String,
    pub(crate) site: Site,
    pub(crate) links: Vec<RawLink>,
    pub(crate) joints: Vec<RawJoint>,
    /// Materials declared at robot level.
    pub(crate) materials: Vec<RawMaterial>,
    pub(crate) transmissions: Vec<RawTransmission>,
}

/// A `<link>`.
#[derive(Debug)]
pub(crate) struct RawLink {
    pub(crate) name: String,
    pub(crate) site: Site,
    pub(crate) inertial: Option<RawInertial>,
    pub(crate) visuals: Vec<RawShape>,
    pub(crate) collisions: Vec<RawShape>,
}

/// An `<inertial>`, values as written.
#[derive(Debug)]
pub(crate) struct RawInertial {
    pub(crate) site: Site,
    /// Placement of the inertial frame (at the centre of mass) in the link frame.
    pub(crate) origin: Transform,
    /// \[kg\] ≥ 0.
    pub(crate) mass: f64,
    /// [kg m²] about the centre of mass, in the inertial frame's axes.
    pub(crate) inertia: Matrix3<f64>,
}

/// A `<joint>`.
#[derive(Debug)]
pub(crate) struct RawJoint {
    pub(crate) name: String,
    pub(crate) site: Site,
    pub(crate) joint_type: JointType,
    pub(crate) parent: String,
    pub(crate) parent_site: Site,
    pub(crate) child: String,
    pub(crate) child_site: Site,
    /// Placement of the joint frame in the parent link frame.
    pub(crate) origin: Transform,
    /// As written, non-zero for a moving joint.
    pub(crate) axis: Vector3<f64>,
    pub(crate) limit: Option<RawLimit>,
    pub(crate) dynamics: JointDynamics,
    pub(crate) mimic: Option<RawMimic>,
}

/// A `<limit>`, values as written.
#[derive(Debug)]
pub(crate) struct RawLimit {
    pub(crate) site: Site,
    pub(crate) lower: Option<f64>,
    pub(crate) upper: Option<f64>,
    pub(crate) effort: Option<f64>,
    pub(crate) velocity: Option<f64>,
}

/// A `<mimic>`.
#[derive(Debug)]
pub(crate) struct RawMimic {
    pub(crate) site: Site,
    pub(crate) joint: String,
    pub(crate) multiplier: f64,
    pub(crate) offset: f64,
}

/// A `<visual>` or `<collision>`.
#[derive(Debug)]
pub(crate) struct RawShape {
    pub(crate) site: Site,
    /// Placement of the shape in the link frame.
    pub(crate) origin: Transform,
    /// Mesh paths not resolved yet.
    pub(crate) geometry: Geometry,
    pub(crate) material: Option<RawMaterial>,
}

/// A `<material>`: a definition if it has a colour or texture, otherwise a reference.
#[derive(Debug)]
pub(crate) struct RawMaterial {
    pub(crate) site: Site,
    /// Empty if not given.
    pub(crate) name: String,
    pub(crate) color: Option<[f64; 4]>,
    pub(crate) texture: Option<String>,
}

/// A `<transmission>`, old (reduction directly inside) or ROS style (inside
/// `<actuator>` or `<joint>`).
#[derive(Debug)]
pub(crate) struct RawTransmission {
    pub(crate) site: Site,
    pub(crate) name: String,
    pub(crate) joints: Vec<RawTransmissionJoint>,
    /// The names of its `<actuator>`s, in document order.
    pub(crate) actuators: Vec<String>,
    /// Every `<mechanicalReduction>` outside its joints with where it is
    /// (`directly inside`, `in <actuator name="m1">`): the one directly inside
    /// first, then the actuators' in document order. The first is the
    /// transmission's reduction.
    pub(crate) reductions: Vec<(f64, String)>,
}

impl RawTransmission {
    /// The reduction of joints without their own: the first of [`Self::reductions`].
    pub(crate) fn reduction(&self) -> Option<f64> {
        self.reductions.first().map(|&(value, _)| value)
    }
}

/// A `<joint>` inside a `<transmission>`.
#[derive(Debug)]
pub(crate) struct RawTransmissionJoint {
    pub(crate) site: Site,
    pub(crate) name: String,
    /// From a `<mechanicalReduction>` inside the `<joint>`.
    pub(crate) reduction: Option<f64>,
}

/// Reads the document into raw structures; returns them with the warnings found.
/// `origins` locates the elements of a xacro expansion in the xacro files.
pub(crate) fn read(
    doc: &Document,
    file: &Path,
    origins: Option<&Origins>,
) -> Result<(RawRobot, Vec<Warning>), ImportError> {
    let mut r = Reader::with_origins(doc, file, origins);
    let root = doc.root_element();
    if root.tag_name().name() != "robot" {
        return Err(ImportError::WrongRoot {
            location: r.site(root).location,
            found: super::xml::tag(root),
            expected: "robot",
        });
    }
    let mut repeatable = vec!["link", "joint", "material", "transmission"];
    repeatable.extend(IGNORED_ROBOT_CHILDREN);
    r.expect_only(root, &["name", "version"], &[], &repeatable);
    check_version(&mut r, root);
    let name = match root.attribute("name") {
        Some(name) => name.to_string(),
        None => {
            let name = name_after(file);
            let message =
                format!("no `name` (urdfdom refuses such a file); the robot is called `{name}` after the file");
            r.warn(root, WarningKind::UnnamedRobot, message);
            name
        }
    };
    let mut robot = RawRobot {
        name,
        site: r.site(root),
        links: Vec::new(),
        joints: Vec::new(),
        materials: Vec::new(),
        transmissions: Vec::new(),
    };
    // In document order, so that the first error is the first in the file.
    for node in root.children().filter(|n| n.tag_name().namespace().is_none()) {
        match node.tag_name().name() {
            "link" => robot.links.push(read_link(&mut r, node)?),
            "joint" => robot.joints.push(read_joint(&mut r, node)?),
            "material" => robot.materials.push(read_material(&mut r, node, true)?),
            "transmission" => {
                let transmission = read_transmission(&mut r, node, robot.transmissions.len())?;
                robot.transmissions.push(transmission);
            }
            // Ignored, or already reported by `expect_only`.
            _ => {}
        }
    }
    Ok((robot, r.warnings))
}

/// The URDF versions urdfdom reads (it refuses a file of another).
const KNOWN_VERSIONS: [&str; 3] = ["1.0", "1.1", "1.2"];

/// Warns about a `version` of `<robot>` that urdfdom does not know; the file is read
/// as this reader reads 1.0 to 1.2.
fn check_version(r: &mut Reader, root: Node) {
    let Some(version) = root.attribute("version") else { return };
    if !KNOWN_VERSIONS.contains(&version.trim()) {
        let message =
            format!("URDF version `{version}`: urdfdom reads 1.0 to 1.2 and refuses others; read as those are");
        r.warn(root, WarningKind::UrdfVersion, message);
    }
}

/// The file's name up to its first `.` (`ur3` for `ur3.urdf.xacro`), `robot` if empty.
fn name_after(file: &Path) -> String {
    let file_name = file.file_name().map(|n| n.to_string_lossy()).unwrap_or_default();
    match file_name.split('.').next() {
        Some(stem) if !stem.is_empty() => stem.to_string(),
        _ => "robot".to_string(),
    }
}

fn read_link(r: &mut Reader, node: Node) -> Result<RawLink, ImportError> {
    r.expect_only(node, &["name"], &["inertial"], &["visual", "collision"]);
    let name = r.required_attribute(node, "name")?.to_string();
    let inertial = child(node, "inertial").map(|n| read_inertial(r, n)).transpose()?;
    let mut shapes = |tag: &str| -> Result<Vec<RawShape>, ImportError> {
        let read: Result<Vec<_>, _> = children(node, tag).map(|n| read_shape(r, n)).collect();
        Ok(read?.into_iter().flatten().collect())
    };
    let visuals = shapes("visual")?;
    let collisions = shapes("collision")?;
    Ok(RawLink { name, site: r.site(node), inertial, visuals, collisions })
}

/// `<origin xyz rpy>` inside `node`, identity if absent.
fn read_origin(r: &mut Reader, node: Node) -> Result<Transform, ImportError> {
    let Some(origin) = child(node, "origin") else {
        return Ok(Transform::identity());
    };
    r.expect_only(origin, &["xyz", "rpy"], &[], &[]);
    let xyz = r.vector3(origin, "xyz", Vector3::zeros())?;
    let rpy = r.vector3(origin, "rpy", Vector3::zeros())?;
    Ok(Transform::from_xyz_rpy(xyz, rpy))
}

fn read_inertial(r: &mut Reader, node: Node) -> Result<RawInertial, ImportError> {
    r.expect_only(node, &[], &["origin", "mass", "inertia"], &[]);
    let origin = read_origin(r, node)?;
    let mass_node = r.required_child(node, "mass")?;
    r.expect_only(mass_node, &["value"], &[], &[]);
    let mass = r.required_number(mass_node, "value")?;
    if mass < 0.0 {
        let site = r.site(mass_node);
        return Err(ImportError::NegativeMass { location: site.location, element: site.element, mass });
    }
    let tensor = r.required_child(node, "inertia")?;
    const ENTRIES: [&str; 6] = ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"];
    r.expect_only(tensor, &ENTRIES, &[], &[]);
    let mut e = [0.0; 6];
    for (value, name) in e.iter_mut().zip(ENTRIES) {
        *value = r.required_number(tensor, name)?;
    }
    let [ixx, ixy, ixz, iyy, iyz, izz] = e;
    Ok(RawInertial {
        site: r.site(node),
        origin,
        mass,
        inertia: Matrix3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz),
    })
}

fn read_joint(r: &mut Reader, node: Node) -> Result<RawJoint, ImportError> {
    let mut known = vec!["origin", "parent", "child", "axis", "limit", "dynamics", "mimic"];
    known.extend(IGNORED_JOINT_CHILDREN);
    r.expect_only(node, &["name", "type"], &known, &[]);
    let name = r.required_attribute(node, "name")?.to_string();
    let type_text = r.required_attribute(node, "type")?;
    let site = r.site(node);
    let joint_type = match type_text {
        "revolute" => JointType::Moving(JointKind::Revolute),
        "continuous" => JointType::Moving(JointKind::Continuous),
        "prismatic" => JointType::Moving(JointKind::Prismatic),
        "fixed" => JointType::Fixed,
        "floating" => JointType::Moving(JointKind::FreeFlyer),
        "planar" => {
            return Err(ImportError::UnsupportedJoint {
                location: site.location,
                element: site.element,
                joint_type: type_text.to_string(),
            });
        }
        _ => {
            return Err(ImportError::UnknownJointType {
                location: site.location,
                element: site.element,
                joint_type: type_text.to_string(),
            });
        }
    };
    let mut link_of = |tag: &str| -> Result<(String, Site), ImportError> {
        let n = r.required_child(node, tag)?;
        r.expect_only(n, &["link"], &[], &[]);
        Ok((r.required_attribute(n, "link")?.to_string(), r.site(n)))
    };
    let (parent, parent_site) = link_of("parent")?;
    let (child_link, child_site) = link_of("child")?;
    let origin = read_origin(r, node)?;
    let axis = read_axis(r, node, joint_type)?;
    let limit = child(node, "limit").map(|n| read_limit(r, n, &name, joint_type)).transpose()?;
    let dynamics = match child(node, "dynamics") {
        Some(n) => {
            r.expect_only(n, &["damping", "friction"], &[], &[]);
            let (damping_unit, friction_unit) =
                if prismatic(joint_type) { ("N s/m", "N") } else { ("N m s/rad", "N m") };
            JointDynamics {
                damping: r.non_negative_number(n, "damping", damping_unit)?.unwrap_or(0.0),
                friction: r.non_negative_number(n, "friction", friction_unit)?.unwrap_or(0.0),
            }
        }
        None => JointDynamics::default(),
    };
    let mimic = child(node, "mimic").map(|n| read_mimic(r, n)).transpose()?;
    Ok(RawJoint {
        name,
        site,
        joint_type,
        parent,
        parent_site,
        child: child_link,
        child_site,
        origin,
        axis,
        limit,
        dynamics,
        mimic,
    })
}

/// Whether the joint translates (its values are in N and m rather than N m and rad).
fn prismatic(joint_type: JointType) -> bool {
    joint_type == JointType::Moving(JointKind::Prismatic)
}

/// How far from 1 the length of an axis may be before it is normalised with a note
/// (files often write 0.7071 for 1/√2).
const AXIS_LENGTH_TOLERANCE: f64 = 1e-6;

/// `<axis xyz>` as a unit vector, (1, 0, 0) if absent: an error if a moving joint's
/// axis is zero, a note if it is normalised. A fixed joint's axis is ignored (as
/// urdfdom does).
fn read_axis(r: &mut Reader, joint: Node, joint_type: JointType) -> Result<Vector3<f64>, ImportError> {
    let Some(node) = child(joint, "axis") else {
        return Ok(Vector3::x());
    };
    r.expect_only(node, &["xyz"], &[], &[]);
    let axis = r.vector3(node, "xyz", Vector3::x())?;
    if !matches!(joint_type, JointType::Moving(kind) if kind.is_scalar()) {
        return Ok(Vector3::x());
    }
    let text = node.attribute("xyz").unwrap_or_default();
    let length = axis.norm();
    if length < 1e-12 {
        let site = r.site(node);
        return Err(ImportError::ZeroAxis { location: site.location, element: site.element, text: text.to_string() });
    }
    let unit = axis / length;
    if (length - 1.0).abs() > AXIS_LENGTH_TOLERANCE {
        let message =
            format!("the axis \"{text}\" has length {length}; normalised to ({}, {}, {})", unit.x, unit.y, unit.z);
        r.warn(node, WarningKind::AxisNormalised, message);
    }
    Ok(unit)
}

/// A `<limit>`; its `effort` and `velocity` are checked on a moving joint only (a
/// fixed joint's limits mean nothing).
fn read_limit(r: &mut Reader, node: Node, joint: &str, joint_type: JointType) -> Result<RawLimit, ImportError> {
    r.expect_only(node, &["lower", "upper", "effort", "velocity"], &[], &[]);
    let (effort, velocity) = match joint_type {
        JointType::Fixed => (r.number(node, "effort")?, r.number(node, "velocity")?),
        JointType::Moving(kind) => {
            let (effort_unit, velocity_unit) = if kind.is_rotational() { ("N m", "rad/s") } else { ("N", "m/s") };
            (
                read_rate_limit(r, node, joint, "effort", effort_unit)?,
                read_rate_limit(r, node, joint, "velocity", velocity_unit)?,
            )
        }
    };
    Ok(RawLimit {
        site: r.site(node),
        lower: r.number(node, "lower")?,
        upper: r.number(node, "upper")?,
        effort,
        velocity,
    })
}

/// `effort` or `velocity` of a `<limit>` \[`unit`\]: `None`, with a warning, when
/// absent (urdfdom refuses that) or ≤ 0 (which URDF tools read as no limit; an
/// effort limit of 0 would cancel every command).
fn read_rate_limit(
    r: &mut Reader,
    node: Node,
    joint: &str,
    name: &str,
    unit: &str,
) -> Result<Option<f64>, ImportError> {
    let problem = match r.number(node, name)? {
        Some(value) if value > 0.0 => return Ok(Some(value)),
        Some(value) => format!("{name}=\"{value}\" ({unit}) is no limit"),
        None => format!("no `{name}` (urdfdom refuses a <limit> without it)"),
    };
    let message = format!("joint `{joint}`: {problem}; imported with no {name} limit");
    r.warn(node, WarningKind::NoLimitValue, message);
    Ok(None)
}

fn read_mimic(r: &mut Reader, node: Node) -> Result<RawMimic, ImportError> {
    r.expect_only(node, &["joint", "multiplier", "offset"], &[], &[]);
    Ok(RawMimic {
        site: r.site(node),
        joint: r.required_attribute(node, "joint")?.to_string(),
        multiplier: r.number(node, "multiplier")?.unwrap_or(1.0),
        offset: r.number(node, "offset")?.unwrap_or(0.0),
    })
}

/// A `<visual>` or `<collision>`; `None` (with a warning) if its geometry holds no
/// shape Lagrange knows.
fn read_shape(r: &mut Reader, node: Node) -> Result<Option<RawShape>, ImportError> {
    let is_visual = node.tag_name().name() == "visual";
    // A collision's <material> is known (so not warned about) but not read, as urdfdom does.
    r.expect_only(node, &["name"], &["origin", "geometry", "material"], &[]);
    let origin = read_origin(r, node)?;
    let geometry_node = r.required_child(node, "geometry")?;
    let mut shapes = geometry_node.children().filter(Node::is_element);
    let Some(shape) = shapes.next() else {
        r.warn(geometry_node, WarningKind::Geometry, "no shape inside; the shape is skipped");
        return Ok(None);
    };
    for extra in shapes {
        r.warn(extra, WarningKind::Geometry, "a second shape in <geometry>; only the first is read");
    }
    let Some(geometry) = read_geometry(r, shape)? else {
        return Ok(None);
    };
    let material = match child(node, "material") {
        Some(n) if is_visual => Some(read_material(r, n, false)?),
        _ => None,
    };
    Ok(Some(RawShape { site: r.site(node), origin, geometry, material }))
}

fn read_geometry(r: &mut Reader, node: Node) -> Result<Option<Geometry>, ImportError> {
    let name = if node.tag_name().namespace().is_none() { node.tag_name().name() } else { "" };
    let geometry = match name {
        "box" => {
            r.expect_only(node, &["size"], &[], &[]);
            Geometry::Box { size: r.required_numbers::<3>(node, "size")?.into() }
        }
        "cylinder" => {
            r.expect_only(node, &["radius", "length"], &[], &[]);
            Geometry::Cylinder {
                radius: r.required_number(node, "radius")?,
                length: r.required_number(node, "length")?,
            }
        }
        "sphere" => {
            r.expect_only(node, &["radius"], &[], &[]);
            Geometry::Sphere { radius: r.required_number(node, "radius")? }
        }
        "mesh" => {
            r.expect_only(node, &["filename", "scale"], &[], &[]);
            let uri = r.required_attribute(node, "filename")?.to_string();
            let scale = r.vector3(node, "scale", Vector3::repeat(1.0))?;
            if scale.iter().any(|&c| c == 0.0) {
                let value = format!("\"{}\"", node.attribute("scale").unwrap_or_default());
                let expected = "three non-zero factors (a negative one mirrors the mesh)";
                return Err(r.out_of_range(node, "scale", value, expected));
            }
            Geometry::Mesh { uri, resolved: None, scale }
        }
        _ => {
            let message = format!(
                "unknown shape <{}>; expected box, cylinder, sphere or mesh; the shape is skipped",
                super::xml::tag(node)
            );
            r.warn(node, WarningKind::Geometry, message);
            return Ok(None);
        }
    };
    Ok(Some(geometry))
}

/// A `<material>`; `named` if the name is required (robot level).
fn read_material(r: &mut Reader, node: Node, named: bool) -> Result<RawMaterial, ImportError> {
    r.expect_only(node, &["name"], &["color", "texture"], &[]);
    let name = if named { r.required_attribute(node, "name")? } else { node.attribute("name").unwrap_or_default() };
    let color = match child(node, "color") {
        Some(n) => {
            r.expect_only(n, &["rgba"], &[], &[]);
            let text = r.required_attribute(n, "rgba")?;
            let count = text.split_whitespace().count();
            if count == 4 {
                Some(r.required_numbers::<4>(n, "rgba")?)
            } else {
                // urdfdom reads such a file without a word.
                let message = format!(
                    "rgba \"{text}\" has {count} numbers; expected 4 (red, green, blue, alpha); the colour is ignored"
                );
                r.warn(n, WarningKind::Material, message);
                None
            }
        }
        None => None,
    };
    let texture = match child(node, "texture") {
        Some(n) => {
            r.expect_only(n, &["filename"], &[], &[]);
            let filename = n.attribute("filename");
            if filename.is_none() {
                r.warn(n, WarningKind::EmptyElement, "a <texture> without `filename` names no texture; ignored");
            }
            filename.map(str::to_string)
        }
        None => None,
    };
    Ok(RawMaterial { site: r.site(node), name: name.to_string(), color, texture })
}

/// The `<transmission>` that is the `index`th of the robot (counted from 0). urdfdom
/// does not read transmissions, so a missing name is only warned about (the
/// transmission is called `transmission{index}`), and a `<joint>` without a name is
/// ignored with a warning.
fn read_transmission(r: &mut Reader, node: Node, index: usize) -> Result<RawTransmission, ImportError> {
    r.expect_only(node, &["name", "type"], &["type", "mechanicalReduction"], &["joint", "actuator"]);
    let name = match node.attribute("name") {
        Some(name) => name.to_string(),
        None => {
            let name = format!("transmission{index}");
            r.warn(node, WarningKind::Transmission, format!("no `name`; called `{name}` (its place in the file)"));
            name
        }
    };
    let mut reductions = Vec::new();
    if let Some(n) = child(node, "mechanicalReduction") {
        reductions.push((r.text_number(n)?, "directly inside".to_string()));
    }
    let mut actuators = Vec::new();
    for actuator in children(node, "actuator") {
        r.expect_only(actuator, &["name"], &["mechanicalReduction"], &["hardwareInterface"]);
        actuators.push(actuator.attribute("name").unwrap_or_default().to_string());
        if let Some(n) = child(actuator, "mechanicalReduction") {
            reductions.push((r.text_number(n)?, format!("in {}", super::xml::label(actuator))));
        }
    }
    let mut joints = Vec::new();
    for joint in children(node, "joint") {
        r.expect_only(joint, &["name"], &["mechanicalReduction"], &["hardwareInterface"]);
        let Some(joint_name) = joint.attribute("name") else {
            r.warn(joint, WarningKind::Transmission, "a <joint> without `name` names no joint; ignored");
            continue;
        };
        joints.push(RawTransmissionJoint {
            site: r.site(joint),
            name: joint_name.to_string(),
            reduction: child(joint, "mechanicalReduction").map(|n| r.text_number(n)).transpose()?,
        });
    }
    Ok(RawTransmission { site: r.site(node), name, joints, actuators, reductions })
}
