//! Commands and teleports in, one fixed step forward.

use bevy::ecs::change_detection::{DetectChanges, Ref};
use bevy::ecs::entity::Entity;
use bevy::ecs::system::{Local, Query, ResMut};
use bevy::log::warn;
use bevy::utils::Parallel;
use lagrange::Model;
use lagrange::simulate::Workspace;

use crate::clock::CoreStep;
use crate::{JointCommand, JointState, LagrangeWorld, RobotSimulation};

/// Applies each changed [`JointCommand`] and teleports each robot whose
/// [`JointState`] was written with other values than its simulated state.
pub(crate) fn apply_inputs(mut robots: Query<(Entity, &mut RobotSimulation, Ref<JointCommand>, &JointState)>) {
    for (entity, mut sim, command, joints) in &mut robots {
        if command.is_changed()
            && !command.0.is_empty()
            && let Err(e) = sim.set_commands(&command.0)
        {
            warn!("robot `{}` ({entity}): JointCommand not applied: {e}", sim.model().name());
        }
        if sim.differs_from(&joints.q, &joints.qd) {
            let (nq, nv) = (sim.model().nq(), sim.model().nv());
            if joints.q.len() == nq && joints.qd.len() == nv {
                sim.teleport(&joints.q, &joints.qd);
            } else {
                warn!(
                    "robot `{}` ({entity}): JointState has {} positions and {} velocities, expected {nq} and {nv}; ignored",
                    sim.model().name(),
                    joints.q.len(),
                    joints.qd.len()
                );
            }
        }
    }
}

/// Advances every robot by one fixed step: `substeps` core steps of
/// `Time<Fixed>::timestep() × time_scale / substeps` ([`crate::LagrangeClock`]). Alone (no [`LagrangeWorld`]), in parallel,
/// each thread stepping its robots in its own [`Workspace`] per model shape (a crowd's
/// step buffers stay in the threads' caches); in a world, every robot in turn at each
/// core step, with its contacts, then the world's bodies.
pub(crate) fn step_robots(
    step: CoreStep,
    mut physics: ResMut<LagrangeWorld>,
    mut robots: Query<&mut RobotSimulation>,
    workspaces: Local<Parallel<Vec<Workspace>>>,
) {
    let (substeps, dt, integrator) = (step.substeps(), step.dt(), step.settings.integrator);
    let Some((world, generation)) = physics.world_mut() else {
        robots.par_iter_mut().for_each(|mut sim| {
            workspaces.scope(|workspaces| {
                let workspace = workspace_for(workspaces, sim.model());
                sim.advance(integrator, dt, substeps, workspace);
            })
        });
        return;
    };
    for mut sim in &mut robots {
        sim.join(world, generation);
        sim.begin_step(integrator, dt);
    }
    for _ in 0..substeps {
        world.begin_step();
        for mut sim in &mut robots {
            sim.substep_in(world);
        }
        world.end_step();
    }
    for mut sim in &mut robots {
        sim.end_step(None);
    }
}

/// The workspace in `workspaces` that fits `model`, made (once per shape) if none does.
fn workspace_for<'a>(workspaces: &'a mut Vec<Workspace>, model: &Model) -> &'a mut Workspace {
    match workspaces.iter().position(|w| w.fits(model)) {
        Some(i) => &mut workspaces[i],
        None => {
            workspaces.push(Workspace::new(model));
            workspaces.last_mut().expect("just pushed")
        }
    }
}
