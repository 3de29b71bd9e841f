//! Fuzzes the simulator's entry with imported models: any text that
//! `lagrange_cad::urdf::parse_str` imports must be accepted by `Simulator::new` and
//! survive a few dozen steps of every integrator under zero torque, position and
//! velocity commands (PD and computed torque) and an external wrench, ending in `Ok`
//! or a `SimError`, never a panic (`fuzz/common/simulate_imported.rs`).
//!
//! The text is named `robot.urdf` in a folder under the temporary folder that does
//! not exist, as for the `urdf` target.
#![no_main]

use lagrange_cad::urdf::{UrdfOptions, parse_str};
use libfuzzer_sys::fuzz_target;

#[path = "../common/simulate_imported.rs"]
mod simulate_imported;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let file = std::env::temp_dir().join("lagrange-fuzz-no-files").join("robot.urdf");
    if let Ok(robot) = parse_str(text, &file, &UrdfOptions::default()) {
        simulate_imported::simulate_imported(&robot.model);
    }
});
