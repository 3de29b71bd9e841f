//! One step of the Solo-12 quadruped standing on the ground on its four feet under joint
//! PD (the world: the robot's smooth step, contact detection against the ground with
//! parry3d, the contact solve): `cargo bench -p lagrange_tests --bench contact_step`.
//! `python3 tests/benches/mujoco_quadruped.py` times MuJoCo's `mj_step` for the same
//! URDF with a free joint added (tests/benches/README.md).

use criterion::{Criterion, criterion_group, criterion_main};
use lagrange::simulate::{Command, Controller, Gains, Integrator, SimState, Simulator};
use lagrange_cad::Surface;
use lagrange_cad::urdf::UrdfOptions;
use lagrange_rapier::collision::MeshMode;
use lagrange_rapier::contact::{Ground, RobotDetector};
use lagrange_rapier::world::World;
use nalgebra::DVector;

const DT: f64 = 1e-3;

/// The quadruped dropped in a crouch (HFE 0.8, KFE −1.6) and settled for 1 s: every
/// collision shape against the ground and the others (`feet_only` false), or only the
/// four feet against the ground, as `mujoco_quadruped.py` sets MuJoCo up.
fn standing(integrator: Integrator, feet_only: bool) -> (World, SimState) {
    let urdf = lagrange_test_support::repo_file("assets/example-robot-data/robots/solo_description/robots/solo12.urdf");
    let description = lagrange_cad::load(&urdf, &UrdfOptions::default()).unwrap().with_floating_base().unwrap();
    let model = description.model().clone();
    let mut q = lagrange::configuration::neutral(&model);
    q[2] = 0.25;
    for leg in 0..4 {
        q.rows_mut(7 + 3 * leg, 3).copy_from_slice(&[0.0, 0.8, -1.6]);
    }
    let mut simulator = Simulator::new(model.clone(), integrator, DT).unwrap();
    simulator.set_controller(Controller::Pd, &vec![Gains { kp: 5.0, kd: 0.1 }; model.nv()]).unwrap();
    let targets: Vec<Command> = (0..model.nv())
        .map(|k| model.scalar_q_index(k).map_or(Command::Torque(0.0), |i| Command::Position { q: q[i], qd: 0.0 }))
        .collect();
    simulator.set_commands(&targets).unwrap();
    let mut detector =
        RobotDetector::from_robot(&description.robot, &description.collision, MeshMode::ConvexHull).unwrap();
    detector.disable_pairs_touching_at(&model, &q);
    if feet_only {
        let feet: Vec<_> = detector.shapes().iter().filter(|s| s.link.ends_with("_FOOT")).cloned().collect();
        detector = RobotDetector::new(&model, feet, &[]).unwrap();
    }
    let mut world = World::new(DT, model.gravity()).unwrap();
    world.set_ground(Ground { height: 0.0, surface: Surface::DEFAULT }).unwrap();
    world.add_robot(simulator, SimState::new(q, DVector::zeros(model.nv())), detector).unwrap();
    for _ in 0..1000 {
        world.step().unwrap();
    }
    let settled = world.robots()[0].state().clone();
    (world, settled)
}

fn contact_step(c: &mut Criterion) {
    let mut group = c.benchmark_group("contact_step/solo12_standing");
    for (integrator, feet_only) in
        [(Integrator::SemiImplicitEuler, true), (Integrator::SemiImplicitEuler, false), (Integrator::Rk4, false)]
    {
        let (mut world, settled) = standing(integrator, feet_only);
        let contacts = world.robots()[0].contacts().len();
        let shapes = if feet_only { "feet only" } else { "all shapes" };
        eprintln!("solo12 standing, {}, {shapes}: {contacts} contact points", integrator.name());
        let mut steps = 0;
        group.bench_function(format!("{}, {shapes}", integrator.name()), |b| {
            b.iter(|| {
                // Back to the settled state every simulated second.
                steps += 1;
                if steps % 1000 == 0 {
                    *world.robot_mut(0).unwrap().state_mut() = settled.clone();
                }
                world.step().unwrap();
            })
        });
    }
    group.finish();
}

criterion_group!(benches, contact_step);
criterion_main!(benches);
