//! One robot's contact detector: its shapes against the ground, the world and itself.

use lagrange::contact::{Contact, ContactDetector, Touches};
use lagrange::{Data, Model, Transform};
use lagrange_cad::{Collision, Robot};
use parry3d::bounding_volume::BoundingSphere;
use parry3d::math::{Pose, Vector};
use parry3d::shape::{PolygonalFeature, SharedShape};

use super::narrow::{self, OtherSide, PairCache, RobotSide};
use super::{ContactError, FreeShape, Ground, WorldShape};
use crate::collision::{BodyShape, MeshMode, body_shapes, collision_pairs};
use crate::convert::{from_real, from_vector, to_pose};

/// The contact detector of one robot ([module docs](super)).
///
/// Set up once (shapes, pairs, ground, static shapes, free shapes), then called by the
/// simulator at every step; the owner of the free bodies moves their shapes
/// ([`RobotDetector::free_shape_mut`]) before each step.
pub struct RobotDetector {
    shapes: Vec<BodyShape>,
    /// Pairs of shape indices `[i, j]` on bodies `a < b` that the collision pairs test;
    /// contacts are on body `b`, touching `a` (`Static` when `a` is the world).
    self_pairs: Vec<[usize; 2]>,
    ground: Option<Ground>,
    /// The ground as a parry half-space, for shapes without a support feature.
    ground_shape: SharedShape,
    statics: Vec<WorldShape>,
    /// World poses of the static shapes, in parry's `f32`.
    static_poses: Vec<Pose>,
    free: Vec<FreeShape>,
    // Buffers of a detection, one entry per robot shape (or per pair).
    x_world_shape: Vec<Transform>,
    poses: Vec<Pose>,
    spheres: Vec<BoundingSphere>,
    free_poses: Vec<Pose>,
    feature: PolygonalFeature,
    self_caches: Vec<PairCache>,
    ground_caches: Vec<PairCache>,
    /// Per robot shape × static shape, robot shape major.
    static_caches: Vec<PairCache>,
    /// Per robot shape × free shape, robot shape major.
    free_caches: Vec<PairCache>,
}

impl RobotDetector {
    /// A detector for `robot`'s collision shapes ([`body_shapes`] with `mode`) and its
    /// tested body pairs ([`collision_pairs`] with `collision`), with no ground and no
    /// world shapes yet.
    pub fn from_robot(robot: &Robot, collision: &Collision, mode: MeshMode) -> Result<Self, ContactError> {
        let shapes = body_shapes(robot, collision, mode)?;
        let pairs = collision_pairs(&robot.model, &robot.collisions, collision);
        Self::new(&robot.model, shapes, &pairs.tested)
    }

    /// A detector for `shapes` on the bodies of `model`, testing the body pairs
    /// `tested` (each `[a, b]`, as [`crate::collision::CollisionPairs::tested`]) for
    /// self-collision. Errors: a shape on a body the model lacks, or a pair of shape
    /// types parry3d has no manifold for.
    pub fn new(model: &Model, shapes: Vec<BodyShape>, tested: &[[usize; 2]]) -> Result<Self, ContactError> {
        let n_bodies = model.n_bodies();
        if let Some((index, s)) = shapes.iter().enumerate().find(|(_, s)| s.body >= n_bodies) {
            return Err(ContactError::NoSuchBody { index, body: s.body, n_bodies });
        }
        let mut self_pairs = Vec::new();
        for (i, a) in shapes.iter().enumerate() {
            for (j, b) in shapes.iter().enumerate() {
                if tested.contains(&[a.body, b.body]) {
                    narrow::check_supported(&*b.shape, &*a.shape)?;
                    self_pairs.push([i, j]);
                }
            }
        }
        let n = shapes.len();
        let detector = Self {
            self_caches: (0..self_pairs.len()).map(|_| PairCache::default()).collect(),
            self_pairs,
            ground: None,
            ground_shape: SharedShape::halfspace(Vector::Z),
            statics: Vec::new(),
            static_poses: Vec::new(),
            free: Vec::new(),
            x_world_shape: vec![Transform::identity(); n],
            poses: vec![Pose::IDENTITY; n],
            spheres: vec![BoundingSphere::new(Vector::ZERO, 0.0); n],
            free_poses: Vec::new(),
            feature: PolygonalFeature::default(),
            ground_caches: (0..n).map(|_| PairCache::default()).collect(),
            static_caches: Vec::new(),
            free_caches: Vec::new(),
            shapes,
        };
        for shape in &detector.shapes {
            narrow::check_supported(&*shape.shape, &*detector.ground_shape)?;
        }
        Ok(detector)
    }

    /// The robot's shapes.
    pub fn shapes(&self) -> &[BodyShape] {
        &self.shapes
    }

    /// The shape-index pairs tested for self-collision.
    pub fn self_pairs(&self) -> &[[usize; 2]] {
        &self.self_pairs
    }

