//! The closed-form inverse kinematics of the Puma 560 (a spherical wrist on a
//! shoulder with a lateral offset): all eight configurations, as the Robotics
//! Toolbox for Python 1.5.0's `Puma560.ikine_a` (after Paul and Zhang, "Inverse
//! kinematics for a PUMA 560", IJRR 5(2), 1986) and the MATLAB Toolbox's `ikine6s`.
//!
//! The arm (joints 1–3) places the wrist centre: left or right of the waist, elbow up
//! or down; the wrist (joints 4–6) is the ZYZ Euler decomposition of the rotation
//! from link 3 to link 6, not flipped or flipped (q₅ of either sign). Joint limits are
//! not considered (see [`crate::kinematics::IkOptions`] for a solver that keeps them).

use std::f64::consts::{FRAC_PI_2, PI};

use nalgebra::{Matrix3, Rotation3, Vector3};

use crate::dh::{DhConvention, DhLink};
use crate::model::JointKind;
use crate::spatial::Transform;

/// Which side of the waist the arm reaches from (the Toolbox's `l` / `r`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Arm {
    /// Left-handed (`l`).
    Left,
    /// Right-handed (`r`).
    Right,
}

/// Where the elbow is (the Toolbox's `u` / `d`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Elbow {
    /// Elbow up (`u`).
    Up,
    /// Elbow down (`d`).
    Down,
}

/// Which of the two wrist solutions (the Toolbox's `n` / `f`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Wrist {
    /// Not flipped (`n`).
    NotFlipped,
    /// Flipped (`f`): q₄ + π, −q₅, q₆ + π.
    Flipped,
}

/// One of the eight configurations of a Puma 560 solution.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PumaConfiguration {
    /// Left or right arm.
    pub arm: Arm,
    /// Elbow up or down.
    pub elbow: Elbow,
    /// Wrist flipped or not.
    pub wrist: Wrist,
}

impl PumaConfiguration {
    /// All eight, in the order `lun, luf, ldn, ldf, run, ruf, rdn, rdf`.
    pub fn all() -> [PumaConfiguration; 8] {
        let mut out = [PumaConfiguration { arm: Arm::Left, elbow: Elbow::Up, wrist: Wrist::NotFlipped }; 8];
        for (k, slot) in out.iter_mut().enumerate() {
            slot.arm = if k < 4 { Arm::Left } else { Arm::Right };
            slot.elbow = if k % 4 < 2 { Elbow::Up } else { Elbow::Down };
            slot.wrist = if k % 2 == 0 { Wrist::NotFlipped } else { Wrist::Flipped };
        }
        out
    }

    /// The Toolbox's three-letter name, e.g. `lun`.
    pub fn name(&self) -> String {
        let arm = if self.arm == Arm::Left { 'l' } else { 'r' };
        let elbow = if self.elbow == Elbow::Up { 'u' } else { 'd' };
        let wrist = if self.wrist == Wrist::NotFlipped { 'n' } else { 'f' };
        format!("{arm}{elbow}{wrist}")
    }
}

/// The lengths of a Puma-560-like arm \[m\] (standard DH, the Toolbox's names): twists
/// (π/2, 0, −π/2, π/2, −π/2, 0), a₁ = a₄ = a₅ = a₆ = 0, d₂ = d₅ = d₆ = 0, no offsets.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PumaGeometry {
    /// \[m\] d₁: height of the shoulder above the base (the pedestal).
    pub d1: f64,
    /// \[m\] a₂: upper-arm length.
    pub a2: f64,
    /// \[m\] a₃: elbow offset.
    pub a3: f64,
    /// \[m\] d₃: lateral shoulder offset.
    pub d3: f64,
    /// \[m\] d₄: forearm length (elbow to wrist centre).
    pub d4: f64,
}

/// The wrist centre is out of the arm's reach.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error(
    "the wrist centre ({:.5}, {:.5}, {:.5}) m (base frame) is {distance:.5} m out of the arm's reach",
    wrist_centre.x, wrist_centre.y, wrist_centre.z
)]
pub struct PumaOutOfReach {
    /// \[m\] the wrist centre asked for, base frame.
    pub wrist_centre: Vector3<f64>,
    /// \[m\] its distance from the reachable wrist centres: a spherical shell about the
    /// shoulder (radii √((a₂ ∓ √(a₃² + d₄²))² + d₃²)), less the cylinder of radius |d₃|
    /// about the waist axis.
    pub distance: f64,
}

impl PumaGeometry {
    /// The geometry of a standard DH table shaped like the Puma 560's, or `None`.
    pub fn from_dh(convention: DhConvention, rows: &[DhLink]) -> Option<Self> {
        const ALPHA: [f64; 6] = [FRAC_PI_2, 0.0, -FRAC_PI_2, FRAC_PI_2, -FRAC_PI_2, 0.0];
        let shaped = convention == DhConvention::Standard
            && rows.len() == 6
            && rows
                .iter()
                .zip(ALPHA)
                .all(|(r, alpha)| r.kind == JointKind::Revolute && r.alpha == alpha && r.offset == 0.0)
            && [rows[0].a, rows[3].a, rows[4].a, rows[5].a, rows[1].d, rows[4].d, rows[5].d].iter().all(|&v| v == 0.0);
        shaped.then(|| PumaGeometry { d1: rows[0].d, a2: rows[1].a, a3: rows[2].a, d3: rows[2].d, d4: rows[3].d })
    }

    /// The built-in Puma 560's ([`crate::robots::puma560`]).
    pub fn puma560() -> Self {
        Self::from_dh(DhConvention::Standard, &crate::robots::puma560::dh_table())
            .expect("the built-in Puma 560 has the Puma's shape")
    }

