//! Fuzzes the simulator's entry with `*.robot.toml` models (DC motors, gearboxes,
//! Coulomb and Stribeck friction, stops): any text that
//! `lagrange_cad::robot_toml::parse_str` imports must be accepted by `Simulator::new`
//! and survive a few dozen steps of every integrator under zero torque, position,
//! velocity, voltage and current commands and an external wrench, ending in `Ok` or a
//! `SimError`, never a panic (`fuzz/common/simulate_imported.rs`).
//!
//! The text is named `robot.robot.toml` in a folder under the temporary folder that
//! does not exist, as for the `robot_toml` target.
#![no_main]

use lagrange_cad::robot_toml::parse_str;
use lagrange_cad::urdf::UrdfOptions;
use libfuzzer_sys::fuzz_target;

#[path = "../common/simulate_imported.rs"]
mod simulate_imported;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let file = std::env::temp_dir().join("lagrange-fuzz-no-files").join("robot.robot.toml");
    if let Ok(robot) = parse_str(text, &file, &UrdfOptions::default()) {
        simulate_imported::simulate_imported(&robot.robot.model);
    }
});
