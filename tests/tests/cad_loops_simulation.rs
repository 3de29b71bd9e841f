//! The CAD exports with closed loops and coupled joints simulated as a user runs them:
//! the iCub wrist (two loops) and the iCub legs (a knee closure; its export's
//! impossible inertias repaired first), released at their export poses under their
//! tool's gravity, keep K + P and stay closed; the Panda's second finger follows the
//! first exactly. Our own SI four-bar (`assets/fourbar/`) swings under the first
//! generation's default gravity, which lies in its plane.

use lagrange::simulate::{Command, Integrator, SimState, Simulator};
use lagrange_cad::Description;
use lagrange_cad::check::{RepairKind, RepairOptions, repair};
use lagrange_cad::urdf::UrdfOptions;
use nalgebra::DVector;

const WRIST: &str = "sm2g_v2_icub_wrist_creo/IC_021_G_207_MECH.xml";
const LEGS: &str = "sm1g_icub_heidelberg01_legs_creo/LEGS_MECHANISM.xml";
const PANDA: &str = "urdf_panda_pybullet_placeholder_inertia/urdf/panda.urdf";

fn load(path: &std::path::Path) -> Description {
    lagrange_cad::load(path, &UrdfOptions::default()).unwrap_or_else(|e| panic!("{e}"))
}

/// Runs `description` from its initial state for `duration` \[s\] with Dormand–Prince
/// (rtol 1e-10); returns the largest relative K + P change, the largest closure
/// residual [m or rad] and how far the joints moved [rad or m].
fn release(name: &str, description: &Description, duration: f64) -> (f64, f64, f64) {
    let model = description.model().clone();
    let integrator = Integrator::DormandPrince { rtol: 1e-10, atol: 1e-12 };
    let mut sim = Simulator::new(model, integrator, 0.01).unwrap().without_source_friction();
    let mut state = SimState::new(description.initial_q.clone(), description.initial_qd.clone());
    sim.project_state(&mut state).unwrap();
    let q0 = state.q.clone();
    let e0 = sim.mechanical_energy(&state);
    let (mut energy, mut residual, mut moved) = (0.0_f64, 0.0_f64, 0.0_f64);
    // K + P relative to the energy that changes form: the largest kinetic energy seen.
    let mut largest_kinetic = 0.0_f64;
    let steps = (duration / 0.01).round() as usize;
    for _ in 0..steps {
        sim.step(&mut state).unwrap();
        let mut data = lagrange::Data::new(sim.model());
        largest_kinetic = largest_kinetic.max(lagrange::kinetic_energy(sim.model(), &mut data, &state.q, &state.qd));
        energy = energy.max((sim.mechanical_energy(&state) - e0).abs());
        residual = residual.max(sim.constraint_residual(&state));
        moved = moved.max((&state.q - &q0).amax());
    }
    let relative = energy / largest_kinetic.max(e0.abs()).max(f64::MIN_POSITIVE);
    eprintln!(
        "{name}: {duration} s, K + P within {relative:.1e} relative ({energy:.1e} J), residual {residual:.1e}, joints moved {moved:.3}"
    );
    (relative, residual, moved)
}

#[test]
fn the_icub_wrist_moves_with_both_loops_closed() {
    let wrist = load(&lagrange_test_support::kept(WRIST));
    assert_eq!(wrist.model().loops().len(), 2);
    let (energy, residual, moved) = release("iCub wrist", &wrist, 2.0);
    assert!(moved > 0.05, "the wrist moves under gravity ({moved} rad)");
    assert!(energy < 1e-6, "K + P within {energy:e}");
    assert!(residual < 1e-5, "closure residual {residual:e}");
}

#[test]
fn the_icub_legs_repaired_move_with_the_knee_closed() {
    let legs = load(&lagrange_test_support::kept(LEGS));
    let options = RepairOptions { repairs: RepairKind::ALL.to_vec(), ..RepairOptions::default() };
    let (robot, _) = repair(&legs.robot, &options).unwrap_or_else(|e| panic!("{e}"));
    let legs = Description { robot, ..legs };
    assert_eq!(legs.model().loops().len(), 1);
    let (energy, residual, moved) = release("iCub legs", &legs, 2.0);
    assert!(moved > 0.05, "the legs move under gravity ({moved} rad)");
    assert!(energy < 1e-6, "K + P within {energy:e}");
    assert!(residual < 1e-5, "closure residual {residual:e}");
}

#[test]
fn our_four_bar_swings_closed_under_the_first_generation_s_gravity() {
    let four_bar = load(&lagrange_test_support::repo_file("assets/fourbar/fourbar.xml"));
    let (energy, residual, moved) = release("SI four-bar", &four_bar, 2.0);
    assert!(moved > 0.5, "the linkage swings in its plane ({moved} rad)");
    assert!(energy < 1e-8, "K + P within {energy:e}");
    assert!(residual < 1e-9, "closure residual {residual:e}");
}

#[test]
fn the_panda_s_second_finger_follows_the_first_exactly() {
    let panda = load(&lagrange_test_support::kept(PANDA));
    let model = panda.model().clone();
    let [coupling] = model.couplings() else { panic!("one <mimic>: {:?}", model.couplings()) };
    assert_eq!(
        (coupling.spec.follower.as_str(), coupling.spec.leader.as_str()),
        ("panda_finger_joint2", "panda_finger_joint1")
    );
    let (follower, leader) = (coupling.follower_q, coupling.leader_q);
    let mut sim = Simulator::new(model.clone(), Integrator::Rk4, 1e-3).unwrap();
    // The first finger driven open and closed by a force; the second has none.
    let mut state = SimState::at_rest(DVector::from_iterator(
        model.nq(),
        (0..model.nq()).map(|i| if i == leader || i == follower { 0.02 } else { 0.0 }),
    ));
    sim.project_state(&mut state).unwrap();
    let mut worst = 0.0_f64;
    let (mut lowest, mut highest) = (f64::INFINITY, f64::NEG_INFINITY);
    for step in 0..2000 {
        let force = if (step / 500) % 2 == 0 { 5.0 } else { -5.0 };
        let mut commands = vec![Command::Torque(0.0); model.nv()];
        commands[coupling.leader] = Command::Torque(force);
        sim.set_commands(&commands).unwrap();
        sim.step(&mut state).unwrap();
        worst = worst.max((state.q[follower] - state.q[leader]).abs());
        lowest = lowest.min(state.q[leader]);
        highest = highest.max(state.q[leader]);
    }
    eprintln!(
        "Panda fingers: follower − leader ≤ {worst:.1e} m while the leader moved in [{lowest:.4}, {highest:.4}] m"
    );
    assert!(highest - lowest > 0.01, "the fingers move ({lowest} to {highest} m)");
    assert!(worst < 1e-12, "the follower is off its leader by {worst:e} m");
}
