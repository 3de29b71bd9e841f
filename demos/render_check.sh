#!/usr/bin/env bash
# Renders every demo under Xvfb with Mesa's software Vulkan (llvmpipe), and
# checks that each pair of PNGs exists, is not a single colour and differs (the
# robot moved). Also checks the headless run and that a bad URDF path is a clear
# error with exit status 1, not a panic.
#
#   demos/render_check.sh            # PNGs in target/render_check/
#   demos/render_check.sh --docs     # also refresh docs/*.png (with the panel)
#
# Needs: xvfb mesa-vulkan-drivers libvulkan1 libxkbcommon-x11-0 libx11-6 libxcursor1
# libxrandr2 libxi6 (Debian packages; .ci/run installs them). Debug build, the
# workspace's target directory.
set -euo pipefail
cd "$(dirname "$0")/.."

if [ -z "${DISPLAY:-}" ]; then
    exec xvfb-run -a -s "-screen 0 1280x720x24" "$0" "$@"
fi

docs=false
[ "${1:-}" = "--docs" ] && docs=true
out=target/render_check
# Frames 10 and 40 (a sixth and two thirds of a second of simulated time): enough for
# every robot to move, and half the wall time of 20 and 80 under llvmpipe.
early=${RENDER_CHECK_EARLY:-10}
late=${RENDER_CHECK_LATE:-40}
samples=../shared/cad_samples
export WGPU_BACKEND=vulkan
mkdir -p "$out"

start=$(date +%s)
# The whole workspace's binaries and examples (the demos and png_check among them): the
# features unify as in `cargo test --workspace`, so after the tests this builds nothing
# (`-p lagrange_demos` alone leaves out the CLI's image crate, which turns on byteorder's
# std, and rebuilds heapless, rstar, parry3d, rapier3d and all above them).
cargo build --workspace --bins --examples
bin=target/debug
echo "render check: built in $(( $(date +%s) - start )) s"

failures=0
passes=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "  $*"; passes=$((passes + 1)); }

# render NAME DEMO ARGS...: one run, two screenshots (frames $early and $late, no
# panel), and the check.
render() {
    local name=$1 demo=$2; shift 2
    local t0; t0=$(date +%s)
    local first="$out/$name-$early.png" last="$out/$name-$late.png"
    rm -f "$first" "$last"
    if ! timeout 600 "$bin/$demo" "$@" --frames "$late" --no-panel --early-screenshot "$early:$first" --screenshot "$last" > "$out/$name.log" 2>&1; then
        fail "$name: $demo $* --frames $late exited with an error (log: $out/$name.log)"
        tail -5 "$out/$name.log"
        return
    fi
    [ -s "$first" ] || { fail "$name: no $first"; return; }
    [ -s "$last" ] || { fail "$name: no $last"; return; }
    if "$bin/examples/png_check" "$first" "$last"; then
        # The run's wall time per frame (the harness prints it; links interpolated
        # between fixed steps, the plugin's default in a window).
        pass "$name: ok in $(( $(date +%s) - t0 )) s; $(grep -m1 '^frames:' "$out/$name.log" || echo 'no frame time printed')"
    else
        fail "$name: the screenshots do not show a moving robot"
    fi
}

