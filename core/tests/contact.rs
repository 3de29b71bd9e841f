//! The contact solve against closed forms, with detectors written here from the
//! geometry of boxes and spheres (so the solver is tested, not a collision library):
//! a box resting, sticking and sliding on an incline, dropped plastically and
//! elastically, and a floating ball hitting a free ball (Newton's third law).

mod sim_common;

use lagrange::contact::{Contact, ContactDetector, ContactSettings, ExternalBody, Touches};
use lagrange::simulate::{Integrator, SimError, SimState, Simulator};
use lagrange::*;
use nalgebra::{DVector, Matrix3, Vector3};

const G: f64 = 9.81;
/// \[m\] half-sides of the test box.
const HALF: [f64; 3] = [0.2, 0.15, 0.1];
const MASS: f64 = 2.0;

/// A free box (a one-body floating robot), gravity `g`.
fn box_robot(g: Vector3<f64>) -> Model {
    let [a, b, c] = HALF;
    let inertia = inertia::solid_box(MASS, 2.0 * a, 2.0 * b, 2.0 * c);
    let mut builder = ModelBuilder::new("box");
    builder.add_link("box", SpatialInertia::from_mass_com_inertia(MASS, Vector3::zeros(), inertia));
    builder.floating_base(true).gravity(g);
    builder.build().unwrap()
}

/// The box's eight corners against the plane z = 0.
struct BoxOnPlane {
    friction: f64,
    restitution: f64,
}

impl ContactDetector for BoxOnPlane {
    fn detect(&mut self, _: &Model, data: &Data, margin: f64, contacts: &mut Vec<Contact>) {
        let x = &data.x_world_body[1];
        for corner in 0..8 {
            let local = Vector3::from_fn(|i, _| if corner >> i & 1 == 1 { HALF[i] } else { -HALF[i] });
            let p = x.transform_point(&local);
            if p.z < margin {
                contacts.push(Contact {
                    body: 1,
                    touches: Touches::Static,
                    point: p - Vector3::z() * (0.5 * p.z),
                    normal: Vector3::z(),
                    distance: p.z,
                    friction: self.friction,
                    restitution: self.restitution,
                });
            }
        }
    }
}

/// The box resting on its face at height `z` [m] of its centre.
fn resting(model: &Model, z: f64) -> SimState {
    let mut q = configuration::neutral(model);
    q[2] = z;
    SimState::new(q, DVector::zeros(6))
}

fn run(sim: &mut Simulator, state: &mut SimState, detector: &mut BoxOnPlane, seconds: f64) {
    for _ in 0..(seconds / sim.dt()).round() as usize {
        sim.step_with_contacts(state, detector, &mut []).unwrap();
    }
}

fn speed(state: &SimState) -> f64 {
    state.qd.norm()
}

#[test]
fn a_box_rests_on_the_ground_without_drift_or_jitter() {
    let model = box_robot(Vector3::new(0.0, 0.0, -G));
    for integrator in [Integrator::SemiImplicitEuler, Integrator::Rk4] {
        let mut sim = Simulator::new(model.clone(), integrator, 1e-3).unwrap();
        // Dropped from 1 cm, settled for 1 s, then watched for 10 s.
        let mut state = resting(&model, HALF[2] + 0.01);
        let mut detector = BoxOnPlane { friction: 0.8, restitution: 0.0 };
        run(&mut sim, &mut state, &mut detector, 1.0);
        let (x0, y0) = (state.q[0], state.q[1]);
        let (mut deepest, mut fastest) = (0.0_f64, 0.0_f64);
        for _ in 0..10_000 {
            sim.step_with_contacts(&mut state, &mut detector, &mut []).unwrap();
            deepest = deepest.max(HALF[2] - state.q[2]);
            fastest = fastest.max(speed(&state));
        }
        let drift = ((state.q[0] - x0).powi(2) + (state.q[1] - y0).powi(2)).sqrt();
        eprintln!("{}: deepest {deepest:.2e} m, fastest {fastest:.2e} m/s, drift {drift:.2e} m", integrator.name());
        assert!(deepest < 1e-3, "penetration {deepest} m");
        assert!(fastest < 1e-6, "speed {fastest} m/s");
        assert!(drift < 1e-9, "drift {drift} m");
        assert_eq!(sim.contacts().len(), 4, "four corners touch");
        let weight: f64 = sim.contacts().iter().map(|c| c.force.z).sum();
        assert!((weight - MASS * G).abs() < 1e-9 * MASS * G, "the contacts carry the weight: {weight} N");
    }
}

