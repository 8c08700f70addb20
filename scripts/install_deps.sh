#!/usr/bin/env bash
# Installs the Debian 12 packages da_bsp_planner needs, by name (there is no rosdep database).
# Idempotent: it only calls apt-get when a package is missing. Needs root (or sudo).
set -euo pipefail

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
  clang-14 libfuzzer-14-dev libclang-rt-14-dev llvm-14 clang-format-14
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
