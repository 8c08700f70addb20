#!/usr/bin/env bash
# Builds and runs every test of the workspace given as $1, checks catkin_lint, and ends with one line
# "N passed, N failed" counted from the JUnit results. Exits non-zero on any failure.
set -euo pipefail
WS=${1:-build/ws}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
RESULTS="$WS/build/test_results"
# The Makefile passes its arguments; these are the same, for a direct call.
read -r -a CATKIN_ARGS <<< "${CATKIN_ARGS:--DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release -Dda_bsp_planner_REPO_ROOT=$ROOT}"

# ROS's own test scripts (roslaunch-check) run "python3" from PATH: make it Debian's, which has rospkg.
export PATH=/usr/bin:$PATH

rm -rf "$RESULTS"
mkdir -p "$RESULTS/da_bsp_planner"
status=0
# Wall time per phase, printed as it ends ("[time] phase: N s"): where CI's 20 minutes go.
phase_start=$SECONDS
phase() { echo "[time] $1: $((SECONDS - phase_start)) s"; phase_start=$SECONDS; }

build_rc=0
(cd "$WS" && catkin_make "${CATKIN_ARGS[@]}" -j"${JOBS:-2}" tests) || build_rc=$?
phase "build the tests"
# The fuzz targets' own clang build (about 5 minutes on 2 cores), niced, beside the tests: most
# rostests wait on their clock, and at nice 19 the build takes only the CPU they leave.
mkdir -p "$ROOT/build"
nice -n 19 bash "$ROOT/scripts/dev/run_fuzz.sh" --build-only > "$ROOT/build/fuzz.smoke_build.log" 2>&1 &
fuzz_build=$!
# Test failures show in the results below; run_tests' own exit code is not relied on.
(cd "$WS" && catkin_make "${CATKIN_ARGS[@]}" -j"${JOBS:-2}" run_tests) || true
phase "run_tests (gtest, rostest)"
# A test target that fails to build writes no result: record the build step, so it counts as failed.
/usr/bin/python3 "$ROOT/scripts/dev/junit_case.py" "$RESULTS/da_bsp_planner/build_tests.xml" \
  build_tests "$build_rc" "catkin_make tests exited $build_rc"
[ "$build_rc" -eq 0 ] || status=1

# After run_tests, which clears the results folder. catkin_lint: no errors and no warnings, recorded as a JUnit case so it is counted like the others.
# Linted through the workspace link, whose folder name is the package name.
lint_rc=0
lint_out=$(catkin_lint -W2 --strict "$WS/src/da_bsp_planner" 2>&1) || lint_rc=$?
/usr/bin/python3 "$ROOT/scripts/dev/junit_case.py" "$RESULTS/da_bsp_planner/catkin_lint.xml" catkin_lint "$lint_rc" "$lint_out"
if [ "$lint_rc" -ne 0 ]; then
  echo "catkin_lint failed:"; echo "$lint_out"; status=1
fi

# The core's layering (scripts/dev/check_layers.py), one case.
layers_rc=0
layers_out=$(/usr/bin/python3 "$ROOT/scripts/dev/check_layers.py" "$ROOT" 2>&1) || layers_rc=$?
/usr/bin/python3 "$ROOT/scripts/dev/junit_case.py" "$RESULTS/da_bsp_planner/check_layers.xml" check_layers "$layers_rc" "$layers_out"
[ "$layers_rc" -eq 0 ] || { echo "$layers_out"; status=1; }

# The docs' figure tables are their templates rendered from docs/figures/*.json (render_figures.py), one
# case; and a second: rendered with the figures this run's unit tests recorded (test_figures.py), they
# still read the same (the accuracy table says what the tests measure).
figures_rc=0
figures_out=$(/usr/bin/python3 "$ROOT/scripts/dev/render_figures.py" --check 2>&1) || figures_rc=$?
/usr/bin/python3 "$ROOT/scripts/dev/junit_case.py" "$RESULTS/da_bsp_planner/render_figures.xml" render_figures "$figures_rc" "$figures_out"
[ "$figures_rc" -eq 0 ] || { echo "$figures_out"; status=1; }
test_figures_rc=0
test_figures_out=$(/usr/bin/python3 "$ROOT/scripts/dev/test_figures.py" "$RESULTS" "$ROOT/build/test_figures.json" 2>&1 &&
  /usr/bin/python3 "$ROOT/scripts/dev/render_figures.py" --check --source test "$ROOT/build/test_figures.json" 2>&1) || test_figures_rc=$?
