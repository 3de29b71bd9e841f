//! What a check finds: severity, kind, place, message and the suggested fix.

use serde::{Serialize, Serializer};

use super::RepairKind;
use crate::{Location, Warning};

/// How bad a finding is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Severity {
    /// Worth knowing; the model is fine as it is.
    Note,
    /// Suspicious or unphysical, but the model can be simulated.
    Warning,
    /// The model cannot be simulated sensibly (a singular or indefinite mass matrix).
    Error,
}

/// What a finding is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FindingKind {
    /// An inertia tensor that is not symmetric.
    AsymmetricInertia,
    /// An inertia tensor with a zero or negative principal moment (and not a mirrored one).
    NotPositiveDefinite,
    /// A negative-definite tensor whose negation is physical: a mirrored part whose
    /// CAD export flipped the sign.
    MirroredInertia,
    /// Principal moments breaking the triangle inequality (the largest exceeds the sum
    /// of the others): no mass distribution has them.
    TriangleInequality,
    /// A link with zero mass but a non-zero inertia tensor.
    MasslessWithInertia,
    /// A moving joint whose moved bodies have no mass or no inertia about its axis:
    /// the mass matrix is singular.
    NothingMoved,
    /// A moving body without mass whose children carry the joint's inertia.
    MasslessMovingBody,
    /// A moving body whose mass is tiny next to the robot's heaviest body.
    TinyMass,
    /// A link welded to the world without mass (harmless for a fixed base).
    MasslessFixedLink,
    /// An inertia orders of magnitude off the inertia of the link's mesh at the link's mass.
    ImplausibleInertia,
    /// A centre of mass outside the bounding box of the link's meshes.
    ComOutsideMesh,
    /// A mesh about 1000 times too big: a millimetre file read as metres.
    MillimetreMesh,
    /// Position limits with `lower > upper`.
    InvertedLimits,
    /// A mesh file that is missing or whose URI could not be resolved.
    MissingMesh,
    /// A mesh file that exists but cannot be read (format, contents).
    UnreadableMesh,
    /// A mesh that is not closed: the mesh-based checks of its link were skipped.
    OpenMesh,
    /// A loop closure or coupling that no configuration near the export pose meets
    /// ([`lagrange::project_configuration`] fails): the loop cannot be assembled.
    LoopCannotClose,
    /// A loop closure or coupling open at the export pose by more than 1e-9 (m or rad):
    /// the initial state is projected onto it.
    LoopOpenAtExport,
}

/// A suggested fix: what to do, and the repair that does it automatically, if any.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Fix {
    /// What to do, in words.
    pub text: String,
    /// The repair that applies it ([`super::repair`], `lagrange check --repair NAME`).
    pub repair: Option<RepairKind>,
    /// The command-line option that applies it (`--repair mirrored-inertia`), when a
    /// repair does.
    pub option: Option<String>,
}

impl Fix {
    /// A fix that a repair applies.
    pub(crate) fn by(repair: RepairKind, text: impl Into<String>) -> Fix {
        Fix { text: text.into(), repair: Some(repair), option: Some(repair.option()) }
    }

    /// A fix to apply by hand.
    pub(crate) fn manual(text: impl Into<String>) -> Fix {
        Fix { text: text.into(), repair: None, option: None }
    }
}

/// One problem of a robot, found by [`super::check`].
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Finding {
    /// How bad it is.
    pub severity: Severity,
    /// What it is about.
    pub kind: FindingKind,
    /// The link concerned, if one is.
    pub link: Option<String>,
    /// The joint concerned, if one is.
    pub joint: Option<String>,
    /// Where in the source file, when the import said (`file:line:column`).
    pub location: Option<Location>,
    /// What is wrong, with numbers and units.
    pub message: String,
    /// The suggested fix.
    pub fix: Option<Fix>,
    /// The import warning that reported the same problem, when there is one (its
    /// location is this finding's).
    #[serde(serialize_with = "warning_text")]
    pub import_warning: Option<Warning>,
}

impl Finding {
    /// A finding without location, fix or import warning.
    pub(crate) fn new(severity: Severity, kind: FindingKind, message: impl Into<String>) -> Finding {
        Finding {
            severity,
            kind,
            link: None,
            joint: None,
            location: None,
            message: message.into(),
            fix: None,
            import_warning: None,
        }
    }

    /// This finding about link `link`.
    pub(crate) fn link(mut self, link: &str) -> Finding {
        self.link = Some(link.to_string());
        self
    }

    /// This finding about joint `joint`.
    pub(crate) fn joint(mut self, joint: &str) -> Finding {
        self.joint = Some(joint.to_string());
        self
    }

    /// This finding with the suggested fix `fix`.
    pub(crate) fn fix(mut self, fix: Fix) -> Finding {
        self.fix = Some(fix);
        self
    }

    /// This finding wrapping the import's warning (and taking its location), if any.
    pub(crate) fn warning(mut self, warning: Option<&Warning>) -> Finding {
        if let Some(warning) = warning {
            self.location = warning.location.clone();
            self.import_warning = Some(warning.clone());
        }
        self
    }
}

impl std::fmt::Display for Finding {
    /// `severity: file:line:column: link `a`: message; fix: … (--repair …)`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let severity = match self.severity {
            Severity::Note => "note",
            Severity::Warning => "warning",
            Severity::Error => "error",
        };
        write!(f, "{severity}: ")?;
        write_place(f, self.location.as_ref(), self.link.as_deref(), self.joint.as_deref())?;
        write!(f, "{}", self.message)?;
        if let Some(fix) = &self.fix {
            write!(f, "; fix: {}", fix.text)?;
            if let Some(option) = &fix.option {
                write!(f, " ({option})")?;
            }
        }
        Ok(())
    }
}

/// `file:line:column: ` (when known) then `joint `j`: ` or `link `l`: `, the start of
/// a finding's or a repair's line.
pub(crate) fn write_place(
    f: &mut std::fmt::Formatter<'_>,
    location: Option<&Location>,
    link: Option<&str>,
    joint: Option<&str>,
) -> std::fmt::Result {
    if let Some(location) = location {
        write!(f, "{location}: ")?;
    }
    match (link, joint) {
        (_, Some(joint)) => write!(f, "joint `{joint}`: "),
        (Some(link), None) => write!(f, "link `{link}`: "),
        (None, None) => Ok(()),
    }
}

/// Everything [`super::check`] found, errors first.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct CheckReport {
    /// The findings, by decreasing severity, then in the order of the model's links
    /// and joints.
    pub findings: Vec<Finding>,
}

impl CheckReport {
    /// Whether the model can be simulated sensibly: no finding is an [`Severity::Error`].
    pub fn can_simulate(&self) -> bool {
        self.findings.iter().all(|f| f.severity != Severity::Error)
    }

    /// The findings of one kind.
    pub fn of_kind(&self, kind: FindingKind) -> impl Iterator<Item = &Finding> {
        self.findings.iter().filter(move |f| f.kind == kind)
    }

    /// The findings about link `link`.
    pub fn about_link<'a>(&'a self, link: &'a str) -> impl Iterator<Item = &'a Finding> {
        self.findings.iter().filter(move |f| f.link.as_deref() == Some(link))
    }
}

fn warning_text<S: Serializer>(warning: &Option<Warning>, s: S) -> Result<S::Ok, S::Error> {
    match warning {
        Some(warning) => s.serialize_str(&warning.to_string()),
        None => s.serialize_none(),
    }
}
