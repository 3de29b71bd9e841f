#!/usr/bin/env bash
# Times Lagrange against Pinocchio's C++ on the UR5, the Panda and Baxter in one process:
# `lagrange bench --against` loads pinocchio_bench.cpp built as a shared library and takes
# each of Pinocchio's batches right after ours of the same algorithm, the same calls over
# the same kind of states; prints ns and Lagrange / Pinocchio ratios. From the repository:
#
#   tests/benches/compare_pinocchio.sh            # REPEATS=3 STATES=256 BATCHES=9 ROUNDS=20
#
# Needs python3 (with venv), g++ and cargo; downloads pin==4.1.0 and cmeel-eigen from PyPI
# into WORK (default target/compare_pinocchio), reused on the next run.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
WORK=${WORK:-$ROOT/target/compare_pinocchio}
REPEATS=${REPEATS:-3}
STATES=${STATES:-256}
BATCHES=${BATCHES:-9}
ROUNDS=${ROUNDS:-20}
SEED=${SEED:-0}
ROBOTS=(ur5_robot panda baxter)
export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-$ROOT/target}
LAGRANGE=$CARGO_TARGET_DIR/release/lagrange

step_start=0
step() {
  step_end
  step_start=$(date +%s)
  step_name=$1
  echo "== $step_name"
}
step_end() {
  if [ "$step_start" != 0 ]; then echo "   ($step_name: $(($(date +%s) - step_start)) s)"; fi
}

step "tools"
if ! command -v g++ > /dev/null; then
  echo "g++ missing; installing it with apt-get (needs root)"
  apt-get install -y g++
fi
g++ --version | head -1
python3 --version
mkdir -p "$WORK"

step "Python venv with pin==4.1.0 and cmeel-eigen==3.4.1 in $WORK/venv"
if [ ! -x "$WORK/venv/bin/python" ]; then python3 -m venv "$WORK/venv"; fi
"$WORK/venv/bin/pip" install -q pin==4.1.0 cmeel-eigen==3.4.1
PY=$WORK/venv/bin/python
PREFIX=$("$PY" -c 'import cmeel, os; print(os.path.join(os.path.dirname(cmeel.__path__[0]), "cmeel.prefix"))')
echo "headers and libraries: $PREFIX"

step "libpinocchio_bench.so (g++ -O3 -march=native -DNDEBUG, algorithms header-only)"
BENCH=$WORK/libpinocchio_bench.so
SOURCE=$ROOT/tests/benches/pinocchio_bench.cpp
if [ ! -f "$BENCH" ] || [ "$SOURCE" -nt "$BENCH" ]; then
  # The definitions pinocchio's CMake target exports, except
  # PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION (which would call the wheel's prebuilt
  # algorithms; the source refuses to compile with it). Only boost_serialization is linked,
  # to read the model. Position-independent, as our own executable (Rust builds PIE).
  g++ -std=c++17 -O3 -march=native -DNDEBUG -shared -fPIC \
    -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 \
    -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_FUSION_INVOKE_MAX_ARITY=12 \
    -I"$PREFIX/include" -I"$PREFIX/include/eigen3" "$SOURCE" -o "$BENCH" \
    -L"$PREFIX/lib" -Wl,-rpath,"$PREFIX/lib" -lboost_serialization
else
  echo "up to date"
fi
if ldd "$BENCH" | grep -q libpinocchio; then
  echo "error: $BENCH links a Pinocchio library; its algorithms must be compiled in" >&2
  exit 1
fi
echo "ldd: no libpinocchio (the algorithms are compiled into the library)"

step "models: pinocchio::urdf::buildModel (through the wheel), saved as text"
# The wheel's libpinocchio_parsers is built for baseline x86-64 (Eigen's 16-byte static
# alignment); a Model passed between it and code built with -march=native (32 bytes with
# AVX) would not have one layout. So the wheel's own code parses (its Python binding of
# buildModel, mimic joints independent) and the model crosses in Pinocchio's text format.
for robot in "${ROBOTS[@]}"; do
  "$PY" -c 'import sys, pinocchio as pin; m = pin.buildModelFromUrdf(sys.argv[1]); m.saveToText(sys.argv[2]); print(f"{sys.argv[1]}: nq {m.nq}, nv {m.nv}")' \
    "$ROOT/tests/data/reference/$robot.urdf" "$WORK/$robot.txt"
done

step "lagrange (cargo build --release -p lagrange_cli)"
(cd "$ROOT" && cargo build --release -p lagrange_cli)

step "runs: $REPEATS × lagrange bench --against per robot; $BATCHES batches × $ROUNDS rounds × $STATES states"
RESULTS=$WORK/results
rm -rf "$RESULTS" && mkdir -p "$RESULTS"
for robot in "${ROBOTS[@]}"; do
  for r in $(seq "$REPEATS"); do
    "$LAGRANGE" bench "$ROOT/tests/data/reference/$robot.urdf" --json \
      --states "$STATES" --batches "$BATCHES" --rounds "$ROUNDS" --seed "$SEED" \
      --against "$BENCH" --against-model "$WORK/$robot.txt" \
      2> "$RESULTS/$robot.log" > "$RESULTS/$robot.$r.json"
    echo "   $robot run $r done"
  done
done

step "table"
"$PY" - "$RESULTS" "$REPEATS" "${ROBOTS[@]}" << 'EOF'
import json, statistics, sys
results, repeats, robots = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
rows = [("rnea", "rnea"), ("crba (symmetric)", "crba"), ("aba", "aba"),
        ("bias / nonLinearEffects", "bias"), ("coriolis_matrix", "coriolis"),
        ("frame_jacobian (world)", "jacobian")]
print(f"median over {repeats} runs of each run's median ns per call; the ratio: the median over")
print("the runs of the median of a run's batch ratios (each Pinocchio batch right after ours),")
print("then the lowest and highest of the runs' ratios, and of all runs' batch ratios")
print("| robot (nv) | algorithm | Lagrange ns | Pinocchio ns | Lagrange / Pinocchio | runs | batches |")
print("| --- | --- | ---: | ---: | ---: | ---: | ---: |")
for robot in robots:
    runs = [json.load(open(f"{results}/{robot}.{r}.json")) for r in range(1, repeats + 1)]
    name = f"{runs[0]['model']} ({runs[0]['nv']})"
    for label, key in rows:
        a = statistics.median(o[f"{key}_ns"] for o in runs)
        b = statistics.median(o["against"][f"{key}_ns"] for o in runs)
        medians = [o["against"]["ratios"][key]["median"] for o in runs]
        ratio = statistics.median(medians)
        low = min(o["against"]["ratios"][key]["low"] for o in runs)
        high = max(o["against"]["ratios"][key]["high"] for o in runs)
        print(f"| {name} | {label} | {a:.0f} | {b:.0f} | {ratio:.2f} | {min(medians):.2f}–{max(medians):.2f} | {low:.2f}–{high:.2f} |")
    b = statistics.median(o["against"]["crba_upper_ns"] for o in runs)
    print(f"| {name} | crba, Pinocchio's upper triangle only | | {b:.0f} | | | |")
    for label, key in [("step euler", "step_euler_ns"), ("step rk4", "step_rk4_ns"), ("step dopri5", "step_dopri5_ns")]:
        a = statistics.median(o[key] for o in runs)
        print(f"| {name} | {label} (1 ms; Lagrange only) | {a:.0f} | | | | |")
EOF
step_end
