//! Scalar time scalings s(t) from s₀ to s₁ with their derivatives: the Robotics
//! Toolbox's `trapezoidal` (linear segment with parabolic blends, the scaling its
//! `ctraj` uses) and `quintic` (`tpoly`, a fifth-order polynomial).

/// A scalar trajectory at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScalarSample {
    /// Value s.
    pub s: f64,
    /// Rate ṡ [per second, or per unit of the time given].
    pub sd: f64,
    /// Second derivative s̈ [per second squared].
    pub sdd: f64,
}

/// `n` evenly spaced times from 0 to `duration` \[s\] (both included; one sample at 0 when `n` is 1).
pub fn linspace(duration: f64, n: usize) -> Vec<f64> {
    let last = n.saturating_sub(1).max(1) as f64;
    (0..n).map(|k| duration * k as f64 / last).collect()
}

/// The Toolbox's trapezoidal velocity profile (`trapezoidal_func(s0, s1, T)` with its
/// default cruise velocity V = 1.5 (s₁ − s₀)/T): a parabolic blend of duration
/// T/3, a linear segment at V, a parabolic blend to rest at T.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trapezoidal {
    s0: f64,
    s1: f64,
    /// \[s\] total duration T.
    duration: f64,
    /// Cruise rate V [per second].
    velocity: f64,
    /// \[s\] duration of each blend.
    blend: f64,
}

impl Trapezoidal {
    /// From `s0` at t = 0 to `s1` at t = `duration` \[s\] (`duration` > 0).
    pub fn new(s0: f64, s1: f64, duration: f64) -> Self {
        let velocity = 1.5 * (s1 - s0) / duration;
        let blend = if velocity == 0.0 { f64::INFINITY } else { (s0 - s1 + velocity * duration) / velocity };
        Self { s0, s1, duration, velocity, blend }
    }

    /// \[s\] the duration of each parabolic blend (the Toolbox's `tblend`).
    pub fn blend(&self) -> f64 {
        self.blend
    }

    /// The profile at time `t` \[s\]; s₀ at rest before 0, s₁ at rest after the end.
    pub fn at(&self, t: f64) -> ScalarSample {
        let Self { s0, s1, duration: tf, velocity: v, blend: tb } = *self;
        let a = if tb.is_finite() { v / tb } else { 0.0 };
        let (s, sd, sdd) = if t < 0.0 {
            (s0, 0.0, 0.0)
        } else if t <= tb {
            (s0 + a / 2.0 * t * t, a * t, a)
        } else if t <= tf - tb {
            ((s1 + s0 - v * tf) / 2.0 + v * t, v, 0.0)
        } else if t <= tf {
            (s1 - a / 2.0 * tf * tf + a * tf * t - a / 2.0 * t * t, a * tf - a * t, -a)
        } else {
            (s1, 0.0, 0.0)
        };
        ScalarSample { s, sd, sdd }
    }
}

/// The quintic polynomial from `s0` (rate `sd0`) at t = 0 to `s1` (rate `sd1`) at
/// t = T, at zero acceleration at both ends (the Toolbox's `quintic`, and per joint its
/// `jtraj`), written in normalised time τ = t/T as the Toolbox computes it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quintic {
    /// Coefficients of τ⁵, τ⁴, τ³, τ (the τ² one is zero) and the constant.
    coefficients: [f64; 5],
    /// \[s\] duration T.
    duration: f64,
}

impl Quintic {
    /// From `s0` at rate `sd0` [per second] to `s1` at rate `sd1` in `duration` \[s\] (> 0).
    pub fn new(s0: f64, s1: f64, sd0: f64, sd1: f64, duration: f64) -> Self {
        let (ds, t) = (s1 - s0, duration);
        let a = 6.0 * ds - 3.0 * (sd1 + sd0) * t;
        let b = -15.0 * ds + (8.0 * sd0 + 7.0 * sd1) * t;
        let c = 10.0 * ds - (6.0 * sd0 + 4.0 * sd1) * t;
        Self { coefficients: [a, b, c, sd0 * t, s0], duration }
    }

    /// The polynomial at time `t` \[s\] (also evaluated outside [0, T]).
    pub fn at(&self, t: f64) -> ScalarSample {
        let [a, b, c, e, f] = self.coefficients;
        let tau = t / self.duration;
        let (t2, t3, t4) = (tau * tau, tau * tau * tau, tau * tau * tau * tau);
        ScalarSample {
            s: a * t4 * tau + b * t4 + c * t3 + e * tau + f,
            sd: (5.0 * a * t4 + 4.0 * b * t3 + 3.0 * c * t2 + e) / self.duration,
            sdd: (20.0 * a * t3 + 12.0 * b * t2 + 6.0 * c * tau) / (self.duration * self.duration),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trapezoid_blends_for_a_third_and_ends_at_rest() {
        let profile = Trapezoidal::new(0.0, 1.0, 3.0);
        assert!((profile.blend() - 1.0).abs() < 1e-15);
        let (start, middle, end) = (profile.at(0.0), profile.at(1.5), profile.at(3.0));
        assert_eq!((start.s, start.sd), (0.0, 0.0));
        assert!((middle.s - 0.5).abs() < 1e-15 && (middle.sd - 0.5).abs() < 1e-15);
        assert!((end.s - 1.0).abs() < 1e-15 && end.sd.abs() < 1e-15);
    }

    #[test]
    fn quintic_meets_its_boundary_conditions() {
        let p = Quintic::new(0.3, -1.2, 0.4, -0.7, 2.5);
        let (a, b) = (p.at(0.0), p.at(2.5));
        for (got, want) in [(a.s, 0.3), (a.sd, 0.4), (a.sdd, 0.0), (b.s, -1.2), (b.sd, -0.7), (b.sdd, 0.0)] {
            assert!((got - want).abs() < 1e-13, "{got} vs {want}");
        }
    }
}
