#!/usr/bin/env bash
# RViz loads rviz/da_bsp.rviz with the BeliefPanel plugin, headless under Xvfb: passes when the panel
# says it loaded and rviz logged no plugin error. Usage: check_rviz_panel.sh WORKSPACE [SCREENSHOT.png]
set -euo pipefail
WS=${1:-build/ws}
SHOT=${2:-}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
# shellcheck source=workspace_env.sh
source "$(dirname "$0")/workspace_env.sh"
use_workspace "$WS"
LOG=$(mktemp -d)
# A master of its own on a free port: never joins one that is already running.
PORT=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://localhost:$PORT
roscore -p "$PORT" > "$LOG/roscore.log" 2>&1 &
CORE=$!
trap 'kill $CORE 2>/dev/null || true; wait 2>/dev/null || true; rm -rf "$LOG"' EXIT
xvfb-run -a -s "-screen 0 1400x800x24" bash -c "
  stdbuf -oL -eL rviz -d '$ROOT/rviz/da_bsp.rviz' > '$LOG/rviz.log' 2>&1 &
  for i in \$(seq 1 600); do grep -qE 'BeliefPanel: loaded|failed to load' '$LOG/rviz.log' && break; sleep 0.1; done
  sleep 2
  if [ -n '$SHOT' ]; then xwd -root -silent | convert xwd:- '$SHOT'; fi
  kill %1; wait" || true
if ! grep -q "da_bsp_planner/BeliefPanel: loaded" "$LOG/rviz.log"; then
  echo "check_rviz_panel: the BeliefPanel did not load; rviz said:"; tail -20 "$LOG/rviz.log"; exit 1
fi
# rviz's own "no such package media_export" (an optional media path it looks up) is not ours.
if grep -E "\[ERROR\]|\[FATAL\]|failed to load|PluginlibFactory|could not be loaded" "$LOG/rviz.log"; then
  echo "check_rviz_panel: rviz logged the errors above"; exit 1
fi
echo "check_rviz_panel: rviz loaded da_bsp_planner/BeliefPanel from rviz/da_bsp.rviz"
