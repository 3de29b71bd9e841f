//! The Robotics Toolbox's `jtraj`: every joint on its own quintic polynomial
//! ([`Quintic`]) between two configurations, with given end velocities and zero end
//! accelerations, all joints sharing the duration.

use nalgebra::DVector;

use super::time_scaling::Quintic;

/// A joint-space trajectory sampled at given times.
#[derive(Clone, Debug, PartialEq)]
pub struct JointTrajectory {
    /// \[s\] sample times.
    pub time: Vec<f64>,
    /// [rad or m] per sample, the joint positions.
    pub q: Vec<DVector<f64>>,
    /// [rad/s or m/s] per sample, the joint velocities.
    pub qd: Vec<DVector<f64>>,
    /// [rad/s² or m/s²] per sample, the joint accelerations.
    pub qdd: Vec<DVector<f64>>,
}

/// `jtraj(q0, q1, time, qd0, qd1)`: from `q0` at velocity `qd0` at t = 0 to `q1` at
/// velocity `qd1` at the last (largest) of `time` \[s\], sampled at each of `time`
/// (the Toolbox's integer form `jtraj(q0, q1, n)` is `time` = [`super::linspace`]`(1.0, n)`).
///
/// # Panics
/// When the vectors differ in length or the largest time is not positive.
pub fn jtraj(
    q0: &DVector<f64>,
    q1: &DVector<f64>,
    qd0: &DVector<f64>,
    qd1: &DVector<f64>,
    time: &[f64],
) -> JointTrajectory {
    let n = q0.len();
    assert!(q1.len() == n && qd0.len() == n && qd1.len() == n, "q0, q1, qd0 and qd1 must have one entry per joint");
    let duration = time.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert!(duration > 0.0, "jtraj needs a positive duration");
    let joints: Vec<Quintic> = (0..n).map(|j| Quintic::new(q0[j], q1[j], qd0[j], qd1[j], duration)).collect();
    let sampled = |f: fn(&super::ScalarSample) -> f64| -> Vec<DVector<f64>> {
        time.iter().map(|&t| DVector::from_iterator(n, joints.iter().map(|p| f(&p.at(t))))).collect()
    };
    JointTrajectory { time: time.to_vec(), q: sampled(|x| x.s), qd: sampled(|x| x.sd), qdd: sampled(|x| x.sdd) }
}
