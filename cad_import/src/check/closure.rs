//! Whether the loop closures and couplings can be met: the export pose (q at the
//! model's neutral configuration, a Simscape file's export pose) projected onto the
//! constraint manifold ([`lagrange::project_configuration`]).

use lagrange::{Data, constraint_residual, project_configuration};

use super::context::Context;
use super::finding::{Finding, FindingKind, Fix, Severity};

/// [m or rad] a residual above this at the export pose is reported (it is projected).
pub(crate) const OPEN_TOLERANCE: f64 = 1e-9;

/// A [`FindingKind::LoopCannotClose`] error when the projection fails, else a
/// [`FindingKind::LoopOpenAtExport`] note when the export pose was open by more than
/// [`OPEN_TOLERANCE`].
pub(super) fn findings(cx: &Context, findings: &mut Vec<Finding>) {
    let model = &cx.robot.model;
    if !model.has_constraints() {
        return;
    }
    let mut data = Data::new(model);
    let mut q = lagrange::configuration::neutral(model);
    let open = constraint_residual(model, &mut data, &q).amax();
    match project_configuration(model, &mut data, &mut q) {
        Err(error) => {
            let mut finding = Finding::new(
                Severity::Error,
                FindingKind::LoopCannotClose,
                format!("at the export pose (open by {open:.3e} m or rad): {error}"),
            );
            finding.fix = Some(Fix::manual(
                "check the closure's frames and kind (a robot.toml [[loop]]), or leave the loop open by cutting it out of the source",
            ));
            findings.push(finding);
        }
        Ok(_) if open > OPEN_TOLERANCE => {
            let message = format!(
                "the loop closures and couplings are open by {open:.3e} m or rad at the export pose; the initial state is projected onto them"
            );
            findings.push(Finding::new(Severity::Note, FindingKind::LoopOpenAtExport, message));
        }
        Ok(_) => {}
    }
}
