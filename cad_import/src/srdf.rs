//! The SRDF reader (MoveIt's Semantic Robot Description Format): the link pairs that
//! never collide and the named joint positions of a robot described by a URDF.
//!
//! Read: `<disable_collisions link1 link2 reason/>` and
//! `<group_state name group><joint name value/></group_state>`. Known and skipped
//! without a warning, as they say nothing about dynamics or contact: `<group>`,
//! `<end_effector>`, `<virtual_joint>`, `<passive_joint>`,
//! `<link_sphere_approximation>`, `<joint_property>`. Skipped with a warning:
//! `<enable_collisions>` and `<disable_default_collisions>` (not read), Pinocchio's
//! `<rotor_params>` (rotor inertias belong in a robot.toml's `[actuators]`) and
//! `<specificities>`. Any other element is an unknown one, warned.
//!
//! Names are checked against the model: a pair naming an unknown link, or a group
//! state's joint that is unknown or fixed (a floating base's `root_joint`, say), is
//! dropped with a located [`WarningKind::UnknownName`] warning.
//!
//! An SRDF is found beside a URDF as the robot-description packages lay it out
//! ([`beside`]): `<stem>.srdf` in the URDF's folder, else `../srdf/<stem>.srdf`.

use std::path::{Path, PathBuf};

use lagrange::{FrameKind, Model};
use nalgebra::DVector;
use roxmltree::Node;

use crate::collision::{DisabledPair, PairSource, link_names};
use crate::model_folder::lexically_normal;
use crate::urdf::xml::{Reader, children, tag};
use crate::xml_document::{DEFAULT_MAX_FILE_SIZE, read_text};
use crate::{Description, ImportError, Warning, WarningKind};

/// Elements that are SRDF (or Pinocchio's additions to it) but hold nothing read here.
const SKIPPED: [&str; 6] =
    ["group", "end_effector", "virtual_joint", "passive_joint", "link_sphere_approximation", "joint_property"];

/// Elements with meaning that is not read, each with why (said in a warning).
const NOT_READ: [(&str, &str); 4] = [
    ("enable_collisions", "re-enabled pairs are not read; the pair stays as the other entries say"),
    ("disable_default_collisions", "disabling all of a link's pairs is not read; list them with <disable_collisions>"),
    ("rotor_params", "Pinocchio's rotor parameters are not read; give them in a robot.toml [actuators] table"),
    ("specificities", "Pinocchio's robot specificities are not read"),
];

/// A named set of joint positions for one planning group.
#[derive(Clone, Debug, PartialEq)]
pub struct GroupState {
    /// The state's name (`home`, `half_sitting`).
    pub name: String,
    /// The planning group it is for.
    pub group: String,
    /// [rad or m] each moving joint's position, in file order (unknown and fixed
    /// joints dropped).
    pub joints: Vec<(String, f64)>,
}

/// An SRDF, read against a model.
#[derive(Clone, Debug, PartialEq)]
pub struct Srdf {
    /// The file it was read from.
    pub file: PathBuf,
    /// The `<disable_collisions>` pairs whose links both exist, in file order.
    pub disabled: Vec<DisabledPair>,
    /// The `<group_state>`s, in file order.
    pub group_states: Vec<GroupState>,
    /// Entries dropped and elements skipped with a warning, in file order.
    pub warnings: Vec<Warning>,
}

impl Srdf {
    /// The group states as poses of `model` [rad or m]: one per name, in order of
    /// first appearance; states of one name (for several groups) together make one
    /// pose, and joints no state of that name sets are 0.
    pub fn poses(&self, model: &Model) -> Vec<(String, DVector<f64>)> {
        let mut poses: Vec<(String, DVector<f64>)> = Vec::new();
        for state in &self.group_states {
            let index = match poses.iter().position(|(name, _)| *name == state.name) {
                Some(i) => i,
                None => {
                    poses.push((state.name.clone(), lagrange::configuration::neutral(model)));
                    poses.len() - 1
                }
            };
            for (joint, value) in &state.joints {
                if let Some(k) = model.joint_index(joint).filter(|&k| model.joints()[k].kind.is_scalar()) {
                    poses[index].1[model.idx_q(k)] = *value;
                }
            }
        }
        poses
    }
}

/// The SRDF of the URDF at `urdf`, where robot-description packages keep it: the
/// same stem with `.srdf` in the same folder (`panda.urdf` → `panda.srdf`), else
/// `../srdf/<stem>.srdf` (`robots/solo.urdf` → `srdf/solo.srdf`). The stem is the
/// file name up to its first dot (`ur5.urdf.xacro` → `ur5`). `None` when neither
/// file exists.
pub fn beside(urdf: &Path) -> Option<PathBuf> {
    let name = urdf.file_name()?.to_str()?;
    let stem = name.split('.').next().filter(|s| !s.is_empty())?;
    let folder = urdf.parent().unwrap_or(Path::new(""));
    let file = format!("{stem}.srdf");
    let candidates = [folder.join(&file), lexically_normal(&folder.join("..").join("srdf").join(&file))];
    candidates.into_iter().find(|p| p.is_file())
}

/// Which SRDF a description is read with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Companion<'a> {
    /// The one [`beside`] its URDF, if there is one.
    Beside,
    /// This file.
    File(&'a Path),
}

impl Companion<'_> {
    /// The SRDF to read for a description whose URDF is `urdf` (`None` for another
    /// format: only an explicit file then).
    pub(crate) fn path(self, urdf: Option<&Path>) -> Option<PathBuf> {
        match self {
            Companion::Beside => urdf.and_then(beside),
            Companion::File(path) => Some(path.to_path_buf()),
        }
    }
}

