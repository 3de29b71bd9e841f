//! # lagrange_test_support — where the test suites find their data
//!
//! One place for every test of the workspace that reads files: the repository's own
//! (`assets/`, `tests/data/`), and the CAD sample collection that lives outside the
//! repository because the licences of some of its files do not allow a copy.
//!
//! The collection is `$LAGRANGE_CAD_SAMPLES` when that is set (it must then be a
//! folder: a wrong setting is a test failure, not a skip), else `../shared/cad_samples`
//! beside the checkout. When it is absent, every test that needs it says so on stderr
//! with a line starting `SKIPPED:` and passes; what the repository keeps
//! (`assets/cad_samples/`) is always tested.
//!
//! [`allocations`] counts allocations, for the tests that a hot path allocates nothing.

use std::path::{Path, PathBuf};

pub mod allocations;

/// The environment variable that names the CAD sample collection.
pub const SAMPLES_VARIABLE: &str = "LAGRANGE_CAD_SAMPLES";

/// The workspace's root folder (the checkout).
pub fn repo_root() -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    std::fs::canonicalize(&root).unwrap_or(root)
}

/// `relative` below the workspace root, which must exist (it is part of the repository).
pub fn repo_file(relative: &str) -> PathBuf {
    let path = repo_root().join(relative);
    assert!(path.exists(), "{} is part of the repository but is missing", path.display());
    path
}

/// The repository's copy of the CAD samples whose licence allows one.
pub fn kept_samples() -> PathBuf {
    repo_root().join("assets/cad_samples")
}

/// `relative` (`folder/file`) in the repository's copy of the samples, which every
/// checkout has.
pub fn kept(relative: &str) -> PathBuf {
    let path = kept_samples().join(relative);
    assert!(path.exists(), "{} is kept in the repository but is missing", path.display());
    path
}

/// The full CAD sample collection, when this machine has it: `$LAGRANGE_CAD_SAMPLES`
/// (which, when set, must be a folder) or `../shared/cad_samples` beside the checkout.
pub fn sample_collection() -> Option<PathBuf> {
    match std::env::var_os(SAMPLES_VARIABLE) {
        Some(dir) => {
            let dir = PathBuf::from(dir);
            assert!(dir.is_dir(), "${SAMPLES_VARIABLE} = {} is not a folder", dir.display());
            Some(dir)
        }
        None => Some(repo_root().join("../shared/cad_samples")).filter(|dir| dir.is_dir()),
    }
}

/// `relative` (`folder/file`) in the repository's copy of the samples, or else in the
/// full collection; `None`, after a `SKIPPED:` line on stderr, when neither has it.
pub fn sample(relative: &str) -> Option<PathBuf> {
    let kept = kept_samples().join(relative);
    if kept.exists() {
        return Some(kept);
    }
    if let Some(path) = sample_collection().map(|dir| dir.join(relative)).filter(|p| p.exists()) {
        return Some(path);
    }
    skipped(&format!("CAD sample {relative}"));
    None
}

/// Every file below the sample folders whose name starts with `folder_prefix`
/// (`"urdf_"`, `"sm"`) that ends in one of `extensions`, sorted: from the collection
/// when it is present, else from the repository's copy (after a `SKIPPED:` line naming
/// what is left out).
pub fn sample_files(folder_prefix: &str, extensions: &[&str]) -> Vec<PathBuf> {
    let root = sample_collection().unwrap_or_else(|| {
        skipped(&format!("the CAD samples {folder_prefix}* that are not kept in the repository"));
        kept_samples()
    });
    let mut files = Vec::new();
    for entry in std::fs::read_dir(&root).into_iter().flatten().flatten() {
        if entry.file_name().to_string_lossy().starts_with(folder_prefix) {
            files_below(&entry.path(), extensions, &mut files);
        }
    }
    files.sort();
    files
}

/// `path` relative to the sample folder it is in, for messages and table keys.
pub fn sample_name(path: &Path) -> String {
    [sample_collection(), Some(kept_samples())]
        .into_iter()
        .flatten()
        .find_map(|root| path.strip_prefix(root).ok().map(|p| p.display().to_string()))
        .unwrap_or_else(|| path.display().to_string())
}

/// Says loudly on stderr that `what` is not tested on this machine, and why: the CAD
/// samples that are not kept are absent.
pub fn skipped(what: &str) {
    skip(&format!(
        "{what}: not in the repository (its licence does not allow a copy) and no sample collection at \
         ${SAMPLES_VARIABLE} or ../shared/cad_samples"
    ));
}

/// Writes `SKIPPED: {why}` to stderr where every `cargo test` run shows it ([`loud`]).
pub fn skip(why: &str) {
    loud("SKIPPED", why);
}

/// Writes `EXPECTED FAILURE: {what}` where every run shows it ([`loud`]): a case that
/// fails on purpose is named, never silent.
pub fn expected_failure(what: &str) {
    loud("EXPECTED FAILURE", what);
}

/// Writes `{label}: {text}` to the process's stderr itself, past the test harness's
/// capture (which swallows `eprintln!` of a passing test).
fn loud(label: &str, text: &str) {
    use std::io::Write;
    let _ = writeln!(std::io::stderr(), "{label}: {text}");
}

fn files_below(dir: &Path, extensions: &[&str], out: &mut Vec<PathBuf>) {
    for path in std::fs::read_dir(dir).into_iter().flatten().flatten().map(|e| e.path()) {
        if path.is_dir() {
            files_below(&path, extensions, out);
        } else if path.file_name().is_some_and(|n| extensions.iter().any(|e| n.to_string_lossy().ends_with(e))) {
            out.push(path);
        }
    }
}
