//! Errors of an import, each with the place in the file that caused it.

use std::fmt;
use std::path::PathBuf;

use thiserror::Error;

/// A place in a source file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Location {
    /// The file as given to the reader.
    pub file: PathBuf,
    /// Line, counted from 1.
    pub line: u32,
    /// Column in characters, counted from 1.
    pub column: u32,
}

impl fmt::Display for Location {
    /// `file:line:column`, the form editors and terminals recognise.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}", self.file.display(), self.line, self.column)
    }
}

impl serde::Serialize for Location {
    /// As its display, `file:line:column`.
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

/// Why a file could not be imported.
///
/// Displayed as `file:line:column: <element>: what is wrong; expected …`, where
/// `<element>` names the element (`<joint name="elbow">`, `<mass> in <link name="arm">`)
/// or, in a `*.robot.toml`, the table or key (`[actuators.joint1]`, `` `dh[0].mass` ``).
#[derive(Debug, Error)]
pub enum ImportError {
    /// The file could not be read.
    #[error("{}: cannot read the file: {source}; expected a readable UTF-8 file", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// What the operating system said.
        source: std::io::Error,
    },
    /// The file is not well-formed XML.
    #[error("{location}: XML: {message}; expected well-formed XML")]
    Xml {
        /// Where the XML parser stopped.
        location: Location,
        /// The parser's description of the problem.
        message: String,
    },
    /// The root element is not the format's root element.
    #[error("{location}: <{found}>: the root element is <{found}>; expected <{expected}>")]
    WrongRoot {
        /// The root element.
        location: Location,
        /// Its tag.
        found: String,
        /// The tag the format requires.
        expected: &'static str,
    },
    /// A required attribute is missing.
    #[error("{location}: {element}: attribute `{attribute}` is missing; expected {attribute}=\"…\"")]
    MissingAttribute {
        /// The element without the attribute.
        location: Location,
        /// The element.
        element: String,
        /// The missing attribute.
        attribute: String,
    },
    /// A required child element is missing.
    #[error("{location}: {element}: no <{child}> element; expected a <{child}> inside")]
    MissingElement {
        /// The element without the child.
        location: Location,
        /// The element.
        element: String,
        /// The missing child's tag.
        child: String,
    },
    /// A value that should be a finite number is not one (NaN and infinities included).
    #[error("{location}: {element}: {} is \"{text}\", not a finite number; expected a number", quantity(.attribute))]
    BadNumber {
        /// The attribute (or the element, for text content).
        location: Location,
        /// The element.
        element: String,
        /// The attribute, or `None` for the element's text.
        attribute: Option<String>,
        /// The offending text.
        text: String,
    },
    /// A vector attribute has the wrong number of components.
    #[error(
        "{location}: {element}: attribute `{attribute}` is \"{text}\" ({found} numbers); expected {expected} numbers"
    )]
    WrongCount {
        /// The attribute.
        location: Location,
        /// The element.
        element: String,
        /// The attribute.
        attribute: String,
        /// The offending text.
        text: String,
        /// How many numbers it holds.
        found: usize,
        /// How many it should hold.
        expected: usize,
    },
    /// A joint type that Lagrange does not support (`planar`).
    #[error(
        "{location}: {element}: type `{joint_type}`: {joint_type} joints are not supported (urdfdom reads them; Lagrange's core has no {joint_type} joint: model it as two prismatic joints and a revolute one); expected revolute, continuous, prismatic, fixed or floating"
    )]
    UnsupportedJoint {
        /// The joint.
        location: Location,
        /// The joint element.
        element: String,
        /// The type as written.
        joint_type: String,
    },
    /// A joint type that the format does not define.
    #[error(
        "{location}: {element}: unknown joint type `{joint_type}`; expected revolute, continuous, prismatic or fixed"
    )]
    UnknownJointType {
        /// The joint.
        location: Location,
        /// The joint element.
        element: String,
        /// The type as written.
        joint_type: String,
    },
    /// A moving joint's axis has zero length.
    #[error("{location}: {element}: the axis \"{text}\" has zero length; expected a non-zero axis")]
    ZeroAxis {
        /// The `<axis>` element.
        location: Location,
        /// The element.
        element: String,
        /// The axis as written.
        text: String,
    },
    /// A number attribute outside the values it may take (a negative damping, a zero
    /// mesh scale).
    #[error("{location}: {element}: attribute `{attribute}` is {value}; expected {expected}")]
    OutOfRange {
        /// The attribute.
        location: Location,
        /// The element.
        element: String,
        /// The attribute.
        attribute: &'static str,
        /// The value as read (a vector as written).
        value: String,
        /// What it may be, with its unit.
        expected: String,
    },
    /// A link has a negative mass.
    #[error("{location}: {element}: the mass is {mass} kg; expected a mass ≥ 0")]
    NegativeMass {
        /// The `<mass>` element.
        location: Location,
        /// The element.
        element: String,
        /// \[kg\] the mass given.
        mass: f64,
    },
    /// Two links or two joints share a name.
    #[error(
        "{location}: {element}: a second {kind} called `{name}` (the first is at line {first_line}); expected unique {kind} names"
    )]
    DuplicateName {
        /// The second element with the name.
        location: Location,
        /// The element.
        element: String,
        /// `link` or `joint`.
        kind: &'static str,
        /// The repeated name.
        name: String,
        /// Line of the first element with the name, in the same file.
        first_line: u32,
    },
    /// A joint names a link that does not exist.
    #[error("{location}: {element}: {role} link `{link}` does not exist; expected the name of a <link>")]
    UnknownLink {
        /// The `<parent>` or `<child>` element.
        location: Location,
        /// The element.
        element: String,
        /// `parent` or `child`.
        role: &'static str,
        /// The missing link.
        link: String,
    },
    /// A link is the child of two joints.
    #[error(
        "{location}: {element}: link `{link}` is already the child of joint `{first_joint}`; expected one parent joint per link"
    )]
    SeveralParents {
        /// The second joint's `<child>` element.
        location: Location,
        /// The element.
        element: String,
        /// The link.
        link: String,
        /// The first joint naming it as child.
        first_joint: String,
    },
    /// No link, or several links, have no parent joint.
    #[error("{location}: {element}: {}; expected exactly one root link (a link that is no joint's child)", roots_text(.roots))]
    RootCount {
        /// The robot (no link) or the second root link.
        location: Location,
        /// The element.
        element: String,
        /// Links without a parent joint.
        roots: Vec<String>,
    },
    /// Joints form a closed loop.
    #[error("{location}: {element}: the joints form a closed loop through links {}; expected a tree", .links.join(" → "))]
    Cycle {
        /// A joint on the loop.
        location: Location,
        /// The element.
        element: String,
        /// Links on the loop, the first repeated at the end.
        links: Vec<String>,
    },
    /// A `*.robot.toml` file is not valid TOML.
    #[error("{location}: TOML: {message}")]
    Toml {
        /// Where the TOML parser stopped.
        location: Location,
        /// The parser's description of the problem and what it expected.
        message: String,
    },
    /// A table of a `*.robot.toml` has a key the format does not define.
    #[error("{location}: {}: unknown key `{key}`; expected {expected}", table_text(.table))]
    UnknownKey {
        /// The key.
        location: Location,
        /// The table, as a dotted path (`actuators.joint1.dc_motor`; empty for the top level).
        table: String,
        /// The unknown key.
        key: String,
        /// The keys the table may hold.
        expected: String,
    },
    /// A table of a `*.robot.toml` lacks a key it must have.
    #[error("{location}: {}: no `{key}`; expected `{key} = …` in it", table_text(.table))]
    MissingKey {
        /// The table (its header, or the start of the file for the top level).
        location: Location,
        /// The table, as a dotted path (empty for the top level).
        table: String,
        /// The missing key.
        key: String,
    },
    /// A value of a `*.robot.toml` has the wrong type, length or sign, or is out of range.
    #[error("{location}: `{key}`: {problem}; expected {expected}")]
    BadValue {
        /// The value.
        location: Location,
        /// The key, as a dotted path (`dh[1].mass`, `actuators.joint1.gear_ratio`).
        key: String,
        /// What is wrong with the value.
        problem: String,
        /// What the format expects there.
        expected: String,
    },
    /// `[actuators.NAME]` names no moving joint of the model.
    #[error("{location}: [actuators.{joint}]: joint `{joint}` {problem}; expected one of the moving joints ({})", .joints.join(", "))]
    UnknownJoint {
        /// The table's name in its header.
        location: Location,
        /// The name given.
        joint: String,
        /// `does not exist` or `is fixed`.
        problem: &'static str,
        /// The model's moving joints.
        joints: Vec<String>,
    },
    /// `[initial] pose` names no pose of `[poses]`.
    #[error("{location}: `initial.pose`: no pose called `{pose}`; expected one of the [poses] ({})", if .poses.is_empty() { "there are none".to_string() } else { .poses.join(", ") })]
    UnknownPose {
        /// The value.
        location: Location,
        /// The name given.
        pose: String,
        /// The names `[poses]` defines.
        poses: Vec<String>,
    },
    /// A `*.robot.toml` gives both a `source` and `[[dh]]` rows, or neither.
    #[error("{location}: {problem}; expected exactly one of `source = \"robot.urdf\"` or [[dh]] rows")]
    ModelSource {
        /// The `source` key, or the start of the file.
        location: Location,
        /// What the file gives.
        problem: &'static str,
    },
    /// A unit the format allows but Lagrange does not know, or a missing unit.
    #[error("{location}: {element}: unit \"{unit}\" is not known; expected one of {expected}")]
    UnknownUnit {
        /// The unit's element or attribute.
        location: Location,
        /// The element.
        element: String,
        /// The unit as written (empty when missing).
        unit: String,
        /// The units accepted there.
        expected: String,
    },
    /// A construct of the format that Lagrange does not read (a xacro feature, a
    /// Simscape joint primitive, …): named, never guessed.
    #[error("{location}: {element}: {construct} is not supported; expected {expected}")]
    Unsupported {
        /// The construct.
        location: Location,
        /// The element.
        element: String,
        /// What the construct is (`xacro:if with a Python expression`).
        construct: String,
        /// What the reader does read there.
        expected: String,
    },
    /// A name that should refer to something defined in the file does not.
    #[error("{location}: {element}: {kind} `{name}` is not defined; expected {expected}")]
    Unresolved {
        /// The reference.
        location: Location,
        /// The element.
        element: String,
        /// What kind of thing is referred to (`frame`, `xacro property`, `macro`).
        kind: &'static str,
        /// The name used.
        name: String,
        /// What would be accepted (the names defined, or how to define one).
        expected: String,
    },
    /// The file is in a robot format Lagrange does not read (MJCF, SDFormat, …), or in
    /// none it recognises.
    #[error("{}: the file is {found}, which Lagrange does not read; expected {expected}", path.display())]
    UnsupportedFormat {
        /// The file.
        path: PathBuf,
        /// What the file looks like (`an MJCF (MuJoCo) model, root <mujoco>`).
        found: String,
        /// The formats Lagrange reads.
        expected: &'static str,
    },
    /// A file is larger than the reader accepts.
    #[error("{}: the file is {size} bytes, over the limit of {limit} bytes; expected a smaller file (the limit is an import option)", path.display())]
    TooLarge {
        /// The file.
        path: PathBuf,
        /// \[bytes\] its size.
        size: u64,
        /// \[bytes\] the limit.
        limit: u64,
    },
    /// The model builder refused the tree (a check the reader does not make itself).
    #[error("{location}: {element}: {source}")]
    Build {
        /// The element the builder's complaint names.
        location: Location,
        /// The element.
        element: String,
        /// The builder's error.
        source: Box<lagrange::BuildError>,
    },
    /// An element's text should hold a fixed number of numbers and holds another.
    #[error("{location}: {element}: the text is \"{text}\" ({found} numbers); expected {expected} numbers")]
    WrongTextCount {
        /// The element.
        location: Location,
        /// The element, as messages name it.
        element: String,
        /// The text.
        text: String,
        /// How many numbers it holds.
        found: usize,
        /// How many it should hold.
        expected: usize,
    },
    /// A xacro directive or expression that cannot be expanded: a syntax error, a
    /// division by zero, a value of the wrong type, a circular definition, an include
    /// cycle, or a limit against hostile input reached.
    #[error("{location}: {element}: {problem}; expected {expected}")]
    Xacro {
        /// The directive, or the character of the expression.
        location: Location,
        /// The element.
        element: String,
        /// What is wrong.
        problem: String,
        /// What would be expanded.
        expected: String,
    },
}

