#include "da_bsp_planner/core/laser/beam_set.h"

#include <cmath>

namespace da_bsp {

BeamSet extractBeams(const LaserScan& scan, const Pose2& base_to_laser, std::size_t max_beams) {
  BeamSet out;
  out.origin = Eigen::Vector2d(base_to_laser.x, base_to_laser.y);
  out.total_beams = scan.ranges.size();
  std::vector<std::size_t> valid;
  for (std::size_t k = 0; k < scan.ranges.size(); ++k) {
    if (isReturn(scan, k))
      valid.push_back(k);
    else
      ++out.no_return;
  }
  if (valid.empty() || max_beams == 0) return out;
  const std::size_t n = std::min(max_beams, valid.size());
  out.points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = valid[i * valid.size() / n];
    const double a = scan.angle(k), r = scan.ranges[k];
    const Pose2 end = compose(base_to_laser, Pose2{r * std::cos(a), r * std::sin(a), 0.0});
    out.points.emplace_back(end.x, end.y);
  }
  return out;
}

}  // namespace da_bsp
