# Sourced by the dev scripts: use_workspace WS puts the catkin workspace WS in the environment (ROS,
# the package, $DA_BSP_SHARED_DATA for the real buildings' maps). ROS's setup scripts read unset
# variables, so nounset is off while they run.
use_workspace() {
  set +u
  # shellcheck disable=SC1091
  source "$1/devel/setup.bash"
  set -u
}