/// Reads the SRDF at `path` against `model` (see [`parse_str`]).
///
/// Errors: [`ImportError::Io`], [`ImportError::TooLarge`], then as [`parse_str`].
pub fn load(path: &Path, model: &Model) -> Result<Srdf, ImportError> {
    let text = read_text(path, DEFAULT_MAX_FILE_SIZE)?;
    parse_str(&text, path, model)
}

/// Reads SRDF `text` (read from `file`, named in messages) against `model`.
///
/// Errors, each at its line and column: malformed XML ([`ImportError::Xml`]), a root
/// other than `<robot>` ([`ImportError::WrongRoot`]), a `<disable_collisions>`
/// without `link1` or `link2`, a `<group_state>` without `name` or `group`, a
/// `<joint>` in it without `name` or `value` ([`ImportError::MissingAttribute`]),
/// and a moving joint's `value` that is not one finite number
/// ([`ImportError::BadNumber`]).
pub fn parse_str(text: &str, file: &Path, model: &Model) -> Result<Srdf, ImportError> {
    let doc = crate::xml_document::parse(text, file)?;
    let mut r = Reader::new(&doc, file);
    let root = doc.root_element();
    if root.tag_name().name() != "robot" {
        return Err(ImportError::WrongRoot { location: r.site(root).location, found: tag(root), expected: "robot" });
    }
    let mut known: Vec<&str> = vec!["disable_collisions", "group_state"];
    known.extend(SKIPPED);
    known.extend(NOT_READ.iter().map(|(name, _)| *name));
    r.expect_only(root, &["name"], &[], &known);
    for node in root.children().filter(Node::is_element) {
        if let Some((_, why)) = NOT_READ.iter().find(|(name, _)| *name == node.tag_name().name()) {
            r.warn(node, WarningKind::UnknownElement, format!("skipped: {why}"));
        }
    }
    let mut disabled = Vec::new();
    for node in children(root, "disable_collisions") {
        r.expect_only(node, &["link1", "link2", "reason"], &[], &[]);
        let link1 = r.required_attribute(node, "link1")?;
        let link2 = r.required_attribute(node, "link2")?;
        let unknown: Vec<&str> = [link1, link2].into_iter().filter(|l| !link_names(model).any(|n| n == *l)).collect();
        if unknown.is_empty() {
            let reason = node.attribute("reason").unwrap_or("").to_string();
            let source = PairSource::Srdf { file: file.to_path_buf(), reason };
            disabled.push(DisabledPair { link1: link1.to_string(), link2: link2.to_string(), source });
        } else {
            let names = unknown.iter().map(|l| format!("`{l}`")).collect::<Vec<_>>().join(" and ");
            let message = format!("the model has no link {names}; the pair is dropped");
            r.warn(node, WarningKind::UnknownName, message);
        }
    }
    let group_states =
        children(root, "group_state").map(|node| group_state(&mut r, node, model)).collect::<Result<_, _>>()?;
    let mut warnings = r.warnings;
    warnings.sort_by_key(|w| w.location.as_ref().map(|l| (l.line, l.column)));
    Ok(Srdf { file: file.to_path_buf(), disabled, group_states, warnings })
}

/// One `<group_state>`; its unknown and fixed joints are dropped with a warning.
fn group_state(r: &mut Reader, node: Node, model: &Model) -> Result<GroupState, ImportError> {
    r.expect_only(node, &["name", "group"], &[], &["joint"]);
    let name = r.required_attribute(node, "name")?.to_string();
    let group = r.required_attribute(node, "group")?.to_string();
    let mut joints = Vec::new();
    for joint in children(node, "joint") {
        r.expect_only(joint, &["name", "value"], &[], &[]);
        let joint_name = r.required_attribute(joint, "name")?;
        let value = r.required_attribute(joint, "value")?;
        if model.joint_index(joint_name).is_some() {
            joints.push((joint_name.to_string(), r.required_number(joint, "value")?));
            continue;
        }
        let fixed = model.frames().iter().any(|f| f.kind == FrameKind::FixedJoint && f.name == joint_name);
        let problem = if fixed { "is fixed" } else { "does not exist in the model" };
        let message = format!("joint `{joint_name}` {problem}; its value \"{value}\" is dropped from state `{name}`");
        r.warn(joint, WarningKind::UnknownName, message);
    }
    Ok(GroupState { name, group, joints })
}

/// Reads the SRDF at `path` against `description`'s model and adds what it says: its
/// pairs to [`Description::collision`], its group states to [`Description::poses`]
/// (after those there; a state whose name is taken is dropped with a warning), its
/// warnings and a note that it was read to the report.
pub(crate) fn attach(description: &mut Description, path: &Path) -> Result<(), ImportError> {
    let srdf = load(path, description.model())?;
    let poses = srdf.poses(description.model());
    let report = &mut description.robot.report.warnings;
    report.push(Warning {
        location: None,
        element: format!("SRDF {}", path.display()),
        message: format!(
            "read: {} disabled collision pairs, {} group states",
            srdf.disabled.len(),
            srdf.group_states.len()
        ),
        kind: WarningKind::SrdfRead,
    });
    report.extend(srdf.warnings);
    for (name, q) in poses {
        if description.poses.iter().any(|(taken, _)| *taken == name) {
            report.push(Warning {
                location: None,
                element: format!("SRDF {}", path.display()),
                message: format!("group state `{name}` is dropped: a pose of that name is given already"),
                kind: WarningKind::Overridden,
            });
        } else {
            description.poses.push((name, q));
        }
    }
    description.collision.disabled.extend(srdf.disabled);
    Ok(())
}
