#!/usr/bin/env bash
# Screenshot of RViz (rviz/da_bsp.rviz) during the simulated demo, under Xvfb.
# Needs the built workspace.
# usage: bash scripts/take_screenshot.sh [SECONDS_INTO_THE_RUN [OUT.png [sim_demo.launch ARGS...]]]
#   default: 4 s into the four_floors demo, docs/rviz_four_floors.png
set -eo pipefail  # the ROS setup scripts read unset variables
ROOT=$(cd "$(dirname "$0")/.." && pwd)
WAIT=${1:-4}
OUT=${2:-$ROOT/docs/rviz_four_floors.png}
shift 2 || shift $#
source "$ROOT/build/ws/devel/setup.bash"
export ROS_MASTER_URI=http://localhost:11711
xvfb-run -a -s "-screen 0 1200x800x24" bash -c "
  roslaunch -p 11711 da_bsp_planner sim_demo.launch rviz:=true real_time_factor:=1.0 $* > /tmp/da_bsp_screenshot.log 2>&1 &
  sleep $WAIT
  xwd -root -silent | convert xwd:- '$OUT'
  kill %1; wait"
echo "wrote $OUT"
