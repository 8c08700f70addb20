#!/usr/bin/env bash
# The real-data regression of make test, one JUnit case: make realdata's whole runs (without evo), then
# what a user of a robot with an old map must see. Wean Hall: no belief message confidently wrong after
# the first 5 s, no hijack, every 10 s global localization never confidently wrong, the truth never
# without weight after 5 s (Wean's and Olin's maps hold every place of their runs); the control, the
# same run with the update before "evidence per newly seen part of the scene", confirmation and
# look-alikes held over time (--view-cell 0 --confirm-weight 0 --look-alike-window 0: every return of
# every scan independent evidence), must be confidently wrong and drop the truth, or the check cannot fail. Olin: tracked, every belief message within 0.3 m of its matched track, none confidently wrong.
# freiburg-101 (the later half of the CARMEN log on a map of its first half): no message confidently
# wrong after 5 s, no hijack, no confidently wrong global localization; its control, the same run
# without look-alikes held over time, confirmation or the credit of what the map never saw
# (--look-alike-window 0 --confirm-weight 0 --unmapped-hit-share 0), must hijack. The mount alarm: never on
# these three (freiburg-101's robot leaves its half-map and recovers 11 times); its control,
# freiburg-101 with every scan's ranges reversed (an upside-down laser read upright), and intel with a
# laser model that declares the laser 0.6 m ahead of where it is (a wrong tf), must raise it. orebro's
# log, which has no raw odometry, is refused without --odometry-from.
# Usage: check_realdata.sh WORKSPACE
set -euo pipefail
WS=${1:-build/ws}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
OUT="$ROOT/build/realdata.check"  # its own: make realdata's build/realdata is what make bench and the docs read
mkdir -p "$OUT"
EVO_SKIP=1 REALDATA_OUT="$OUT" REALDATA_LOGS="wean1 olin freiburg-101" bash "$ROOT/scripts/dev/run_realdata.sh" "$WS" > "$OUT.log" 2>&1 || { cat "$OUT.log"; exit 1; }
grep "^realdata" "$OUT.log"
# shellcheck source=workspace_env.sh
source "$(dirname "$0")/workspace_env.sh"
use_workspace "$WS"
"$WS/devel/lib/da_bsp_planner/realdata" --log "$OUT/wean1.log" --world "$ROOT/config/worlds/wean.yaml" --name wean1_control \
  --reference "$ROOT/../shared/data/recordings/wean_robotdata1_reference.csv" --time-offset 1700000000 \
  --global-every 0 --view-cell 0 --confirm-weight 0 --look-alike-window 0 --json "$OUT/wean1_control.json" &
wean_control=$!
"$WS/devel/lib/da_bsp_planner/realdata" --carmen "$ROOT/../shared/data/recordings/freiburg-101-corrected.log.gz" \
  --name freiburg-101_reversed --global-every 0 --reverse-scans 1 --json "$OUT/freiburg-101_reversed.json" > /dev/null &
reversed=$!
"$WS/devel/lib/da_bsp_planner/realdata" --carmen "$ROOT/../shared/data/recordings/intel-corrected.log.gz" \
  --name intel_offset --global-every 0 --mount-error 0.6,0 --json "$OUT/intel_offset.json" > /dev/null &
offset=$!
"$WS/devel/lib/da_bsp_planner/realdata" --carmen "$ROOT/../shared/data/recordings/freiburg-101-corrected.log.gz" \
  --name freiburg-101_control --global-every 0 --look-alike-window 0 --confirm-weight 0 --unmapped-hit-share 0 --json "$OUT/freiburg-101_control.json"
wait "$wean_control"
wait "$reversed"
wait "$offset"
# orebro's log has no raw odometry (its ODOM lines echo the corrected poses): a run on it would stand
# still, so realdata refuses it unless it borrows real logs' odometry errors (--odometry-from).
orebro_refused=0
if ! msg=$("$WS/devel/lib/da_bsp_planner/realdata" --carmen "$ROOT/../shared/data/recordings/orebro-corrected.log.gz" \
  --name orebro_still --global-every 0 2>&1) && grep -q "no raw odometry" <<< "$msg"; then
  orebro_refused=1
