//! Raw transmissions → [`Transmission`]s, one per driven joint, and the gear ratios
//! they give the joints' actuators.

use lagrange::Model;

use super::raw::{RawRobot, RawTransmission};
use crate::{ImportReport, Transmission, WarningKind};

/// The transmissions of the moving joints. A reduction inside the `<joint>` wins
/// over one directly inside the `<transmission>`, which wins over the first
/// `<actuator>`'s; without any, 1 is assumed with a warning. A reduction of 0
/// (which cannot drive a joint) and a second transmission of one joint are kept
/// with a warning. A transmission of several actuators or reductions, or of several
/// joints, is warned about with the rule applied.
pub(crate) fn transmissions(raw: &RawRobot, model: &Model, report: &mut ImportReport) -> Vec<Transmission> {
    let mut out: Vec<Transmission> = Vec::new();
    for transmission in &raw.transmissions {
        if transmission.joints.is_empty() {
            let warning = transmission.site.warning(WarningKind::Transmission, "no <joint>; ignored");
            report.warnings.push(warning);
        }
        warn_several(transmission, report);
        for joint in &transmission.joints {
            if model.joint_index(&joint.name).is_none() {
                let what = if raw.joints.iter().any(|j| j.name == joint.name) { "is fixed" } else { "does not exist" };
                let message = format!("joint `{}` {what}; the transmission is ignored", joint.name);
                report.warnings.push(joint.site.warning(WarningKind::Transmission, message));
                continue;
            }
            let mechanical_reduction = joint.reduction.or(transmission.reduction()).unwrap_or_else(|| {
                let message = "no <mechanicalReduction>; a reduction of 1 is assumed";
                report.warnings.push(transmission.site.warning(WarningKind::Transmission, message));
                1.0
            });
            if mechanical_reduction == 0.0 {
                let message = format!(
                    "joint `{}`: a mechanical reduction of 0 cannot drive the joint; its gear ratio stays 1",
                    joint.name
                );
                report.warnings.push(transmission.site.warning(WarningKind::Transmission, message));
            } else if let Some(first) =
                out.iter().rev().find(|t| t.joint == joint.name && t.mechanical_reduction != 0.0)
            {
                let message = format!(
                    "joint `{}` is already driven by transmission `{}` (reduction {}); this reduction {} replaces it",
                    joint.name, first.name, first.mechanical_reduction, mechanical_reduction
                );
                report.warnings.push(joint.site.warning(WarningKind::Transmission, message));
            }
            out.push(Transmission { name: transmission.name.clone(), joint: joint.name.clone(), mechanical_reduction });
        }
    }
    out
}

/// Warns about a transmission that couples several actuators or joints, which
/// Lagrange does not model (one actuator per joint), saying what is used instead.
fn warn_several(transmission: &RawTransmission, report: &mut ImportReport) {
    let quoted = |names: Vec<&str>| names.iter().map(|n| format!("`{n}`")).collect::<Vec<_>>().join(", ");
    let mut values: Vec<f64> = transmission.reductions.iter().map(|&(v, _)| v).collect();
    values.dedup();
    let actuators = &transmission.actuators;
    if actuators.len() > 1 || values.len() > 1 {
        let mut what = Vec::new();
        if actuators.len() > 1 {
            what.push(format!(
                "{} <actuator>s ({})",
                actuators.len(),
                quoted(actuators.iter().map(String::as_str).collect())
            ));
        }
        if values.len() > 1 {
            let listed: Vec<String> = transmission.reductions.iter().map(|(v, place)| format!("{v} {place}")).collect();
            what.push(format!("reductions {}", listed.join(", ")));
        }
        let rule = match transmission.reductions.first() {
            Some((value, place)) => format!("the reduction {value} ({place}) is used for the joints without their own"),
            None => "no reduction is given".to_string(),
        };
        let message = format!("{}; one actuator per joint is modelled: {rule}", what.join(" and "));
        report.warnings.push(transmission.site.warning(WarningKind::Transmission, message));
    }
    if transmission.joints.len() > 1 {
        let message = format!(
            "drives {} joints ({}); each is imported as driven on its own, by its own <mechanicalReduction> \
             or else the transmission's; the coupling between them is not modelled",
            transmission.joints.len(),
            quoted(transmission.joints.iter().map(|j| j.name.as_str()).collect())
        );
        report.warnings.push(transmission.site.warning(WarningKind::Transmission, message));
    }
}

/// `model` with each driven joint's gear ratio set to its transmission's reduction
/// (the last one's, if several; none of 0). URDF gives no rotor inertia, so the
/// armature stays 0 and the dynamics do not change.
pub(crate) fn geared(model: &Model, transmissions: &[Transmission]) -> Model {
    let mut actuators: Vec<_> = model.joints().iter().map(|j| j.actuator).collect();
    for t in transmissions.iter().filter(|t| t.mechanical_reduction != 0.0) {
        if let Some(k) = model.joint_index(&t.joint) {
            actuators[k].gear_ratio = t.mechanical_reduction;
        }
    }
    model.with_actuators(&actuators)
}
