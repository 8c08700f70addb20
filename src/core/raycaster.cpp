#include "da_bsp_planner/core/raycaster.h"

#include <cmath>
#include <limits>

namespace da_bsp {

Raycaster::Raycaster(const OccupancyMap& map, const DistanceField& field) : map_(map), field_(field) {}

double Raycaster::cast(const Eigen::Vector2d& origin, double angle, double max_range) const {
  const double inf = std::numeric_limits<double>::infinity();
  const double res = map_.resolution();
  const double dx = std::cos(angle), dy = std::sin(angle);
  const Eigen::Vector2d lo = map_.minCorner(), hi = map_.maxCorner();
  double t = 0.0;
  while (t <= max_range) {
    const double x = origin.x() + t * dx, y = origin.y() + t * dy;
    if (x < lo.x() || y < lo.y() || x >= hi.x() || y >= hi.y()) return inf;
    const Eigen::Vector2i c = map_.cellOf({x, y});
    // Only a cell-by-cell step can enter an occupied cell, so t is where the ray entered it; the
    // return is half a cell further, where a map built from returns puts them.
    if (map_.at(c.x(), c.y()) == Cell::kOccupied) return t + 0.5 * res <= max_range ? t + 0.5 * res : inf;
    const double d = field_.at({x, y});  // this cell's centre to the nearest occupied centre
    if (d <= 2.0 * res) {
      // Near a wall: step to the next cell boundary (Amanatides-Woo), so no corner is clipped.
      const double bx = dx > 0 ? lo.x() + (c.x() + 1) * res : lo.x() + c.x() * res;
      const double by = dy > 0 ? lo.y() + (c.y() + 1) * res : lo.y() + c.y() * res;
      const double tx = dx != 0.0 ? (bx - x) / dx : inf;
      const double ty = dy != 0.0 ? (by - y) / dy : inf;
      t += std::min(tx, ty) + 1e-9;
    } else {
      // The point may sit res/sqrt(2) from its cell's centre and the occupied cell extends res/sqrt(2)
      // from its own, so the nearest occupied cell is at least d - sqrt(2) res away.
      t += d - 1.4143 * res;
    }
  }
  return inf;
}

std::vector<float> Raycaster::castScan(const Pose2& base, const Pose2& base_to_laser, const LaserScan& layout) const {
  const Pose2 laser = compose(base, base_to_laser);
  std::vector<float> ranges(layout.ranges.size());
  for (std::size_t k = 0; k < ranges.size(); ++k) {
    const double r = cast({laser.x, laser.y}, laser.yaw + layout.angle(k), layout.range_max);
    ranges[k] = (r >= layout.range_min && r <= layout.range_max) ? static_cast<float>(r)
                                                                   : std::numeric_limits<float>::infinity();
  }
  return ranges;
}

}  // namespace da_bsp
