#!/usr/bin/env bash
# make bench's global localizations on the shared real logs, as users run them: per log, SCANS scans of
# the run where its map holds the reference (CARMEN logs: the map from the log's first half), each
# globally localised at 1 and 2 threads (realdata --global-bench), one log at a time so that the
# threads have the cores to themselves. Writes build/bench/global_<log>.json; bench_summary.py merges them.
# Usage: bench_global.sh WORKSPACE [SCANS]; BENCH_GLOBAL_ARGS: more realdata options for every log
# (--max-search-nodes N). Also Wean's scans on Wean's map with the Olin floor beside it (side_by_side_map.py),
# the building-scale case.
set -euo pipefail
WS=${1:-build/ws}
SCANS=${2:-20}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
DATA="$ROOT/../shared/data"
OUT=${BENCH_GLOBAL_OUT:-$ROOT/build/bench}
# shellcheck source=workspace_env.sh
source "$(dirname "$0")/workspace_env.sh"
use_workspace "$WS"
mkdir -p "$OUT"
TOOL="$WS/devel/lib/da_bsp_planner/realdata"
read -r -a EXTRA <<< "${BENCH_GLOBAL_ARGS:-}"
for f in wean_robotdata1.bag wean_robotdata1_reference.csv macfirst_floor_take_2.bag; do
  [ -f "$DATA/recordings/$f" ] || { echo "bench_global: no $DATA/recordings/$f (../shared/data beside the repository)" >&2; exit 1; }
done
bag() {  # NAME BAG: the bag as a CARMEN log (scripts/bag_to_carmen)
  /usr/bin/python3 "$ROOT/scripts/bag_to_carmen" "$DATA/recordings/$2" "$OUT/$1.log" > /dev/null
}
bag wean1 wean_robotdata1.bag
"$TOOL" --name wean1 --log "$OUT/wean1.log" --world "$ROOT/config/worlds/wean.yaml" \
  --reference "$DATA/recordings/wean_robotdata1_reference.csv" --time-offset 1700000000 \
  --global-bench "$SCANS" --json "$OUT/global_wean1.json" "${EXTRA[@]}"
# The building scale: Wean Hall's map with the Olin floor beside it (109 x 80 m at 0.1 m), Wean's scans.
/usr/bin/python3 "$ROOT/scripts/dev/side_by_side_map.py" "$DATA/maps/wean.yaml" "$DATA/maps/mac_1st_floor_final.yaml" \
  "$OUT/wean_beside_olin_map.yaml" > /dev/null
cat > "$OUT/wean_beside_olin.yaml" <<WORLD
# Wean Hall with the Olin floor beside it, one floor (scripts/dev/bench_global.sh)
frame: map
laser_height: 0.3
scene_size: 4.0
max_distance: 2.0
floors:
  - {name: wean_beside_olin, elevation: 0.0, map: "$OUT/wean_beside_olin_map.yaml"}
WORLD
"$TOOL" --name wean-beside-olin --log "$OUT/wean1.log" --world "$OUT/wean_beside_olin.yaml" \
  --reference "$DATA/recordings/wean_robotdata1_reference.csv" --time-offset 1700000000 \
  --global-bench "$SCANS" --json "$OUT/global_wean-beside-olin.json" "${EXTRA[@]}"
bag olin macfirst_floor_take_2.bag
"$TOOL" --name olin --log "$OUT/olin.log" --world "$ROOT/config/worlds/mac_1st_floor.yaml" --start global \
  --global-bench "$SCANS" --json "$OUT/global_olin.json" "${EXTRA[@]}"
for name in intel csail freiburg-101 orebro seattle; do
  "$TOOL" --name "$name" --carmen "$DATA/recordings/$name-corrected.log.gz" --global-bench "$SCANS" \
    --json "$OUT/global_$name.json" "${EXTRA[@]}"
done
