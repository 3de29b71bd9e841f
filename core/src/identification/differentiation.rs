//! Velocities and accelerations from sampled positions without phase lag: a
//! second-order Butterworth low-pass run forwards and backwards (MATLAB's `filtfilt`,
//! gain |H(f)|², zero phase), then central differences (zero phase too).

use std::f64::consts::PI;

/// `x` sampled every `dt` \[s\], low-passed at `cutoff` \[Hz\] with zero phase: a
/// second-order Butterworth filter forwards, then backwards, each started at rest on
/// its first sample (so a constant passes unchanged). A cutoff at or above the Nyquist
/// frequency returns `x` unchanged.
pub fn zero_phase_lowpass(x: &[f64], dt: f64, cutoff: f64) -> Vec<f64> {
    if x.len() < 3 || !(cutoff > 0.0 && cutoff * dt < 0.5) {
        return x.to_vec();
    }
    // Bilinear transform with prewarping.
    let k = (PI * cutoff * dt).tan();
    let norm = 1.0 / (1.0 + std::f64::consts::SQRT_2 * k + k * k);
    let b = [k * k * norm, 2.0 * k * k * norm, k * k * norm];
    let a = [2.0 * (k * k - 1.0) * norm, (1.0 - std::f64::consts::SQRT_2 * k + k * k) * norm];
    let pass = |input: &mut Vec<f64>| {
        let start = input[0];
        let (mut x1, mut x2, mut y1, mut y2) = (start, start, start, start);
        for v in input.iter_mut() {
            let x0 = *v;
            let y0 = b[0] * x0 + b[1] * x1 + b[2] * x2 - a[0] * y1 - a[1] * y2;
            (x2, x1, y2, y1) = (x1, x0, y1, y0);
            *v = y0;
        }
    };
    let mut y = x.to_vec();
    pass(&mut y);
    y.reverse();
    pass(&mut y);
    y.reverse();
    y
}

/// The derivative of `x` sampled every `dt` \[s\]: central differences inside,
/// one-sided differences at both ends.
pub fn derivative(x: &[f64], dt: f64) -> Vec<f64> {
    let n = x.len();
    if n < 2 {
        return vec![0.0; n];
    }
    (0..n)
        .map(|i| match i {
            0 => (x[1] - x[0]) / dt,
            i if i == n - 1 => (x[n - 1] - x[n - 2]) / dt,
            i => (x[i + 1] - x[i - 1]) / (2.0 * dt),
        })
        .collect()
}