/// Gravity tilted by `theta` about y: the same as a plane inclined by `theta`.
fn incline(theta: f64) -> Vector3<f64> {
    Vector3::new(G * theta.sin(), 0.0, -G * theta.cos())
}

#[test]
fn a_box_sticks_below_the_friction_angle() {
    let mu: f64 = 0.5;
    let theta = (0.95 * mu).atan();
    let model = box_robot(incline(theta));
    let mut sim = Simulator::new(model.clone(), Integrator::Rk4, 1e-3).unwrap();
    let mut state = resting(&model, HALF[2]);
    let mut detector = BoxOnPlane { friction: mu, restitution: 0.0 };
    run(&mut sim, &mut state, &mut detector, 10.0);
    let creep = state.q[0].abs() + state.q[1].abs();
    eprintln!("stick at tan θ = 0.95 μ: creep {creep:.2e} m over 10 s");
    assert!(creep < 1e-9, "creep {creep} m");
}

#[test]
fn a_box_slides_above_the_friction_angle_with_the_coulomb_acceleration() {
    let mu: f64 = 0.5;
    let theta = (1.4 * mu).atan();
    let model = box_robot(incline(theta));
    let expected = G * (theta.sin() - mu * theta.cos());
    for integrator in [Integrator::SemiImplicitEuler, Integrator::Rk4] {
        let mut sim = Simulator::new(model.clone(), integrator, 1e-3).unwrap();
        let mut state = resting(&model, HALF[2]);
        let mut detector = BoxOnPlane { friction: mu, restitution: 0.0 };
        run(&mut sim, &mut state, &mut detector, 1.0);
        let acceleration = state.qd[0] / state.time;
        let relative = (acceleration - expected).abs() / expected;
        eprintln!(
            "{}: slide {acceleration} m/s² vs g (sin θ − μ cos θ) = {expected} ({relative:.1e})",
            integrator.name()
        );
        assert!(relative < 1e-6, "acceleration {acceleration} vs {expected}");
        assert!(state.qd[2].abs() < 1e-9, "stays on the plane");
    }
}

#[test]
fn a_plastic_drop_never_gains_energy_and_the_ledger_balances() {
    let model = box_robot(Vector3::new(0.0, 0.0, -G));
    let mut sim = Simulator::new(model.clone(), Integrator::Rk4, 1e-3).unwrap();
    let mut state = resting(&model, 0.5);
    // A tumble, so that corners hit one after the other.
    state.qd.copy_from_slice(&[0.3, 0.0, 0.0, 2.0, -1.5, 0.5]);
    let mut detector = BoxOnPlane { friction: 0.8, restitution: 0.0 };
    let e0 = sim.mechanical_energy(&state);
    let (mut previous, mut largest_kinetic, mut worst_gain) = (e0, 0.0_f64, 0.0_f64);
    for _ in 0..3000 {
        sim.step_with_contacts(&mut state, &mut detector, &mut []).unwrap();
        let e = sim.mechanical_energy(&state);
        worst_gain = worst_gain.max(e - previous);
        previous = e;
        largest_kinetic = largest_kinetic.max(kinetic_energy(&model, &mut Data::new(&model), &state.q, &state.qd));
    }
    let balance = sim.mechanical_energy(&state) - e0 - state.energy.contact;
    eprintln!(
        "plastic drop: largest gain per step {worst_gain:.2e} J, ledger off by {balance:.2e} J, contact {:.4} J",
        state.energy.contact
    );
    assert!(state.energy.contact < -1.0, "the impacts dissipated energy");
    assert!(worst_gain <= 1e-9 * largest_kinetic, "gained {worst_gain} J in a step");
    assert!(balance.abs() < 1e-8 * largest_kinetic, "ledger off by {balance} J");
    assert!(speed(&state) < 1e-6, "at rest after 3 s");
}

