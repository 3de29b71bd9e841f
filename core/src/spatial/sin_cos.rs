//! Sines and cosines of joint angles, two at a time.
//!
//! [`wide`]'s two-lane `sin_cos` (Cephes polynomials after Agner Fog's vector class
//! library: one reduction by π/2 in three parts, two short polynomials) within one
//! rounding of musl's `sincos` for |x| ≤ [`REDUCTION_LIMIT`], and musl's `sincos` (the
//! [libm](https://crates.io/crates/libm) crate, a full Payne–Hanek reduction) beyond it,
//! lane by lane. One angle takes the same lane operations as a pair, so a joint placed
//! alone ([`sin_cos`]) and one placed in a pair ([`sin_cos_pair`]) agree bit for bit.

use wide::f64x2;

/// \[rad\] the largest |x| given to the two-lane reduction: its first part of π/2 has 27
/// significant bits, so `round(x · 2/π) · (π/2)₁` stays exact well beyond this.
pub const REDUCTION_LIMIT: f64 = 1.0e7;

/// `([sin x₀, sin x₁], [cos x₀, cos x₁])`.
#[inline(always)]
pub fn sin_cos_pair(x: [f64; 2]) -> ([f64; 2], [f64; 2]) {
    let (s, c) = f64x2::from_array(x).sin_cos();
    let (mut s, mut c) = (s.to_array(), c.to_array());
    for k in 0..2 {
        // Also NaN and ±∞ (NaN either way).
        let reduced = x[k].abs() <= REDUCTION_LIMIT;
        if !reduced {
            (s[k], c[k]) = libm::sincos(x[k]);
        }
    }
    (s, c)
}

/// `(sin x, cos x)`, as one lane of [`sin_cos_pair`].
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    let (s, c) = sin_cos_pair([x, x]);
    (s[0], c[0])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Within one rounding (2⁻⁵³ · 2, as |sin|, |cos| ≤ 1) of musl's sincos over ±10⁶ rad,
    /// equal to it beyond the limit, NaN for NaN and ±∞, exact at 0.
    #[test]
    fn within_one_rounding_of_musl() {
        let n = 400_000;
        for range in [std::f64::consts::PI, 50.0, 1.0e6] {
            for k in 0..n {
                let x = (2.0 * k as f64 / n as f64 - 1.0) * range + 1.0e-7 * (k % 7) as f64;
                let (s, c) = sin_cos(x);
                let (ms, mc) = libm::sincos(x);
                assert!(
                    (s - ms).abs() <= f64::EPSILON && (c - mc).abs() <= f64::EPSILON,
                    "x = {x}: ({s}, {c}) vs musl ({ms}, {mc})"
                );
            }
        }
        for x in [REDUCTION_LIMIT * 1.5, -3.0e9, 1.0e300] {
            assert_eq!(sin_cos(x), libm::sincos(x), "x = {x}");
        }
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let (s, c) = sin_cos(x);
            assert!(s.is_nan() && c.is_nan(), "x = {x}");
        }
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
    }

    #[test]
    fn a_pair_equals_its_lanes_alone() {
        for (a, b) in [(0.3, -2.9), (1.0e8, 0.5), (f64::NAN, 1.0), (-7.0, 7.0)] {
            let (s, c) = sin_cos_pair([a, b]);
            let (alone_a, alone_b) = (sin_cos(a), sin_cos(b));
            assert_eq!((s[1].to_bits(), c[1].to_bits()), (alone_b.0.to_bits(), alone_b.1.to_bits()));
            if !a.is_nan() {
                assert_eq!((s[0].to_bits(), c[0].to_bits()), (alone_a.0.to_bits(), alone_a.1.to_bits()));
            }
        }
    }
}
