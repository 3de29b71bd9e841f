#!/usr/bin/env bash
# Runs every fuzz target (fuzz_targets/*.rs, as `cargo fuzz list` names them: the readers of
# lagrange_cad, and urdf_simulate and robot_toml_simulate, the simulator on every URDF and
# robot.toml that imports) for a while.
#
#   fuzz/run.sh [SECONDS_PER_TARGET]        (default 60)
#
# What it does, and why:
# - Installs cargo-fuzz 0.13.2 (`cargo install cargo-fuzz --locked --version 0.13.2`, the
#   version this was tested with) if `cargo fuzz` is missing.
# - Builds on the stable toolchain with RUSTC_BOOTSTRAP=1: cargo fuzz passes nightly-only
#   flags (-Zsanitizer=address, the sanitizer-coverage passes), and the project has no
#   nightly. The stable toolchain ships the address sanitizer runtime, so ASan links; set
#   LAGRANGE_FUZZ_SANITIZER=none to build without it where it does not (coverage-guided
#   fuzzing still works, only memory errors in unsafe code go unseen).
# - Builds optimised (`cargo fuzz build -O`: overflow checks and debug assertions off) into fuzz/target, which
#   git ignores.
# - Runs the targets one after another (the machines have few cores), each for
#   SECONDS_PER_TARGET (the binaries as built, as `cargo fuzz run` runs them) with -max_total_time, -rss_limit_mb=2048 (an input using more
#   memory is a finding) and -timeout=10 (an input taking longer than 10 s is one too).
#   Each run reads the committed seeds in fuzz/corpus/TARGET but writes the inputs it
#   finds to the scratch corpus fuzz/target/corpus/TARGET (kept between runs), so runs
#   do not dirty git. Logs go to fuzz/target/logs/TARGET.log.
# - Exits 1 if a target crashed (a panic, a timeout, out of memory), after running the
#   others, printing each reproducer (written by libFuzzer to fuzz/artifacts/TARGET/, which
#   git ignores).
#   Reproduce one with `cargo fuzz run -O TARGET REPRODUCER` (with the same environment);
#   `cargo fuzz tmin -O TARGET REPRODUCER` minimises it. Add fixed inputs to
#   fuzz/corpus/TARGET/: cad_import/tests/fuzz_corpus.rs replays them in `cargo test`.
set -euo pipefail

seconds="${1:-60}"
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -eq 0 ]; then
    echo "usage: $0 [SECONDS_PER_TARGET]   (a positive whole number; default 60)" >&2
    exit 2
fi

cd "$(dirname "$0")"
export RUSTC_BOOTSTRAP=1
export CARGO_TARGET_DIR="$PWD/target"
sanitizer="${LAGRANGE_FUZZ_SANITIZER:-address}"

if ! cargo fuzz --version >/dev/null 2>&1; then
    echo "== installing cargo-fuzz"
    start=$SECONDS
    cargo install cargo-fuzz --locked --version 0.13.2
    echo "== cargo-fuzz installed in $((SECONDS - start)) s"
fi

echo "== building the fuzz targets (sanitizer: $sanitizer)"
start=$SECONDS
cargo fuzz build -O --sanitizer "$sanitizer"
echo "== built in $((SECONDS - start)) s"

# The binaries cargo fuzz built, run as they are: `cargo fuzz run` would rebuild them first
# whenever a source file changed meanwhile.
binaries="target/$(rustc -vV | sed -n 's/^host: //p')/release"
mkdir -p target/logs
crashed=()
for target in $(cargo fuzz list); do
    echo "== fuzzing $target for $seconds s"
    mkdir -p "target/corpus/$target"
    log="target/logs/$target.log"
    mkdir -p "artifacts/$target"
    if "$binaries/$target" -artifact_prefix="artifacts/$target/" -max_total_time="$seconds" -rss_limit_mb=2048 \
        -timeout=10 -print_final_stats=1 "target/corpus/$target" "corpus/$target" >"$log" 2>&1; then
        grep -E '^#[0-9]+.*DONE|^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)' "$log" || true
    else
        crashed+=("$target")
        tail -n 40 "$log"
        reproducer=$(grep -oE 'Test unit written to [^ ]+' "$log" | awk '{print $NF}' | tail -n 1)
        echo "!! $target crashed; reproducer: ${reproducer:-see $log}"
    fi
done

if [ ${#crashed[@]} -ne 0 ]; then
    echo "== crashed: ${crashed[*]}"
    exit 1
fi
echo "== no crash in ${seconds} s per target"