#[test]
fn an_elastic_impact_returns_the_normal_speed_times_the_restitution() {
    let model = box_robot(Vector3::new(0.0, 0.0, -G));
    let mut sim = Simulator::new(model.clone(), Integrator::SemiImplicitEuler, 1e-4).unwrap();
    let mut state = resting(&model, HALF[2] + 0.05);
    state.qd[2] = -1.0;
    let mut detector = BoxOnPlane { friction: 0.8, restitution: 0.5 };
    let mut lowest = 0.0_f64;
    let mut rebound = None;
    for _ in 0..2000 {
        let before = state.qd[2];
        sim.step_with_contacts(&mut state, &mut detector, &mut []).unwrap();
        lowest = lowest.min(before);
        if before < 0.0 && state.qd[2] > 0.0 && rebound.is_none() {
            rebound = Some((before, state.qd[2]));
        }
    }
    // The impact speed is the one at the step's end before the impulse: −g dt more.
    let (before, after) = rebound.expect("it bounced");
    let impact = before - G * sim.dt();
    assert!((after + 0.5 * impact).abs() < 1e-9, "rebound {after} m/s for impact {impact} m/s");
}

/// A floating ball of radius `R` (the robot) and a free ball (an external body).
const R: f64 = 0.1;

/// Detects the ball–ball contact from the robot's pose and the free ball's centre.
struct BallAndBody {
    other_center: Vector3<f64>,
}

impl ContactDetector for BallAndBody {
    fn detect(&mut self, _: &Model, data: &Data, margin: f64, contacts: &mut Vec<Contact>) {
        let center = data.x_world_body[1].translation;
        let d = center - self.other_center;
        let distance = d.norm() - 2.0 * R;
        if distance < margin {
            let normal = d.normalize();
            contacts.push(Contact {
                body: 1,
                touches: Touches::External(0),
                point: self.other_center + normal * (R + 0.5 * distance),
                normal,
                distance,
                friction: 0.5,
                restitution: 0.0,
            });
        }
    }
}

#[test]
fn a_floating_robot_and_a_free_body_exchange_equal_and_opposite_impulses() {
    let mut builder = ModelBuilder::new("ball");
    let inertia = Matrix3::identity() * (0.4 * 1.5 * R * R);
    builder.add_link("ball", SpatialInertia::from_mass_com_inertia(1.5, Vector3::zeros(), inertia));
    builder.floating_base(true).gravity(Vector3::zeros());
    let model = builder.build().unwrap();
    let mut sim = Simulator::new(model.clone(), Integrator::Rk4, 1e-3).unwrap();
    let mut state = resting(&model, 0.0);
    state.q[1] = 0.05; // off-centre: the impact spins both
    state.qd[0] = 1.0;
    let mut body = [ExternalBody {
        mass: 0.7,
        inertia: Matrix3::identity() * (0.4 * 0.7 * R * R),
        center_of_mass: Vector3::new(0.5, 0.0, 0.0),
        linear_velocity: Vector3::new(-0.5, 0.0, 0.0),
        angular_velocity: Vector3::zeros(),
    }];
    let momentum = |state: &SimState, body: &ExternalBody| {
        let mut data = Data::new(&model);
        centroidal_momentum(&model, &mut data, &state.q, &state.qd).linear + body.linear_velocity * body.mass
    };
    let p0 = momentum(&state, &body[0]);
    let mut touched = false;
    for _ in 0..1000 {
        let mut detector = BallAndBody { other_center: body[0].center_of_mass };
        sim.step_with_contacts(&mut state, &mut detector, &mut body).unwrap();
        touched |= !sim.contacts().is_empty();
        let v = body[0].linear_velocity;
        body[0].center_of_mass += v * sim.dt();
    }
    let p = momentum(&state, &body[0]);
    let error = (p - p0).norm() / p0.norm();
    eprintln!("ball on free ball: momentum off by {error:.1e} (relative)");
    assert!(touched, "they collided");
    assert!(body[0].linear_velocity.x > 0.0, "the free ball was pushed away");
    assert!(error < 1e-12, "momentum changed by {error}");
}

#[test]
fn contact_with_the_adaptive_integrator_is_refused() {
    let model = box_robot(Vector3::new(0.0, 0.0, -G));
    let mut sim = Simulator::new(model.clone(), Integrator::DormandPrince { rtol: 1e-9, atol: 1e-9 }, 1e-3).unwrap();
    let mut state = resting(&model, HALF[2]);
    let mut detector = BoxOnPlane { friction: 0.8, restitution: 0.0 };
    assert_eq!(sim.step_with_contacts(&mut state, &mut detector, &mut []), Err(SimError::ContactNeedsFixedStep));
    assert_eq!(sim.contact_settings(), &ContactSettings::default());
}

