#!/usr/bin/env bash
# make active-localization: active_loc per world (two at a time on the 2 cores), then the report.
#   run_active_localization.sh WS STARTS [WORLDS...]
set -eo pipefail
ws=$1
starts=$2
shift 2
worlds=("$@")
# WORLD or WORLD@RANGE (the laser's range in metres; 8 by default): the real buildings with a 3 m laser
# too, where look-alike offices appear in the simulator (with the 8 m laser one scan tells them apart).
[ ${#worlds[@]} -gt 0 ] || worlds=(two_rooms four_floors two_corridors willow mac_1st_floor willow@3)
source "$ws/devel/setup.bash"  # before set -u: ROS's profile scripts read unset variables
set -u
out=build/active_loc
mkdir -p "$out"
run() {
  local world=${1%@*} range=8
  [ "$world" = "$1" ] || range=${1#*@}
  "$ws/devel/lib/da_bsp_planner/active_loc" --world "$world" --range "$range" --starts "$starts" --csv "$out/$1.csv" \
    --trajectories "$out/$1_trajectories.csv" 2> "$out/$1.log" || { echo "active_loc $1 failed: $out/$1.log"; return 1; }
  echo "active_loc $1: $(grep -c ': localized in' "$out/$1.log") localised right, $(grep -c 'CONFIDENTLY WRONG' "$out/$1.log") confidently wrong of $(grep -c ' run [0-9]*: ' "$out/$1.log") runs"
}
pids=()
for w in "${worlds[@]}"; do
  run "$w" &
  pids+=($!)
  if [ ${#pids[@]} -ge 2 ]; then wait "${pids[0]}"; pids=("${pids[@]:1}"); fi
done
for p in "${pids[@]}"; do wait "$p"; done
csvs=() trajs=()
for w in "${worlds[@]}"; do csvs+=("$out/$w.csv"); trajs+=("$out/${w}_trajectories.csv"); done
/usr/bin/python3 scripts/plot_active_localization "${csvs[@]}" --trajectories "${trajs[@]}" \
  --json "$out/active_loc.json" --command "make active-localization ACTIVE_STARTS=$starts"
echo "wrote docs/active_localization.md, docs/active_localization_*.png and $out/active_loc.json"
