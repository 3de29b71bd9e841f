//! Transform interpolation: between two fixed steps a link's `Transform` lies between
//! their poses, equal to a step's pose at the step instants; off headless by default
//! and for a robot that opts out.

use std::time::Duration;

use crate::common::{app, until_spawned};
use bevy::prelude::*;
use bevy::time::TimeUpdateStrategy;
use bevy_lagrange::prelude::*;

/// Each fixed step's pose of the robot's link `LINK_BODY`, recorded inside the fixed
/// schedule right after the plugin wrote it.
#[derive(Resource, Default)]
struct StepPoses(Vec<Transform>);

const LINK_BODY: usize = 3;

fn record(links: Query<(&RobotLink, &Transform)>, mut poses: ResMut<StepPoses>) {
    for (link, transform) in &links {
        if link.body == LINK_BODY {
            poses.0.push(*transform);
        }
    }
}

/// The falling Puma's link `LINK_BODY`: a fixed step of 1 ms, frames of 0.5 ms (every
/// other frame takes a step), `plugin`'s interpolation; `opt_out` adds
/// [`NoInterpolation`]. Returns (frame's link transform, overstep fraction, steps
/// recorded) per frame.
fn run(plugin: LagrangePlugin, opt_out: bool) -> (Vec<(Transform, f32, usize)>, Vec<Transform>) {
    let mut app = app(plugin, 1e-3);
    app.insert_resource(TimeUpdateStrategy::ManualDuration(Duration::from_micros(500)));
    app.init_resource::<StepPoses>().add_systems(FixedUpdate, record.after(LagrangeSystems::Writeback));
    let robot = app.world_mut().spawn(BuiltinRobot("puma560".into())).id();
    if opt_out {
        app.world_mut().entity_mut(robot).insert(NoInterpolation);
    }
    until_spawned(&mut app, robot);
    let mut links = app.world_mut().query::<(&RobotLink, &Transform)>();
    let mut frames = Vec::new();
    for _ in 0..40 {
        app.update();
        let transform = *links.iter(app.world()).find(|(l, _)| l.body == LINK_BODY).unwrap().1;
        let overstep = app.world().resource::<Time<Fixed>>().overstep_fraction();
        frames.push((transform, overstep, app.world().resource::<StepPoses>().0.len()));
    }
    (frames, app.world().resource::<StepPoses>().0.clone())
}

#[test]
fn interpolated_links_lie_between_the_two_step_poses() {
    let (frames, steps) = run(LagrangePlugin::new().with_interpolation(true), false);
    let (mut at_steps, mut between) = (0, 0);
    for &(transform, s, n) in frames.iter().filter(|f| f.2 >= 2) {
        let (previous, current) = (steps[n - 2], steps[n - 1]);
        assert!(previous.translation != current.translation, "the arm falls");
        if s == 0.0 {
            // A step instant: the pose of the step before the last (one step behind).
            assert_eq!(transform, previous);
            at_steps += 1;
        } else {
            let want = previous.translation.lerp(current.translation, s);
            assert!(
                (transform.translation - want).length() < 1e-6,
                "{transform:?} at {s} between {previous:?} and {current:?}"
            );
            assert!(transform.rotation.angle_between(previous.rotation.slerp(current.rotation, s)) < 1e-5);
            between += 1;
        }
    }
    assert!(at_steps >= 15 && between >= 15, "{at_steps} step instants, {between} frames between");
}

#[test]
fn headless_by_default_and_opted_out_robots_show_the_step_poses() {
    for (plugin, opt_out) in [(LagrangePlugin::new(), false), (LagrangePlugin::new().with_interpolation(true), true)] {
        let (frames, steps) = run(plugin, opt_out);
        for &(transform, _, n) in frames.iter().filter(|f| f.2 >= 1) {
            assert_eq!(transform, steps[n - 1], "opt-out {opt_out}");
        }
    }
}
