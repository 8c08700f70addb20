#!/usr/bin/env bash
# Whole runs on real logs whose map was made at another time (make realdata): each bag converted by
# scripts/bag_to_carmen, tracked by the realdata tool as the node tracks it, scored against its
# reference (Wean: the shared reference track; Olin: the laser's track matched scan by scan), the
# absolute pose error by evo_ape on the same poses, the weight plot per log (docs/realdata_<log>.png),
# and build/realdata/realdata.json (read by make bench); the five CARMEN buildings with their map from
# the log's first half. Usage: run_realdata.sh WORKSPACE (REALDATA_LOGS: which, default all;
# REALDATA_ARGS: more realdata options; REALDATA_OUT: the folder, default build/realdata)
set -euo pipefail
WS=${1:-build/ws}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
DATA="$ROOT/../shared/data"
OUT=${REALDATA_OUT:-$ROOT/build/realdata}
read -r -a EXTRA <<< "${REALDATA_ARGS:-}"  # more realdata options for every log (a sweep: --view-cell 1)
EVO="$ROOT/build/evo/bin"
# shellcheck source=workspace_env.sh
source "$(dirname "$0")/workspace_env.sh"
use_workspace "$WS"
mkdir -p "$OUT"
for f in recordings/wean_robotdata1.bag recordings/wean_robotdata1_reference.csv recordings/macfirst_floor_take_2.bag; do
  [ -f "$DATA/$f" ] || { echo "run_realdata: no $DATA/$f (../shared/data beside the repository)" >&2; exit 1; }
done
TOOL="$WS/devel/lib/da_bsp_planner/realdata"

# name, bag, world, reference arguments
run() {
  local name=$1 bag=$2 world=$3
  shift 3
  /usr/bin/python3 "$ROOT/scripts/bag_to_carmen" "$DATA/recordings/$bag" "$OUT/$name.log" > /dev/null
  "$TOOL" --log "$OUT/$name.log" --world "$ROOT/config/worlds/$world.yaml" --name "$name" "$@" "${EXTRA[@]}" \
    --json "$OUT/$name.json" --samples-csv "$OUT/$name.csv" --tum-est "$OUT/${name}_est.tum" --tum-ref "$OUT/${name}_ref.tum"
  finish "$name"
}

# evo_ape on a log's TUM files and its weight plot.
finish() {
  local name=$1
  if [ -n "${EVO_SKIP:-}" ]; then
    :  # make test's check: realdata's own APE only
  elif [ -x "$EVO/evo_ape" ]; then
    # Both tracks in the map frame: no alignment; the translation part, as realdata's APE.
    "$EVO/evo_ape" tum "$OUT/${name}_ref.tum" "$OUT/${name}_est.tum" --pose_relation trans_part --save_results "$OUT/${name}_ape.zip" \
      --no_warnings > "$OUT/${name}_ape.txt"
    sed -n '/rmse/p;/median/p;/max/p' "$OUT/${name}_ape.txt" | sed "s/^/evo_ape $name: /"
  else
    echo "run_realdata: no evo_ape in $EVO (scripts/install_deps.sh --evo): the APE is realdata's own" >&2
  fi
  [ -n "${EVO_SKIP:-}" ] || /usr/bin/python3 "$ROOT/scripts/plot_realdata" "$OUT/$name.csv" "$ROOT/docs/realdata_$name.png" "$name"
}

# A CARMEN building: its map from the log's first half, the run its second half (realdata --carmen).
carmen() {
  local name=$1
  shift
  "$TOOL" --carmen "$DATA/recordings/$name-corrected.log.gz" --name "$name" "$@" "${EXTRA[@]}" --json "$OUT/$name.json" \
    --samples-csv "$OUT/$name.csv" --tum-est "$OUT/${name}_est.tum" --tum-ref "$OUT/${name}_ref.tum"
  finish "$name"
}

