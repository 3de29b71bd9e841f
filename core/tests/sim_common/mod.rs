//! Small robots for the simulator's tests, and stepping helpers.
#![allow(dead_code)]

use lagrange::actuator::DcMotor;
use lagrange::simulate::{SimState, Simulator};
use lagrange::*;
use nalgebra::{Matrix3, Vector3};

/// A rod of mass `m` \[kg\] and length `l` \[m\] hanging from its joint along −z (its
/// centre of mass at −l/2 z), thin about z.
pub fn rod(m: f64, l: f64) -> SpatialInertia {
    SpatialInertia::from_mass_com_inertia(
        m,
        Vector3::new(0.0, 0.0, -l / 2.0),
        Matrix3::from_diagonal(&Vector3::new(m * l * l / 12.0, m * l * l / 12.0, 1e-6)),
    )
}

/// A revolute joint about y from `parent` to `child`, `offset` \[m\] down the parent.
pub fn hinge(name: &str, parent: &str, child: &str, offset: f64) -> JointSpec {
    let placement = Transform::from_translation(Vector3::new(0.0, 0.0, -offset));
    JointSpec::new(name, JointType::Moving(JointKind::Revolute), parent, child, placement, Vector3::y())
}

/// A rod of mass `m` \[kg\] and length `l` \[m\] hinged at one end about y, gravity −z;
/// q = 0 hangs straight down.
pub fn pendulum(m: f64, l: f64, actuator: Actuator, limits: Option<PositionLimits>) -> Model {
    let mut joint = hinge("hinge", "base", "rod", 0.0);
    joint.actuator = actuator;
    joint.limits = limits;
    let mut b = ModelBuilder::new("pendulum");
    b.add_link("base", SpatialInertia::zero()).add_link("rod", rod(m, l)).add_joint(joint);
    b.build().unwrap()
}

/// Example 5.2's geared arm with a DC motor (parameters of our choosing); also its
/// mass \[kg\] and length \[m\].
pub fn geared_arm(inductance: f64) -> (Model, f64, f64) {
    let motor = DcMotor {
        resistance: 1.2,
        inductance,
        torque_constant: 0.05,
        back_emf: 0.05,
        voltage_limit: None,
        current_limit: None,
    };
    let a = Actuator {
        gear_ratio: 20.0,
        rotor_inertia: 3e-5,
        motor_viscous: 2e-5,
        joint_viscous: 0.01,
        motor: Some(motor),
        ..Actuator::default()
    };
    (pendulum(0.8, 0.4, a, None), 0.8, 0.4)
}

/// A chain of rods `0.4 m` long hinged about y (a vertical plane), one joint per
/// actuator and limits, with a `tool` frame welded at the tip.
pub fn planar_chain(name: &str, joints: &[(Actuator, Option<PositionLimits>)]) -> Model {
    let mut b = ModelBuilder::new(name);
    b.add_link("base", SpatialInertia::zero());
    let mut parent = "base".to_string();
    for (k, (actuator, limits)) in joints.iter().enumerate() {
        let link = format!("link{}", k + 1);
        let mut joint = hinge(&format!("joint{}", k + 1), &parent, &link, if k == 0 { 0.0 } else { 0.4 });
        joint.actuator = *actuator;
        joint.limits = *limits;
        b.add_link(&link, rod(2.0 / (k + 1) as f64, 0.4)).add_joint(joint);
        parent = link;
    }
    let tool = Transform::from_translation(Vector3::new(0.05, 0.0, -0.4));
    b.add_link("tool", SpatialInertia::zero()).add_joint(JointSpec::new(
        "tool_weld",
        JointType::Fixed,
        parent,
        "tool",
        tool,
        Vector3::z(),
    ));
    b.build().unwrap()
}

/// Steps `seconds` \[s\], calling `each` after every step.
pub fn run(sim: &mut Simulator, state: &mut SimState, seconds: f64, mut each: impl FnMut(&mut Simulator, &SimState)) {
    let steps = (seconds / sim.dt()).round() as usize;
    for _ in 0..steps {
        sim.step(state).unwrap();
        each(sim, state);
    }
}

/// Every number of a state as bits (time, q, q̇, currents, ledger, step size), so that
/// `-0.0` and `0.0` differ and NaN equals itself.
pub fn bits(state: &SimState) -> Vec<u64> {
    let e = &state.energy;
    let ledger = [e.electrical, e.resistive, e.friction, e.actuator_work, e.external_work, e.impacts];
    [state.time, state.step_size]
        .iter()
        .chain(state.q.iter())
        .chain(state.qd.iter())
        .chain(state.current.iter())
        .chain(ledger.iter())
        .map(|x| x.to_bits())
        .collect()
}

/// \[J\] ∫ f dt over samples `f` spaced `dt` \[s\] apart, by the trapezoid rule.
pub fn trapezoid(samples: &[f64], dt: f64) -> f64 {
    samples.windows(2).map(|w| 0.5 * (w[0] + w[1]) * dt).sum()
}