    /// Joints 1–3 placing the wrist centre `p` [m, base frame], or how far out of reach it is.
    fn arm(&self, p: &Vector3<f64>, arm: Arm, elbow: Elbow) -> Result<[f64; 3], PumaOutOfReach> {
        let (px, py, pz) = (p.x, p.y, p.z - self.d1);
        let radius = px.hypot(py);
        if radius < self.d3.abs() || radius == 0.0 {
            return Err(PumaOutOfReach { wrist_centre: *p, distance: self.d3.abs() - radius });
        }
        let q1 = match arm {
            Arm::Right => py.atan2(px) + (self.d3 / radius).asin(),
            Arm::Left => py.atan2(px) + PI - (self.d3 / radius).asin(),
        };
        let sign = match (arm, elbow) {
            (Arm::Right, Elbow::Up) | (Arm::Left, Elbow::Down) => 1.0,
            _ => -1.0,
        };
        // Shoulder to wrist centre in the arm's plane, and its length.
        let horizontal = px * q1.cos() + py * q1.sin();
        let reach = horizontal.hypot(pz);
        let forearm = self.a3.hypot(self.d4);
        let cos_psi = (self.a2 * self.a2 - forearm * forearm + reach * reach) / (2.0 * self.a2 * reach);
        if !(-1.0..=1.0).contains(&cos_psi) {
            // The reachable wrist centres form a spherical shell about the shoulder:
            // the arm's plane reaches |a₂ ± forearm| and d₃ adds a lateral offset.
            let from_shoulder = reach.hypot(self.d3);
            let outer = (self.a2 + forearm).hypot(self.d3);
            let inner = (self.a2 - forearm).hypot(self.d3);
            let distance = (from_shoulder - outer).max(inner - from_shoulder);
            return Err(PumaOutOfReach { wrist_centre: *p, distance });
        }
        let q2 = pz.atan2(horizontal) + sign * cos_psi.acos();
        let num = q2.cos() * horizontal + q2.sin() * pz - self.a2;
        let den = q2.cos() * pz - q2.sin() * horizontal;
        let q3 = self.a3.atan2(self.d4) - num.atan2(den);
        Ok([wrap(q1), wrap(q2), wrap(q3)])
    }
}

/// An angle wrapped to [−π, π) (the Toolbox's `angdiff`).
fn wrap(angle: f64) -> f64 {
    (angle + PI).rem_euclid(2.0 * PI) - PI
}

/// Rotation of DH row `Rz(θ) Rx(α)`.
fn dh_rotation(theta: f64, alpha: f64) -> Matrix3<f64> {
    (Rotation3::from_axis_angle(&Vector3::z_axis(), theta) * Rotation3::from_axis_angle(&Vector3::x_axis(), alpha))
        .into_inner()
}

/// ZYZ Euler angles (φ, θ, ψ) of `r = Rz(φ) Ry(θ) Rz(ψ)`, the Toolbox's `tr2eul`
/// (θ ≥ 0, or θ ≤ 0 when `flip`; φ = 0 at the singularity θ = 0).
fn zyz_euler(r: &Matrix3<f64>, flip: bool) -> [f64; 3] {
    let singular = r[(0, 2)].abs() < 20.0 * f64::EPSILON && r[(1, 2)].abs() < 20.0 * f64::EPSILON;
    let phi = match (singular, flip) {
        (true, _) => 0.0,
        (false, false) => r[(1, 2)].atan2(r[(0, 2)]),
        (false, true) => (-r[(1, 2)]).atan2(-r[(0, 2)]),
    };
    let (sp, cp) = phi.sin_cos();
    let theta = (cp * r[(0, 2)] + sp * r[(1, 2)]).atan2(r[(2, 2)]);
    let psi = (-sp * r[(0, 0)] + cp * r[(1, 0)]).atan2(-sp * r[(0, 1)] + cp * r[(1, 1)]);
    [phi, theta, psi]
}

/// The joint angles \[rad\] that put the last link's frame (link 6, no tool) at
/// `x_base_link6` [base frame] in configuration `configuration`: joints 1–3 wrapped
/// to [−π, π), joints 4–6 in (−π, π]. Joint limits are not considered.
pub fn puma_ikine(
    geometry: &PumaGeometry,
    x_base_link6: &Transform,
    configuration: PumaConfiguration,
) -> Result<[f64; 6], PumaOutOfReach> {
    // d₅ = d₆ = 0: link 6's origin is the wrist centre.
    let [q1, q2, q3] = geometry.arm(&x_base_link6.translation, configuration.arm, configuration.elbow)?;
    let r_base_link3 = dh_rotation(q1, FRAC_PI_2) * dh_rotation(q2, 0.0) * dh_rotation(q3, -FRAC_PI_2);
    // Link 3 to link 6 is Rz(q₄) Ry(−q₅) Rz(q₆).
    let [q4, minus_q5, q6] =
        zyz_euler(&(r_base_link3.transpose() * x_base_link6.rotation), configuration.wrist == Wrist::Flipped);
    Ok([q1, q2, q3, q4, -minus_q5, q6])
}

/// [`puma_ikine`] in all eight configurations ([`PumaConfiguration::all`]'s order);
/// they share the wrist centre, so either all are in reach or none is.
pub fn puma_ikine_all(
    geometry: &PumaGeometry,
    x_base_link6: &Transform,
) -> Result<[(PumaConfiguration, [f64; 6]); 8], PumaOutOfReach> {
    let mut out = [(PumaConfiguration::all()[0], [0.0; 6]); 8];
    for (slot, configuration) in out.iter_mut().zip(PumaConfiguration::all()) {
        *slot = (configuration, puma_ikine(geometry, x_base_link6, configuration)?);
    }
    Ok(out)
}
