//! `lagrange bench` as a user runs it: every figure of `--json` is present and positive
//! (the Panda with its 9 joints, coupled fingers independent, and a floating base), and
//! bad input is a clear error, never a panic.

mod common;

use common::*;
use serde_json::Value;

/// The figures `--json` must give, in ns per call.
const FIGURES: [&str; 9] = [
    "rnea_ns",
    "crba_ns",
    "aba_ns",
    "bias_ns",
    "coriolis_ns",
    "jacobian_ns",
    "step_euler_ns",
    "step_rk4_ns",
    "step_dopri5_ns",
];

/// `lagrange bench MODEL --json` with a tiny batch setup: (success, stdout as JSON or
/// Null, stderr).
fn bench(model: &str, extra: &[&str]) -> (bool, Value, String) {
    let mut args = vec!["bench", model, "--json", "--batches", "1", "--states", "3", "--rounds", "1"];
    args.extend_from_slice(extra);
    let out = lagrange(&args, None);
    let stderr = text(&out.stderr);
    assert!(!stderr.contains("panicked"), "{stderr}");
    (out.status.success(), serde_json::from_slice(&out.stdout).unwrap_or(Value::Null), stderr)
}

#[test]
fn json_has_every_figure_positive() {
    let model = reference("panda.urdf");
    let (ok, json, stderr) = bench(model.to_str().unwrap(), &[]);
    assert!(ok, "{stderr}");
    for key in FIGURES {
        let ns = json[key].as_f64().unwrap_or_else(|| panic!("no `{key}` in {json}"));
        assert!(ns > 0.0 && ns.is_finite(), "{key} = {ns}");
    }
    assert_eq!(json["model"], "panda");
    assert_eq!(json["nv"], 9, "the fingers' coupling is dropped, as for eval");
    assert_eq!(
        (json["batches"].as_u64(), json["states"].as_u64(), json["rounds"].as_u64()),
        (Some(1), Some(3), Some(1))
    );
    assert_eq!(json["calls_per_batch"], 3);
    assert!(json["frame"].is_string());
    assert_eq!(json["debug_build"], cfg!(debug_assertions));
    if cfg!(debug_assertions) {
        assert!(stderr.contains("debug build"), "{stderr}");
    }
}

#[test]
fn floating_base_and_builtin_robots() {
    let model = reference("ur5_robot.urdf");
    let (ok, json, stderr) = bench(model.to_str().unwrap(), &["--floating-base"]);
    assert!(ok, "{stderr}");
    assert_eq!((json["nq"].as_u64(), json["nv"].as_u64()), (Some(13), Some(12)));
    let (ok, json, stderr) = bench("builtin:puma560", &[]);
    assert!(ok, "{stderr}");
    assert!(json["step_dopri5_ns"].as_f64().is_some_and(|ns| ns > 0.0));
}

#[test]
fn table_without_json() {
    let out = lagrange(&["bench", "builtin:puma560", "--batches", "1", "--states", "2", "--rounds", "1"], None);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let table = text(&out.stdout);
    for row in
        ["rnea", "crba", "aba", "bias", "coriolis_matrix", "frame_jacobian", "step euler", "step rk4", "step dopri5"]
    {
        assert!(table.contains(row), "{table}");
    }
}

#[test]
fn bad_input_is_a_clear_error() {
    let (ok, _, stderr) = bench("no/such/robot.urdf", &[]);
    assert!(!ok && stderr.contains("no/such/robot.urdf"), "{stderr}");
    let (ok, _, stderr) = bench("builtin:nonesuch", &[]);
    assert!(!ok && stderr.contains("no built-in robot is called `nonesuch`"), "{stderr}");
    let out = lagrange(&["bench", "builtin:puma560", "--batches", "0"], None);
    let stderr = text(&out.stderr);
    assert!(!out.status.success() && stderr.contains("--batches"), "{stderr}");
    let out = lagrange(&["bench", "builtin:puma560", "--states", "many"], None);
    let stderr = text(&out.stderr);
    assert!(!out.status.success() && stderr.contains("--states"), "{stderr}");
}

/// A bench library for `--against` (the C interface of `cli/src/bench_against.rs`):
/// algorithm k takes 1000 + k ns per call; `open` reads the robot's nv from the model
/// file (a number) and fails on a file that does not start with one.
const STUB_C: &str = r#"
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
static const char *error = "";
const char *lagrange_bench_name(void) { return "Stub 1.0"; }
void *lagrange_bench_open(const char *model, const char *frame, uint32_t states, uint64_t seed) {
  (void)frame; (void)states; (void)seed;
  FILE *f = fopen(model, "r");
  unsigned nv;
  if (!f) { error = "cannot open the file"; return NULL; }
  int ok = fscanf(f, "%u", &nv) == 1;
  fclose(f);
  if (!ok) { error = "no nv in the file"; return NULL; }
  uint32_t *bench = malloc(sizeof *bench);
  *bench = nv;
  return bench;
}
const char *lagrange_bench_error(void) { return error; }
uint32_t lagrange_bench_nv(void *bench) { return *(uint32_t *)bench; }
double lagrange_bench_batch_ns(void *bench, uint32_t k, uint32_t rounds) { (void)bench; (void)rounds; return 1000.0 + k; }
void lagrange_bench_close(void *bench) { free(bench); }
"#;

