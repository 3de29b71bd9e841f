//! A [`LinkDrag`] pulls its link with a spring: the joints feel Jᵀ F (checked against
//! the core simulator driven by those joint torques), and removing it lets go. With
//! [`LagrangeDragPlugin`], a primary-button drag starting on a link's mesh grabs the
//! hit point and letting go removes the spring.

use bevy::math::DVec3;
use bevy::prelude::*;
use bevy_lagrange::prelude::*;
use lagrange::simulate::{Command, Integrator, SimState, Simulator};
use nalgebra::{DVector, Vector3};

use crate::common::{app, until_spawned};

/// The dragged UR5 body (`forearm_link`) and the grabbed point in its frame \[m\].
const BODY: usize = 3;
const POINT: DVec3 = DVec3::new(0.05, -0.02, 0.3);

/// A paused UR5 (semi-implicit Euler, 1 ms, one substep) spawned moving at q0, q̇0,
/// its root's global transform propagated.
fn paused_ur5(app: &mut App) -> Entity {
    app.world_mut().resource_mut::<LagrangeClock>().paused = true;
    let handle = app.world().resource::<AssetServer>().load("ur5/ur5_robot.urdf");
    let joints = JointState { q: vec![0.3, -1.0, 1.2, -0.5, 0.4, 0.2], qd: vec![0.4, -0.3, 0.2, 0.5, -0.6, 0.1] };
    let robot = app.world_mut().spawn((Robot(handle), joints)).id();
    until_spawned(app, robot);
    app.update();
    robot
}

fn ur5_app() -> App {
    app(LagrangePlugin::new().with_integrator(Integrator::SemiImplicitEuler), 1e-3)
}

/// Bevy's y-up world → the URDF's z-up model frame, for a robot at the origin (its
/// root turns model +z to Bevy +y): (x, y, z) ↦ (x, −z, y).
fn bevy_to_model(p: Vec3) -> Vector3<f64> {
    Vector3::new(f64::from(p.x), -f64::from(p.z), f64::from(p.y))
}

#[test]
fn a_link_drag_applies_its_spring_force_as_joint_torques_j_transpose_f() {
    let mut app = ur5_app();
    let robot = paused_ur5(&mut app);
    let target = Vec3::new(0.3, 0.8, 0.2);
    let drag = LinkDrag { body: BODY, point_in_body: POINT, target, stiffness: 120.0, damping: 15.0 };
    app.world_mut().entity_mut(robot).insert(drag);
    app.update();

    // The pull, computed here from the state at the step's start.
    let sim = app.world().get::<RobotSimulation>(robot).unwrap();
    let start = sim.state().clone();
    let model = sim.model().clone();
    let pull = *sim.drag_pull().expect("the drag pulls");
    assert_eq!(pull.body, BODY);
    // The target passes through Bevy's f32 transforms: equal to f32 precision.
    assert!((pull.target - bevy_to_model(target)).norm() < 1e-6, "target {} in the model frame", pull.target);
    let mut data = lagrange::Data::new(&model);
    lagrange::forward_kinematics(&model, &mut data, &start.q);
    let point = data.x_world_body[BODY].transform_point(&Vector3::new(POINT.x, POINT.y, POINT.z));
    assert!((pull.point - point).norm() < 1e-15, "the grabbed point {} vs {point}", pull.point);
    lagrange::point_jacobian(&model, &mut data, BODY, &point);
    let j = data.jacobian.fixed_rows::<3>(0).into_owned();
    let velocity = &j * &start.qd;
    let force = 120.0 * (pull.target - point) - 15.0 * velocity;
    assert!((pull.force - force).norm() <= 1e-12 * force.norm(), "F {} vs {force}", pull.force);
    let torques: DVector<f64> = j.transpose() * force;
    // Within the joints' effort limits, which the core's torque commands are held to.
    for (k, joint) in model.joints().iter().enumerate() {
        let limit = joint.effort_limit.unwrap_or(f64::INFINITY);
        assert!(torques[k].abs() < limit, "joint {k}: Jᵀ F = {} N m beyond its limit {limit}", torques[k]);
    }
    assert!(torques.norm() > 10.0, "a pull worth testing: Jᵀ F = {torques}");

    // One step in the plugin, one in the core with the joint torques Jᵀ F.
    app.world_mut().resource_mut::<LagrangeClock>().step_once();
    app.update();
    let plugin = app.world().get::<RobotSimulation>(robot).unwrap().state().clone();
    let mut core = Simulator::new(model, Integrator::SemiImplicitEuler, 1e-3).unwrap();
    core.set_commands(&torques.iter().map(|t| Command::Torque(*t)).collect::<Vec<_>>()).unwrap();
    let mut state = SimState::new(start.q.clone(), start.qd.clone());
    core.step(&mut state).unwrap();
    assert!((&plugin.qd - &start.qd).norm() > 1e-3, "the step moved the arm");
    assert!((&plugin.qd - &state.qd).norm() < 1e-12, "q̇ {} vs {}", plugin.qd, state.qd);
    assert!((&plugin.q - &state.q).norm() < 1e-14, "q {} vs {}", plugin.q, state.q);

    // Without the spring the same step differs: the torques were felt.
    let mut free = Simulator::new(core.shared_model().clone(), Integrator::SemiImplicitEuler, 1e-3).unwrap();
    let mut alone = SimState::new(start.q.clone(), start.qd.clone());
    free.step(&mut alone).unwrap();
    assert!((&plugin.qd - &alone.qd).norm() > 1e-3, "the spring changed q̇ by {}", (&plugin.qd - &alone.qd).norm());
}

