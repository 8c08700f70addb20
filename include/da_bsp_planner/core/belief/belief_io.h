// A belief from YAML, the format of config/*_start.yaml and of the node's initial_components (one
// parser for both, so that a file and a parameter mean the same):
//   initial_components:
//     - {x: 2.0, y: 0.0, yaw: 0.0, floor: 1, sigma_xy: 0.1, sigma_yaw: 0.05, weight: 0.25}
// sigma_x and sigma_y, when given, override sigma_xy per axis (a belief stretched along a corridor).
// So the scenarios' start beliefs live in one place for the node, the tools, the tests and benchmarks.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "da_bsp_planner/core/belief/gmm.h"

namespace da_bsp {

// The standard deviations a start belief may have [m, rad]: a variance below 1e-12 is no covariance
// the belief takes (setBelief), and above 1e12 it holds no place.
constexpr double kMinSigma = 1e-6;
constexpr double kMaxSigma = 1e6;

// What a component leaves out.
struct BeliefDefaults {
  double initial_sigma_xy = 0.3;   // [m] in [kMinSigma, kMaxSigma]
  double initial_sigma_yaw = 0.1;  // [rad]

  void validate() const;
};

// The components of a YAML list; throws std::invalid_argument naming `where`[k] and the field (a
// missing x, a value of the wrong type, a floor that is not an integer in [0, num_floors), sigmas
// outside [kMinSigma, kMaxSigma], non-positive or non-finite weights). An empty list gives an empty
// belief.
Gmm parseBelief(const YAML::Node& components, int num_floors, const std::string& where, const BeliefDefaults& defaults = {});

// The file's initial_components; throws std::runtime_error naming the file and the field.
Gmm loadBelief(const std::string& yaml_path, int num_floors, const BeliefDefaults& defaults = {});

}  // namespace da_bsp
