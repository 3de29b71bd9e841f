//! `[[loop]]`: loop closures a robot.toml declares between two links of its model
//! (a URDF source cannot state them).
//!
//! ```toml
//! [[loop]]
//! name = "knee_closure"
//! link_a = "coupler"        # frame A's link (the cut joint's parent side)
//! link_b = "rocker"         # frame B's link
//! kind = "revolute"         # revolute, prismatic, cylindrical, spherical, planar or weld
//! axis = [0.0, 0.0, 1.0]    # frame A's axes; [0, 0, 1] by default (ignored by spherical and weld)
//! xyz_a = [0.35, 0.0, 0.0]  # m, frame A in link_a; zero by default
//! rpy_a = [0.0, 0.0, 0.0]   # rad, roll pitch yaw as URDF's; zero by default
//! xyz_b = [0.25, 0.0, 0.0]  # m, frame B in link_b
//! rpy_b = [0.0, 0.0, 0.0]
//! ```

use lagrange::{FrameKind, LoopKind, LoopSpec, Model, Transform};
use nalgebra::Vector3;

use super::checks::{bad_value, numbers};
use super::document::{Document, Step};
use super::raw::RawLoop;
use crate::ImportError;

/// `model` with the `[[loop]]` closures added. Errors ([`ImportError::BadValue`] at
/// the value): a link the model does not have, an unknown kind, a zero or non-finite
/// axis, arrays of the wrong length; the builder's refusals ([`ImportError::Build`] at
/// the `[[loop]]`): two closures of one name, both frames on one rigid body.
pub(crate) fn apply(doc: &Document, raw: &[RawLoop], model: &Model) -> Result<Model, ImportError> {
    if raw.is_empty() {
        return Ok(model.clone());
    }
    let links: Vec<&str> =
        model.frames().iter().filter(|f| f.kind == FrameKind::Link).map(|f| f.name.as_str()).collect();
    let mut specs = Vec::new();
    for (i, l) in raw.iter().enumerate() {
        let at = |key: &'static str| [Step::Key("loop"), Step::Index(i), Step::Key(key)];
        for (key, link) in [("link_a", &l.link_a), ("link_b", &l.link_b)] {
            if !links.contains(&link.as_str()) {
                let problem = format!("the model has no link `{link}`");
                return Err(bad_value(
                    doc,
                    &at(key),
                    problem,
                    format!("one of the model's links ({})", links.join(", ")),
                ));
            }
        }
        let kind = LoopKind::from_name(&l.kind).ok_or_else(|| {
            let names: Vec<&str> = LoopKind::ALL.iter().map(|k| k.name()).collect();
            bad_value(
                doc,
                &at("kind"),
                format!("no loop kind is called `{}`", l.kind),
                format!("one of {}", names.join(", ")),
            )
        })?;
        let vector = |key: &'static str, values: &Option<Vec<f64>>, default: Vector3<f64>, what: &str| match values {
            Some(v) => numbers(doc, &at(key), v, 3, what).map(|v| Vector3::new(v[0], v[1], v[2])),
            None => Ok(default),
        };
        let axis = vector("axis", &l.axis, Vector3::z(), "[x, y, z], frame A's axes")?;
        if axis.norm() <= 1e-12 && !matches!(kind, LoopKind::Spherical | LoopKind::Weld) {
            let problem = format!("the axis [{}, {}, {}] is zero", axis.x, axis.y, axis.z);
            return Err(bad_value(
                doc,
                &at("axis"),
                problem,
                "a non-zero direction [x, y, z] in frame A's axes".to_string(),
            ));
        }
        let zero = Vector3::zeros();
        let frame = |xyz: &'static str, rpy: &'static str, p: &Option<Vec<f64>>, r: &Option<Vec<f64>>| {
            let xyz = vector(xyz, p, zero, "[x, y, z] in m, the link's frame")?;
            let rpy = vector(rpy, r, zero, "[roll, pitch, yaw] in rad")?;
            Ok::<_, ImportError>(Transform::from_xyz_rpy(xyz, rpy))
        };
        specs.push(LoopSpec {
            name: l.name.clone(),
            link_a: l.link_a.clone(),
            x_link_a_frame: frame("xyz_a", "rpy_a", &l.xyz_a, &l.rpy_a)?,
            link_b: l.link_b.clone(),
            x_link_b_frame: frame("xyz_b", "rpy_b", &l.xyz_b, &l.rpy_b)?,
            kind,
            axis,
        });
    }
    crate::check::with_loops(model, specs).map_err(|source| {
        // The builder's message names the closure; point at the first [[loop]].
        ImportError::Build {
            location: doc.key_location(&[Step::Key("loop")]),
            element: "[[loop]]".to_string(),
            source: Box::new(source),
        }
    })
}
