//! Reflection and required components: `commands.spawn(Robot(handle))` is enough, and
//! every public component and resource is reflected and registered.

use std::any::TypeId;

use crate::common::{app, until_spawned};
use bevy::ecs::reflect::{ReflectComponent, ReflectResource};
use bevy::prelude::*;
use bevy_lagrange::prelude::*;

#[test]
fn a_robot_alone_requires_what_it_needs() {
    let mut app = app(LagrangePlugin::new(), 1e-3);
    let handle = app.world_mut().resource_mut::<Assets<RobotAsset>>().add(RobotAsset::from_builtin("scara").unwrap());
    let robot = app.world_mut().spawn(Robot(handle)).id();
    let builtin = app.world_mut().spawn(BuiltinRobot("puma560".into())).id();
    for entity in [robot, builtin] {
        let e = app.world().entity(entity);
        assert!(e.contains::<Transform>() && e.contains::<JointState>(), "{entity}");
        assert!(e.contains::<JointCommand>() && e.contains::<Actuators>(), "{entity}");
    }
    until_spawned(&mut app, robot);
    until_spawned(&mut app, builtin);
    let nq = app.world().get::<RobotSimulation>(robot).unwrap().model().nq();
    assert_eq!(app.world().get::<JointState>(robot).unwrap().q.len(), nq, "filled when the robot spawned");
}

#[test]
fn public_components_and_resources_are_registered_for_reflection() {
    let app = app(LagrangePlugin::new(), 1e-3);
    let registry = app.world().resource::<AppTypeRegistry>().read();
    let components = [
        TypeId::of::<Robot>(),
        TypeId::of::<BuiltinRobot>(),
        TypeId::of::<JointState>(),
        TypeId::of::<JointCommand>(),
        TypeId::of::<Actuators>(),
        TypeId::of::<RobotRoot>(),
        TypeId::of::<RobotLink>(),
        TypeId::of::<RobotJoint>(),
        TypeId::of::<RobotJoints>(),
        TypeId::of::<JointPosition>(),
        TypeId::of::<JointVelocity>(),
        TypeId::of::<JointEffort>(),
        TypeId::of::<MotorCurrent>(),
        TypeId::of::<JointDrive>(),
        TypeId::of::<RobotContacts>(),
        TypeId::of::<StaticBody>(),
        TypeId::of::<DynamicBody>(),
        TypeId::of::<Collider>(),
        TypeId::of::<NoInterpolation>(),
        TypeId::of::<PlaceOnFloor>(),
        TypeId::of::<LinkDrag>(),
    ];
    for id in components {
        let registration = registry.get(id).unwrap_or_else(|| panic!("{id:?} is not registered"));
        assert!(registration.data::<ReflectComponent>().is_some(), "{}", registration.type_info().type_path());
    }
    for id in [TypeId::of::<Ground>(), TypeId::of::<LagrangeSettings>()] {
        let registration = registry.get(id).unwrap_or_else(|| panic!("{id:?} is not registered"));
        assert!(registration.data::<ReflectResource>().is_some(), "{}", registration.type_info().type_path());
    }
}

#[cfg(feature = "picking")]
#[test]
fn the_drag_plugins_resource_is_registered_for_reflection() {
    let app =
        crate::common::app_with(&crate::common::assets(), (LagrangePlugin::new(), LagrangeDragPlugin::default()), 1e-3);
    let registry = app.world().resource::<AppTypeRegistry>().read();
    let registration = registry.get(TypeId::of::<LinkGrab>()).expect("LinkGrab is registered");
    assert!(registration.data::<ReflectResource>().is_some());
}
