#!/usr/bin/env bash
# Installs the workspace ($1) into a temporary prefix and runs the node from there, on its own ROS
# master port: the installed package must find its config, worlds (the real buildings' through
# $DA_BSP_SHARED_DATA) and primitives, and start. Exits non-zero, saying why, otherwise.
set -euo pipefail
WS=$(cd "${1:-build/ws}" && pwd)
read -r -a CATKIN_ARGS <<< "${CATKIN_ARGS:-}"
PREFIX=$(mktemp -d /tmp/da_bsp_install.XXXXXX)
LOG="$PREFIX.log"
cleanup() { [ -z "${MASTER:-}" ] || kill "$MASTER" 2>/dev/null || true; rm -rf "$PREFIX"; }
trap cleanup EXIT
(cd "$WS" && catkin_make "${CATKIN_ARGS[@]}" -DCMAKE_INSTALL_PREFIX="$PREFIX" install > "$LOG" 2>&1) || { tail -20 "$LOG"; exit 1; }
# Back to the devel prefix for later builds of the workspace.
(cd "$WS" && cmake -DCMAKE_INSTALL_PREFIX="$WS/install" build > /dev/null)
set +u
# shellcheck disable=SC1091
source "$PREFIX/setup.bash"
set -u
SHARE=$(rospack find da_bsp_planner)
case "$SHARE" in "$PREFIX"*) ;; *) echo "check_install: rospack finds da_bsp_planner at $SHARE, not in $PREFIX"; exit 1 ;; esac
PORT=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://localhost:$PORT
roscore -p "$PORT" > "$PREFIX.roscore.log" 2>&1 &
MASTER=$!
for _ in $(seq 100); do rostopic list > /dev/null 2>&1 && break; sleep 0.1; done
for world in two_rooms willow; do
  out=$(timeout 30 rosrun da_bsp_planner da_bsp_planner __name:=installed_$world \
        _world:="$SHARE/config/worlds/$world.yaml" _primitives:="$SHARE/config/primitives.yaml" 2>&1 &
        pid=$!; sleep 8; kill -INT $pid 2>/dev/null; wait $pid 2>/dev/null; true)
  if ! grep -q "da_bsp_planner: .*$world.yaml (" <<< "$out"; then
    echo "check_install: the installed node did not start on $world:"; echo "$out" | tail -5; exit 1
  fi
  echo "check_install: the node installed in $PREFIX starts on $world"
done
# The RViz panel: rviz finds the installed plugin description, and the library it names.
plugin=$(rospack plugins --attrib=plugin rviz | awk '$1 == "da_bsp_planner" {print $2}')
case "$plugin" in "$PREFIX"*) ;; *) echo "check_install: rviz finds da_bsp_planner's plugins at '$plugin', not in $PREFIX"; exit 1 ;; esac
lib=$(sed -n 's/.*<library path="\([^"]*\)".*/\1/p' "$plugin")
[ -f "$PREFIX/$lib.so" ] || { echo "check_install: $plugin names $lib, not installed as $PREFIX/$lib.so"; exit 1; }
echo "check_install: the RViz panel's plugin is installed ($PREFIX/$lib.so)"
