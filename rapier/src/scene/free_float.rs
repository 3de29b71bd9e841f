//! `free-float`: the Solo-12 floating in zero gravity, its base spinning and drifting,
//! its joints driven by torques; the total momentum over [`DURATION`].
//!
//! From the crouch at the origin with the base velocity [`BASE_VELOCITY`] and
//! [`BASE_ANGULAR_VELOCITY`] (base axes), every joint k is driven by
//! τ_k(t) = [`AMPLITUDE`] sin(2π [`FREQUENCY`] t + k) (the same on both sides, at the
//! start of each step). The joint torques are internal: the linear momentum and the
//! angular momentum about the centre of mass are conserved. Compared every
//! [`SAMPLE`]: both sides' momentum against its start value (ours conserved to the
//! integrator's precision) and against each other.

use lagrange::simulate::{Command, Integrator, SimState, Simulator};
use lagrange::{CentroidalMomentum, Model};
use nalgebra::{DVector, Vector3};

use super::twin::twin;
use super::{Check, SceneError, SceneReport, momentum, solo};
use crate::collision::MeshMode;
use crate::compare::comparison_model;
use crate::contact::RobotDetector;
use crate::world::World;

/// \[s\] the step of both sides.
pub const DT: f64 = 1e-3;
/// \[s\] simulated time.
pub const DURATION: f64 = 1.0;
/// \[s\] the momentum is compared at this interval.
pub const SAMPLE: f64 = 0.1;
/// [N m] amplitude of the joint torques.
pub const AMPLITUDE: f64 = 0.005;
/// \[Hz\] their frequency.
pub const FREQUENCY: f64 = 2.0;
/// \[m/s\] the base's initial velocity, base axes.
pub const BASE_VELOCITY: [f64; 3] = [0.2, -0.1, 0.05];
/// \[rad/s\] the base's initial angular velocity, base axes.
pub const BASE_ANGULAR_VELOCITY: [f64; 3] = [0.5, -0.3, 1.0];
/// Our momentum's largest change over the run, relative to its size at the start:
/// RK4's global error, of order (|q̇|max dt)⁴ = (5.3 rad/s × 1e-3 s)⁴ ≈ 8e-10 (the
/// joints reach 5.3 rad/s).
pub const OURS_DRIFT_TOLERANCE: f64 = 1e-9;
/// The largest difference between rapier's momentum and ours, relative to the size at
/// the start: rapier's state is `f32` (1.2e-7 relative per operation, its bodies'
/// velocities summed over 13 bodies and 1000 steps), and its semi-implicit Euler with the
/// Coriolis and gyroscopic terms linearized over each substep does not conserve
/// momentum exactly: O(dt |q̇|) per unit time, here dt × 1 rad/s = 1e-3.
pub const AGREEMENT_TOLERANCE: f64 = 1e-3;

/// The integrator of our side (no contact here: a fourth-order one conserves what it
/// should to round-off).
const INTEGRATOR: Integrator = Integrator::Rk4;

/// The joint torques at time `t` \[s\] (zero on the free-flyer).
fn torques(model: &Model, t: f64) -> DVector<f64> {
    DVector::from_fn(model.nv(), |v, _| match model.scalar_q_index(v) {
        Some(_) => AMPLITUDE * (2.0 * std::f64::consts::PI * FREQUENCY * t + v as f64).sin(),
        None => 0.0,
    })
}

