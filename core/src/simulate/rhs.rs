//! The right-hand side of the equations of motion (5.26):
//! (D + r²I_m) q̈ = τ_actuator − F_v q̇ − F_c(q̇) − C q̇ − φ + Jᵀ f_ext + J_cᵀ λ,
//! with the motors' electrical equations, the loop closures' and couplings' forces J_cᵀ λ
//! ([`crate::constraint`]) and the energy ledger's rates.
//!
//! The state is one flat vector `[q, q̇, i, ledger]` and its rate the tangent vector
//! `[q̇, q̈, di/dt, ledger rates]` ([`super::layout`]); joints held by static friction
//! or by a stop are locked for the step (q̇ = q̈ = 0).

use nalgebra::{DMatrix, DVector};

use super::command::{Command, Controller, Gains};
use super::layout::Layout;
use crate::actuator::Actuator;
use crate::data::Data;
use crate::model::Model;
use crate::spatial::Force;

/// Number of ledger entries integrated with the state (see [`super::EnergyLedger`]).
pub(crate) const LEDGER: usize = 5;

/// Everything the right-hand side reads, fixed over a step.
pub(crate) struct Inputs<'a> {
    pub model: &'a Model,
    /// Per joint: the actuator with the source's joint friction merged in.
    pub actuators: &'a [Actuator],
    pub commands: &'a [Command],
    pub controller: Controller,
    pub gains: &'a [Gains],
    /// Per body, body frame: wrenches the environment applies.
    pub external: &'a [Force],
    pub has_external: bool,
    /// Per joint: held for this step.
    pub locked: &'a [bool],
    /// Per joint: the direction Coulomb friction opposes during this step.
    pub direction: &'a [f64],
    /// Motor currents are integrated with the state (otherwise held, updated exactly).
    pub coupled_current: bool,
}

/// Buffers of the right-hand side, allocated once.
#[derive(Clone, Debug)]
pub(crate) struct Scratch {
    pub data: Data,
    pub q: DVector<f64>,
    pub qd: DVector<f64>,
    /// [N m] joint torque from the actuators (after saturation).
    pub tau: DVector<f64>,
    /// [N m] friction torque.
    pub friction: DVector<f64>,
    /// \[A\] motor currents.
    pub current: DVector<f64>,
    /// [N m] net torque τ − friction.
    pub net: DVector<f64>,
    /// [rad/s²] accelerations.
    pub qdd: DVector<f64>,
    /// [N m] torque a locked joint's friction or stop must supply (see `f_needed`).
    pub holding: DVector<f64>,
}

impl Scratch {
    pub fn new(model: &Model) -> Self {
        let n = model.nv();
        Self {
            data: Data::new(model),
            q: DVector::zeros(model.nq()),
            qd: DVector::zeros(n),
            tau: DVector::zeros(n),
            friction: DVector::zeros(n),
            current: DVector::zeros(n),
            net: DVector::zeros(n),
            qdd: DVector::zeros(n),
            holding: DVector::zeros(n),
        }
    }
}

/// Evaluates the rate `dx = f(x)`; fills `scratch` with the torques, currents and
/// accelerations.
pub(crate) fn evaluate(inputs: &Inputs, s: &mut Scratch, x: &DVector<f64>, dx: &mut DVector<f64>) {
    let model = inputs.model;
    let n = model.nv();
    let layout = Layout::new(model);
    s.q.copy_from(&x.rows(0, layout.nq));
    s.qd.copy_from(&x.rows(layout.qd(0), n));
    for k in 0..n {
        if inputs.locked[k] {
            s.qd[k] = 0.0;
        }
    }
    let mut rates = [0.0; LEDGER];
    actuator_torques(inputs, s, x, dx, &mut rates, &layout);
    for k in 0..n {
        let a = &inputs.actuators[k];
        let qd = s.qd[k];
        s.friction[k] =
            if inputs.locked[k] { 0.0 } else { a.viscous() * qd + a.coulomb_level(qd, inputs.direction[k]) };
        s.net[k] = s.tau[k] - s.friction[k];
        rates[2] += s.friction[k] * qd;
    }
    accelerations(inputs, s);
    if inputs.has_external {
        rates[4] += external_power(inputs, s);
    }
    for k in 0..n {
        dx[k] = s.qd[k];
        dx[n + k] = s.qdd[k];
    }
    for (j, r) in rates.iter().enumerate() {
        dx[3 * n + j] = *r;
    }
}

