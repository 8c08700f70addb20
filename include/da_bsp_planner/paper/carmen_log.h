// Reader for CARMEN laser logs (plain or gzipped), such as the Intel Research Lab's corrected log:
// FLASER lines with their corrected laser poses, and the raw odometry prediction for each scan.
#pragma once

#include <string>
#include <vector>

#include "da_bsp_planner/core/common/laser_scan.h"
#include "da_bsp_planner/core/common/se2.h"

namespace da_bsp {

struct CarmenScan {
  double timestamp = 0.0;  // [s]
  LaserScan scan;          // front laser, angles from -fov/2
  Pose2 pose;              // the log's (corrected) laser pose
  // The odometry's pose at this scan. In a corrected log the chain restarts at the corrected pose
  // after every scan, so between(previous pose, odometry) is the raw increment.
  Pose2 odometry;
};

struct CarmenOptions {
  double fov = M_PI;        // [rad] of the front laser
  double range_min = 0.05;  // [m]
  double range_max = 50.0;  // [m]; the log writes no-returns as longer readings
};

// Throws std::runtime_error naming the file and line for an unreadable file or a malformed FLASER line.
std::vector<CarmenScan> readCarmenLog(const std::string& path, const CarmenOptions& options = CarmenOptions());

}  // namespace da_bsp