/// Runs the scene on both sides.
pub fn run() -> Result<SceneReport, SceneError> {
    let description = solo::load()?;
    let model = comparison_model(description.model()).with_gravity(Vector3::zeros());
    let q0 = solo::crouch(&description, 0.0);
    let mut qd0 = DVector::zeros(model.nv());
    qd0.fixed_rows_mut::<3>(0).copy_from_slice(&BASE_VELOCITY);
    qd0.fixed_rows_mut::<3>(3).copy_from_slice(&BASE_ANGULAR_VELOCITY);

    let mut world = World::new(DT, Vector3::zeros())?;
    let simulator = Simulator::new(model.clone(), INTEGRATOR, DT)?;
    let mut detector = RobotDetector::from_robot(&description.robot, &description.collision, MeshMode::ConvexHull)?;
    // The base's and upper legs' hulls overlap by design; the legs meet nothing else.
    detector.disable_pairs_touching_at(&model, &q0);
    world.add_robot(simulator, SimState::new(q0.clone(), qd0.clone()), detector)?;
    let (mut robot, _) = twin(&description, &model, DT, &q0, &qd0)?;

    let h0 = momentum::ours(&model, &q0, &qd0);
    let h0_rapier = momentum::rapier(&robot);
    let (scale_linear, scale_angular) = (h0.linear.norm(), h0.angular.norm());
    let relative = |a: &CentroidalMomentum, b: &CentroidalMomentum| {
        [(a.linear - b.linear).norm() / scale_linear, (a.angular - b.angular).norm() / scale_angular]
    };
    let mut worst = Worst::default();
    worst.record(&relative(&h0_rapier, &h0), &[0.0; 2], &[0.0; 2]);
    let steps = (DURATION / DT).round() as usize;
    let every = (SAMPLE / DT).round() as usize;
    for step in 1..=steps {
        let tau = torques(&model, (step - 1) as f64 * DT);
        let ours = world.robot_mut(0).expect("added");
        let commands: Vec<Command> = tau.iter().map(|t| Command::Torque(*t)).collect();
        ours.simulator_mut().set_commands(&commands)?;
        world.step()?;
        robot.set_torques(&tau)?;
        robot.step()?;
        if step % every == 0 {
            let state = world.robots()[0].state();
            let h_ours = momentum::ours(&model, &state.q, &state.qd);
            let h_rapier = momentum::rapier(&robot);
            worst.record(&relative(&h_rapier, &h_ours), &relative(&h_ours, &h0), &relative(&h_rapier, &h0_rapier));
        }
    }
    let start = [(scale_linear, h0_rapier.linear.norm()), (scale_angular, h0_rapier.angular.norm())];
    let mut checks = Vec::new();
    for (i, (name, symbol, unit)) in
        [("linear momentum", "p", "kg m/s"), ("angular momentum about the centre of mass", "L", "kg m²/s")]
            .into_iter()
            .enumerate()
    {
        checks.push(Check {
            quantity: format!("{name}: our largest change / |{symbol}₀| (rapier's own shown)"),
            unit: "1",
            ours: worst.ours_drift[i],
            rapier: worst.rapier_drift[i],
            error: worst.ours_drift[i],
            tolerance: OURS_DRIFT_TOLERANCE,
            judged: "ours; RK4's (|q̇| dt)⁴",
        });
        checks.push(Check {
            quantity: format!(
                "{name}: largest |{symbol}_rapier − {symbol}_ours| / |{symbol}₀| (|{symbol}₀| in {unit} shown)"
            ),
            unit: "1",
            ours: start[i].0,
            rapier: start[i].1,
            error: worst.difference[i],
            tolerance: AGREEMENT_TOLERANCE,
            judged: "over the samples; f32 and rapier's linearized velocity terms, O(dt |q̇|)",
        });
    }
    Ok(SceneReport {
        scene: "free-float",
        setup: format!(
            "Solo-12 floating in zero gravity from its crouch, base v = {BASE_VELOCITY:?} m/s, ω = {BASE_ANGULAR_VELOCITY:?} rad/s \
             (base axes), joint torques {AMPLITUDE} sin(2π {FREQUENCY} t + k) N m; {DURATION} s at dt = {DT} s \
             (ours: RK4; rapier: 4 substeps), momentum every {SAMPLE} s"
        ),
        checks,
        notes: Vec::new(),
    })
}

/// The largest relative differences seen: [linear, angular].
#[derive(Default)]
struct Worst {
    /// Rapier against ours.
    difference: [f64; 2],
    /// Ours against our start.
    ours_drift: [f64; 2],
    /// Rapier's against its start.
    rapier_drift: [f64; 2],
}

impl Worst {
    fn record(&mut self, difference: &[f64; 2], ours: &[f64; 2], rapier: &[f64; 2]) {
        for (worst, seen) in
            [(&mut self.difference, difference), (&mut self.ours_drift, ours), (&mut self.rapier_drift, rapier)]
        {
            for (w, s) in worst.iter_mut().zip(seen) {
                *w = w.max(*s);
            }
        }
    }
}
