//! What makes an actuator's parameters sensible: the invariants the simulator relies
//! on (its clamps, divisions and energy ledger), checked once when a model is built
//! and when a simulator is made.

use thiserror::Error;

use super::{Actuator, Coulomb, DcMotor, Stribeck};

/// An actuator parameter that makes no sense (NaN, a negative friction, a zero
/// resistance, …).
#[derive(Debug, Error, Clone, PartialEq)]
#[error("{quantity} is {value}{}{unit}, expected {expected}", if unit.is_empty() { "" } else { " " })]
pub struct ActuatorError {
    /// Which parameter (`the DC motor's armature resistance`).
    pub quantity: &'static str,
    /// Its value.
    pub value: f64,
    /// Its unit (`Ω`), empty for a ratio.
    pub unit: &'static str,
    /// What it must be (`a positive finite number`).
    pub expected: &'static str,
}

/// What a parameter must be, and the check itself.
#[derive(Clone, Copy)]
enum Rule {
    /// Finite and ≠ 0.
    NonZero,
    /// Finite and ≥ 0.
    NonNegative,
    /// Finite and > 0.
    Positive,
    /// Finite and ≤ 0.
    NonPositive,
}

impl Rule {
    fn expected(self) -> &'static str {
        match self {
            Rule::NonZero => "a finite, non-zero number",
            Rule::NonNegative => "a finite number ≥ 0",
            Rule::Positive => "a finite number > 0",
            Rule::NonPositive => "a finite number ≤ 0",
        }
    }

    fn holds(self, value: f64) -> bool {
        value.is_finite()
            && match self {
                Rule::NonZero => value != 0.0,
                Rule::NonNegative => value >= 0.0,
                Rule::Positive => value > 0.0,
                Rule::NonPositive => value <= 0.0,
            }
    }
}

/// `Ok` if `value` obeys `rule`.
fn check(quantity: &'static str, value: f64, unit: &'static str, rule: Rule) -> Result<(), ActuatorError> {
    if rule.holds(value) {
        return Ok(());
    }
    Err(ActuatorError { quantity, value, unit, expected: rule.expected() })
}

/// Coulomb levels: the positive one ≥ 0, the negative one ≤ 0 (friction never drives).
fn check_levels(levels: &Coulomb, positive: &'static str, negative: &'static str) -> Result<(), ActuatorError> {
    check(positive, levels.positive, "N m or N", Rule::NonNegative)?;
    check(negative, levels.negative, "N m or N", Rule::NonPositive)
}

impl Stribeck {
    /// Checks that the static levels are signed like Coulomb levels and the Stribeck
    /// velocity is positive (it divides the joint speed).
    pub fn validate(&self) -> Result<(), ActuatorError> {
        check_levels(
            &self.static_levels,
            "the Stribeck static level for positive speed",
            "the Stribeck static level for negative speed",
        )?;
        check("the Stribeck velocity", self.velocity, "rad/s or m/s", Rule::Positive)
    }
}

impl DcMotor {
    /// A DC motor without voltage or current limits, if its constants make sense
    /// (see [`DcMotor::validate`]).
    pub fn new(
        resistance: f64,
        inductance: f64,
        torque_constant: f64,
        back_emf: f64,
    ) -> Result<DcMotor, ActuatorError> {
        let motor =
            DcMotor { resistance, inductance, torque_constant, back_emf, voltage_limit: None, current_limit: None };
        motor.validate()?;
        Ok(motor)
    }

    /// This motor with its supply voltage limited to ±`volts` \[V\] (> 0).
    pub fn with_voltage_limit(self, volts: f64) -> Result<DcMotor, ActuatorError> {
        check("the DC motor's voltage limit", volts, "V", Rule::Positive)?;
        Ok(DcMotor { voltage_limit: Some(volts), ..self })
    }

    /// This motor with its current limited to ±`amperes` \[A\] (> 0).
    pub fn with_current_limit(self, amperes: f64) -> Result<DcMotor, ActuatorError> {
        check("the DC motor's current limit", amperes, "A", Rule::Positive)?;
        Ok(DcMotor { current_limit: Some(amperes), ..self })
    }