/// The box with a flap hinged on its top +x edge about y: limits ±0.6 rad (enforced)
/// and Coulomb friction 0.02 N m on the hinge.
fn box_with_flap() -> Model {
    sim_common::box_with_flap(MASS, HALF)
}

/// The box's corners and the flap's two tip corners against the plane z = 0.
struct FlapOnPlane;

impl ContactDetector for FlapOnPlane {
    fn detect(&mut self, model: &Model, data: &Data, margin: f64, contacts: &mut Vec<Contact>) {
        BoxOnPlane { friction: 0.8, restitution: 0.0 }.detect(model, data, margin, contacts);
        for y in [-0.1, 0.1] {
            let p = data.x_world_body[2].transform_point(&Vector3::new(0.2, y, 0.0));
            if p.z < margin {
                let (point, distance) = (p - Vector3::z() * (0.5 * p.z), p.z);
                let contact = Contact {
                    body: 2,
                    touches: Touches::Static,
                    point,
                    normal: Vector3::z(),
                    distance,
                    friction: 0.8,
                    restitution: 0.0,
                };
                contacts.push(contact);
            }
        }
    }
}

#[test]
fn stops_and_sticking_are_solved_with_the_contacts() {
    let model = box_with_flap();
    let mut sim = Simulator::new(model.clone(), Integrator::Rk4, 1e-3).unwrap();
    let mut q = configuration::neutral(&model);
    q[2] = 0.3;
    q[7] = 0.3;
    let mut qd = DVector::zeros(model.nv());
    qd.copy_from_slice(&[0.2, 0.0, 0.0, 0.5, -1.0, 0.3, 6.0]);
    let mut state = SimState::new(q, qd);
    let mut detector = FlapOnPlane;
    let e0 = sim.mechanical_energy(&state);
    let (mut previous, mut worst_gain, mut largest_kinetic, mut at_stop) = (e0, 0.0_f64, 0.0_f64, false);
    for _ in 0..4000 {
        sim.step_with_contacts(&mut state, &mut detector, &mut []).unwrap();
        let e = sim.mechanical_energy(&state);
        worst_gain = worst_gain.max(e - previous);
        previous = e;
        largest_kinetic = largest_kinetic.max(kinetic_energy(&model, &mut Data::new(&model), &state.q, &state.qd));
        assert!(state.q[7].abs() <= 0.6 + 1e-12, "the flap stays within its stops: {}", state.q[7]);
        at_stop |= (state.q[7].abs() - 0.6).abs() < 1e-12;
    }
    let e = &state.energy;
    let balance = sim.mechanical_energy(&state) - e0 - (e.contact - e.impacts - e.friction);
    eprintln!(
        "box with flap: worst gain {worst_gain:.1e} J, ledger off by {balance:.1e} J, contact {:.4} J, impacts {:.4} J, friction {:.4} J",
        e.contact, e.impacts, e.friction
    );
    assert!(at_stop, "the flap hit a stop");
    assert!(worst_gain <= 1e-9 * largest_kinetic, "gained {worst_gain} J in a step");
    assert!(balance.abs() < 1e-8 * largest_kinetic, "ledger off by {balance} J");
    assert!(state.qd.amax() < 1e-6, "at rest after 4 s: {:?}", state.qd.as_slice());
}

#[test]
fn a_box_started_inside_the_ground_is_pushed_out() {
    let model = box_robot(Vector3::new(0.0, 0.0, -G));
    let mut sim = Simulator::new(model.clone(), Integrator::Rk4, 1e-3).unwrap();
    let mut state = resting(&model, HALF[2] - 0.05);
    let mut detector = BoxOnPlane { friction: 0.8, restitution: 0.0 };
    run(&mut sim, &mut state, &mut detector, 2.0);
    let depth = HALF[2] - state.q[2];
    assert!(depth < sim.contact_settings().margin, "still {depth} m deep after 2 s");
    assert!(state.energy.contact > 0.0, "lifting it out is booked: {} J", state.energy.contact);
}
