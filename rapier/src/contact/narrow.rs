//! parry3d's contact manifolds between two posed shapes, as the core's contacts.

use lagrange::contact::{Contact, Touches};
use lagrange_cad::Surface;
use parry3d::math::Pose;
use parry3d::query::{ContactManifold, ContactManifoldsWorkspace, DefaultQueryDispatcher, PersistentQueryDispatcher};
use parry3d::shape::Shape;

use super::ContactError;
use crate::convert::{from_real, from_vector, to_real};

/// The manifolds of one shape pair and parry's workspace for it (composite shapes keep
/// their sub-shape pairs there), kept from one detection to the next so that nothing is
/// allocated once the pair has been in contact.
#[derive(Default)]
pub(super) struct PairCache {
    manifolds: Vec<ContactManifold<(), ()>>,
    workspace: Option<ContactManifoldsWorkspace>,
}

/// The robot side of a shape pair: the body, the shape and its world pose.
pub(super) struct RobotSide<'a> {
    pub body: usize,
    pub shape: &'a dyn Shape,
    pub pose: &'a Pose,
    pub surface: Surface,
}

/// The other side: what the contact touches, the shape and its world pose.
pub(super) struct OtherSide<'a> {
    pub touches: Touches,
    pub shape: &'a dyn Shape,
    pub pose: &'a Pose,
    pub surface: Surface,
}

/// Checks that parry3d computes manifolds between shapes of these two types.
pub(super) fn check_supported(first: &dyn Shape, second: &dyn Shape) -> Result<(), ContactError> {
    let mut cache = PairCache::default();
    let far = Pose::translation(1e3, 0.0, 0.0);
    DefaultQueryDispatcher
        .contact_manifolds(&far, first, second, 0.0, &mut cache.manifolds, &mut cache.workspace)
        .map_err(|_| ContactError::Unsupported {
            first: format!("{:?}", first.shape_type()),
            second: format!("{:?}", second.shape_type()),
        })
}

/// Appends the contacts between `robot` and `other` within `margin` \[m\] (parry's
/// prediction distance): per manifold point, the normal from `other` into the robot
/// shape, parry's signed distance and the point halfway between the two surfaces, world
/// frame, with the surfaces combined by [`super::combine`]. parry computes in `f32`.
pub(super) fn contacts(
    cache: &mut PairCache,
    robot: &RobotSide<'_>,
    other: &OtherSide<'_>,
    margin: f64,
    contacts: &mut Vec<Contact>,
) {
    // Emptied so that parry does not copy the previous points (it would allocate) to
    // match them with the new ones; the contact solve keeps no warm start.
    for manifold in &mut cache.manifolds {
        manifold.points.clear();
    }
    let pos12 = robot.pose.inv_mul(other.pose);
    let supported = DefaultQueryDispatcher.contact_manifolds(
        &pos12,
        robot.shape,
        other.shape,
        to_real(margin),
        &mut cache.manifolds,
        &mut cache.workspace,
    );
    debug_assert!(supported.is_ok(), "shape types are checked when the pair is set up");
    let surface = super::combine(robot.surface, other.surface);
    for manifold in &cache.manifolds {
        let pose1 = manifold.subshape_pos1().map_or(*robot.pose, |p| *robot.pose * *p);
        let pose2 = manifold.subshape_pos2().map_or(*other.pose, |p| *other.pose * *p);
        // parry's normal points out of the first (robot) shape towards the second.
        let normal = -from_vector(pose1.rotation * manifold.local_n1);
        for point in &manifold.points {
            let distance = from_real(point.dist);
            if distance > margin {
                continue;
            }
            let on_robot = from_vector(pose1 * point.local_p1);
            let on_other = from_vector(pose2 * point.local_p2);
            contacts.push(Contact {
                body: robot.body,
                touches: other.touches,
                point: 0.5 * (on_robot + on_other),
                normal,
                distance,
                friction: surface.friction,
                restitution: surface.restitution,
            });
        }
    }
}
