//! The headless examples run and print what they promise (`cargo test` builds the
//! examples before it runs the tests; the windowed one is only built).

use std::path::PathBuf;
use std::process::Command;

/// `target/<profile>/examples/<name>` beside this test's binary.
fn example(name: &str) -> PathBuf {
    let exe = std::env::current_exe().expect("the test binary's path");
    exe.parent().and_then(|deps| deps.parent()).expect("target/<profile>/deps").join("examples").join(name)
}

/// Runs the example `name` with the plugin's folder as its manifest folder (where Bevy
/// looks for assets, as under `cargo run`); its stdout.
fn run(name: &str) -> String {
    let path = example(name);
    assert!(
        path.exists(),
        "{} is missing: run `cargo test` (which builds the examples), not `--test examples` alone",
        path.display()
    );
    let out =
        Command::new(&path).env("CARGO_MANIFEST_DIR", env!("CARGO_MANIFEST_DIR")).output().expect("the example starts");
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(out.status.success(), "{}\n{}", stdout, String::from_utf8_lossy(&out.stderr));
    stdout
}

#[test]
fn the_headless_example_runs() {
    let stdout = run("headless");
    assert!(stdout.contains("(500 steps): q = ["), "{stdout}");
}

/// With no torques and no contact, a floating robot released at rest falls as one rigid
/// body: its base drops ½ g t² = ½ · 1.62 · 0.5² = 0.2025 m (RK4 is exact for it).
#[test]
fn the_loader_settings_example_falls_under_the_moons_gravity() {
    let stdout = run("loader_settings");
    assert!(stdout.contains("solo: nq 19, nv 18, gravity [0.0, 0.0, -1.62]"), "{stdout}");
    assert!(stdout.contains("after 0.500 s the base is at z = -0.2025 m (fell 0.2025 m)"), "{stdout}");
}
