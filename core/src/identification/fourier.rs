//! Finite Fourier series joint trajectories (Swevers, Ganseman, Tükel, De Schutter and
//! Van Brussel 1997), periodic with base frequency ω_f:
//! q_j(t) = q0_j + Σ_l [a_jl / (ω_f l) sin(ω_f l t) − b_jl / (ω_f l) cos(ω_f l t)],
//! so q̇_j = Σ_l [a_jl cos(ω_f l t) + b_jl sin(ω_f l t)].

use nalgebra::{DMatrix, DVector};

/// A periodic joint trajectory, one finite Fourier series per joint.
#[derive(Clone, Debug, PartialEq)]
pub struct FourierTrajectory {
    /// [rad/s] base angular frequency ω_f (period 2π / ω_f).
    pub base_frequency: f64,
    /// [rad or m] per joint, the offset q0.
    pub offset: DVector<f64>,
    /// [rad/s or m/s] joints × harmonics: the velocity's cosine amplitudes a_jl.
    pub a: DMatrix<f64>,
    /// [rad/s or m/s] joints × harmonics: the velocity's sine amplitudes b_jl.
    pub b: DMatrix<f64>,
}

impl FourierTrajectory {
    /// \[s\] the period 2π / ω_f.
    pub fn period(&self) -> f64 {
        std::f64::consts::TAU / self.base_frequency
    }

    /// (q, q̇, q̈) [rad, rad/s, rad/s² or m, m/s, m/s²] at time `t` \[s\].
    pub fn sample(&self, t: f64) -> (DVector<f64>, DVector<f64>, DVector<f64>) {
        let n = self.offset.len();
        let (mut q, mut qd, mut qdd) = (self.offset.clone(), DVector::zeros(n), DVector::zeros(n));
        for l in 0..self.a.ncols() {
            let w = self.base_frequency * (l + 1) as f64;
            let (s, c) = (w * t).sin_cos();
            for j in 0..n {
                let (a, b) = (self.a[(j, l)], self.b[(j, l)]);
                q[j] += (a * s - b * c) / w;
                qd[j] += a * c + b * s;
                qdd[j] += w * (b * c - a * s);
            }
        }
        (q, qd, qdd)
    }

    /// Joint `j`'s largest |q − q0| and |q̇| over `samples` evenly spaced times of a period.
    pub fn extent(&self, j: usize, samples: usize) -> (f64, f64) {
        let mut extent = (0.0_f64, 0.0_f64);
        for s in 0..samples {
            let (q, qd, _) = self.sample(self.period() * s as f64 / samples as f64);
            extent = (extent.0.max((q[j] - self.offset[j]).abs()), extent.1.max(qd[j].abs()));
        }
        extent
    }
}
