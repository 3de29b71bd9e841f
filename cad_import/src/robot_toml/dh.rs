//! `[[dh]]` rows → [`lagrange::dh::dh_model`].

use lagrange::dh::{DhConvention, DhLink, dh_model};
use lagrange::{Actuator, BuildError, JointKind, Model};
use nalgebra::{Matrix3, Vector3};

use super::checks::{Rule, bad_value, number, numbers};
use super::document::{Document, Step, dotted};
use super::raw::{RawConvention, RawDhRow, RawKind};
use crate::{ImportError, ImportReport, Warning, WarningKind, reader_tail};

/// The model of the `[[dh]]` rows (base to tip), actuators ideal.
pub(crate) fn model(
    doc: &Document,
    name: &str,
    convention: Option<RawConvention>,
    rows: &[RawDhRow],
    gravity: Vector3<f64>,
    report: &mut ImportReport,
) -> Result<Model, ImportError> {
    let convention = match convention {
        Some(RawConvention::Modified) => DhConvention::Modified,
        Some(RawConvention::Standard) | None => DhConvention::Standard,
    };
    let links = rows.iter().enumerate().map(|(i, row)| link(doc, i, row, report)).collect::<Result<Vec<_>, _>>()?;
    dh_model(name, convention, &links, gravity).map_err(|source| build_error(doc, rows, source))
}

/// Row `i` as a [`DhLink`].
fn link(doc: &Document, i: usize, row: &RawDhRow, report: &mut ImportReport) -> Result<DhLink, ImportError> {
    let at = |key: &'static str| [Step::Key("dh"), Step::Index(i), Step::Key(key)];
    // The joint variable (q + offset) and the row's constant of the other kind.
    let (kind, unit, variable, given, constant_key, constant_unit, constant) = match row.kind {
        RawKind::Revolute => (JointKind::Revolute, "rad", "theta", row.theta, "d", "m", row.d),
        RawKind::Prismatic => (JointKind::Prismatic, "m", "d", row.d, "theta", "rad", row.theta),
    };
    if given.is_some() {
        let kind = row.kind.name();
        let problem = format!("a {kind} row's `{variable}` is its joint variable, q + offset");
        let expected = format!("no `{variable}` in a {kind} row (`offset` [{unit}] shifts the variable)");
        return Err(bad_value(doc, &at(variable), problem, expected));
    }
    let constant = number(doc, &at(constant_key), constant.unwrap_or(0.0), constant_key, constant_unit, Rule::Finite)?;
    let qlim = match &row.qlim {
        None => None,
        Some(values) => {
            let v = numbers(doc, &at("qlim"), values, 2, &format!("[lower, upper] in {unit}"))?;
            if v[0] >= v[1] {
                let problem = format!("lower {} {unit} ≥ upper {} {unit}", v[0], v[1]);
                return Err(bad_value(doc, &at("qlim"), problem, "lower < upper".to_string()));
            }
            Some((v[0], v[1]))
        }
    };
    let com = match &row.com {
        None => Vector3::zeros(),
        Some(values) => Vector3::from_column_slice(&numbers(doc, &at("com"), values, 3, "[x, y, z] in m")?),
    };
    let mass = number(doc, &at("mass"), row.mass, "mass", "kg", Rule::NonNegative)?;
    let inertia = match &row.inertia {
        None => {
            warn_no_inertia(doc, &at("mass"), mass, report);
            Matrix3::zeros()
        }
        Some(t) => {
            let entries = [t.ixx, t.iyy, t.izz, t.ixy, t.ixz, t.iyz];
            for (key, value) in ["ixx", "iyy", "izz", "ixy", "ixz", "iyz"].into_iter().zip(entries) {
                let path = [Step::Key("dh"), Step::Index(i), Step::Key("inertia"), Step::Key(key)];
                number(doc, &path, value, "tensor entry", "kg m²", Rule::Finite)?;
            }
            Matrix3::new(t.ixx, t.ixy, t.ixz, t.ixy, t.iyy, t.iyz, t.ixz, t.iyz, t.izz)
        }
    };
    warn_inertia_defects(doc, &at("inertia"), mass, &inertia, report);
    let (d, theta) = if kind == JointKind::Revolute { (constant, 0.0) } else { (0.0, constant) };
    Ok(DhLink {
        joint: row.joint.clone(),
        kind,
        a: number(doc, &at("a"), row.a, "link length a", "m", Rule::Finite)?,
        alpha: number(doc, &at("alpha"), row.alpha, "link twist alpha", "rad", Rule::Finite)?,
        d,
        theta,
        offset: number(doc, &at("offset"), row.offset, "offset", unit, Rule::Finite)?,
        qlim,
        mass,
        com,
        inertia,
        actuator: Actuator::default(),
    })
}

/// A row without `inertia`: its link is a point mass at its centre of mass (the
/// Robotics Toolbox's default), with no rotational inertia, or massless. Reported at
/// the row's `mass`.
fn warn_no_inertia(doc: &Document, mass_path: &[Step], mass: f64, report: &mut ImportReport) {
    let message = if mass == 0.0 {
        "no `inertia` and mass 0 kg: the link is imported massless".to_string()
    } else {
        format!(
            "no `inertia`: the link is imported as a point mass of {mass} kg at its centre of mass, with no rotational inertia about it"
        )
    };
    report.warnings.push(Warning {
        location: Some(doc.value_location(mass_path)),
        element: format!("`{}`", dotted(&mass_path[..2])),
        message,
        kind: WarningKind::NoInertial,
    });
}

/// Physically impossible tensors, as every reader reports them
/// ([`reader_tail::inertia_defects`]); a zero tensor is a point mass (the Robotics
/// Toolbox's default), not a defect.
fn warn_inertia_defects(doc: &Document, path: &[Step], mass: f64, inertia: &Matrix3<f64>, report: &mut ImportReport) {
    if mass != 0.0 && inertia.iter().all(|&v| v == 0.0) {
        return;
    }
    for message in reader_tail::inertia_defects(mass, inertia) {
        report.warnings.push(Warning {
            location: Some(doc.value_location(path)),
            element: format!("`{}`", dotted(path)),
            message,
            kind: WarningKind::InertiaDefect,
        });
    }
}

/// The builder's complaint, at the row whose joint it names (the first row if none).
fn build_error(doc: &Document, rows: &[RawDhRow], source: BuildError) -> ImportError {
    let joints = rows.iter().enumerate().map(|(i, r)| (r.joint.as_str(), i));
    let i = reader_tail::locate(&source, std::iter::empty(), joints).unwrap_or(0);
    let path = [Step::Key("dh"), Step::Index(i)];
    ImportError::Build {
        location: doc.value_location(&path),
        element: format!("`{}`", dotted(&path)),
        source: Box::new(source),
    }
}
