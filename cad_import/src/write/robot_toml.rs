//! A `*.robot.toml` beside a written URDF: the URDF as `source`, plus every actuator
//! value URDF cannot say.

use std::fmt::Write as _;

use lagrange::actuator::Coulomb;
use lagrange::{Actuator, Model};

/// The `*.robot.toml` text for `model` whose links and joints are in the URDF at
/// `source` (a path relative to the robot.toml). Each joint whose actuator differs
/// from the ideal one gets an `[actuators.NAME]` table with the keys that differ
/// (the gear ratio too, though the URDF's transmission says it, so the file reads on
/// its own). Motor masses carried by links (`motor_mass`) are part of the written
/// inertias and are not repeated. The gravity is written, and each loop closure as a
/// `[[loop]]` (URDF can state neither). Couplings are the URDF's `<mimic>`s.
pub fn to_robot_toml(model: &Model, source: &str) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "# written by lagrange {}", env!("CARGO_PKG_VERSION"));
    let _ = writeln!(out, "name = {}", quoted(model.name()));
    let _ = writeln!(out, "source = {}", quoted(source));
    let g = model.gravity();
    let _ = writeln!(out, "gravity = [{:?}, {:?}, {:?}]", g.x, g.y, g.z);
    let ideal = Actuator::default();
    for joint in model.joints().iter().filter(|j| j.actuator != ideal) {
        let a = &joint.actuator;
        let _ = writeln!(out, "\n[actuators.{}]", quoted(&joint.name));
        let numbers = [
            ("gear_ratio", a.gear_ratio, ideal.gear_ratio),
            ("rotor_inertia", a.rotor_inertia, ideal.rotor_inertia),
            ("viscous", a.motor_viscous, ideal.motor_viscous),
            ("joint_viscous", a.joint_viscous, ideal.joint_viscous),
        ];
        for (key, value, default) in numbers {
            if value != default {
                let _ = writeln!(out, "{key} = {value:?}");
            }
        }
        for (key, levels) in [("coulomb", a.motor_coulomb), ("joint_coulomb", a.joint_coulomb)] {
            if levels != Coulomb::default() {
                let _ = writeln!(out, "{key} = [{:?}, {:?}]", levels.positive, levels.negative);
            }
        }
        if let Some(s) = a.stribeck {
            let (p, n, v) = (s.static_levels.positive, s.static_levels.negative, s.velocity);
            let _ = writeln!(out, "stribeck = {{ static = [{p:?}, {n:?}], velocity = {v:?} }}");
        }
        if let Some(m) = a.motor {
            let _ = writeln!(out, "[actuators.{}.dc_motor]", quoted(&joint.name));
            let _ = writeln!(out, "resistance = {:?}", m.resistance);
            let _ = writeln!(out, "inductance = {:?}", m.inductance);
            let _ = writeln!(out, "torque_constant = {:?}", m.torque_constant);
            let _ = writeln!(out, "back_emf = {:?}", m.back_emf);
            if let Some(limit) = m.voltage_limit {
                let _ = writeln!(out, "voltage_limit = {limit:?}");
            }
            if let Some(limit) = m.current_limit {
                let _ = writeln!(out, "current_limit = {limit:?}");
            }
        }
    }
    for closure in model.loops() {
        let s = &closure.spec;
        let _ = writeln!(out, "\n[[loop]]");
        let _ = writeln!(out, "name = {}", quoted(&s.name));
        let _ = writeln!(out, "link_a = {}", quoted(&s.link_a));
        let _ = writeln!(out, "link_b = {}", quoted(&s.link_b));
        let _ = writeln!(out, "kind = {}", quoted(s.kind.name()));
        let _ = writeln!(out, "axis = {}", triple(&s.axis.into()));
        for (suffix, x) in [("a", &s.x_link_a_frame), ("b", &s.x_link_b_frame)] {
            let _ = writeln!(out, "xyz_{suffix} = {}", triple(&x.translation.into()));
            let _ = writeln!(out, "rpy_{suffix} = {}", triple(&super::urdf::rpy(&x.rotation)));
        }
    }
    out
}

/// `[x, y, z]` in shortest round-trip form.
fn triple(v: &[f64; 3]) -> String {
    format!("[{:?}, {:?}, {:?}]", v[0], v[1], v[2])
}

/// A TOML basic string.
fn quoted(text: &str) -> String {
    let mut out = String::from("\"");
    for c in text.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if c.is_control() => {
                let _ = write!(out, "\\u{:04X}", u32::from(c));
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}