/// Joint torques from the commands, motor currents and their rates into `dx`,
/// electrical and mechanical powers into `rates`.
fn actuator_torques(
    inputs: &Inputs,
    s: &mut Scratch,
    x: &DVector<f64>,
    dx: &mut DVector<f64>,
    rates: &mut [f64],
    layout: &Layout,
) {
    let model = inputs.model;
    let n = model.nv();
    let mut any_target = false;
    for k in 0..n {
        let a = &inputs.actuators[k];
        let r = a.gear_ratio;
        let omega_motor = r * s.qd[k];
        dx[2 * n + k] = 0.0;
        s.current[k] = 0.0;
        let tau = match (inputs.commands[k], a.motor) {
            (Command::Torque(t), _) => t,
            (Command::Current(i), Some(m)) => {
                let i = m.saturate_current(i);
                s.current[k] = i;
                r * m.torque_constant * i
            }
            (Command::Voltage(v), Some(m)) => {
                let v = m.saturate_voltage(v);
                let i = if m.inductance > 0.0 {
                    let i = x[layout.current(k)];
                    if inputs.coupled_current {
                        let mut rate = m.current_rate(v, i, omega_motor);
                        if m.current_limit.is_some_and(|l| i.abs() >= l && rate * i > 0.0) {
                            rate = 0.0;
                        }
                        dx[2 * n + k] = rate;
                        rates[0] += (m.resistance * i + m.inductance * rate + m.back_emf * omega_motor) * i;
                    } else {
                        rates[0] += v * i;
                    }
                    i
                } else {
                    let i = m.saturate_current(m.algebraic_current(v, omega_motor));
                    rates[0] += (m.resistance * i + m.back_emf * omega_motor) * i;
                    i
                };
                s.current[k] = i;
                rates[1] += m.resistance * i * i;
                r * m.torque_constant * i
            }
            (Command::Position { .. } | Command::Velocity(_), _) => {
                any_target = true;
                0.0
            }
            // A current or voltage command on a joint without a motor is refused by
            // the simulator before it gets here.
            (Command::Current(_) | Command::Voltage(_), None) => 0.0,
        };
        s.tau[k] = tau;
    }
    if any_target {
        controller_torques(inputs, s);
    }
    for k in 0..n {
        if let Some(limit) = model.dof_joint(k).effort_limit {
            // Effort limits are positive and finite (the builder's `validate_joint`,
            // checked again by `Simulator::new`), so the clamp cannot panic.
            debug_assert!(limit > 0.0 && limit.is_finite());
            s.tau[k] = s.tau[k].clamp(-limit, limit);
        }
        let electrical = matches!(inputs.commands[k], Command::Voltage(_));
        if !electrical {
            rates[3] += s.tau[k] * s.qd[k];
        }
    }
}

/// The controller's torques on the joints whose command is a target.
fn controller_torques(inputs: &Inputs, s: &mut Scratch) {
    let model = inputs.model;
    let n = model.nv();
    // Reference accelerations: kp e + kd ė on target joints, zero elsewhere.
    for k in 0..n {
        let g = inputs.gains[k];
        s.net[k] = match inputs.commands[k] {
            // Targets are refused on coordinates of spherical and free-flyer joints
            // (`Simulator::set_command`), so the position index exists.
            Command::Position { q, qd } => {
                g.kp * (q - model.scalar_q_index(k).map_or(q, |i| s.q[i])) + g.kd * (qd - s.qd[k])
            }
            Command::Velocity(v) => g.kd * (v - s.qd[k]),
            _ => 0.0,
        };
    }
    match inputs.controller {
        Controller::Pd => {
            for k in 0..n {
                if inputs.commands[k].is_target() {
                    s.tau[k] = s.net[k];
                }
            }
        }
        Controller::ComputedTorque => {
            // τ = D q̈_ref + C q̇ + φ + friction: RNEA at (q, q̇, q̈_ref) includes D's armature.
            let tau = crate::rnea(model, &mut s.data, &s.q, &s.qd, &s.net);
            for k in 0..n {
                if inputs.commands[k].is_target() {
                    let a = &inputs.actuators[k];
                    s.tau[k] = tau[k] + a.viscous() * s.qd[k] + a.coulomb_level(s.qd[k], s.qd[k]);
                }
            }
        }
    }
}

