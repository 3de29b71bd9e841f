//! Each robot's contacts of the last step, for systems to read.

use bevy::ecs::component::Component;
use bevy::ecs::entity::Entity;
use bevy::ecs::reflect::ReflectComponent;
use bevy::ecs::system::{Query, Res};
use bevy::reflect::Reflect;
use bevy::reflect::std_traits::ReflectDefault;
use lagrange::contact::Touches;
use nalgebra::Vector3;

use crate::{LagrangeWorld, RobotSimulation};

/// The contacts of a robot in the last fixed step (its last core step), written in
/// [`crate::LagrangeSystems::Writeback`]; empty when the robot is not in a world
/// ([`LagrangeWorld`]). Points, normals and forces are in the physics world's frame (z
/// up; the robot's model frame), SI units. Reflected as an opaque value (nalgebra vectors).
#[derive(Component, Reflect, Clone, Debug, Default, PartialEq)]
#[reflect(opaque, Component, Debug, Default, PartialEq, Clone)]
pub struct RobotContacts(pub Vec<RobotContact>);

/// One contact of a robot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RobotContact {
    /// The robot's body that touches (its index in the model, as [`crate::RobotLink::body`]).
    pub body: usize,
    /// What it touches.
    pub with: Touching,
    /// \[m\] the contact point, halfway between the two surfaces, world frame.
    pub point: Vector3<f64>,
    /// The unit normal, from the other side into the robot's body, world frame.
    pub normal: Vector3<f64>,
    /// \[N\] the mean force on the robot's body over the step, world frame (the other
    /// side receives its opposite).
    pub force: Vector3<f64>,
}

/// What a robot's body touches.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Touching {
    /// The [`crate::Ground`] or a [`crate::StaticBody`].
    Static,
    /// Another body of the same robot (self-collision), by its body index.
    Robot(usize),
    /// A [`crate::DynamicBody`] entity.
    Body(Entity),
}

/// Copies each robot's contacts into [`RobotContacts`].
pub(crate) fn write_contacts(physics: Res<LagrangeWorld>, mut robots: Query<(&RobotSimulation, &mut RobotContacts)>) {
    for (sim, mut contacts) in &mut robots {
        if contacts.0.is_empty() && sim.contacts().is_empty() {
            continue;
        }
        let contacts = &mut contacts.0;
        contacts.clear();
        contacts.extend(sim.contacts().iter().filter_map(|c| {
            let with = match c.contact.touches {
                Touches::Static => Touching::Static,
                Touches::Robot(body) => Touching::Robot(body),
                Touches::External(k) => Touching::Body(physics.body_entity(k)?),
            };
            Some(RobotContact {
                body: c.contact.body,
                with,
                point: c.contact.point,
                normal: c.contact.normal,
                force: c.force,
            })
        }));
    }
}
