//! Physical checks of an imported robot, and the repairs of what they find.
//!
//! [`check`] looks for what makes a model impossible to simulate sensibly
//! ([`Severity::Error`]: an indefinite tensor, a joint that moves nothing) and what is
//! unphysical or suspicious ([`Severity::Warning`]: a broken triangle inequality, a
//! tensor orders of magnitude off its mesh's, a centre of mass outside the mesh, a
//! millimetre mesh, inverted limits, missing meshes), and whether the loop closures and
//! couplings can be met near the export pose (an error when they cannot). Each [`Finding`] names the link
//! or joint, the place in the source file when the import's warnings give it (the
//! warning is kept in the finding), the numbers with their units and the suggested
//! [`Fix`], with the [`RepairKind`] that applies it. [`repair`] applies the repairs
//! asked for and reports each one.
//!
//! Non-finite numbers cannot reach a [`lagrange::Model`] (its builder refuses them); a
//! mesh with one is an unreadable mesh.
//!
//! ```
//! use std::path::Path;
//! use lagrange_cad::check::{self, CheckOptions, FindingKind, RepairKind, RepairOptions};
//! use lagrange_cad::urdf::{parse_str, UrdfOptions};
//!
//! let text = r#"<robot name="r"><link name="base"/>
//!   <link name="leg"><inertial><mass value="2"/>
//!     <inertia ixx="-0.1" ixy="0" ixz="0" iyy="-0.1" iyz="0" izz="-0.15"/></inertial></link>
//!   <joint name="hip" type="continuous"><parent link="base"/><child link="leg"/></joint>
//! </robot>"#;
//! let robot = parse_str(text, Path::new("r.urdf"), &UrdfOptions::default()).unwrap();
//! let report = check::check(&robot, &CheckOptions::default());
//! assert!(!report.can_simulate());
//! assert_eq!(report.findings[0].kind, FindingKind::MirroredInertia);
//! let options = RepairOptions { repairs: vec![RepairKind::MirroredInertia], ..RepairOptions::default() };
//! let (repaired, repairs) = check::repair(&robot, &options).unwrap();
//! assert_eq!(repairs.len(), 1);
//! assert!(check::check(&repaired, &CheckOptions::default()).can_simulate());
//! ```

mod closure;
mod context;
mod finding;
mod geometry;
mod inertia;
mod limits;
mod mass;
mod options;
mod rebuild;
mod repair;
mod repair_kind;
mod tensor;
mod twin;

pub use finding::{CheckReport, Finding, FindingKind, Fix, Severity};
pub use options::CheckOptions;
pub(crate) use rebuild::{floating as floating_model, with_loops};
pub use repair::{Repair, RepairOptions, repair};
pub use repair_kind::RepairKind;

use crate::Robot;

/// Checks `robot`: every finding, errors first.
pub fn check(robot: &Robot, options: &CheckOptions) -> CheckReport {
    report(&context::Context::new(robot, options))
}

/// The findings of the checks on a robot read into `cx`.
fn report(cx: &context::Context) -> CheckReport {
    let mut findings = Vec::new();
    inertia::findings(cx, &mut findings);
    mass::findings(cx, &mut findings);
    geometry::findings(cx, &mut findings);
    limits::findings(cx, &mut findings);
    closure::findings(cx, &mut findings);
    findings.sort_by_key(|f| std::cmp::Reverse(f.severity));
    CheckReport { findings }
}