    /// Checks R > 0 (it divides), L ≥ 0, k_t ≥ 0, k_e ≥ 0 and limits > 0, all finite:
    /// what [`DcMotor::saturate_voltage`], [`DcMotor::saturate_current`] and the
    /// current's equations need.
    pub fn validate(&self) -> Result<(), ActuatorError> {
        check("the DC motor's armature resistance", self.resistance, "Ω", Rule::Positive)?;
        check("the DC motor's armature inductance", self.inductance, "H", Rule::NonNegative)?;
        check("the DC motor's torque constant", self.torque_constant, "N m/A", Rule::NonNegative)?;
        check("the DC motor's back-EMF constant", self.back_emf, "V s/rad", Rule::NonNegative)?;
        if let Some(l) = self.voltage_limit {
            check("the DC motor's voltage limit", l, "V", Rule::Positive)?;
        }
        if let Some(l) = self.current_limit {
            check("the DC motor's current limit", l, "A", Rule::Positive)?;
        }
        Ok(())
    }
}

impl Actuator {
    /// Checks every parameter: a finite non-zero gear ratio, rotor inertia and viscous
    /// coefficients ≥ 0, Coulomb levels that oppose motion (positive ≥ 0, negative ≤
    /// 0), and the Stribeck and DC-motor parameters ([`Stribeck::validate`],
    /// [`DcMotor::validate`]). A model's builder and the simulator refuse an actuator
    /// that fails.
    pub fn validate(&self) -> Result<(), ActuatorError> {
        check("the gear ratio", self.gear_ratio, "", Rule::NonZero)?;
        check("the rotor inertia", self.rotor_inertia, "kg m²", Rule::NonNegative)?;
        check("the motor-side viscous friction", self.motor_viscous, "N m s/rad", Rule::NonNegative)?;
        check("the joint-side viscous friction", self.joint_viscous, "N m s/rad or N s/m", Rule::NonNegative)?;
        check_levels(
            &self.motor_coulomb,
            "the motor-side Coulomb level for positive speed",
            "the motor-side Coulomb level for negative speed",
        )?;
        check_levels(
            &self.joint_coulomb,
            "the joint-side Coulomb level for positive speed",
            "the joint-side Coulomb level for negative speed",
        )?;
        if let Some(s) = &self.stribeck {
            s.validate()?;
        }
        if let Some(m) = &self.motor {
            m.validate()?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_nonsensical_parameter_is_named() {
        let bad = |a: Actuator| a.validate().unwrap_err().to_string();
        assert!(Actuator::default().validate().is_ok());
        assert_eq!(
            bad(Actuator { rotor_inertia: -1e-4, ..Actuator::default() }),
            "the rotor inertia is -0.0001 kg m², expected a finite number ≥ 0"
        );
        assert_eq!(
            bad(Actuator { gear_ratio: f64::NAN, ..Actuator::default() }),
            "the gear ratio is NaN, expected a finite, non-zero number"
        );
        assert!(bad(Actuator { joint_viscous: -0.1, ..Actuator::default() }).starts_with("the joint-side viscous"));
        let pushing = Coulomb { positive: -0.2, negative: -0.3 };
        assert!(bad(Actuator { joint_coulomb: pushing, ..Actuator::default() }).starts_with("the joint-side Coulomb"));
        let stribeck = Stribeck { static_levels: Coulomb::symmetric(1.0), velocity: 0.0 };
        assert!(bad(Actuator { stribeck: Some(stribeck), ..Actuator::default() }).starts_with("the Stribeck velocity"));
        let motor = DcMotor::new(1.0, 0.0, 0.1, 0.1).unwrap();
        assert_eq!(
            DcMotor::new(0.0, 0.0, 0.1, 0.1).unwrap_err().to_string(),
            "the DC motor's armature resistance is 0 Ω, expected a finite number > 0"
        );
        assert!(motor.with_voltage_limit(-1.0).is_err());
        assert!(motor.with_current_limit(f64::NAN).is_err());
        let limited = DcMotor { current_limit: Some(-2.0), ..motor };
        assert!(
            bad(Actuator { motor: Some(limited), ..Actuator::default() }).starts_with("the DC motor's current limit")
        );
    }
}