render gallery gallery
render puma560_fall puma560_fall
render puma560_fall_nofriction puma560_fall --nofriction
render dc_motor_arm dc_motor_arm
render rr_simulink rr_simulink
render scara scara
render rapier_side_by_side rapier_side_by_side
# Robots in a world with contact: standing, pushing boxes, falling onto steps.
render quadruped quadruped
render push push
render ragdoll ragdoll
render urdf_ur5 urdf_viewer assets/ur5/ur5_robot.urdf --wave --q 0,-1.2,1.4,-1.6,-1.57,0
render robot_toml_rr_arm urdf_viewer assets/rr_arm.robot.toml --wave
# A drag in progress: the free UR5's forearm pulled up and aside by the mouse's spring
# (the orange line), as if the user held it there.
render drag_ur5 urdf_viewer assets/ur5/ur5_robot.urdf --free --drag forearm_link:-0.2,0.9,0.5
# CAD exports kept in the repository, their loops closed and shown: a Simscape 2G
# parallel wrist (two loop closures) and the Simscape 1G iCub legs (a knee closure;
# left-leg inertias repaired from their right twins), free under their tool's gravity;
# our own SI four-bar (Simscape 1G) swinging in its plane. (The Fusion 360 xacro is a
# base on two wheels: spinning wheels change no pixel, so it is checked by the tests,
# not here.)
render simscape_icub_wrist urdf_viewer assets/cad_samples/sm2g_v2_icub_wrist_creo/IC_021_G_207_MECH.xml --free
render simscape_icub_legs urdf_viewer assets/cad_samples/sm1g_icub_heidelberg01_legs_creo/LEGS_MECHANISM.xml --repair mirror-twin --free
render simscape_fourbar urdf_viewer assets/fourbar/fourbar.xml --free
if [ -d "$samples" ]; then
    render sample_onshape_arm urdf_viewer "$samples/urdf_onshape_adjustable_height_arm/robot.urdf" --wave
    render sample_panda urdf_viewer "$samples/urdf_panda_pybullet_placeholder_inertia/urdf/panda.urdf" --wave
    render sample_puma_negative_ixx urdf_viewer "$samples/urdf_puma560_handmade_bad/puma560_negative_ixx.urdf" --wave
    render sample_sw_arm urdf_viewer "$samples/urdf_sw_exporter_robotic_arm/urdf/Robotic_Arm_URDF.urdf" --wave
    render sample_ur5_classic urdf_viewer "$samples/urdf_ur5_classic/urdf/ur5.urdf" --wave
    render sample_simscape_fourbar urdf_viewer "$samples/sm1g_fourbar_proe_lbm_in/fourbar.xml" --free
    render sample_simscape_pendulum urdf_viewer "$samples/sm2g_v2_pendulum_solidworks_step/full assembly.xml" --wave
    # Not well-formed XML: a clear error and status 1.
    set +e
    "$bin/urdf_viewer" "$samples/urdf_puma560_handmade_bad/puma560_malformed_xml.urdf" > "$out/malformed.log" 2>&1
    status=$?
    set -e
    if [ "$status" = 1 ] && grep -q "error: cannot open" "$out/malformed.log" && ! grep -q panicked "$out/malformed.log"; then
        pass "malformed URDF: exit 1, $(head -1 "$out/malformed.log")"
    else
        fail "malformed URDF: status $status: $(cat "$out/malformed.log")"
    fi
else
    echo "  ($samples not found: the CAD samples are skipped)"
fi

# A missing file: status 1, no window.
set +e
"$bin/urdf_viewer" /nonexistent/robot.urdf > "$out/missing.log" 2>&1
status=$?
set -e
if [ "$status" = 1 ] && ! grep -q panicked "$out/missing.log"; then
    pass "missing URDF: exit 1, $(head -1 "$out/missing.log")"
else
    fail "missing URDF: status $status: $(cat "$out/missing.log")"
fi

# Headless: no window, the robots' final states on stdout.
if "$bin/gallery" --headless --frames 120 > "$out/headless.log" 2>&1 && [ "$(grep -c ': t = ' "$out/headless.log")" = 7 ]; then
    pass "headless gallery: ok ($(grep -c ': t = ' "$out/headless.log") robots)"
else
    fail "headless gallery: $(cat "$out/headless.log")"
fi

if $docs; then
    "$bin/gallery" --frames 150 --screenshot docs/gallery.png > /dev/null 2>&1 || fail "docs/gallery.png"
    "$bin/urdf_viewer" assets/ur5/ur5_robot.urdf --wave --q 0,-1.2,1.4,-1.6,-1.57,0 --frames 90 --screenshot docs/urdf_viewer_ur5.png > /dev/null 2>&1 || fail "docs/urdf_viewer_ur5.png"
    "$bin/rapier_side_by_side" --frames 150 --screenshot docs/rapier_side_by_side.png > /dev/null 2>&1 || fail "docs/rapier_side_by_side.png"
    "$bin/urdf_viewer" assets/ur5/ur5_robot.urdf --free --drag forearm_link:-0.2,0.9,0.5 --frames 90 --no-panel --screenshot docs/urdf_viewer_drag.png > /dev/null 2>&1 || fail "docs/urdf_viewer_drag.png"
    "$bin/urdf_viewer" assets/fourbar/fourbar.xml --free --frames 60 --screenshot docs/urdf_viewer_fourbar.png > /dev/null 2>&1 || fail "docs/urdf_viewer_fourbar.png"
    "$bin/urdf_viewer" assets/cad_samples/sm2g_v2_icub_wrist_creo/IC_021_G_207_MECH.xml --free --frames 60 --screenshot docs/urdf_viewer_icub_wrist.png > /dev/null 2>&1 || fail "docs/urdf_viewer_icub_wrist.png"
    for demo in quadruped push ragdoll; do
        "$bin/$demo" --frames 150 --screenshot "docs/$demo.png" > /dev/null 2>&1 || fail "docs/$demo.png"
    done
fi

echo "render check: $(( $(date +%s) - start )) s in all"
echo "render_check: $passes passed, $failures failed"
[ "$failures" = 0 ]