#[test]
fn removing_the_drag_lets_go() {
    let mut app = ur5_app();
    let robot = paused_ur5(&mut app);
    let drag = LinkDrag { body: BODY, point_in_body: POINT, target: Vec3::ONE, stiffness: 500.0, damping: 0.0 };
    app.world_mut().entity_mut(robot).insert(drag);
    app.update();
    assert!(app.world().get::<RobotSimulation>(robot).unwrap().drag_pull().is_some());
    app.world_mut().entity_mut(robot).remove::<LinkDrag>();
    app.update();
    let sim = app.world().get::<RobotSimulation>(robot).unwrap();
    assert!(sim.drag_pull().is_none(), "let go");
    let start = sim.state().clone();
    let mut core = Simulator::new(sim.simulator().shared_model().clone(), Integrator::SemiImplicitEuler, 1e-3).unwrap();
    app.world_mut().resource_mut::<LagrangeClock>().step_once();
    app.update();
    let mut state = SimState::new(start.q, start.qd);
    core.step(&mut state).unwrap();
    let plugin = app.world().get::<RobotSimulation>(robot).unwrap().state();
    assert_eq!(plugin.qd, state.qd, "no force left: the same step as the core's, bit for bit");
}

#[test]
fn a_drag_on_the_base_or_past_the_last_body_pulls_nothing() {
    let mut app = ur5_app();
    let robot = paused_ur5(&mut app);
    for body in [0, 99] {
        let drag = LinkDrag { body, point_in_body: POINT, target: Vec3::ONE, stiffness: 500.0, damping: 0.0 };
        app.world_mut().entity_mut(robot).insert(drag);
        app.update();
        assert!(app.world().get::<RobotSimulation>(robot).unwrap().drag_pull().is_none(), "body {body}");
    }
}

/// The mouse path (the `picking` feature).
#[cfg(feature = "picking")]
mod mouse {
    use bevy::camera::NormalizedRenderTarget;
    use bevy::math::DVec3;
    use bevy::picking::backend::HitData;
    use bevy::picking::events::{DragEnd, DragStart, Pointer};
    use bevy::picking::pointer::{Location, PointerButton, PointerId};
    use bevy::prelude::*;
    use bevy_lagrange::prelude::*;

    use super::{BODY, paused_ur5};
    use crate::common::{app_with, assets};

    /// A pointer event of the mouse at the window's corner.
    fn pointer<E: std::fmt::Debug + Clone + Reflect>(entity: Entity, event: E) -> Pointer<E> {
        let location =
            Location { target: NormalizedRenderTarget::None { width: 1280, height: 720 }, position: Vec2::ZERO };
        Pointer::new(PointerId::Mouse, location, event, entity)
    }

    #[test]
    fn a_mouse_drag_on_a_link_mesh_grabs_the_hit_point_and_letting_go_removes_the_spring() {
        let mut app = app_with(&assets(), (LagrangePlugin::new(), LagrangeDragPlugin::default()), 1e-3);
        let robot = paused_ur5(&mut app);
        let (link, link_global) = {
            let world = app.world_mut();
            let mut links = world.query::<(Entity, &RobotLink, &GlobalTransform)>();
            links.iter(world).find(|(_, l, _)| l.robot == robot && l.body == BODY).map(|(e, _, g)| (e, *g)).unwrap()
        };
        // A mesh under the link (as the plugin's visuals are), hit 0.3 m along the link's z.
        let mesh = app.world_mut().spawn((ChildOf(link), Transform::default())).id();
        let camera = app.world_mut().spawn(GlobalTransform::from(Transform::from_xyz(2.0, 1.0, 2.0))).id();
        let hit = link_global.transform_point(Vec3::new(0.0, 0.0, 0.3));
        let start = DragStart { button: PointerButton::Primary, hit: HitData::new(camera, 2.5, Some(hit), None) };
        app.world_mut().trigger(pointer(mesh, start));
        app.world_mut().flush();

        let drag = *app.world().get::<LinkDrag>(robot).expect("grabbed");
        assert_eq!(drag.body, BODY);
        assert!((drag.point_in_body - DVec3::new(0.0, 0.0, 0.3)).length() < 1e-5, "{}", drag.point_in_body);
        assert_eq!(drag.target, hit, "the spring starts slack");
        // The default spring: the robot's whole mass at 10 rad/s, critically damped.
        let mass = app.world().get::<RobotSimulation>(robot).unwrap().model().total_mass();
        assert!((drag.stiffness - 100.0 * mass).abs() < 1e-9 * drag.stiffness);
        assert!((drag.damping - 20.0 * mass).abs() < 1e-9 * drag.damping);
        assert_eq!(app.world().resource::<LinkGrab>().robot(), Some(robot));

        app.world_mut().trigger(pointer(mesh, DragEnd { button: PointerButton::Primary, distance: Vec2::ONE }));
        app.world_mut().flush();
        assert!(app.world().get::<LinkDrag>(robot).is_none(), "let go");
        assert_eq!(app.world().resource::<LinkGrab>().robot(), None);

        // Another button, or a drag that starts off the robot, grabs nothing.
        let secondary = DragStart { button: PointerButton::Secondary, hit: HitData::new(camera, 2.5, Some(hit), None) };
        app.world_mut().trigger(pointer(mesh, secondary));
        let elsewhere = app.world_mut().spawn(Transform::default()).id();
        app.world_mut().trigger(pointer(
            elsewhere,
            DragStart { button: PointerButton::Primary, hit: HitData::new(camera, 2.5, Some(hit), None) },
        ));
        app.world_mut().flush();
        assert!(app.world().get::<LinkDrag>(robot).is_none(), "nothing grabbed");
    }
}
