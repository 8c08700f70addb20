// Expected ranges from a pose on a floor: sphere tracing the distance field far from walls (each step
// advances by the distance to the nearest obstacle, so open space costs few steps), cell-by-cell
// traversal near them (exact: no corner is clipped). Both read one byte per cell: the clearance to the
// nearest occupied cell in whole cells (0: occupied), a map 8x smaller than the distance field.
#pragma once

#include <cstdint>
#include <vector>

#include "da_bsp_planner/core/common/laser_scan.h"
#include "da_bsp_planner/core/common/se2.h"
#include "da_bsp_planner/core/world/distance_field.h"
#include "da_bsp_planner/core/world/occupancy_map.h"

namespace da_bsp {

class Raycaster {
 public:
  Raycaster(const OccupancyMap& map, const DistanceField& field);
  // Range [m] from the sensor at (x, y) along `angle` to the first occupied cell; infinity when no
  // obstacle lies within max_range or the ray leaves the map.
  double cast(const Eigen::Vector2d& origin, double angle, double max_range) const;
  double cast(const Eigen::Vector2d& origin, const Eigen::Vector2d& unit_direction, double max_range) const;
  // A full scan from the laser at `base` (+) `base_to_laser` with the beams of `layout` (its angles and
  // range limits); no-return beams are +inf.
  std::vector<float> castScan(const Pose2& base, const Pose2& base_to_laser, const LaserScan& layout) const;
  double resolution() const { return resolution_; }  // [m] of the map's cells

 private:
  int width_, height_;
  double resolution_;
  Eigen::Vector2d origin_;
  std::vector<std::uint8_t> clearance_;  // row-major; floor(distance field / resolution), capped at 255
};

}  // namespace da_bsp
