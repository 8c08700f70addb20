#!/usr/bin/env bash
# Screenshot of RViz (rviz/da_bsp.rviz) during the simulated demo, under Xvfb.
# Needs the built workspace.
# usage: [BEFORE_SHOT='commands'] bash scripts/take_screenshot.sh [SECONDS_INTO_THE_RUN [OUT.png [sim_demo.launch ARGS...]]]
#   default: 10 s into the four_floors demo, docs/rviz_four_floors.png. BEFORE_SHOT runs after the wait
#   (e.g. service calls); the Willow screenshot of the README:
#   BEFORE_SHOT='rosservice call /global_localization; sleep 4; rosservice call /execute_step; sleep 3' \
#     bash scripts/take_screenshot.sh 12 docs/rviz_willow.png scenario:=$PWD/config/scenarios/willow.yaml \
#     true_start:=office interactive:=true rviz_config:=$PWD/rviz/willow.rviz
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
WAIT=${1:-10}
OUT=${2:-$ROOT/docs/rviz_four_floors.png}
shift 2 || shift $#
set +u  # the ROS setup scripts read unset variables
source "$ROOT/build/ws/devel/setup.bash"
set -u
# A free port of its own: never joins a master that is already running.
PORT=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://localhost:$PORT
xvfb-run -a -s "-screen 0 1400x800x24" bash -c "
  stdbuf -oL roslaunch -p $PORT da_bsp_planner sim_demo.launch rviz:=true real_time_factor:=1.0 $* > /tmp/da_bsp_screenshot.log 2>&1 &
  sleep $WAIT
  ${BEFORE_SHOT:-}
  xwd -root -silent | convert xwd:- '$OUT'
  kill %1; wait"
echo "wrote $OUT"