fi
/usr/bin/python3 - "$OUT" "$orebro_refused" <<'PY'
import json, os, sys
out = sys.argv[1]
if sys.argv[2] != "1":
    print("check_realdata: FAILED: realdata ran orebro's log, which has no raw odometry, without --odometry-from")
    sys.exit(1)
load = lambda n: json.load(open(os.path.join(out, n + ".json")))
wean, control, olin = load("wean1"), load("wean1_control"), load("olin")
freiburg, freiburg_control = load("freiburg-101"), load("freiburg-101_control")
reversed_scans, offset = load("freiburg-101_reversed"), load("intel_offset")
failures = []
if wean["confident_wrong_after_settle"] != 0:
    failures.append("wean1: %d belief messages confidently wrong after 5 s" % wean["confident_wrong_after_settle"])
if wean["hijacks"] != 0:
    failures.append("wean1: %d hijacks" % wean["hijacks"])
if wean["global_confident_wrong"] != 0:
    failures.append("wean1: %d global localizations confidently wrong" % wean["global_confident_wrong"])
for name, r in (("wean1", wean), ("olin", olin)):  # logs whose map holds every place of the run
    if r["truth_dropped_after_settle"] != 0:
        failures.append("%s: the truth holds no weight in %d belief messages after 5 s, where the map holds it"
                        % (name, r["truth_dropped_after_settle"]))
if control["truth_dropped_after_settle"] == 0:
    failures.append("control (--view-cell 0 --confirm-weight 0 --look-alike-window 0) never drops the truth: the check cannot fail")
if control["confident_wrong_after_settle"] == 0:
    failures.append("control (--view-cell 0 --confirm-weight 0 --look-alike-window 0) is never confidently wrong: the check cannot fail")
for name, r in (("freiburg-101", freiburg),):
    if r["confident_wrong_after_settle"] or r["hijacks"] or r["global_confident_wrong"]:
        failures.append("%s: %d confidently wrong after 5 s, %d hijacks, %d global localizations confidently wrong"
                        % (name, r["confident_wrong_after_settle"], r["hijacks"], r["global_confident_wrong"]))
if freiburg_control["hijacks"] == 0:
    failures.append("control (freiburg-101, --look-alike-window 0 --confirm-weight 0 --unmapped-hit-share 0) never hijacks: "
                    "the check cannot fail")
for name, r in (("wean1", wean), ("olin", olin), ("freiburg-101", freiburg)):
    if r["mount_suspect"]:
        failures.append("%s: the mount alarm on a laser mounted as declared (%d steps)" % (name, r["mount_suspect"]))
if reversed_scans["mount_suspect"] == 0:
    failures.append("control (freiburg-101, --reverse-scans 1) never raises the mount alarm: the check cannot fail")
if offset["mount_suspect"] == 0:
    failures.append("intel with the laser declared 0.6 m ahead (--mount-error 0.6,0) never raises the mount alarm")
if olin["messages"] < 350 or olin["ape_max_m"] > 0.3 or olin["confident_wrong"] != 0 or olin["hijacks"] != 0:
    failures.append("olin: %d messages, APE max %.3f m, %d confidently wrong, %d hijacks"
                    % (olin["messages"], olin["ape_max_m"], olin["confident_wrong"], olin["hijacks"]))
print("check_realdata: wean1 %d/%d confidently wrong after 5 s (control %d), the truth dropped in %d (control %d), %d hijacks; "
      "olin APE max %.3f m; "
      "freiburg-101 %d/%d confidently wrong after 5 s, %d hijacks (control %d, %d); mount alarm %d, %d, %d (reversed scans %d, "
      "a tf 0.6 m off %d)"
      % (wean["confident_wrong_after_settle"], wean["messages_after_settle"], control["confident_wrong_after_settle"],
         wean["truth_dropped_after_settle"], control["truth_dropped_after_settle"], wean["hijacks"], olin["ape_max_m"], freiburg["confident_wrong_after_settle"], freiburg["messages_after_settle"],
         freiburg["hijacks"], freiburg_control["confident_wrong_after_settle"], freiburg_control["hijacks"],
         wean["mount_suspect"], olin["mount_suspect"], freiburg["mount_suspect"], reversed_scans["mount_suspect"],
         offset["mount_suspect"]))
for f in failures:
    print("check_realdata: FAILED: " + f)
sys.exit(1 if failures else 0)
PY
