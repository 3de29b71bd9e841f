//! The simulation every imported model must survive, shared by the `urdf_simulate`
//! and `robot_toml_simulate` fuzz targets and the corpus replay of
//! `cad_import/tests/fuzz_corpus.rs` (all include this file with `#[path]`).
//!
//! A model the importer accepts must be accepted by [`Simulator::new`] (the builder
//! and the simulator check the same invariants), and a few dozen steps of every
//! integrator, under zero torque, under position and velocity commands (PD and
//! computed torque), under voltage and current commands on the joints with a DC motor,
//! with joints started on their stops and moving, and with an external wrench, must
//! end in `Ok` or a [`lagrange::simulate::SimError`], never a panic.

use lagrange::simulate::{Command, Controller, Gains, Integrator, SimState, Simulator};
use lagrange::{Force, Model};
use nalgebra::{DVector, Vector3};

/// Steps per run.
const STEPS: usize = 30;

/// Runs `model` through every integrator and command kind; panics on what must not
/// happen (the simulator refusing an imported model, or a panic inside it).
pub fn simulate_imported(model: &Model) {
    let integrators =
        [Integrator::SemiImplicitEuler, Integrator::Rk4, Integrator::DormandPrince { rtol: 1e-6, atol: 1e-9 }];
    for integrator in integrators {
        let new = || match Simulator::new(model.clone(), integrator, 1e-3) {
            Ok(sim) => sim,
            Err(e) => panic!("an imported model is refused by the simulator: {e}"),
        };
        run(&mut new(), model, None);
        for controller in [Controller::Pd, Controller::ComputedTorque] {
            let mut sim = new();
            let gains = vec![Gains { kp: 100.0, kd: 20.0 }; model.nv()];
            sim.set_controller(controller, &gains).expect("one gain per joint");
            // Targets on the joints with one degree of freedom (a floating base takes torques only).
            for k in (0..model.nv()).filter(|&k| model.scalar_q_index(k).is_some()) {
                let command = if k % 2 == 0 { Command::Position { q: 0.3, qd: 0.0 } } else { Command::Velocity(-0.5) };
                sim.set_command(k, command).expect("a joint index");
            }
            run(&mut sim, model, None);
        }
        if model.joints().iter().any(|j| j.actuator.motor.is_some()) {
            for drive in [Command::Voltage(12.0), Command::Current(-3.0)] {
                let mut sim = new();
                for (k, joint) in model.joints().iter().enumerate() {
                    if joint.actuator.motor.is_some() {
                        sim.set_command(model.idx_v(k), drive).expect("a joint with a motor");
                    }
                }
                run(&mut sim, model, None);
            }
        }
        if let Some(frame) = model.frames().len().checked_sub(1) {
            let wrench = Force::new(Vector3::new(0.0, 0.3, 1.0), Vector3::new(2.0, -1.0, 0.5));
            run(&mut new(), model, Some((frame, wrench)));
        }
    }
}

/// [`STEPS`] steps from a state with each limited joint on its upper stop (a floating
/// base at the origin) and every coordinate moving; an error ends the run.
fn run(sim: &mut Simulator, model: &Model, wrench: Option<(usize, Force)>) {
    if let Some((frame, wrench)) = wrench {
        sim.add_external_wrench(frame, wrench);
    }
    let mut q = lagrange::configuration::neutral(model);
    for (k, joint) in model.joints().iter().enumerate().filter(|(_, j)| j.kind.is_scalar()) {
        q[model.idx_q(k)] = joint.limits.filter(|l| l.enforced).map_or(0.1, |l| l.upper);
    }
    let mut state = SimState::new(q, DVector::from_element(model.nv(), 1.0));
    for _ in 0..STEPS {
        if sim.step(&mut state).is_err() {
            return;
        }
    }
}
