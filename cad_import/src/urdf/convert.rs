//! The validated model: raw links and joints → [`lagrange::Model`], with the
//! physical warnings (inertia defects, massless moving bodies, odd limits), and the
//! `<mimic>` couplings.

use lagrange::{BuildError, JointKind, JointSpec, JointType, Model, ModelBuilder, PositionLimits, SpatialInertia};
use nalgebra::Vector3;

use super::raw::{RawInertial, RawJoint, RawLimit, RawLink, RawRobot};
use super::xml::Site;
use crate::{ImportError, ImportReport, WarningKind, reader_tail};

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
    for coupling in couplings(raw, report) {
        builder.add_coupling(coupling);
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

/// Physically impossible tensors ([`reader_tail::inertia_defects`]).
fn warn_inertia_defects(inertial: &RawInertial, report: &mut ImportReport) {
    for message in reader_tail::inertia_defects(inertial.mass, &inertial.inertia) {
        report.warnings.push(inertial.site.warning(WarningKind::InertiaDefect, message));
    }
}

fn joint_spec(joint: &RawJoint, report: &mut ImportReport) -> JointSpec {
    let mut spec = JointSpec::new(&joint.name, joint.joint_type, &joint.parent, &joint.child, joint.origin, joint.axis);
    spec.dynamics = joint.dynamics;
    if let JointType::Moving(kind) = joint.joint_type
        && !kind.is_scalar()
    {
        // A floating joint moves freely: urdfdom reads its <limit> and <dynamics>,
        // Pinocchio ignores them, and so does the model.
        if joint.limit.is_some() || joint.dynamics != lagrange::JointDynamics::default() {
            let message = "a floating joint has no limits or friction; its <limit> and <dynamics> are ignored";
            report.warnings.push(joint.site.warning(WarningKind::IgnoredLimits, message));
        }
        spec.dynamics = lagrange::JointDynamics::default();
        return spec;
    }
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
    spec
}

/// The `<mimic>`s as couplings `q_follower = multiplier · q_leader + offset` (URDF's
/// defaults: multiplier 1, offset 0), each noted ([`WarningKind::Mimic`]); one whose
/// follower or leader is not a moving joint with one degree of freedom, or that
/// follows itself, is imported independent with a [`WarningKind::MimicIgnored`]
/// warning.
fn couplings(raw: &RawRobot, report: &mut ImportReport) -> Vec<lagrange::CouplingSpec> {
    let scalar = |name: &str| {
        raw.joints
            .iter()
            .find(|j| j.name == name)
            .is_some_and(|j| matches!(j.joint_type, JointType::Moving(k) if k.is_scalar()))
    };
    let mut out = Vec::new();
    for joint in &raw.joints {
        let Some(mimic) = &joint.mimic else { continue };
        let problem = if !scalar(&joint.name) {
            Some("it is not a moving joint with one degree of freedom".to_string())
        } else if !raw.joints.iter().any(|j| j.name == mimic.joint) {
            Some(format!("no joint is called `{}`", mimic.joint))
        } else if !scalar(&mimic.joint) {
            Some(format!("`{}` is not a moving joint with one degree of freedom", mimic.joint))
        } else if mimic.joint == joint.name {
            Some("a joint cannot follow itself".to_string())
        } else {
            None
        };
        if let Some(problem) = problem {
            let message = format!(
                "joint `{}` mimics `{}`, but {problem}; imported as an independent joint",
                joint.name, mimic.joint
            );
            report.warnings.push(mimic.site.warning(WarningKind::MimicIgnored, message));
            continue;
        }
        let message = format!(
            "joint `{}` follows `{}`: q = {} · q_{} + {} (a coupling; `--mimic independent` frees it)",
            joint.name, mimic.joint, mimic.multiplier, mimic.joint, mimic.offset
        );
        report.warnings.push(mimic.site.warning(WarningKind::Mimic, message));
        out.push(lagrange::CouplingSpec {
            follower: joint.name.clone(),
            leader: mimic.joint.clone(),
            multiplier: mimic.multiplier,
            offset: mimic.offset,
        });
    }
    out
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
    let (limits, warning) =
        reader_tail::position_limits(limit.lower.unwrap_or(0.0), limit.upper.unwrap_or(0.0), kind.is_rotational());
    if let Some((kind, message)) = warning {
        report.warnings.push(limit.site.warning(kind, message));
    }
    Some(limits)
}

/// Bodies (a moved link plus the links welded to it) without mass.
fn warn_massless_bodies(model: &Model, raw: &RawRobot, report: &mut ImportReport) {
    for (link, joint) in reader_tail::massless_moving_bodies(model) {
        let site = raw.links.iter().find(|l| l.name == link).map_or(&raw.site, |l| &l.site);
        let message = reader_tail::massless_message("link", link, joint);
        report.warnings.push(site.warning(WarningKind::MasslessMovingLink, message));
    }
}

/// The builder's error, located at the link or joint it names (the robot if none).
fn build_error(source: BuildError, raw: &RawRobot) -> ImportError {
    let links = raw.links.iter().map(|l| (l.name.as_str(), &l.site));
    let joints = raw.joints.iter().map(|j| (j.name.as_str(), &j.site));
    let site: &Site = reader_tail::locate(&source, links, joints).unwrap_or(&raw.site);
    ImportError::Build { location: site.location.clone(), element: site.element.clone(), source: Box::new(source) }
}
