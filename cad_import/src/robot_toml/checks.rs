//! Checked values of a robot.toml: numbers in range, arrays of the right length,
//! Coulomb levels with the Robotics Toolbox's signs. A failed check is an
//! [`ImportError::BadValue`] at the value.

use lagrange::actuator::Coulomb;

use super::document::{Document, Step, dotted};
use crate::ImportError;

/// What a number must be (besides finite).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Rule {
    /// Any finite number.
    Finite,
    /// ≥ 0.
    NonNegative,
    /// > 0.
    Positive,
    /// ≠ 0.
    NonZero,
    /// In \[0, 1\].
    UnitInterval,
}

/// `value` (the number at `path`, `what` in `unit`) if it obeys `rule`.
pub(crate) fn number(
    doc: &Document,
    path: &[Step],
    value: f64,
    what: &str,
    unit: &str,
    rule: Rule,
) -> Result<f64, ImportError> {
    let ok = value.is_finite()
        && match rule {
            Rule::Finite => true,
            Rule::NonNegative => value >= 0.0,
            Rule::Positive => value > 0.0,
            Rule::NonZero => value != 0.0,
            Rule::UnitInterval => (0.0..=1.0).contains(&value),
        };
    if ok {
        return Ok(value);
    }
    let unit = if unit.is_empty() { String::new() } else { format!(" {unit}") };
    let expected = match rule {
        Rule::Finite => format!("a finite {what}"),
        Rule::NonNegative => format!("a {what} ≥ 0{unit}"),
        Rule::Positive => format!("a {what} > 0{unit}"),
        Rule::NonZero => format!("a finite, non-zero {what}"),
        Rule::UnitInterval => format!("a {what} in [0, 1]{unit}"),
    };
    Err(bad_value(doc, path, format!("the {what} is {value}{unit}"), expected))
}

/// The `n` finite numbers of the array at `path` (`what` says what they are).
pub(crate) fn numbers(
    doc: &Document,
    path: &[Step],
    values: &[f64],
    n: usize,
    what: &str,
) -> Result<Vec<f64>, ImportError> {
    if values.len() != n {
        let count = |k: usize| if k == 1 { "1 number".to_string() } else { format!("{k} numbers") };
        return Err(bad_value(doc, path, count(values.len()), format!("{}: {what}", count(n))));
    }
    for (i, &v) in values.iter().enumerate() {
        if !v.is_finite() {
            let mut element = path.to_vec();
            element.push(Step::Index(i));
            return Err(bad_value(doc, &element, format!("{v} is not finite"), format!("finite numbers: {what}")));
        }
    }
    Ok(values.to_vec())
}

/// Coulomb levels `[positive, negative]` at `path`, signed as the Robotics Toolbox's
/// `Tc`: the level for positive speed ≥ 0, the one for negative speed ≤ 0.
pub(crate) fn coulomb(doc: &Document, path: &[Step], values: &[f64], unit: &str) -> Result<Coulomb, ImportError> {
    let what = format!("[level for positive speed ≥ 0, level for negative speed ≤ 0] in {unit}");
    let v = numbers(doc, path, values, 2, &what)?;
    if v[0] < 0.0 || v[1] > 0.0 {
        let problem = format!("the levels are [{}, {}]", v[0], v[1]);
        return Err(bad_value(doc, path, problem, what));
    }
    Ok(Coulomb { positive: v[0], negative: v[1] })
}

/// An [`ImportError::BadValue`] at the value at `path`.
pub(crate) fn bad_value(doc: &Document, path: &[Step], problem: String, expected: String) -> ImportError {
    ImportError::BadValue { location: doc.value_location(path), key: dotted(path), problem, expected }
}
