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

/// A free box of `mass` \[kg\] and half-sides `half` \[m\] with a flap (0.3 kg) hinged on
/// its top +x edge about y: limits ±0.6 rad (enforced) and Coulomb friction 0.02 N m on
/// the hinge.
pub fn box_with_flap(mass: f64, half: [f64; 3]) -> Model {
    let [a, b, c] = half;
    let mut builder = ModelBuilder::new("box_with_flap");
    builder.add_link(
        "box",
        SpatialInertia::from_mass_com_inertia(
            mass,
            Vector3::zeros(),
            inertia::solid_box(mass, 2.0 * a, 2.0 * b, 2.0 * c),
        ),
    );
    let flap = SpatialInertia::from_mass_com_inertia(
        0.3,
        Vector3::new(0.1, 0.0, 0.0),
        inertia::solid_box(0.3, 0.2, 0.2, 0.01),
    );
    builder.add_link("flap", flap);
    let mut hinge = JointSpec::new(
        "hinge",
        JointType::Moving(JointKind::Revolute),
        "box",
        "flap",
        Transform::from_translation(Vector3::new(a, 0.0, c)),
        Vector3::y(),
    );
    hinge.limits = Some(PositionLimits { lower: -0.6, upper: 0.6, enforced: true });
    hinge.actuator = Actuator { joint_coulomb: actuator::Coulomb::symmetric(0.02), ..Actuator::default() };
    builder.add_joint(hinge).floating_base(true);
    builder.build().unwrap()
}

/// Two 0.2 m arms pivoted 1 m apart whose tips a spherical closure joins: their tips
/// never meet, so the loop cannot close.
pub fn arms_apart() -> Model {
    let arm = |name: &str, x: f64| {
        JointSpec::new(
            name,
            JointType::Moving(JointKind::Revolute),
            "base",
            format!("{name}_link"),
            Transform::from_translation(Vector3::new(x, 0.0, 0.0)),
            Vector3::z(),
        )
    };
    let tip = Transform::from_translation(Vector3::new(0.2, 0.0, 0.0));
    let mut b = ModelBuilder::new("apart");
    b.add_link("base", SpatialInertia::zero())
        .add_link("left_link", robots::four_bar::bar(0.2))
        .add_link("right_link", robots::four_bar::bar(0.2))
        .add_joint(arm("left", 0.0))
        .add_joint(arm("right", 1.0))
        .add_loop(LoopSpec {
            name: "tips".into(),
            link_a: "left_link".into(),
            x_link_a_frame: tip,
            link_b: "right_link".into(),
            x_link_b_frame: tip,
            kind: LoopKind::Spherical,
            axis: Vector3::z(),
        });
    b.build().unwrap()
}
