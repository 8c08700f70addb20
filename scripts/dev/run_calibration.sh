#!/usr/bin/env bash
# The calibration figures: converts the real bag, runs calibrate over the three data sets, draws the
# reliability diagram. Usage: run_calibration.sh WORKSPACE TRIALS
set -euo pipefail
WS=${1:-build/ws}
TRIALS=${2:-500}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
OUT="$ROOT/build/calib"
# shellcheck source=workspace_env.sh
source "$(dirname "$0")/workspace_env.sh"
use_workspace "$WS"
mkdir -p "$OUT"
BAG="$ROOT/../shared/data/recordings/macfirst_floor_take_2.bag"
if [ ! -f "$BAG" ]; then
  echo "run_calibration: no $BAG (../shared/data beside the repository)" >&2
  exit 1
fi
/usr/bin/python3 "$ROOT/scripts/bag_to_carmen" "$BAG" "$OUT/olin.log"
"$WS/devel/lib/da_bsp_planner/calibrate" --root "$ROOT" --data sim,intel,olin --olin-log "$OUT/olin.log" \
  --trials "$TRIALS" --crop 180,8 --json "$OUT/calibration.json" --bins-csv "$OUT/calibration_bins.csv"
/usr/bin/python3 "$ROOT/scripts/plot_calibration" "$OUT/calibration_bins.csv" "$ROOT/docs/calibration_reliability.png"
