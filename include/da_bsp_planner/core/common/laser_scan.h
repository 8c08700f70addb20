// A planar laser scan as the sensor gives it, its validation, and its valid returns as points in the
// laser frame. Readings that are NaN, inf, or outside [range_min, range_max] are "no return".
#pragma once

#include <string>
#include <vector>

#include "da_bsp_planner/core/common/se2.h"

namespace da_bsp {

struct LaserScan {
  double angle_min = 0.0;        // [rad]
  double angle_max = 0.0;        // [rad], of the last reading
  double angle_increment = 0.0;  // [rad]
  double range_min = 0.0;        // [m]
  double range_max = 0.0;        // [m]
  std::vector<float> ranges;     // [m]

  double angle(std::size_t k) const { return angle_min + static_cast<double>(k) * angle_increment; }
};

// More readings than any planar laser gives (a SICK LMS at 0.1667 deg has 2161): a corrupt scan.
constexpr std::size_t kMaxReadings = 10000;
// [m] no planar laser reaches this far; a range_max beyond it is a corrupt message, and would turn
// into ray lengths and cell indices no map holds.
constexpr double kMaxLaserRange = 1000.0;

// Empty when the scan's metadata is usable; otherwise why not (empty ranges, non-finite angles,
// zero increment, a range count that does not match the angles, range_min > range_max, ...).
// A bad reading is not an error: it is no return.
std::string checkScan(const LaserScan& scan);
// A scan layout: n beams evenly from angle_min to angle_max, with range limits; ranges are +inf.
LaserScan makeScanLayout(std::size_t n, double angle_min, double angle_max, double range_min, double range_max);
bool isReturn(const LaserScan& scan, std::size_t k);
// What a narrower, shorter laser would have seen of `scan`: the readings within +-fov/2 of angle 0,
// with range_max lowered to `range_max` (longer readings become no return).
LaserScan cropScan(const LaserScan& scan, double fov, double range_max);

}  // namespace da_bsp
