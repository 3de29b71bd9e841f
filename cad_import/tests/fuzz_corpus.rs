//! The fuzz corpora (`fuzz/corpus/TARGET/`: the seeds and the inputs the fuzz
//! targets crashed on once) replayed through the reader each target fuzzes, as
//! the targets call it (`fuzz/fuzz_targets/TARGET.rs`), so the fixed inputs stay
//! fixed without cargo-fuzz. An `Err` is fine; a panic is not. The `urdf_simulate` and
//! `robot_toml_simulate` corpora also go through the simulation their targets run on
//! every imported model (`fuzz/common/simulate_imported.rs`, included here as it is
//! there).

use std::panic::{self, AssertUnwindSafe};
use std::path::{Path, PathBuf};

use lagrange_cad::simscape::SimscapeOptions;
use lagrange_cad::urdf::UrdfOptions;
use lagrange_cad::{robot_toml, simscape, urdf};

#[path = "../../fuzz/common/simulate_imported.rs"]
mod simulate_imported;

/// The corpora of every fuzz target.
fn corpus_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../fuzz/corpus")
}

/// The file name the fuzz target `target` gives its text: in a folder that does
/// not exist, so that no include, mesh or `source` resolves.
fn fake_file(target: &str) -> PathBuf {
    let name = match target {
        "urdf" | "urdf_simulate" => "robot.urdf",
        "xacro" => "robot.urdf.xacro",
        "simscape" => "robot.xml",
        "robot_toml" | "robot_toml_simulate" => "robot.robot.toml",
        other => panic!("fuzz/corpus/{other}: no fuzz target of that name"),
    };
    std::env::temp_dir().join("lagrange-fuzz-no-files").join(name)
}

/// Reads `text` as the fuzz target `target` does, ignoring the result; whether a
/// model was simulated.
fn read(target: &str, text: &str) -> bool {
    let file = fake_file(target);
    match target {
        "urdf" | "xacro" => drop(urdf::parse_str(text, &file, &UrdfOptions::default())),
        "urdf_simulate" => {
            if let Ok(robot) = urdf::parse_str(text, &file, &UrdfOptions::default()) {
                simulate_imported::simulate_imported(&robot.model);
                return true;
            }
        }
        "robot_toml_simulate" => {
            if let Ok(description) = robot_toml::parse_str(text, &file, &UrdfOptions::default()) {
                simulate_imported::simulate_imported(&description.robot.model);
                return true;
            }
        }
        "simscape" => drop(simscape::parse_str(text, &file, &SimscapeOptions::default())),
        _ => drop(robot_toml::parse_str(text, &file, &UrdfOptions::default())),
    }
    false
}

#[test]
fn every_corpus_input_reads_without_a_panic() {
    let mut targets: Vec<PathBuf> =
        std::fs::read_dir(corpus_root()).expect("fuzz/corpus").map(|e| e.expect("entry").path()).collect();
    targets.sort();
    assert!(targets.len() >= 6, "fuzz/corpus has {} targets", targets.len());
    let mut panicked = Vec::new();
    let mut count = 0;
    let mut simulations = 0;
    for dir in targets {
        let target = dir.file_name().expect("a name").to_string_lossy().into_owned();
        let mut inputs: Vec<PathBuf> =
            std::fs::read_dir(&dir).expect("a corpus").map(|e| e.expect("entry").path()).collect();
        inputs.sort();
        assert!(!inputs.is_empty(), "{} is empty", dir.display());
        for input in inputs {
            let bytes = std::fs::read(&input).expect("readable");
            // The targets skip bytes that are not UTF-8.
            let Ok(text) = std::str::from_utf8(&bytes) else { continue };
            count += 1;
            match panic::catch_unwind(AssertUnwindSafe(|| read(&target, text))) {
                Ok(simulated) => simulations += simulated as usize,
                Err(_) => panicked.push(input.display().to_string()),
            }
        }
    }
    assert!(count > 0, "no input replayed");
    // The samples and seeds of the simulating targets import: the simulation is replayed too.
    assert!(simulations >= 6, "only {simulations} imported models were simulated");
    assert!(panicked.is_empty(), "the readers panicked on {panicked:#?}");
}