impl ImportError {
    /// Where in the file the problem is (`None` for an unreadable file).
    pub fn location(&self) -> Option<&Location> {
        match self {
            ImportError::Io { .. } | ImportError::UnsupportedFormat { .. } | ImportError::TooLarge { .. } => None,
            ImportError::Xml { location, .. }
            | ImportError::WrongRoot { location, .. }
            | ImportError::MissingAttribute { location, .. }
            | ImportError::MissingElement { location, .. }
            | ImportError::BadNumber { location, .. }
            | ImportError::WrongCount { location, .. }
            | ImportError::UnsupportedJoint { location, .. }
            | ImportError::UnknownJointType { location, .. }
            | ImportError::ZeroAxis { location, .. }
            | ImportError::OutOfRange { location, .. }
            | ImportError::NegativeMass { location, .. }
            | ImportError::DuplicateName { location, .. }
            | ImportError::UnknownLink { location, .. }
            | ImportError::SeveralParents { location, .. }
            | ImportError::RootCount { location, .. }
            | ImportError::Cycle { location, .. }
            | ImportError::Build { location, .. }
            | ImportError::Toml { location, .. }
            | ImportError::UnknownKey { location, .. }
            | ImportError::MissingKey { location, .. }
            | ImportError::BadValue { location, .. }
            | ImportError::UnknownJoint { location, .. }
            | ImportError::UnknownPose { location, .. }
            | ImportError::ModelSource { location, .. }
            | ImportError::UnknownUnit { location, .. }
            | ImportError::Unsupported { location, .. }
            | ImportError::Unresolved { location, .. }
            | ImportError::WrongTextCount { location, .. }
            | ImportError::Xacro { location, .. } => Some(location),
        }
    }
}

fn quantity(attribute: &Option<String>) -> String {
    match attribute {
        Some(name) => format!("attribute `{name}`"),
        None => "the text".to_string(),
    }
}

/// A robot.toml table as messages name it.
fn table_text(table: &str) -> String {
    if table.is_empty() { "the top-level table".to_string() } else { format!("`{table}`") }
}

fn roots_text(roots: &[String]) -> String {
    match roots {
        [] => "the robot has no link".to_string(),
        _ => format!("{} root links ({})", roots.len(), roots.join(", ")),
    }
}