/usr/bin/python3 "$ROOT/scripts/dev/junit_case.py" "$RESULTS/da_bsp_planner/test_figures.xml" test_figures "$test_figures_rc" "$test_figures_out"
[ "$test_figures_rc" -eq 0 ] || { echo "$test_figures_out"; status=1; }

# The C++ sources are formatted by .clang-format, one case.
format_rc=0
format_out=$(cd "$ROOT" && git ls-files '*.cpp' '*.h' | xargs clang-format-14 --dry-run -Werror 2>&1) || format_rc=$?
/usr/bin/python3 "$ROOT/scripts/dev/junit_case.py" "$RESULTS/da_bsp_planner/clang_format.xml" clang_format "$format_rc" "$format_out"
[ "$format_rc" -eq 0 ] || { echo "$format_out" | head -20; status=1; }

# The package installed into a temporary prefix runs from there, one case.
install_rc=0
install_out=$(CATKIN_ARGS="${CATKIN_ARGS[*]}" bash "$ROOT/scripts/dev/check_install.sh" "$WS" 2>&1) || install_rc=$?
echo "$install_out" | tail -3
/usr/bin/python3 "$ROOT/scripts/dev/junit_case.py" "$RESULTS/da_bsp_planner/check_install.xml" check_install "$install_rc" "$install_out"
[ "$install_rc" -eq 0 ] || status=1
phase "catkin_lint, layers, figures, clang-format, install"

# RViz loads the BeliefPanel plugin from rviz/da_bsp.rviz, headless under Xvfb, one case.
panel_rc=0
panel_out=$(bash "$ROOT/scripts/dev/check_rviz_panel.sh" "$WS" 2>&1) || panel_rc=$?
/usr/bin/python3 "$ROOT/scripts/dev/junit_case.py" "$RESULTS/da_bsp_planner/rviz_panel.xml" rviz_panel "$panel_rc" "$panel_out"
[ "$panel_rc" -eq 0 ] || { echo "$panel_out" | tail -20; status=1; }
phase "rviz panel"

# Whole runs on the real logs (scripts/dev/check_realdata.sh), one case. After the tests, not beside
# them: niced beside them it still cost the node on the Wean bag at 2x 21 of 713 scans.
realdata_rc=0
realdata_out=$(bash "$ROOT/scripts/dev/check_realdata.sh" "$WS" 2>&1) || realdata_rc=$?
echo "$realdata_out" | tail -4
/usr/bin/python3 "$ROOT/scripts/dev/junit_case.py" "$RESULTS/da_bsp_planner/check_realdata.xml" check_realdata "$realdata_rc" "$realdata_out"
[ "$realdata_rc" -eq 0 ] || status=1
phase "check_realdata"

# A short smoke of every fuzz target (its own clang build; the full runs are make fuzz), one case each.
fuzz_build_rc=0
wait "$fuzz_build" || fuzz_build_rc=$?
phase "fuzz build (the rest of it, after the tests)"
/usr/bin/python3 "$ROOT/scripts/dev/junit_case.py" "$RESULTS/da_bsp_planner/fuzz_build.xml" fuzz_build "$fuzz_build_rc" \
  "$(tail -40 "$ROOT/build/fuzz.smoke_build.log")"
if [ "$fuzz_build_rc" -eq 0 ]; then
  bash "$ROOT/scripts/dev/run_fuzz.sh" "${FUZZ_SMOKE_SECONDS:-3}" --no-build --junit "$RESULTS/da_bsp_planner" || status=1
else
  tail -40 "$ROOT/build/fuzz.smoke_build.log"; status=1
fi
phase "fuzz smoke"

catkin_test_results --all "$RESULTS" || status=1
/usr/bin/python3 "$ROOT/scripts/dev/count_results.py" "$RESULTS" || status=1
exit $status
