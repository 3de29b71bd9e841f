//! Actuators: the gearbox, rotor inertia, friction and DC motor between a command
//! and the joint (the chapter's example 5.2 and section 5.2.2).
//!
//! A gear ratio `r` maps joint speed to motor speed, `ω_m = r q̇` (sign allowed, as
//! the Robotics Toolbox's `G`). Seen from the joint: rotor inertia `r² I_m` (MuJoCo's
//! armature, added to D(q)), viscous friction `r² B_m + B_l`, Coulomb friction
//! `|r| T_c` (levels chosen by the sign of the joint velocity) plus the joint's own,
//! motor torque `r τ_m`.

mod dc_motor;
mod friction;
mod validate;

pub use dc_motor::DcMotor;
pub use friction::{Coulomb, Stribeck};
pub use validate::ActuatorError;

/// Everything between the command and one joint. The default is an ideal actuator:
/// ratio 1, no inertia, no friction, no motor (the command is the joint torque).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Actuator {
    /// Motor speed per joint speed, `ω_m = r q̇` (sign allowed).
    pub gear_ratio: f64,
    /// [kg m²] rotor inertia, motor side.
    pub rotor_inertia: f64,
    /// [N m s/rad] viscous friction, motor side (reflected as r² B_m).
    pub motor_viscous: f64,
    /// [N m s/rad or N s/m] viscous friction, joint side.
    pub joint_viscous: f64,
    /// [N m] Coulomb friction, motor side (reflected as |r| T_c).
    pub motor_coulomb: Coulomb,
    /// [N m or N] Coulomb friction, joint side.
    pub joint_coulomb: Coulomb,
    /// Optional Stribeck rise to static levels near rest (joint side).
    pub stribeck: Option<Stribeck>,
    /// The DC motor, if the joint is driven by one.
    pub motor: Option<DcMotor>,
}

impl Default for Actuator {
    fn default() -> Self {
        Self {
            gear_ratio: 1.0,
            rotor_inertia: 0.0,
            motor_viscous: 0.0,
            joint_viscous: 0.0,
            motor_coulomb: Coulomb::default(),
            joint_coulomb: Coulomb::default(),
            stribeck: None,
            motor: None,
        }
    }
}

impl Actuator {
    /// [kg m² or kg] the reflected rotor inertia r² I_m added to D(q)'s diagonal.
    #[inline]
    pub fn armature(&self) -> f64 {
        self.gear_ratio * self.gear_ratio * self.rotor_inertia
    }

    /// [N m s/rad] joint-side viscous coefficient r² B_m + B_l.
    #[inline]
    pub fn viscous(&self) -> f64 {
        self.gear_ratio * self.gear_ratio * self.motor_viscous + self.joint_viscous
    }

    /// [N m] joint-side Coulomb levels |r| T_c,motor + T_c,joint.
    #[inline]
    pub fn coulomb(&self) -> Coulomb {
        self.motor_coulomb.scaled(self.gear_ratio.abs()) + self.joint_coulomb
    }

    /// [N m] the joint-side Coulomb (and Stribeck) level for joint speed `qd` moving in
    /// `direction` (the sign of `qd`, or of the impending motion at rest).
    pub fn coulomb_level(&self, qd: f64, direction: f64) -> f64 {
        let kinetic = self.coulomb().level(direction);
        match self.stribeck {
            Some(s) => {
                let fs = s.static_levels.level(direction);
                kinetic + (fs - kinetic) * (-(qd / s.velocity).powi(2)).exp()
            }
            None => kinetic,
        }
    }

    /// [N m] the joint-side static band `[negative, positive]` a joint at rest can hold.
    pub fn static_band(&self) -> Coulomb {
        match self.stribeck {
            Some(s) => s.static_levels,
            None => self.coulomb(),
        }
    }

    /// [N m] the friction torque at joint speed `qd` (Robotics Toolbox convention: the
    /// torque the joint must supply to overcome it, zero at rest):
    /// `(r² B_m + B_l) q̇ + level(sign q̇)`.
    pub fn friction_torque(&self, qd: f64) -> f64 {
        self.viscous() * qd + self.coulomb_level(qd, qd)
    }

    /// Whether this actuator has any Coulomb or Stribeck friction (joints that can stick).
    pub fn has_coulomb(&self) -> bool {
        !self.coulomb().is_zero() || self.stribeck.is_some()
    }

    /// This actuator without Coulomb and Stribeck friction (the Toolbox's `nofriction()`).
    pub fn without_coulomb(&self) -> Actuator {
        Actuator { motor_coulomb: Coulomb::default(), joint_coulomb: Coulomb::default(), stribeck: None, ..*self }
    }

    /// This actuator without any friction (`nofriction(viscous=True)`).
    pub fn without_friction(&self) -> Actuator {
        Actuator { motor_viscous: 0.0, joint_viscous: 0.0, ..self.without_coulomb() }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn puma_joint_1() -> Actuator {
        // Robotics Toolbox Puma 560, joint 1.
        Actuator {
            gear_ratio: -62.6111,
            rotor_inertia: 2e-4,
            motor_viscous: 1.48e-3,
            motor_coulomb: Coulomb { positive: 0.395, negative: -0.435 },
            ..Actuator::default()
        }
    }

    #[test]
    fn reflection_follows_the_toolbox() {
        let a = puma_joint_1();
        let r: f64 = -62.6111;
        assert!((a.armature() - r * r * 2e-4).abs() < 1e-15);
        // Level chosen by the sign of the joint velocity even though G < 0.
        assert!((a.friction_torque(0.5) - (r * r * 1.48e-3 * 0.5 + r.abs() * 0.395)).abs() < 1e-12);
        assert!((a.friction_torque(-0.5) - (r * r * 1.48e-3 * -0.5 + r.abs() * -0.435)).abs() < 1e-12);
        assert_eq!(a.friction_torque(0.0), 0.0);
        assert_eq!(a.without_coulomb().friction_torque(0.0), 0.0);
        assert!((a.without_coulomb().friction_torque(1.0) - r * r * 1.48e-3).abs() < 1e-12);
    }

    #[test]
    fn stribeck_rises_to_the_static_level_at_rest() {
        let a = Actuator {
            joint_coulomb: Coulomb::symmetric(1.0),
            stribeck: Some(Stribeck { static_levels: Coulomb::symmetric(1.5), velocity: 0.1 }),
            ..Actuator::default()
        };
        assert!((a.coulomb_level(0.0, 1.0) - 1.5).abs() < 1e-15);
        assert!((a.coulomb_level(10.0, 1.0) - 1.0).abs() < 1e-12);
        assert!((a.coulomb_level(-0.1, -1.0) - (-1.0 - 0.5 * (-1.0f64).exp())).abs() < 1e-12);
    }

    #[test]
    fn dc_motor_exact_current_is_the_ode_solution() {
        let m = DcMotor {
            resistance: 2.0,
            inductance: 0.01,
            torque_constant: 0.1,
            back_emf: 0.1,
            voltage_limit: None,
            current_limit: None,
        };
        // Tiny explicit steps converge to the exact update.
        let (v, w, dt) = (12.0, 30.0, 0.004);
        let mut i = 0.5;
        let n = 400_000;
        for _ in 0..n {
            i += m.current_rate(v, i, w) * dt / n as f64;
        }
        assert!((m.exact_current(v, 0.5, w, dt) - i).abs() < 1e-5);
        assert!(!m.constants_disagree());
    }
}