/// Builds the stub library with `cc` (the C compiler Rust links with) in a fresh
/// directory; returns the directory and the library.
fn stub_library(name: &str) -> (std::path::PathBuf, std::path::PathBuf) {
    let dir = std::env::temp_dir().join(format!("lagrange_bench_against_{name}_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let source = dir.join("stub.c");
    std::fs::write(&source, STUB_C).unwrap();
    let library = dir.join("libstub.so");
    let out = std::process::Command::new("cc")
        .args(["-shared", "-fPIC", "-O2", "-o"])
        .arg(&library)
        .arg(&source)
        .output()
        .expect("`cc` (the C compiler Rust links with) runs");
    assert!(out.status.success(), "cc failed: {}", text(&out.stderr));
    (dir, library)
}

#[test]
fn against_a_library_in_the_same_process() {
    let (dir, library) = stub_library("ok");
    let their_model = dir.join("panda.txt");
    std::fs::write(&their_model, "9\n").unwrap();
    let model = reference("panda.urdf");
    let args = ["--against", library.to_str().unwrap(), "--against-model", their_model.to_str().unwrap()];
    let (ok, json, stderr) = bench(model.to_str().unwrap(), &args);
    assert!(ok, "{stderr}");
    let against = &json["against"];
    assert_eq!(against["name"], "Stub 1.0");
    // The algorithms' numbers are the interface's: rnea 0 … jacobian 5, crba_upper 6.
    for (k, name) in ["rnea", "crba", "aba", "bias", "coriolis", "jacobian", "crba_upper"].iter().enumerate() {
        assert_eq!(against[format!("{name}_ns")].as_f64(), Some(1000.0 + k as f64), "{against}");
    }
    // Their batches take a constant time, so the median of the batch ratios is our median over theirs.
    for (k, name) in ["rnea", "crba", "aba", "bias", "coriolis", "jacobian"].iter().enumerate() {
        let ours = json[format!("{name}_ns")].as_f64().unwrap();
        let ratios = &against["ratios"][name];
        assert_eq!(ratios["median"].as_f64(), Some(ours / (1000.0 + k as f64)), "{name}: {ratios}");
        let (low, high) = (ratios["low"].as_f64().unwrap(), ratios["high"].as_f64().unwrap());
        assert!(low <= ratios["median"].as_f64().unwrap() && ratios["median"].as_f64().unwrap() <= high, "{ratios}");
    }
    assert!(against["ratios"].get("crba_upper").is_none(), "we time no upper-triangle CRBA");
    // The table shows theirs too (the Puma 560: the stub's model file now says 6).
    std::fs::write(&their_model, "6\n").unwrap();
    let table_args = ["bench", "builtin:puma560", "--batches", "1", "--states", "2", "--rounds", "1"];
    let out = lagrange(&[&table_args[..], &args].concat(), None);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let table = text(&out.stdout);
    assert!(table.contains("Stub 1.0 in the same process") && table.contains("crba_upper"), "{table}");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn against_errors_name_the_library_and_the_model() {
    let (dir, library) = stub_library("errors");
    let model = reference("panda.urdf");
    let model = model.to_str().unwrap();
    // A library that is not there.
    let (ok, _, stderr) = bench(model, &["--against", "no/such/libbench.so", "--against-model", "x.txt"]);
    assert!(!ok && stderr.contains("cannot use `no/such/libbench.so` as a bench library"), "{stderr}");
    // The library refuses the model, with its reason.
    let bad = dir.join("bad.txt");
    std::fs::write(&bad, "nine").unwrap();
    let (ok, _, stderr) =
        bench(model, &["--against", library.to_str().unwrap(), "--against-model", bad.to_str().unwrap()]);
    assert!(!ok && stderr.contains("Stub 1.0 cannot open") && stderr.contains("no nv in the file"), "{stderr}");
    // Another robot.
    std::fs::write(&bad, "7").unwrap();
    let (ok, _, stderr) =
        bench(model, &["--against", library.to_str().unwrap(), "--against-model", bad.to_str().unwrap()]);
    assert!(!ok && stderr.contains("nv = 7") && stderr.contains("nv = 9"), "{stderr}");
    // One of the two options alone.
    let (ok, _, stderr) = bench(model, &["--against", library.to_str().unwrap()]);
    assert!(!ok && stderr.contains("--against-model"), "{stderr}");
    std::fs::remove_dir_all(dir).unwrap();
}
