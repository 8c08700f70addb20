// A scan's returns as points in the base frame: what the beam model, the scan matcher and the global
// search score.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "da_bsp_planner/core/common/laser_scan.h"
#include "da_bsp_planner/core/common/se2.h"

namespace da_bsp {

// The returns of a scan, subsampled to at most max_beams (evenly), in the base frame given the
// base->laser offset.
struct BeamSet {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // the laser in the base frame [m]
  std::vector<Eigen::Vector2d> points;               // beam endpoints in the base frame [m]
  std::size_t total_beams = 0;                       // readings in the scan
  std::size_t no_return = 0;                         // readings that were no return
};
BeamSet extractBeams(const LaserScan& scan, const Pose2& base_to_laser, std::size_t max_beams);

}  // namespace da_bsp
