#!/usr/bin/env bash
# Screenshot of RViz (rviz/da_bsp.rviz) during the simulated demo, under Xvfb: docs/rviz_four_floors.png.
# Needs the built workspace. usage: bash scripts/take_screenshot.sh [SECONDS_INTO_THE_RUN]
set -eo pipefail  # the ROS setup scripts read unset variables
ROOT=$(cd "$(dirname "$0")/.." && pwd)
WAIT=${1:-4}
source "$ROOT/build/ws/devel/setup.bash"
export ROS_MASTER_URI=http://localhost:11711
xvfb-run -a -s "-screen 0 1200x800x24" bash -c "
  roslaunch -p 11711 da_bsp_planner sim_demo.launch rviz:=true real_time_factor:=1.0 > /tmp/da_bsp_screenshot.log 2>&1 &
  sleep $WAIT
  xwd -root -silent | convert xwd:- '$ROOT/docs/rviz_four_floors.png'
  kill %1; wait"
echo "wrote docs/rviz_four_floors.png"