    /// Sets (or removes) the ground plane. Errors: a height, friction or restitution
    /// that is not finite, a negative friction, a restitution outside [0, 1].
    pub fn set_ground(&mut self, ground: Option<Ground>) -> Result<(), ContactError> {
        if let Some(g) = &ground {
            check_surface(&g.surface)?;
            if !g.height.is_finite() {
                return Err(ContactError::Coefficient {
                    what: "ground height", value: g.height, range: "(-∞, ∞) m"
                });
            }
        }
        self.ground = ground;
        Ok(())
    }

    /// The ground plane, if any.
    pub fn ground(&self) -> Option<&Ground> {
        self.ground.as_ref()
    }

    /// Adds a static shape and returns its index. Errors: a surface out of range, a
    /// shape type parry3d cannot pair with one of the robot's.
    pub fn add_static(&mut self, shape: WorldShape) -> Result<usize, ContactError> {
        check_surface(&shape.surface)?;
        self.check_against_robot(&shape.shape)?;
        self.static_poses.push(to_pose(&shape.x_world_shape));
        self.statics.push(shape);
        self.static_caches = caches(self.shapes.len() * self.statics.len());
        Ok(self.statics.len() - 1)
    }

    /// The static shapes.
    pub fn statics(&self) -> &[WorldShape] {
        &self.statics
    }

    /// Adds a shape of a free body and returns its index among the free shapes (not
    /// the body's index, which the shape carries). Errors as [`Self::add_static`].
    pub fn add_free(&mut self, shape: FreeShape) -> Result<usize, ContactError> {
        check_surface(&shape.surface)?;
        self.check_against_robot(&shape.shape)?;
        self.free.push(shape);
        self.free_poses.push(Pose::IDENTITY);
        self.free_caches = caches(self.shapes.len() * self.free.len());
        Ok(self.free.len() - 1)
    }

    /// Removes the ground, the static shapes and the free shapes (the robot's own
    /// shapes and tested pairs stay), so that a new world can be attached.
    pub fn clear_world(&mut self) {
        self.ground = None;
        self.statics.clear();
        self.static_poses.clear();
        self.static_caches.clear();
        self.free.clear();
        self.free_poses.clear();
        self.free_caches.clear();
    }

    /// The free bodies' shapes.
    pub fn free_shapes(&self) -> &[FreeShape] {
        &self.free
    }

    /// Free shape `k`, to move it before a step.
    pub fn free_shape_mut(&mut self, k: usize) -> Option<&mut FreeShape> {
        self.free.get_mut(k)
    }

    /// Stops testing the body pairs whose shapes already overlap at configuration `q`
    /// (MoveIt's setup assistant disables such pairs for its SRDFs): a CAD model's
    /// convex hulls of neighbouring links often overlap by design, and contact would
    /// push them apart. Returns the body pairs `[a, b]` (a < b) no longer tested.
    pub fn disable_pairs_touching_at(&mut self, model: &Model, q: &nalgebra::DVector<f64>) -> Vec<[usize; 2]> {
        let mut data = Data::new(model);
        lagrange::forward_kinematics(model, &mut data, q);
        self.pose_shapes(&data);
        let mut contacts = Vec::new();
        let mut removed: Vec<[usize; 2]> = Vec::new();
        for (pair, cache) in self.self_pairs.iter().zip(&mut self.self_caches) {
            let [i, j] = *pair;
            let (a, b) = (&self.shapes[i], &self.shapes[j]);
            let robot = RobotSide { body: b.body, shape: &*b.shape, pose: &self.poses[j], surface: b.surface };
            let other =
                OtherSide { touches: Touches::Static, shape: &*a.shape, pose: &self.poses[i], surface: a.surface };
            contacts.clear();
            narrow::contacts(cache, &robot, &other, 0.0, &mut contacts);
            if contacts.iter().any(|c| c.distance < 0.0) && !removed.contains(&[a.body, b.body]) {
                removed.push([a.body, b.body]);
            }
        }
        let shapes = &self.shapes;
        self.self_pairs.retain(|[i, j]| !removed.contains(&[shapes[*i].body, shapes[*j].body]));
        self.self_caches = caches(self.self_pairs.len());
        removed
    }

    /// Poses every robot shape and its bounding sphere from `data.x_world_body`.
    fn pose_shapes(&mut self, data: &Data) {
        for (k, shape) in self.shapes.iter().enumerate() {
            self.x_world_shape[k] = data.x_world_body[shape.body].compose(&shape.x_body_shape);
            self.poses[k] = to_pose(&self.x_world_shape[k]);
            self.spheres[k] = shape.shape.compute_bounding_sphere(&self.poses[k]);
        }
    }

    fn check_against_robot(&self, other: &SharedShape) -> Result<(), ContactError> {
        self.shapes.iter().try_for_each(|s| narrow::check_supported(&*s.shape, &**other))
    }
}

