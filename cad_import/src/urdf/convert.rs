//! The validated model: raw links and joints → [`lagrange::Model`], with the
//! physical warnings (inertia defects, massless moving bodies, odd limits, mimic).

use lagrange::inertia::physical_defects;
use lagrange::{BuildError, JointKind, JointSpec, JointType, Model, ModelBuilder, PositionLimits, SpatialInertia};
use nalgebra::Vector3;

use super::raw::{RawInertial, RawJoint, RawLimit, RawLink, RawRobot};
use super::xml::Site;
use crate::{ImportError, ImportReport, WarningKind};

/// Builds the model of a robot whose tree [`super::validate::check_tree`] accepted.
/// Joints are added in document order, so siblings keep that order.
pub(crate) fn model(raw: &RawRobot, gravity: Vector3<f64>, report: &mut ImportReport) -> Result<Model, ImportError> {
    let mut builder = ModelBuilder::new(&raw.name);
    builder.gravity(gravity);
    for link in &raw.links {
        builder.add_link(&link.name, link_inertia(link, report));
    }
    for joint in &raw.joints {
        builder.add_joint(joint_spec(joint, report));
    }
    let model = builder.build().map_err(|source| build_error(source, raw))?;
    warn_massless_bodies(&model, raw, report);
    Ok(model)
}

/// The link's spatial inertia in the link frame. URDF gives the tensor about the
/// centre of mass in the inertial frame's axes, so it is turned into link axes:
/// `I_link = R I Rᵀ` with `R` the inertial origin's rotation.
fn link_inertia(link: &RawLink, report: &mut ImportReport) -> SpatialInertia {
    let Some(inertial) = &link.inertial else {
        let warning = link.site.warning(WarningKind::NoInertial, "no <inertial>; imported massless");
        report.warnings.push(warning);
        return SpatialInertia::zero();
    };
    warn_inertia_defects(inertial, report);
    let r = inertial.origin.rotation;
    let inertia_link = r * inertial.inertia * r.transpose();
    SpatialInertia::from_mass_com_inertia(inertial.mass, inertial.origin.translation, inertia_link)
}

/// Physically impossible tensors. A zero tensor with zero mass is a massless link
/// (no defect); a non-zero tensor with zero mass is one.
fn warn_inertia_defects(inertial: &RawInertial, report: &mut ImportReport) {
    let zero_tensor = inertial.inertia.iter().all(|&v| v == 0.0);
    let site = &inertial.site;
    if inertial.mass == 0.0 {
        if !zero_tensor {
            let message = "the mass is 0 kg but the inertia tensor is not zero; both kept as given";
            report.warnings.push(site.warning(WarningKind::InertiaDefect, message));
        }
        return;
    }
    for defect in physical_defects(&inertial.inertia) {
        let message = format!("impossible inertia: {defect}");
        report.warnings.push(site.warning(WarningKind::InertiaDefect, message));
    }
}

fn joint_spec(joint: &RawJoint, report: &mut ImportReport) -> JointSpec {
    let mut spec = JointSpec::new(&joint.name, joint.joint_type, &joint.parent, &joint.child, joint.origin, joint.axis);
    spec.dynamics = joint.dynamics;
    if let JointType::Moving(kind) = joint.joint_type {
        match &joint.limit {
            Some(limit) => {
                spec.limits = position_limits(kind, limit, report);
                spec.effort_limit = limit.effort;
                spec.velocity_limit = limit.velocity;
            }
            None if kind != JointKind::Continuous => {
                let message = format!("a {} joint without <limit>; imported without position limits", kind.name());
                report.warnings.push(joint.site.warning(WarningKind::MissingLimits, message));
            }
            None => {}
        }
    }
    if let Some(mimic) = &joint.mimic {
        let message = format!(
            "joint `{}` mimics `{}` (multiplier {}, offset {}); imported as an independent joint",
            joint.name, mimic.joint, mimic.multiplier, mimic.offset
        );
        report.warnings.push(mimic.site.warning(WarningKind::Mimic, message));
    }
    spec
}

