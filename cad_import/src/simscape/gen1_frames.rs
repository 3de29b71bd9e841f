//! First-generation `<Frame>`s: a position and a column-major 3 × 3 orientation
//! ("3x3 Transform", the frame's axes as columns), both given in WORLD at the
//! export pose.

use lagrange::Transform;
use nalgebra::Matrix3;
use roxmltree::Node;

use super::super::graph::{RotationTolerance, Snapped, snapped_rotation};
use super::super::units::Quantity;
use super::xml::{Doc, string};
use crate::urdf::xml::{Site, child};
use crate::{ImportError, Warning};

/// How far from orthonormal an orientation may be. The exports round to six
/// significant digits: the samples' orientations are off by up to 9.6e-7 (max
/// |RᵀR − I|; 8.9e-7 in the four-bar, 9.6e-7 in the iCub legs), so 5e-6 is rounding;
/// up to 1e-4 an orientation is snapped with a warning, beyond it is refused.
const TOLERANCE: RotationTolerance = RotationTolerance { rounding: 5e-6, refused: 1e-4 };

/// A `<Frame>` that defines a frame (not a `<Frame ref="…"/>` reference).
#[derive(Clone, Debug)]
pub(super) struct RawFrame<'a> {
    /// Its `<name>` (`CG`, `CS1`, …).
    pub(super) name: &'a str,
    /// Its `<displayName>`, empty if absent (user frames carry their CAD name here).
    pub(super) display_name: &'a str,
    /// Its `ref` attribute, by which joints name it.
    pub(super) reference: Option<&'a str>,
    /// Pose of the frame in the world at the export pose (`x_world_frame`).
    pub(super) x_world_frame: Transform,
    /// The unit of its position, as written (`mm`).
    pub(super) position_unit: &'a str,
    /// \[m\] one position unit.
    pub(super) metre: f64,
    /// The `<Frame>` element.
    pub(super) site: Site,
    /// Set when its orientation was off orthonormal by more than rounding.
    pub(super) orientation_warning: Option<Warning>,
}

/// Reads a `<Frame>` element with its position and orientation.
pub(super) fn frame<'a>(doc: &Doc<'a, '_>, node: Node<'a, '_>) -> Result<RawFrame<'a>, ImportError> {
    for tag in ["positionOrigin", "positionReferenceFrame", "orientationReferenceFrame"] {
        expect_string(doc, node, tag, "WORLD", "frames given in WORLD")?;
    }
    expect_string(doc, node, "orientationType", "3x3 Transform", "a column-major \"3x3 Transform\"")?;
    let metre = doc.unit(node, "positionUnits", Quantity::Length)?;
    doc.unit(node, "orientationUnits", Quantity::Angle)?;
    let position = nalgebra::Vector3::from(doc.child_numbers::<3>(node, "position")?) * metre;
    let orientation = doc.required_child(node, "orientation")?;
    let values = doc.numbers::<9>(orientation)?;
    let site = doc.site(orientation);
    let Snapped { rotation, warning } = snapped_rotation(&Matrix3::from_column_slice(&values), TOLERANCE, &site)
        .ok_or_else(|| not_a_rotation(&site, orientation))?;
    Ok(RawFrame {
        name: doc.required_string(node, "name")?,
        display_name: child(node, "displayName").map(string).unwrap_or(""),
        reference: node.attribute("ref"),
        x_world_frame: Transform::new(rotation, position),
        position_unit: child(node, "positionUnits").map(string).unwrap_or(""),
        metre,
        site: doc.site(node),
        orientation_warning: warning,
    })
}

/// Child `tag` of `node` must say `expected` (`what` explains it); anything else is
/// not supported.
pub(super) fn expect_string(doc: &Doc, node: Node, tag: &str, expected: &str, what: &str) -> Result<(), ImportError> {
    let element = doc.required_child(node, tag)?;
    let value = string(element);
    if value == expected {
        return Ok(());
    }
    let site = doc.site(element);
    Err(ImportError::Unsupported {
        location: site.location,
        element: site.element,
        construct: format!("<{tag}> \"{value}\""),
        expected: format!("\"{expected}\" ({what})"),
    })
}

fn not_a_rotation(site: &Site, node: Node) -> ImportError {
    ImportError::Unsupported {
        location: site.location.clone(),
        element: site.element.clone(),
        construct: format!("the orientation \"{}\", which is not a rotation", node.text().unwrap_or("").trim()),
        expected: "an orthonormal 3 × 3 matrix with determinant +1, listed column by column".to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Location;

    fn site() -> Site {
        Site { location: Location { file: "robot.xml".into(), line: 3, column: 5 }, element: "<orientation>".into() }
    }

    fn rotation(m: &Matrix3<f64>) -> Option<Matrix3<f64>> {
        snapped_rotation(m, TOLERANCE, &site()).map(|s| s.rotation)
    }

    #[test]
    fn rounded_rotations_are_orthonormalised_silently() {
        // PRT0001's CG frame in the four-bar sample, rounded to six digits.
        let m = Matrix3::from_column_slice(&[-0.319989, 0.947421, 0.0, 0.0, 0.0, 1.0, 0.947421, 0.319989, 0.0]);
        let snapped = snapped_rotation(&m, TOLERANCE, &site()).expect("a rotation");
        let r = snapped.rotation;
        assert!((r.transpose() * r - Matrix3::identity()).abs().max() < 1e-15);
        assert!((r - m).abs().max() < 1e-6);
        assert!(snapped.warning.is_none());
    }

    #[test]
    fn orientations_off_by_more_than_rounding_are_snapped_with_a_warning() {
        // Four digits: off by 3.3e-5.
        let m = Matrix3::from_column_slice(&[-0.32, 0.9474, 0.0, 0.0, 0.0, 1.0, 0.9474, 0.32, 0.0]);
        let snapped = snapped_rotation(&m, TOLERANCE, &site()).expect("a rotation");
        let warning = snapped.warning.expect("a warning");
        assert_eq!(warning.location.map(|l| (l.line, l.column)), Some((3, 5)));
        assert!(warning.message.starts_with("the orientation is off orthonormal by 3.32e-5"), "{}", warning.message);
    }

    #[test]
    fn mirrors_and_shears_are_refused() {
        assert_eq!(rotation(&Matrix3::from_diagonal(&nalgebra::Vector3::new(1.0, 1.0, -1.0))), None);
        assert_eq!(rotation(&Matrix3::new(1.0, 0.1, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)), None);
        assert_eq!(rotation(&Matrix3::zeros()), None);
        assert_eq!(rotation(&Matrix3::from_element(f64::NAN)), None);
    }
}
