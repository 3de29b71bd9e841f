#!/usr/bin/env bash
# Times Lagrange (`lagrange bench`) against Pinocchio's C++ (pinocchio_bench.cpp) on the
# UR5, the Panda and Baxter, the same calls over the same kind of states and batches,
# runs interleaved, and prints ns and Lagrange / Pinocchio ratios. From the repository:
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

step "pinocchio_bench (g++ -O3 -march=native -DNDEBUG, algorithms header-only)"
BENCH=$WORK/pinocchio_bench
SOURCE=$ROOT/tests/benches/pinocchio_bench.cpp
if [ ! -x "$BENCH" ] || [ "$SOURCE" -nt "$BENCH" ]; then
  # The definitions pinocchio's CMake target exports, except
  # PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION (which would call the wheel's prebuilt
  # algorithms; the source refuses to compile with it). Only boost_serialization is linked,
  # to read the model.
  g++ -std=c++17 -O3 -march=native -DNDEBUG \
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
echo "ldd: no libpinocchio (the algorithms are compiled into the binary)"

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

step "runs, interleaved: $REPEATS × (lagrange, pinocchio) per robot; $BATCHES batches × $ROUNDS rounds × $STATES states"
RESULTS=$WORK/results
rm -rf "$RESULTS" && mkdir -p "$RESULTS"
for robot in "${ROBOTS[@]}"; do
  for r in $(seq "$REPEATS"); do
    "$LAGRANGE" bench "$ROOT/tests/data/reference/$robot.urdf" --json \
      --states "$STATES" --batches "$BATCHES" --rounds "$ROUNDS" --seed "$SEED" \
      2> "$RESULTS/$robot.lagrange.log" > "$RESULTS/$robot.lagrange.$r.json"
    frame=$("$PY" -c 'import json, sys; print(json.load(open(sys.argv[1]))["frame"])' "$RESULTS/$robot.lagrange.$r.json")
    "$BENCH" "$WORK/$robot.txt" "$frame" "$STATES" "$BATCHES" "$ROUNDS" "$SEED" > "$RESULTS/$robot.pinocchio.$r.json"
    echo "   $robot run $r done (frame $frame)"
  done
done

step "table"
"$PY" - "$RESULTS" "$REPEATS" "${ROBOTS[@]}" << 'EOF'
import json, statistics, sys
results, repeats, robots = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
rows = [("rnea", "rnea_ns"), ("crba (symmetric)", "crba_ns"), ("aba", "aba_ns"),
        ("bias / nonLinearEffects", "bias_ns"), ("coriolis_matrix", "coriolis_ns"),
        ("frame_jacobian (world)", "jacobian_ns")]
def load(robot, who):
    return [json.load(open(f"{results}/{robot}.{who}.{r}.json")) for r in range(1, repeats + 1)]
print(f"median over {repeats} interleaved runs of each run's median ns per call; the last")
print("column: the lowest and highest ratio of one run's pair (Lagrange, then Pinocchio)")
print("| robot (nv) | algorithm | Lagrange ns | Pinocchio ns | Lagrange / Pinocchio | pairs |")
print("| --- | --- | ---: | ---: | ---: | ---: |")
for robot in robots:
    ours, theirs = load(robot, "lagrange"), load(robot, "pinocchio")
    assert ours[0]["nv"] == theirs[0]["nv"], f"{robot}: nv {ours[0]['nv']} vs {theirs[0]['nv']}"
    name = f"{ours[0]['model']} ({ours[0]['nv']})"
    for label, key in rows:
        a = statistics.median(o[key] for o in ours)
        b = statistics.median(t[key] for t in theirs)
        pairs = [o[key] / t[key] for o, t in zip(ours, theirs)]
        print(f"| {name} | {label} | {a:.0f} | {b:.0f} | {a / b:.2f} | {min(pairs):.2f}–{max(pairs):.2f} |")
    b = statistics.median(t["crba_upper_ns"] for t in theirs)
    print(f"| {name} | crba, Pinocchio's upper triangle only | | {b:.0f} | | |")
    for label, key in [("step euler", "step_euler_ns"), ("step rk4", "step_rk4_ns"), ("step dopri5", "step_dopri5_ns")]:
        a = statistics.median(o[key] for o in ours)
        print(f"| {name} | {label} (1 ms; Lagrange only) | {a:.0f} | | | |")
EOF
step_end
