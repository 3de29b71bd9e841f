//! `simulate --ground`, `--friction`, `--drop`: the robot alone, or in a world with a
//! ground plane and boxes dropped around it (`lagrange_rapier::world`).

use clap::Args;
use lagrange::Transform;
use lagrange::contact::ContactImpulse;
use lagrange::simulate::{SimState, Simulator};
use lagrange_cad::{Description, Surface};
use lagrange_rapier::collision::MeshMode;
use lagrange_rapier::contact::{ContactError, Ground, RobotDetector};
use lagrange_rapier::world::{FreeBody, World, WorldError};
use nalgebra::Vector3;

/// \[kg/m³\] density of the boxes of `--drop` (softwood; a 0.1 m cube weighs 0.5 kg).
pub const DROP_DENSITY: f64 = 500.0;

/// Options that put the robot in a world.
#[derive(Args, Debug, Clone)]
pub struct SceneArgs {
    /// A ground plane at height Z [m] (default 0), normal +z; the robot's collision
    /// shapes rest on it.
    #[arg(long, value_name = "Z", num_args = 0..=1, default_missing_value = "0", allow_negative_numbers = true)]
    pub ground: Option<f64>,
    /// Coulomb friction coefficient of the ground and of the dropped boxes (averaged
    /// with the robot's surfaces, 0.8 unless its description says otherwise).
    #[arg(long, value_name = "MU", default_value_t = Surface::DEFAULT.friction, allow_negative_numbers = true)]
    pub friction: f64,
    /// Drop a box of sides SX,SY,SZ [m] (density 500 kg/m³) with its centre at X,Y,Z
    /// [m], axes aligned, at rest: `box:SX,SY,SZ@X,Y,Z`; repeatable.
    #[arg(long = "drop", value_name = "box:SX,SY,SZ@X,Y,Z", value_parser = parse_drop)]
    pub drops: Vec<Drop>,
}

/// A box dropped into the world.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drop {
    /// \[m\] its sides along x, y, z.
    pub size: Vector3<f64>,
    /// \[m\] its centre at the start, world frame.
    pub position: Vector3<f64>,
}

/// Why the world could not be built.
#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    /// A collision shape could not be read or paired.
    #[error("the robot's collision shapes: {0}")]
    Shapes(#[from] ContactError),
    /// The world refused a setting, or a step.
    #[error(transparent)]
    World(#[from] WorldError),
    /// The simulator refused a step (the robot alone).
    #[error(transparent)]
    Sim(#[from] lagrange::simulate::SimError),
}

impl SceneArgs {
    /// Whether any option asks for a world.
    pub fn wants_world(&self) -> bool {
        self.ground.is_some() || !self.drops.is_empty()
    }
}

/// What the robot is simulated in: alone, or in a world.
pub enum Scene {
    /// The robot alone, touching nothing: its simulator and its state (boxed, as the
    /// world, to keep the scene small).
    Alone(Box<(Simulator, SimState)>),
    /// The robot in a world.
    World(Box<World>),
}

impl Scene {
    /// The scene `args` ask for, with `simulator` at `state`: alone when no option asks
    /// for a world; otherwise a world with the ground and boxes, and the robot's
    /// collision shapes (meshes as convex hulls). Errors: a shape that cannot be read,
    /// a friction out of range.
    pub fn new(
        args: &SceneArgs,
        loaded: &Description,
        simulator: Simulator,
        state: SimState,
    ) -> Result<Scene, SceneError> {
        if !args.wants_world() {
            return Ok(Scene::Alone(Box::new((simulator, state))));
        }
        let mut detector = RobotDetector::from_robot(&loaded.robot, &loaded.collision, MeshMode::ConvexHull)?;
        // Links whose hulls overlap at the start touch by design, not by contact.
        let model = simulator.model();
        for [a, b] in detector.disable_pairs_touching_at(model, &state.q) {
            eprintln!(
                "note: links `{}` and `{}` overlap at the initial state; their pair is not tested for self-collision",
                model.body_name(a),
                model.body_name(b)
            );
        }
        let mut world = World::new(simulator.dt(), simulator.model().gravity())?;
        world.add_robot(simulator, state, detector)?;
        let surface = Surface { friction: args.friction, restitution: 0.0 };
        if let Some(height) = args.ground {
            world.set_ground(Ground { height, surface })?;
        }
        for drop in &args.drops {
            let at = Transform::from_translation(drop.position);
            let body = FreeBody { surface, ..FreeBody::cuboid(drop.size, DROP_DENSITY, at) };
            world.add_body(body)?;
        }
        Ok(Scene::World(Box::new(world)))
    }

    /// The robot's simulator and state.
    pub fn robot(&mut self) -> (&mut Simulator, &mut SimState) {
        match self {
            Scene::Alone(robot) => (&mut robot.0, &mut robot.1),
            Scene::World(world) => world.robot_mut(0).expect("the world holds the robot").parts_mut(),
        }
    }

    /// Steps the robot (and the world).
    pub fn step(&mut self) -> Result<(), SceneError> {
        match self {
            Scene::Alone(robot) => Ok(robot.0.step(&mut robot.1)?),
            Scene::World(world) => Ok(world.step()?),
        }
    }

    /// The robot's contacts of the last step, or `None` alone.
    pub fn contacts(&self) -> Option<&[ContactImpulse]> {
        match self {
            Scene::Alone(_) => None,
            Scene::World(world) => Some(world.robots()[0].contacts()),
        }
    }
}

/// Parses `box:SX,SY,SZ@X,Y,Z`.
fn parse_drop(spec: &str) -> Result<Drop, String> {
    let shape = spec.strip_prefix("box:").ok_or("expected `box:SX,SY,SZ@X,Y,Z` (only boxes can be dropped)")?;
    let (size, position) = shape.split_once('@').ok_or("expected `@X,Y,Z` after the sides")?;
    let triple = |text: &str, what: &str| -> Result<Vector3<f64>, String> {
        let values: Vec<f64> = text
            .split(',')
            .map(|v| v.trim().parse::<f64>().map_err(|_| format!("{what}: `{v}` is not a number")))
            .collect::<Result<_, _>>()?;
        match values[..] {
            [x, y, z] if values.iter().all(|v| v.is_finite()) => Ok(Vector3::new(x, y, z)),
            _ => Err(format!("{what}: expected three finite numbers, got `{text}`")),
        }
    };
    let size = triple(size, "sides")?;
    if size.iter().any(|s| *s <= 0.0) {
        return Err(format!("sides: expected three positive lengths in m, got {}, {}, {}", size.x, size.y, size.z));
    }
    Ok(Drop { size, position: triple(position, "position")? })
}
