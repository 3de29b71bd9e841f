//! What every reader does once it has read its tree, in one place: the builder's
//! complaints located at the element they name, impossible inertias and massless
//! moving bodies found, position limits checked.

use lagrange::inertia::physical_defects;
use lagrange::{BuildError, Model, PositionLimits};
use nalgebra::Matrix3;

use crate::WarningKind;

/// Which named element of the file a builder error is about: `(name, k)` is the
/// `k`-th element of that name (a duplicate points at its second declaration).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Subject<'e> {
    /// A link (a body in Simscape).
    Link(&'e str, usize),
    /// A joint.
    Joint(&'e str, usize),
    /// Whichever link or joint the message names in back-quotes (a non-finite number).
    Mentioned(&'e str),
}

/// What `error` is about, if it names anything.
pub(crate) fn subject(error: &BuildError) -> Option<Subject<'_>> {
    match error {
        BuildError::DuplicateLink { name } => Some(Subject::Link(name, 1)),
        BuildError::DuplicateJoint { name } => Some(Subject::Joint(name, 1)),
        BuildError::NonFinite { what, .. } => Some(Subject::Mentioned(what)),
        _ => error.joint().map(|j| Subject::Joint(j, 0)).or_else(|| error.link().map(|l| Subject::Link(l, 0))),
    }
}

/// What locates the subject of `error` among a file's `links` and `joints` (each a
/// name and what locates it, in file order), if it names one of them.
pub(crate) fn locate<'n, T>(
    error: &BuildError,
    links: impl Iterator<Item = (&'n str, T)>,
    joints: impl Iterator<Item = (&'n str, T)>,
) -> Option<T> {
    let nth = |list: &mut dyn Iterator<Item = (&'n str, T)>, name: &str, k: usize| {
        list.filter(|(n, _)| *n == name).nth(k).map(|(_, t)| t)
    };
    match subject(error)? {
        Subject::Link(name, k) => nth(&mut { links }, name, k),
        Subject::Joint(name, k) => nth(&mut { joints }, name, k),
        Subject::Mentioned(what) => links.chain(joints).find(|(n, _)| what.contains(&format!("`{n}`"))).map(|(_, t)| t),
    }
}

/// What is physically impossible about a body of `mass` [kg] with the tensor
/// `inertia_com` [kg m², about its centre of mass], one message each: a zero mass with
/// a tensor, or the tensor's defects (asymmetry, not positive definite, the triangle
/// inequality). A zero tensor with zero mass is a massless body, not a defect.
pub(crate) fn inertia_defects(mass: f64, inertia_com: &Matrix3<f64>) -> Vec<String> {
    if mass == 0.0 {
        let zero_tensor = inertia_com.iter().all(|&v| v == 0.0);
        return if zero_tensor {
            Vec::new()
        } else {
            vec!["the mass is 0 kg but the inertia tensor is not zero; both kept as given".to_string()]
        };
    }
    physical_defects(inertia_com).into_iter().map(|defect| format!("impossible inertia: {defect}")).collect()
}

/// The moving bodies of `model` without mass (a moved link with the links welded to
/// it): `(body name, joint name)` of each.
pub(crate) fn massless_moving_bodies(model: &Model) -> impl Iterator<Item = (&str, &str)> {
    (1..model.n_bodies())
        .filter(|&body| model.inertia(body).mass == 0.0)
        .map(|body| (model.body_name(body), model.joint(body).name.as_str()))
}

/// The message of a massless moving body, a `noun` (`link`, `body`) moved by `joint`.
pub(crate) fn massless_message(noun: &str, body: &str, joint: &str) -> String {
    format!(
        "massless moving {noun}: joint `{joint}` moves {noun} `{body}`, which (with the {noun}s welded to it) has zero mass"
    )
}

/// Position limits `lower`, `upper` [rad when `rotational`, else m] as the model keeps
/// them — enforced only when `lower < upper` — and the warning they deserve when not.
pub(crate) fn position_limits(
    lower: f64,
    upper: f64,
    rotational: bool,
) -> (PositionLimits, Option<(WarningKind, String)>) {
    let unit = if rotational { "rad" } else { "m" };
    let warning = if lower == upper {
        let message =
            format!("lower = upper = {lower} {unit} would lock the joint; the limits are kept but not enforced");
        Some((WarningKind::ZeroWidthLimits, message))
    } else if lower > upper {
        let message = format!("lower {lower} {unit} > upper {upper} {unit}; the limits are kept but not enforced");
        Some((WarningKind::InvertedLimits, message))
    } else {
        None
    };
    (PositionLimits { lower, upper, enforced: lower < upper }, warning)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_duplicate_points_at_its_second_declaration_and_a_number_at_its_owner() {
        let links = || [("a", 1), ("b", 2), ("a", 3)].into_iter();
        let joints = || [("j", 10), ("k", 11)].into_iter();
        let duplicate = BuildError::DuplicateLink { name: "a".into() };
        assert_eq!(locate(&duplicate, links(), joints()), Some(3));
        let axis = BuildError::ZeroAxis { joint: "k".into(), axis: [0.0; 3] };
        assert_eq!(locate(&axis, links(), joints()), Some(11));
        let nan = BuildError::NonFinite { what: "the origin of joint `j`".into(), value: f64::NAN };
        assert_eq!(locate(&nan, links(), joints()), Some(10));
        let cycle = BuildError::Cycle { links: vec!["b".into(), "a".into()] };
        assert_eq!(locate(&cycle, links(), joints()), Some(2));
        assert_eq!(locate(&BuildError::RootCount { roots: vec![] }, links(), joints()), None);
    }

    #[test]
    fn limits_are_enforced_only_when_they_leave_room() {
        assert_eq!(
            position_limits(-1.0, 1.0, true),
            (PositionLimits { lower: -1.0, upper: 1.0, enforced: true }, None)
        );
        let (limits, warning) = position_limits(0.5, 0.5, false);
        assert!(!limits.enforced);
        assert_eq!(warning.map(|w| w.0), Some(WarningKind::ZeroWidthLimits));
        let (limits, warning) = position_limits(1.0, -1.0, true);
        assert!(!limits.enforced);
        assert!(
            warning.is_some_and(
                |(kind, text)| kind == WarningKind::InvertedLimits && text.contains("1 rad > upper -1 rad")
            )
        );
    }

    #[test]
    fn a_point_mass_is_impossible_but_a_massless_body_is_not() {
        assert!(inertia_defects(0.0, &Matrix3::zeros()).is_empty());
        assert_eq!(inertia_defects(0.0, &Matrix3::identity()).len(), 1);
        assert!(inertia_defects(1.0, &Matrix3::identity()).is_empty());
        assert!(inertia_defects(1.0, &Matrix3::zeros())[0].starts_with("impossible inertia"));
    }
}
