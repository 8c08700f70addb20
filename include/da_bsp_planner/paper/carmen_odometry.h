// The raw odometry of a corrected CARMEN log, and where a log has none. Some corrected logs (orebro's)
// write the corrected pose as their ODOM line, so every increment between two scans is zero while the
// robot moves: a run on that odometry is a robot standing still, and the tracker never updates. Such
// a log gets the odometry errors of real logs that have them (borrowOdometry), so its scans and map
// stay real and its odometry is as wrong as a real robot's.
#pragma once

#include <cstdint>
#include <vector>

#include "da_bsp_planner/paper/carmen_log.h"

namespace da_bsp {

// One scan's raw odometry against the corrected poses: the corrected increment from the previous
// scan and the raw increment's error in its frame (between(corrected, raw)).
struct OdometryError {
  Pose2 increment;
  Pose2 error;
};

// Of the scans whose corrected pose moved more than 0.1 m or 0.1 rad from the previous scan's, the
// share whose raw increment is zero (below 1e-6 m and rad): 0 on a log with raw odometry, near 1 on
// one that echoes the corrected poses. NaN when no scan moved.
double stillOdometryShare(const std::vector<CarmenScan>& log);

// The errors of every increment of a log with raw odometry.
std::vector<OdometryError> odometryErrors(const std::vector<CarmenScan>& log);

// Each scan's odometry (after the first) replaced by its corrected increment composed with the error
// of one of `errors`, drawn (seeded) among the `nearest` whose corrected increments are most alike
// (distance in m plus rotation in rad), so that a turn gets a turn's error. Throws
// std::invalid_argument when `errors` is empty.
void borrowOdometry(std::vector<CarmenScan>& log, const std::vector<OdometryError>& errors, std::uint64_t seed = 1,
                    std::size_t nearest = 10);

}  // namespace da_bsp
