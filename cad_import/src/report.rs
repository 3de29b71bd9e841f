//! The import report: everything suspicious that did not stop the import.

use std::fmt;

use crate::Location;
use crate::check::Severity;

/// What a warning is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum WarningKind {
    /// A link has no `<inertial>`; it was imported massless.
    NoInertial,
    /// An inertia tensor is physically impossible (not positive definite, triangle
    /// inequality broken), or a massless link has a non-zero tensor.
    InertiaDefect,
    /// A moving joint moves a body (its child link plus the links welded to it)
    /// whose mass is zero.
    MasslessMovingLink,
    /// `lower = upper`: the limits are kept but not enforced.
    ZeroWidthLimits,
    /// `lower > upper`: the limits are kept but not enforced.
    InvertedLimits,
    /// A revolute or prismatic joint has no `<limit>`; it is imported unlimited.
    MissingLimits,
    /// A continuous joint gives `lower`/`upper`; they are ignored.
    IgnoredLimits,
    /// A `<mimic>` joint is coupled to its leader ([`lagrange::CouplingSpec`]; a note).
    Mimic,
    /// A `<mimic>` that cannot be coupled (its follower or leader is not a moving
    /// joint with one degree of freedom): imported as an independent joint.
    MimicIgnored,
    /// A mesh file was not found, or its URI could not be resolved.
    MissingMesh,
    /// A `package://` name was not found; the mesh was found by trying the path
    /// after the package name against the URDF's folder and its ancestors.
    GuessedPackage,
    /// A material name is used but never defined, or defined twice differently.
    Material,
    /// A `<geometry>` holds no shape Lagrange knows (or several); the shape is skipped.
    Geometry,
    /// A transmission names an unknown joint, gives no (or a zero) mechanical
    /// reduction, or drives a joint another transmission drives already.
    Transmission,
    /// A DC motor's torque constant differs from its back-EMF constant (in SI units
    /// they are equal for a real motor): the motor creates or destroys energy.
    MotorConstants,
    /// A `*.robot.toml` value replaces a different one its URDF `source` gives
    /// (a transmission's reduction).
    Overridden,
    /// An element the reader does not know (and that is not in its ignore list), or
    /// one it knows but does not read (an SRDF's `<enable_collisions>`; the message
    /// says why).
    UnknownElement,
    /// An attribute the reader does not know.
    UnknownAttribute,
    /// An element given twice where only one is read.
    RepeatedElement,
    /// Joints close a kinematic loop: a spanning tree is kept and this joint is cut,
    /// then closed by a loop-closure constraint ([`lagrange::LoopSpec`]) where its
    /// primitives allow one (the message says which, or why not).
    ClosedLoop,
    /// A unit was missing and assumed, or values were converted in a way worth
    /// knowing (model units used where data units are missing).
    Units,
    /// A joint was inferred from constraints (Simscape 2G mates), or could not be.
    InferredJoint,
    /// A constraint or joint primitive that is not modelled (kept out of the model).
    UnsupportedConstraint,
    /// The exporter itself reported a problem (its error log is in the file).
    ExporterMessage,
    /// A mesh path leaves the model's folder and the allowed package folders; the
    /// mesh is not read.
    MeshOutsideRoot,
    /// The `<robot>` has no `name` (urdfdom refuses such a file); the file's name
    /// without its extensions is used.
    UnnamedRobot,
    /// A moving joint's `<limit>` has no `effort` or `velocity` (urdfdom refuses
    /// that), or one ≤ 0, which URDF tools read as "no limit": it is imported as no
    /// limit (an effort limit of 0 would cancel every command).
    NoLimitValue,
    /// A joint axis that is not a unit vector was normalised (a note).
    AxisNormalised,
    /// The `<robot>`'s `version` is not one urdfdom reads (1.0 to 1.2); the file is
    /// read as those are.
    UrdfVersion,
    /// An element that says nothing (a `<texture>` without `filename`) was ignored
    /// (a note).
    EmptyElement,
    /// An SRDF was read with the description (a note naming it and what it gave).
    SrdfRead,
    /// An SRDF entry names a link or joint the model does not have, or a fixed joint
    /// where a moving one is needed; the entry is dropped.
    UnknownName,
}

impl WarningKind {
    /// How much warnings of this kind matter: [`Severity::Note`] where the import
    /// did what the file evidently means (nothing to fix), [`Severity::Warning`]
    /// otherwise (an import warning is never an [`Severity::Error`]).
    pub fn severity(self) -> Severity {
        match self {
            WarningKind::AxisNormalised | WarningKind::EmptyElement | WarningKind::SrdfRead | WarningKind::Mimic => {
                Severity::Note
            }
            _ => Severity::Warning,
        }
    }
}

/// One suspicious thing in an imported file.
#[derive(Clone, Debug, PartialEq)]
pub struct Warning {
    /// Where it is, when the file says.
    pub location: Option<Location>,
    /// The element concerned (`<link name="arm">`, `<limit> in <joint name="elbow">`).
    pub element: String,
    /// What is suspicious and what the import did about it.
    pub message: String,
    /// The category, for programs that filter warnings.
    pub kind: WarningKind,
}

impl fmt::Display for Warning {
    /// `file:line:column: <element>: message` (without the location if unknown).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(location) = &self.location {
            write!(f, "{location}: ")?;
        }
        write!(f, "{}: {}", self.element, self.message)
    }
}

/// All warnings of one import, in the order they were found.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ImportReport {
    /// The warnings.
    pub warnings: Vec<Warning>,
}

impl ImportReport {
    /// The warnings of one kind.
    pub fn of_kind(&self, kind: WarningKind) -> impl Iterator<Item = &Warning> {
        self.warnings.iter().filter(move |w| w.kind == kind)
    }
}