impl ContactDetector for RobotDetector {
    fn detect(&mut self, _model: &Model, data: &Data, margin: f64, contacts: &mut Vec<Contact>) {
        let reach = margin as f32;
        self.pose_shapes(data);
        for (pose, free) in self.free_poses.iter_mut().zip(&self.free) {
            *pose = to_pose(&free.x_world_shape);
        }
        let ground_pose = self.ground.map(|g| Pose::translation(0.0, 0.0, g.height as f32));
        for (k, shape) in self.shapes.iter().enumerate() {
            let robot =
                RobotSide { body: shape.body, shape: &*shape.shape, pose: &self.poses[k], surface: shape.surface };
            // The world's own shapes (body 0) cannot touch the immovable ground and
            // static shapes: only free bodies meet them.
            let moves = shape.body != 0;
            if let (true, Some(ground), Some(pose)) = (moves, &self.ground, &ground_pose) {
                let lowest = from_real(self.spheres[k].center.z - self.spheres[k].radius);
                let start = contacts.len();
                if lowest <= ground.height + margin
                    && !ground.contacts(shape, &self.x_world_shape[k], margin, &mut self.feature, contacts)
                {
                    let other = OtherSide {
                        touches: Touches::Static,
                        shape: &*self.ground_shape,
                        pose,
                        surface: ground.surface,
                    };
                    narrow::contacts(&mut self.ground_caches[k], &robot, &other, margin, contacts);
                }
                merge_close(contacts, start);
            }
            for (s, world) in self.statics.iter().enumerate().filter(|_| moves) {
                let pose = &self.static_poses[s];
                if near(&self.spheres[k], &world.shape.compute_bounding_sphere(pose), reach) {
                    let other =
                        OtherSide { touches: Touches::Static, shape: &*world.shape, pose, surface: world.surface };
                    let cache = &mut self.static_caches[k * self.statics.len() + s];
                    narrow::contacts(cache, &robot, &other, margin, contacts);
                }
            }
            for (f, free) in self.free.iter().enumerate() {
                let pose = &self.free_poses[f];
                if near(&self.spheres[k], &free.shape.compute_bounding_sphere(pose), reach) {
                    let touches = Touches::External(free.body);
                    let other = OtherSide { touches, shape: &*free.shape, pose, surface: free.surface };
                    let cache = &mut self.free_caches[k * self.free.len() + f];
                    narrow::contacts(cache, &robot, &other, margin, contacts);
                }
            }
        }
        for (pair, cache) in self.self_pairs.iter().zip(&mut self.self_caches) {
            // The robot side is the higher body `b` of the pair; the lower one may be the
            // world (body 0), which does not move.
            let [i, j] = *pair;
            if !near(&self.spheres[i], &self.spheres[j], reach) {
                continue;
            }
            let (a, b) = (&self.shapes[i], &self.shapes[j]);
            let robot = RobotSide { body: b.body, shape: &*b.shape, pose: &self.poses[j], surface: b.surface };
            let touches = if a.body == 0 { Touches::Static } else { Touches::Robot(a.body) };
            let other = OtherSide { touches, shape: &*a.shape, pose: &self.poses[i], surface: a.surface };
            narrow::contacts(cache, &robot, &other, margin, contacts);
        }
    }
}

/// \[m\] a shape's contacts with the ground all within this distance of their centre
/// are one contact: a rounded foot's hull touches on a facet a few millimetres wide,
/// and three nearly coincident rows slow the solve by hundreds of sweeps for nothing
/// (they can carry no moment a point foot cannot).
pub const MERGE_RADIUS: f64 = 5e-3;

/// Replaces the contacts from `start` on by one at their centre, with the deepest
/// distance, when they all lie within [`MERGE_RADIUS`] of it.
fn merge_close(contacts: &mut Vec<Contact>, start: usize) {
    let n = contacts.len() - start;
    if n < 2 {
        return;
    }
    let centre = contacts[start..].iter().map(|c| c.point).sum::<nalgebra::Vector3<f64>>() / n as f64;
    if contacts[start..].iter().any(|c| (c.point - centre).norm() > MERGE_RADIUS) {
        return;
    }
    let deepest = contacts[start..].iter().fold(f64::INFINITY, |d, c| d.min(c.distance));
    contacts[start].point = centre;
    contacts[start].distance = deepest;
    contacts.truncate(start + 1);
}

/// Whether two bounding spheres come within `margin` \[m\] of each other.
fn near(a: &BoundingSphere, b: &BoundingSphere, margin: f32) -> bool {
    let gap = from_vector(a.center - b.center).norm();
    gap <= from_real(a.radius) + from_real(b.radius) + from_real(margin)
}

fn caches(n: usize) -> Vec<PairCache> {
    (0..n).map(|_| PairCache::default()).collect()
}

fn check_surface(surface: &lagrange_cad::Surface) -> Result<(), ContactError> {
    let friction = surface.friction;
    if !(friction.is_finite() && friction >= 0.0) {
        return Err(ContactError::Coefficient { what: "friction", value: friction, range: "[0, ∞)" });
    }
    let restitution = surface.restitution;
    if !(0.0..=1.0).contains(&restitution) {
        return Err(ContactError::Coefficient { what: "restitution", value: restitution, range: "[0, 1]" });
    }
    Ok(())
}
