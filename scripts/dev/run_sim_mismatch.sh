#!/usr/bin/env bash
# Simulated whole runs in a world that is not its map (make realdata): per world, mismatch rate and
# view_cell, six seeds of `realdata --sim` (400 scans, 80 s), and the table of docs/realdata.md
# (build/realdata/sim_mismatch.md); its figures join build/realdata/realdata.json as sim_mismatch_*.
# Usage: run_sim_mismatch.sh WORKSPACE
set -euo pipefail
WS=${1:-build/ws}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
OUT="$ROOT/build/realdata/sim"
# shellcheck source=workspace_env.sh
source "$(dirname "$0")/workspace_env.sh"
use_workspace "$WS"
mkdir -p "$OUT"
TOOL="$WS/devel/lib/da_bsp_planner/realdata"
for w in mac_1st_floor willow; do
  for m in 3,3 8,8; do
    for v in 0 0.5; do
      for s in 1 2 3 4 5 6; do
        "$TOOL" --sim "$ROOT/config/worlds/$w.yaml" --name "${w}_${m}_${v}_$s" --mismatch "$m" --view-cell "$v" --scans 400 \
          --seed "$s" --global-every 0 --json "$OUT/${w}_${m}_${v}_$s.json" > "$OUT/${w}_${m}_${v}_$s.txt" 2>&1 &
        while [ "$(jobs -r | wc -l)" -ge 2 ]; do sleep 0.2; done
      done
    done
  done
done
wait
/usr/bin/python3 - "$OUT" <<'PY' | tee "$OUT/../sim_mismatch.md"
import collections, glob, json, os, sys
agg = collections.defaultdict(lambda: [0, 0, 0, 0, 0])
for f in glob.glob(os.path.join(sys.argv[1], "*.json")):
    w, m, v, _ = os.path.basename(f)[:-5].rsplit("_", 3)
    r = json.load(open(f))
    a = agg[(w, m, v)]
    a[0] += r["confident_wrong_after_settle"]; a[1] += r["messages_after_settle"]; a[2] += r["hijacks"]
    a[3] += r["confident_wrong_after_settle"] > 0; a[4] += 1
print("| world | added, removed per 100 m2 | view_cell | confidently wrong after 5 s | hijacks | runs with any |")
print("|---|---|---|---|---|---|")
flat = {}
for (w, m, v), a in sorted(agg.items()):
    print("| %s | %s | %s | %d of %d | %d | %d of %d |" % (w, m.replace(",", ", "), v, a[0], a[1], a[2], a[3], a[4]))
    key = "sim_mismatch_%s_%s_view%s_" % (w, m.replace(",", "x"), v)
    flat.update({key + "confident_wrong": a[0], key + "messages": a[1], key + "hijacks": a[2],
                 key + "runs_confident_wrong": a[3], key + "runs": a[4]})
path = os.path.join(sys.argv[1], "..", "realdata.json")
merged = json.load(open(path)) if os.path.exists(path) else {}
merged.update(flat)
with open(path, "w") as f:
    json.dump(merged, f, indent=2, sort_keys=True)
PY
