#!/usr/bin/env bash
# Node benchmarks (make bench): da_bsp_planner on willow-full-0.05 fed by aliased_world_sim with the
# robot circling, every scan updating the belief (update_min_d/a tiny), at 10 Hz and at 75 Hz scans;
# then the real Olin bag replayed through the node at its own rate, tracking from the bag's start and
# with no belief at all (every message handled, nothing localised), for the CPU that is per-message
# handling (olin_replay_*). Reads the node's update-latency percentiles from /diagnostics, its
# resident memory and CPU time from /proc of the process it started. Writes build/bench/node.json.
# Starts its own roscore on a free port and stops what it started.
set -euo pipefail
WS=${1:-build/ws}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
OUT="$ROOT/build/bench"
mkdir -p "$OUT"
# shellcheck source=workspace_env.sh
source "$(dirname "$0")/workspace_env.sh"
use_workspace "$WS"
PORT=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$PORT
WORLD="$ROOT/config/worlds/willow_005.yaml"
X=46.5; Y=37.2  # a free pose with 1 m clearance
PIDS=()
cleanup() { for p in "${PIDS[@]}"; do kill -INT "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; }
trap cleanup EXIT
roscore -p "$PORT" > /dev/null 2>&1 & PIDS+=($!)
for _ in $(seq 100); do rostopic list > /dev/null 2>&1 && break; sleep 0.2; done
# A value of the last /diagnostics read into DIAG.
value() { echo "$DIAG" | grep -A1 "key: \"$1\"" | grep value | sed 's/.*value: "\(.*\)"/\1/'; }
echo "{" > "$OUT/node.json.tmp"
for RATE in 10 75; do
  rosrun da_bsp_planner aliased_world_sim __name:=sim _world:="$WORLD" _start_x:=$X _start_y:=$Y \
    _scan_rate:=$RATE _sim_step:=0.005 > /dev/null 2>&1 & SIM=$!
  rosparam set /da_bsp_planner/initial_components "[{x: $X, y: $Y, yaw: 0.0, floor: 0, sigma_xy: 0.1, sigma_yaw: 0.05}]"
  rosrun da_bsp_planner da_bsp_planner __name:=da_bsp_planner _world:="$WORLD" \
    _primitives:="$ROOT/config/primitives.yaml" _update_min_d:=0.001 _update_min_a:=0.001 > /dev/null 2>&1 & NODE=$!
  rostopic pub -r 20 /cmd_vel geometry_msgs/Twist '{linear: {x: 0.3}, angular: {z: 0.4}}' > /dev/null 2>&1 & PUB=$!
  PIDS+=($SIM $NODE $PUB)
  sleep 25
  DIAG=$(timeout 10 rostopic echo -n 1 /diagnostics 2>/dev/null || true)
  RSS=$(awk '/VmRSS/ {print $2 / 1024}' /proc/$NODE/status)  # rosrun execs the node: $NODE is its PID
  echo "  \"node_update_${RATE}hz_p50_ms\": $(value 'update p50 \[ms\]'), \"node_update_${RATE}hz_p99_ms\": $(value 'update p99 \[ms\]')," >> "$OUT/node.json.tmp"
  echo "  \"node_scans_${RATE}hz\": $(value scans), \"node_updates_${RATE}hz\": $(value updates), \"node_rss_willow005_${RATE}hz_mb\": $RSS," >> "$OUT/node.json.tmp"
  kill -INT $PUB $NODE $SIM 2>/dev/null || true
  wait $PUB $NODE $SIM 2>/dev/null || true
done

# CPU seconds (user + system) of a process so far.
cpu_s() { awk -v hz="$(getconf CLK_TCK)" '{print ($14 + $15) / hz}' "/proc/$1/stat"; }
BAG="${DA_BSP_SHARED_DATA:-$ROOT/../shared/data}/recordings/macfirst_floor_take_2.bag"
OLIN="$ROOT/config/worlds/mac_1st_floor.yaml"
rosparam set /use_sim_time true
for MODE in tracking idle; do
  rosparam delete /da_bsp_planner > /dev/null 2>&1 || true
  [ "$MODE" = idle ] || rosparam load "$ROOT/config/mac_first_floor_start.yaml" /da_bsp_planner
  rosrun da_bsp_planner da_bsp_planner __name:=da_bsp_planner _world:="$OLIN" _primitives:="$ROOT/config/primitives.yaml" \
    _laser_range_max:=12.0 > /dev/null 2>&1 & NODE=$!
  PIDS+=($NODE)
  for _ in $(seq 100); do rosservice list 2>/dev/null | grep -q global_localization && break; sleep 0.2; done
  CPU0=$(cpu_s $NODE)
  rosbag play --clock -q "$BAG" > /dev/null 2>&1
  sleep 1
  CPU1=$(cpu_s $NODE)
  DIAG=$(timeout 10 rostopic echo -n 1 /diagnostics 2>/dev/null || true)
  eval "OLIN_CPU_$MODE=$(awk -v a="$CPU0" -v b="$CPU1" 'BEGIN {print b - a}')"
  eval "OLIN_SCANS_$MODE=$(value scans)"
  eval "OLIN_UPDATES_$MODE=$(value updates)"
  kill -INT $NODE 2>/dev/null || true
  wait $NODE 2>/dev/null || true
done
rosparam set /use_sim_time false
/usr/bin/python3 - "$OLIN_CPU_tracking" "$OLIN_SCANS_tracking" "$OLIN_UPDATES_tracking" "$OLIN_CPU_idle" >> "$OUT/node.json.tmp" <<'PY'
import sys
cpu, scans, updates, idle = float(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
print('  "olin_replay_cpu_s": %.3f, "olin_replay_idle_cpu_s": %.3f, "olin_replay_scans": %d, "olin_replay_updates": %d,'
      % (cpu, idle, scans, updates))
print('  "olin_replay_cpu_s_per_scan": %.5f, "olin_replay_cpu_s_per_update": %.5f, "olin_replay_idle_cpu_share": %.3f,'
      % (cpu / scans, cpu / max(1, updates), idle / cpu))
PY
echo "  \"node_bench_seconds\": 25" >> "$OUT/node.json.tmp"
echo "}" >> "$OUT/node.json.tmp"
mv "$OUT/node.json.tmp" "$OUT/node.json"
cat "$OUT/node.json"
