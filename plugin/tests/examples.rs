//! The headless example runs and prints the fall (`cargo test` builds the examples
//! before it runs the tests; the windowed one is only built).

use std::path::PathBuf;
use std::process::Command;

/// `target/<profile>/examples/<name>` beside this test's binary.
fn example(name: &str) -> PathBuf {
    let exe = std::env::current_exe().expect("the test binary's path");
    exe.parent().and_then(|deps| deps.parent()).expect("target/<profile>/deps").join("examples").join(name)
}

#[test]
fn the_headless_example_runs() {
    let path = example("headless");
    assert!(
        path.exists(),
        "{} is missing: run `cargo test` (which builds the examples), not `--test examples` alone",
        path.display()
    );
    let out = Command::new(&path).output().expect("the example starts");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{}\n{}", stdout, String::from_utf8_lossy(&out.stderr));
    assert!(stdout.contains("(500 steps): q = ["), "{stdout}");
}
