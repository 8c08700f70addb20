#!/usr/bin/env bash
# Builds the fuzz targets (fuzz/, clang-14 with libFuzzer, ASan and UBSan, in build/fuzz) and runs each
# for SECONDS (FUZZ_SECONDS, default 60) over its regression corpus (test/fuzz_corpus/<target>, the
# inputs of past findings), seeds from the test bags and config files, and a growing corpus in
# build/fuzz/corpus. Prints one line per target (executions, crashes) and exits non-zero on any crash;
# a crash's input is left in build/fuzz/findings. With --junit DIR (make test's smoke), writes one
# JUnit case per target there. --build-only builds and stops; --no-build runs what is built.
# Usage: run_fuzz.sh [SECONDS] [--junit DIR] [--build-only | --no-build] [TARGET...]
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
OUT="$ROOT/build/fuzz"
SECONDS_EACH=${FUZZ_SECONDS:-60}
JUNIT=""
BUILD=1
RUN=1
TARGETS=()
while [ $# -gt 0 ]; do
  case "$1" in
    --junit) JUNIT=$2; shift 2 ;;
    --build-only) RUN=0; shift ;;
    --no-build) BUILD=0; shift ;;
    [0-9]*) SECONDS_EACH=$1; shift ;;
    *) TARGETS+=("$1"); shift ;;
  esac
done
[ ${#TARGETS[@]} -gt 0 ] || TARGETS=(scan odometry stamps initialpose plan_request parameters world_file map_file primitives_file belief_file)

if [ "$BUILD" -eq 1 ]; then
  cmake -S "$ROOT/fuzz" -B "$OUT" -DCMAKE_CXX_COMPILER=clang++-14 > "$OUT.configure.log" 2>&1 || { cat "$OUT.configure.log"; exit 1; }
  cmake --build "$OUT" -j"${JOBS:-2}" > "$OUT.build.log" 2>&1 || { tail -40 "$OUT.build.log"; exit 1; }
fi
[ "$RUN" -eq 1 ] || exit 0
rm -rf "$OUT/seeds"
/usr/bin/python3 "$ROOT/scripts/dev/fuzz_seeds.py" "$ROOT" "$OUT/seeds" || exit 1

# One target: its run, its line and its JUnit case; exits non-zero on a finding.
fuzz_one() {
  local t=$1
  mkdir -p "$OUT/corpus/$t" "$OUT/findings" "$ROOT/test/fuzz_corpus/$t"
  local rc=0 log execs crashes
  log="$OUT/fuzz_$t.log"
  # Leaks are not findings here: Ceres and yaml-cpp keep static allocations. The alarm is for hangs:
  # a global search under the sanitizers takes up to ~40 s (0.4 s without: build/fuzz-release).
  ASAN_OPTIONS=detect_leaks=0 "$OUT/fuzz_$t" -max_total_time="$SECONDS_EACH" -timeout=120 -rss_limit_mb=2560 \
    -print_final_stats=1 -artifact_prefix="$OUT/findings/$t-" \
    "$OUT/corpus/$t" "$ROOT/test/fuzz_corpus/$t" "$OUT/seeds/$t" > "$log" 2>&1 || rc=$?
  execs=$(grep -o "stat::number_of_executed_units: *[0-9]*" "$log" | grep -o "[0-9]*$" || true)
  crashes=$([ $rc -eq 0 ] && echo 0 || echo 1)
  printf "fuzz_%-16s %4s s  %9s executions  %s crashes\n" "$t" "$SECONDS_EACH" "${execs:-0}" "$crashes"
  if [ $rc -ne 0 ]; then
    grep -E "ERROR|SUMMARY|runtime error|Test unit written" "$log" | head -5 || true
  fi
  if [ -n "$JUNIT" ]; then
    /usr/bin/python3 "$ROOT/scripts/dev/junit_case.py" "$JUNIT/fuzz_$t.xml" "fuzz_smoke_$t" "$rc" "$(tail -20 "$log")"
  fi
  return $rc
}

# JOBS targets at a time (2: the smoke is mostly each target's run over its seeds).
status=0
pids=()
for t in "${TARGETS[@]}"; do
  fuzz_one "$t" &
  pids+=($!)
  if [ ${#pids[@]} -ge "${JOBS:-2}" ]; then
    wait "${pids[0]}" || status=1
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || status=1; done
exit $status