LOGS=${REALDATA_LOGS:-wean1 olin intel csail freiburg-101 orebro seattle}
pids=()
for name in $LOGS; do  # two at a time
  case $name in
    wean1) run wean1 wean_robotdata1.bag wean --reference "$DATA/recordings/wean_robotdata1_reference.csv" --time-offset 1700000000 ;;
    olin) run olin macfirst_floor_take_2.bag mac_1st_floor --start global ;;
    # orebro's log has no raw odometry (its ODOM lines echo the corrected poses): it borrows the others' errors.
    orebro) carmen orebro --odometry-from "$(printf "$DATA/recordings/%s-corrected.log.gz," intel csail freiburg-101 seattle | sed 's/,$//')" ;;
    *) carmen "$name" ;;
  esac > "$OUT/$name.out" 2>&1 &
  pids+=($!)
  if [ ${#pids[@]} -ge 2 ]; then wait "${pids[0]}" || { cat "$OUT/${LOGS%% *}.out"; exit 1; }; pids=("${pids[@]:1}"); fi
done
for p in "${pids[@]}"; do wait "$p" || exit 1; done
for name in $LOGS; do cat "$OUT/$name.out"; done
/usr/bin/python3 - "$OUT" $LOGS <<'PY'
import csv, json, os, sys
out = sys.argv[1]
flat = {}
for name in sys.argv[2:]:
    with open(os.path.join(out, name + ".json")) as f:
        r = json.load(f)
    flat["realdata_confident_wrong_share_%s" % name] = round(r["confident_wrong_share"], 4)
    flat["realdata_confident_wrong_after_settle_%s" % name] = r["confident_wrong_after_settle"]
    flat["realdata_messages_%s" % name] = r["messages"]
    flat["realdata_truth_dropped_after_settle_%s" % name] = r["truth_dropped_after_settle"]
    flat["realdata_truth_pruned_after_settle_%s" % name] = r["truth_pruned_after_settle"]
    flat["realdata_hijacks_%s" % name] = r["hijacks"]
    flat["realdata_ape_rmse_%s_m" % name] = round(r["ape_rmse_m"], 3)
    flat["realdata_seconds_localized_%s" % name] = round(r["seconds_localized"], 1)
    flat["realdata_seconds_ambiguous_%s" % name] = round(r["seconds_ambiguous"], 1)
    flat["realdata_seconds_lost_%s" % name] = round(r["seconds_lost"], 1)
    flat["realdata_global_right_%s" % name] = r["global_right"]
    flat["realdata_global_confident_wrong_%s" % name] = r["global_confident_wrong"]
    flat["realdata_global_ambiguous_%s" % name] = r["global_ambiguous"]
    flat["realdata_recoveries_%s" % name] = r["recoveries"]
    flat["realdata_mount_suspect_%s" % name] = r["mount_suspect"]
    flat["realdata_cpu_ms_per_scan_%s" % name] = round(1e3 * r["tracking_cpu_s"] / max(1, r["scans"]), 3)
    flat["realdata_step_p50_ms_%s" % name] = round(r["step_p50_ms"], 3)
    flat["realdata_step_p99_ms_%s" % name] = round(r["step_p99_ms"], 3)
    flat["realdata_peak_rss_%s_mb" % name] = round(r["peak_rss_mb"], 1)
    # A global localization of one real scan in the log's own building, as the node runs it (the
    # configured threads), every 10 s of the log: its wall time and whether the truth is held.
    flat["realdata_global_p50_s_%s" % name] = round(r["global_p50_s"], 3)  # beside another log's run
    flat["realdata_global_p90_s_%s" % name] = round(r["global_p90_s"], 3)
    flat["realdata_global_truth_held_%s" % name] = r["global_truth_held"]
    flat["realdata_global_n_%s" % name] = r["global_right"] + r["global_confident_wrong"] + r["global_ambiguous"]
    flat["realdata_scans_%s" % name] = r["scans"]
    flat["realdata_ape_rmse_localized_%s_m" % name] = round(r["ape_rmse_localized_m"], 3)
    with open(os.path.join(out, name + ".csv")) as f:
        comps = [int(row["components"]) for row in csv.DictReader(f)]
    flat["realdata_components_mean_%s" % name] = round(sum(comps) / max(1, len(comps)), 1)
    flat["realdata_components_max_%s" % name] = max(comps or [0])
    txt = os.path.join(out, name + "_ape.txt")  # evo_ape's, where it ran
    for line in open(txt) if os.path.exists(txt) else []:
        if line.split() and line.split()[0] == "rmse":
            flat["realdata_evo_ape_rmse_%s_m" % name] = round(float(line.split()[1]), 3)
with open(os.path.join(out, "realdata.json"), "w") as f:
    json.dump(flat, f, indent=2, sort_keys=True)
print("wrote %s" % os.path.join(out, "realdata.json"))

# The table a user compares with other localisers' benchmarks (docs/benchmarks.md): per log, the pose
# error against the reference (evo_ape where it ran, else realdata's own), CPU per scan, a scan's step
# latency, peak memory, and the mixture's components where a particle filter gives its particles.
import csv
rows = ["| log | scans | components (mean, max) | APE rmse [m] | CPU per scan [ms] | step p50 / p99 [ms] | peak RSS [MB] "
        "| global localization p50 / p90 [s] (of n, truth held) |",
        "|---|---|---|---|---|---|---|---|"]
for name in sys.argv[2:]:
    with open(os.path.join(out, name + ".json")) as f:
        r = json.load(f)
    with open(os.path.join(out, name + ".csv")) as f:
        comps = [int(row["components"]) for row in csv.DictReader(f)]
    ape, by = r["ape_rmse_m"], "realdata"
    txt = os.path.join(out, name + "_ape.txt")
    if os.path.exists(txt):
        for line in open(txt):
            if line.split() and line.split()[0] == "rmse":
                ape, by = float(line.split()[1]), "evo"
    n_global = r["global_right"] + r["global_confident_wrong"] + r["global_ambiguous"]
    rows.append("| %s | %d | %.1f, %d | %.3f (%s) | %.2f | %.3f / %.1f | %.0f | %.2f / %.2f (%d, %d) |" % (
        name, r["scans"], sum(comps) / max(1, len(comps)), max(comps or [0]), ape, by,
        1e3 * r["tracking_cpu_s"] / max(1, r["scans"]), r["step_p50_ms"], r["step_p99_ms"], r["peak_rss_mb"],
        r["global_p50_s"], r["global_p90_s"], n_global, r["global_truth_held"]))
with open(os.path.join(out, "benchmarks.md"), "w") as f:
    f.write("\n".join(rows) + "\n")
print("\n".join(rows))
PY