/// q̈ from the net torques by ABA, the locked joints held (q̈ = 0 there, [`crate::aba_locked`]).
/// Loop closures and couplings then correct q̈ ([`crate::constraint`]). For locked
/// joints `holding` receives the torque their friction or stop supplies.
fn accelerations(inputs: &Inputs, s: &mut Scratch) {
    let model = inputs.model;
    let any_locked = inputs.locked.iter().any(|&l| l);
    let external = inputs.has_external.then_some(inputs.external);
    let qdd = if any_locked {
        crate::aba_locked(model, &mut s.data, &s.q, &s.qd, &s.net, external, inputs.locked)
    } else if let Some(external) = external {
        crate::aba_with_external(model, &mut s.data, &s.q, &s.qd, &s.net, external)
    } else {
        crate::aba(model, &mut s.data, &s.q, &s.qd, &s.net)
    };
    s.qdd.copy_from(qdd);
    // Holding torque: what friction (or the stop) must supply so that q̈ₖ = 0, the net
    // torque less what the joint must transmit: f = τ − (D q̈ + bias)ₖ.
    for (k, &locked) in inputs.locked.iter().enumerate() {
        s.holding[k] = if locked { s.net[k] - s.data.tau[k] } else { 0.0 };
    }
    if model.has_constraints() {
        crate::constraint::enforce(model, &mut s.data, &s.q, &s.qd, &mut s.qdd, Some(inputs.locked));
        // The closures' correction Δq̈ changes what a locked joint transmits by
        // (D Δq̈)ₖ, and their forces (Jᵀ λ)ₖ act on it too.
        let data = &s.data;
        for (k, _) in inputs.locked.iter().enumerate().filter(|(_, l)| **l) {
            let d_step: f64 =
                data.mass_matrix.row(k).iter().zip(data.constraints.step.iter()).map(|(d, s)| d * s).sum();
            s.holding[k] -= d_step - data.constraints.forces[k];
        }
    }
}

/// Columns `k` of `m⁻¹` for every `k` with `wanted[k]`, written to the same columns of
/// `out` (`column` is scratch); `m` is factorised once, in place. No allocation.
pub(crate) fn inverse_columns(
    m: &mut DMatrix<f64>,
    wanted: &[bool],
    out: &mut DMatrix<f64>,
    column: &mut DVector<f64>,
) {
    let n = column.len();
    let matrix = std::mem::take(m);
    let Some(cholesky) = nalgebra::Cholesky::new(matrix) else {
        out.fill(f64::NAN);
        *m = DMatrix::zeros(n, n);
        return;
    };
    for (k, _) in wanted.iter().enumerate().filter(|(_, w)| **w) {
        column.fill(0.0);
        column[k] = 1.0;
        cholesky.solve_mut(column);
        out.column_mut(k).copy_from(column);
    }
    *m = cholesky.unpack();
}

/// \[W\] power of the external wrenches: Σ f_ext,i · vᵢ (body frames), from the
/// velocities the last ABA or RNEA left in `data.v`.
fn external_power(inputs: &Inputs, s: &Scratch) -> f64 {
    (1..inputs.model.n_bodies()).map(|i| s.data.v[i].dot(&inputs.external[i])).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spd() -> DMatrix<f64> {
        let a = DMatrix::from_fn(4, 4, |i, j| ((i * 7 + j * 3) as f64).sin());
        &a * a.transpose() + DMatrix::identity(4, 4)
    }

    #[test]
    fn inverse_columns_are_the_inverse_columns() {
        let m = spd();
        let inverse = m.clone().try_inverse().unwrap();
        let wanted = [true, false, true, true];
        let (mut work, mut out, mut column) = (m.clone(), DMatrix::zeros(4, 4), DVector::zeros(4));
        inverse_columns(&mut work, &wanted, &mut out, &mut column);
        for (k, &w) in wanted.iter().enumerate() {
            if w {
                assert!((out.column(k) - inverse.column(k)).amax() < 1e-12, "column {k}");
            }
        }
    }
}
