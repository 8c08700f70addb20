#!/usr/bin/env bash
# Runs the benchmark executables of the workspace $1 and writes build/bench/results.json: one flat JSON
# object, each figure named with its unit. Prints a table. Never fails on a time.
set -euo pipefail
WS=${1:-build/ws}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
OUT="$ROOT/build/bench"
mkdir -p "$OUT"
BIN="$WS/devel/lib/da_bsp_planner"
# shellcheck source=workspace_env.sh
source "$(dirname "$0")/workspace_env.sh"
use_workspace "$WS"
for b in bench_core bench_laser; do
  "$BIN/$b" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
    --benchmark_out="$OUT/$b.json" --benchmark_out_format=json
done
bash "$ROOT/scripts/dev/bench_node.sh" "$WS"
bash "$ROOT/scripts/dev/bench_global.sh" "$WS" 20  # global localization on the real logs (about 5 minutes)
# The calibration keys (calibration_ece_*, confident_wrong_gl_*): from `make calibration` when it ran,
# else a run of it here (about 10 minutes).
[ -f "$ROOT/build/calib/calibration.json" ] || bash "$ROOT/scripts/dev/run_calibration.sh" "$WS" 500
/usr/bin/python3 "$ROOT/scripts/dev/bench_summary.py" "$OUT" "$OUT/bench_core.json" "$OUT/bench_laser.json"
