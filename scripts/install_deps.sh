#!/usr/bin/env bash
# Installs the Debian 12 packages da_bsp_planner needs, by name (there is no rosdep database).
# Idempotent: it only calls apt-get when a package is missing. Needs root (or sudo).
set -euo pipefail

# install_deps.sh --evo DIR: evo (PyPI; evo_ape for make realdata) in a venv at DIR, as Debian's
# python3 refuses pip installs outside one (PEP 668).
if [ "${1:-}" = "--evo" ]; then
  DIR=${2:?install_deps.sh --evo DIR}
  [ -x "$DIR/bin/evo_ape" ] && { echo "install_deps: evo present in $DIR"; exit 0; }
  dpkg-query -W -f='${Status}' python3-venv 2>/dev/null | grep -q "install ok installed" || {
    SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
    $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends python3-venv
  }
  /usr/bin/python3 -m venv "$DIR"
  "$DIR/bin/pip" install -q evo
  echo "install_deps: evo $("$DIR/bin/pip" show evo | sed -n 's/^Version: //p') in $DIR"
  exit 0
fi

PKGS=(
  # build tools and the ROS 1 core from Debian
  build-essential cmake rsync catkin python3-catkin-pkg catkin-lint
  ros-core ros-base-dev rosbash ros-message-generation ros-message-runtime
  libroscpp-dev libmessage-filters-dev librosbag-dev librostest-dev python3-rostest python3-rospy python3-rosbag
  libstd-msgs-dev libstd-srvs-dev python3-std-srvs libgeometry-msgs-dev libsensor-msgs-dev libnav-msgs-dev
  libvisualization-msgs-dev libdiagnostic-msgs-dev libdiagnostic-updater-dev
  libtf2-dev libtf2-ros-dev libtf2-geometry-msgs-dev libtf2-eigen-dev python3-tf2-ros
  python3-std-msgs python3-geometry-msgs python3-sensor-msgs python3-nav-msgs python3-visualization-msgs
  python3-diagnostic-msgs python3-rosgraph-msgs libros-rosgraph-msgs-dev
  rviz librviz-dev tf2-tools
  # the core's numerics
  libeigen3-dev libceres-dev liboctomap-dev octomap-tools libyaml-cpp-dev zlib1g-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # fuzzing (make fuzz; a smoke of each target in make test)
  clang-14 libfuzzer-14-dev libclang-rt-14-dev llvm-14 clang-format-14 pkg-config
  # plots, headless RViz screenshots
  python3-numpy python3-yaml python3-matplotlib xvfb xauth x11-apps imagemagick
)

missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#PKGS[@]} Debian packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
echo "install_deps: installing ${#missing[@]} missing packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
