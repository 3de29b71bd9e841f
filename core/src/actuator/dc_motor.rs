//! The DC motor's electrical model (the chapter's example 5.2).

/// A permanent-magnet DC motor: `L di/dt = v − R i − k_e ω_m`, torque `k_t i`
/// (motor side). With `inductance = 0` the current is algebraic,
/// `i = (v − k_e ω_m) / R`, as in (5.13).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DcMotor {
    /// \[Ω\] armature resistance (> 0).
    pub resistance: f64,
    /// \[H\] armature inductance (≥ 0; 0 makes the current algebraic).
    pub inductance: f64,
    /// [N m/A] torque constant k_t.
    pub torque_constant: f64,
    /// [V s/rad] back-EMF constant k_e (equal to k_t in SI units for a real motor).
    pub back_emf: f64,
    /// \[V\] largest supply voltage magnitude, if limited.
    pub voltage_limit: Option<f64>,
    /// \[A\] largest current magnitude, if limited.
    pub current_limit: Option<f64>,
}

impl DcMotor {
    /// \[V\] the command saturated by the voltage limit.
    ///
    /// The limit must be positive and finite ([`DcMotor::validate`], which the model
    /// builder and the simulator apply); a negative or NaN one would make the clamp panic.
    pub fn saturate_voltage(&self, v: f64) -> f64 {
        self.voltage_limit.map_or(v, |l| {
            debug_assert!(l > 0.0, "voltage limit {l} V: DcMotor::validate refuses it");
            v.clamp(-l, l)
        })
    }

    /// \[A\] the current saturated by the current limit (positive and finite, as for
    /// [`DcMotor::saturate_voltage`]).
    pub fn saturate_current(&self, i: f64) -> f64 {
        self.current_limit.map_or(i, |l| {
            debug_assert!(l > 0.0, "current limit {l} A: DcMotor::validate refuses it");
            i.clamp(-l, l)
        })
    }

    /// \[A\] the steady current `(v − k_e ω_m) / R` at motor speed `omega_motor` [rad/s].
    pub fn algebraic_current(&self, voltage: f64, omega_motor: f64) -> f64 {
        (voltage - self.back_emf * omega_motor) / self.resistance
    }

    /// [A/s] `di/dt = (v − R i − k_e ω_m) / L` (for `inductance > 0`).
    pub fn current_rate(&self, voltage: f64, current: f64, omega_motor: f64) -> f64 {
        (voltage - self.resistance * current - self.back_emf * omega_motor) / self.inductance
    }

    /// \[A\] the exact current after `dt` \[s\] with voltage and motor speed held
    /// constant: `i∞ + (i − i∞) e^{−R dt / L}` (stable for any step).
    pub fn exact_current(&self, voltage: f64, current: f64, omega_motor: f64, dt: f64) -> f64 {
        let steady = self.algebraic_current(voltage, omega_motor);
        if self.inductance <= 0.0 {
            return steady;
        }
        steady + (current - steady) * (-self.resistance * dt / self.inductance).exp()
    }

    /// \[s\] electrical time constant L / R.
    pub fn time_constant(&self) -> f64 {
        self.inductance / self.resistance
    }

    /// Whether k_t ≠ k_e (relative 1e-6): such a motor creates or destroys energy.
    pub fn constants_disagree(&self) -> bool {
        (self.torque_constant - self.back_emf).abs() > 1e-6 * self.torque_constant.abs().max(self.back_emf.abs())
    }
}
