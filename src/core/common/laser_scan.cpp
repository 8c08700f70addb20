#include "da_bsp_planner/core/common/laser_scan.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace da_bsp {

std::string checkScan(const LaserScan& scan) {
  std::ostringstream why;
  if (scan.ranges.empty()) return "scan has no ranges";
  if (scan.ranges.size() > kMaxReadings)
    return "scan has " + std::to_string(scan.ranges.size()) + " ranges, more than a planar laser's " +
           std::to_string(kMaxReadings);
  if (!std::isfinite(scan.angle_min) || !std::isfinite(scan.angle_max) || !std::isfinite(scan.angle_increment))
    return "scan angles are not finite";
  if (scan.angle_increment == 0.0) return "scan angle_increment is 0";
  // Drivers differ on whether angle_max is the last reading's angle or one increment beyond it.
  const double expected = (scan.angle_max - scan.angle_min) / scan.angle_increment + 1.0;
  if (std::abs(expected - static_cast<double>(scan.ranges.size())) > 1.01) {
    why << "scan has " << scan.ranges.size() << " ranges but its angles imply " << std::lround(expected);
    return why.str();
  }
  if (!std::isfinite(scan.range_min) || !std::isfinite(scan.range_max) || scan.range_min < 0.0) {
    why << "scan range limits are invalid (range_min " << scan.range_min << ", range_max " << scan.range_max << ")";
    return why.str();
  }
  if (scan.range_max > kMaxLaserRange) {
    why << "scan range_max " << scan.range_max << " m is beyond any planar laser (at most " << kMaxLaserRange << " m)";
    return why.str();
  }
  if (scan.range_min >= scan.range_max) {
    why << "scan range_min " << scan.range_min << " >= range_max " << scan.range_max;
    return why.str();
  }
  if (std::abs(scan.angle_increment) * static_cast<double>(scan.ranges.size() - 1) > 2.0 * M_PI + 1e-6)
    return "scan spans more than 360 degrees";
  return {};
}

LaserScan makeScanLayout(std::size_t n, double angle_min, double angle_max, double range_min, double range_max) {
  LaserScan s;
  s.angle_min = angle_min;
  s.angle_max = angle_max;
  s.angle_increment = n > 1 ? (angle_max - angle_min) / static_cast<double>(n - 1) : 1.0;
  s.range_min = range_min;
  s.range_max = range_max;
  s.ranges.assign(n, std::numeric_limits<float>::infinity());
  return s;
}

LaserScan cropScan(const LaserScan& scan, double fov, double range_max) {
  LaserScan out = scan;
  out.ranges.clear();
  bool first = true;
  for (std::size_t k = 0; k < scan.ranges.size(); ++k) {
    const double a = scan.angle(k);
    if (std::abs(a) > 0.5 * fov + 1e-9) continue;
    if (first) out.angle_min = a;
    first = false;
    out.angle_max = a;
    out.ranges.push_back(scan.ranges[k]);
  }
  out.range_max = std::min(scan.range_max, range_max);
  return out;
}

bool isReturn(const LaserScan& scan, std::size_t k) {
  const float r = scan.ranges[k];
  return std::isfinite(r) && r >= scan.range_min && r <= scan.range_max;
}

}  // namespace da_bsp
