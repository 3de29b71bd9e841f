//! How a step is written in tables and plots.

/// A step `dt` \[s\] as `1/N` when it is the inverse of a whole number (`1/7680`), else
/// in scientific notation (`1.000e-4`).
pub fn step_label(dt: f64) -> String {
    let inverse = 1.0 / dt;
    if (inverse - inverse.round()).abs() < 1e-6 * inverse { format!("1/{:.0}", inverse) } else { format!("{dt:.3e}") }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn whole_inverses_are_fractions() {
        assert_eq!(step_label(1.0 / 240.0), "1/240");
        assert_eq!(step_label(1.0 / 7680.0), "1/7680");
        assert_eq!(step_label(3e-4), "3.000e-4");
    }
}