/// Position limits of a revolute or prismatic joint (URDF's defaults: 0), kept but
/// not enforced when `lower ≥ upper`. A continuous joint has none.
fn position_limits(kind: JointKind, limit: &RawLimit, report: &mut ImportReport) -> Option<PositionLimits> {
    if kind == JointKind::Continuous {
        if limit.lower.is_some() || limit.upper.is_some() {
            let message = "a continuous joint has no position limits; `lower` and `upper` are ignored";
            report.warnings.push(limit.site.warning(WarningKind::IgnoredLimits, message));
        }
        return None;
    }
    let unit = if kind.is_rotational() { "rad" } else { "m" };
    let lower = limit.lower.unwrap_or(0.0);
    let upper = limit.upper.unwrap_or(0.0);
    if lower == upper {
        let message =
            format!("lower = upper = {lower} {unit} would lock the joint; the limits are kept but not enforced");
        report.warnings.push(limit.site.warning(WarningKind::ZeroWidthLimits, message));
    } else if lower > upper {
        let message = format!("lower {lower} {unit} > upper {upper} {unit}; the limits are kept but not enforced");
        report.warnings.push(limit.site.warning(WarningKind::InvertedLimits, message));
    }
    Some(PositionLimits { lower, upper, enforced: lower < upper })
}

/// Bodies (a moved link plus the links welded to it) without mass.
fn warn_massless_bodies(model: &Model, raw: &RawRobot, report: &mut ImportReport) {
    for body in 1..model.n_bodies() {
        if model.inertia(body).mass != 0.0 {
            continue;
        }
        let link = model.body_name(body);
        let joint = &model.joint(body).name;
        let site = raw.links.iter().find(|l| l.name == link).map_or(&raw.site, |l| &l.site);
        let message = format!(
            "massless moving link: joint `{joint}` moves link `{link}`, which (with the links welded to it) has zero mass"
        );
        report.warnings.push(site.warning(WarningKind::MasslessMovingLink, message));
    }
}

/// The builder's error, located at the element its names point to (the robot if
/// none does).
fn build_error(source: BuildError, raw: &RawRobot) -> ImportError {
    let link = |name: &str| raw.links.iter().find(|l| l.name == name).map(|l| &l.site);
    let joint = |name: &str| raw.joints.iter().find(|j| j.name == name).map(|j| &j.site);
    let site: Option<&Site> = match &source {
        BuildError::DuplicateLink { name } => raw.links.iter().filter(|l| &l.name == name).nth(1).map(|l| &l.site),
        BuildError::DuplicateJoint { name } => raw.joints.iter().filter(|j| &j.name == name).nth(1).map(|j| &j.site),
        BuildError::UnknownLink { joint: name, .. } | BuildError::ZeroAxis { joint: name, .. } => joint(name),
        BuildError::SeveralParents { second, .. } => joint(second),
        BuildError::RootCount { roots } => roots.get(1).and_then(|name| link(name)),
        BuildError::Cycle { links } => links.first().and_then(|name| link(name)),
        BuildError::NegativeMass { link: name, .. } => link(name),
        BuildError::BadJointValue { joint: name, .. } | BuildError::InvertedLimits { joint: name, .. } => joint(name),
        // `what` names the link or joint in back-quotes.
        BuildError::NonFinite { what, .. } => raw
            .links
            .iter()
            .map(|l| (&l.name, &l.site))
            .chain(raw.joints.iter().map(|j| (&j.name, &j.site)))
            .find(|(name, _)| what.contains(&format!("`{name}`")))
            .map(|(_, site)| site),
    };
    let site = site.unwrap_or(&raw.site);
    ImportError::Build { location: site.location.clone(), element: site.element.clone(), source: Box::new(source) }
}
