// A belief from YAML, the format of config/*_start.yaml (and of the node's initial_components):
//   initial_components:
//     - {x: 2.0, y: 0.0, yaw: 0.0, floor: 1, sigma_xy: 0.1, sigma_yaw: 0.05, weight: 0.25}
// sigma_x and sigma_y, when given, override sigma_xy per axis (a belief stretched along a corridor).
// So the scenarios' start beliefs live in one place for the node, the tools, the tests and benchmarks.
#pragma once

#include <string>

#include "da_bsp_planner/core/belief/gmm.h"

namespace da_bsp {

// Throws std::runtime_error naming the file and the field (a missing x, a floor outside
// [0, num_floors), non-positive sigmas or weights); an empty list gives an empty belief.
Gmm loadBelief(const std::string& yaml_path, int num_floors);

}  // namespace da_bsp
