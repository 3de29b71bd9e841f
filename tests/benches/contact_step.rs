//! One step of the Solo-12 quadruped standing on the ground on its four feet under joint
//! PD (the world: the robot's smooth step, contact detection against the ground with
//! parry3d, the contact solve): `cargo bench -p lagrange_tests --bench contact_step`.
//! `python3 tests/benches/mujoco_quadruped.py` times MuJoCo's `mj_step` for the same
//! URDF with a free joint added (tests/benches/README.md).

use criterion::{Criterion, criterion_group, criterion_main};
use lagrange::simulate::{Gains, Integrator, SimState};
use lagrange_rapier::scene::solo::standing_world;
use lagrange_rapier::world::World;

const DT: f64 = 1e-3;

/// The quadruped dropped in a crouch (HFE 0.8, KFE −1.6) under PD kp 5, kd 0.1 and
/// settled for 1 s: every collision shape against the ground and the others
/// (`feet_only` false), or only the four feet against the ground, as
/// `mujoco_quadruped.py` sets MuJoCo up.
fn standing(integrator: Integrator, feet_only: bool) -> (World, SimState) {
    let mut world = standing_world(DT, integrator, 0.25, Gains { kp: 5.0, kd: 0.1 }, feet_only).unwrap();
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
