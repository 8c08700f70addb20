#include "da_bsp_planner/core/world/occupancy_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace da_bsp {

OccupancyMap::OccupancyMap(int width, int height, double resolution, Eigen::Vector2d origin, std::vector<Cell> cells)
    : width_(width), height_(height), resolution_(resolution), origin_(std::move(origin)), cells_(std::move(cells)) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("map size must be positive");
  if (!(resolution > 0.0) || !std::isfinite(resolution)) throw std::invalid_argument("map resolution must be > 0");
  if (!origin_.allFinite()) throw std::invalid_argument("map origin must be finite");
  if (cells_.size() != static_cast<std::size_t>(width) * height)
    throw std::invalid_argument("map cell count does not match width * height");
}

namespace {
// A coordinate in cells as an int: however far (a pose drawn from a belief metres wide, a return at
// 1e30 m) at most 1e9 cells off, on its side of the map; not a number, a cell outside it.
int cellIndex(double v) {
  constexpr double kFar = 1e9;
  return std::isnan(v) ? static_cast<int>(-kFar) : static_cast<int>(std::clamp(std::floor(v), -kFar, kFar));
}
}  // namespace

Eigen::Vector2i OccupancyMap::cellOf(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d c = (p - origin_) / resolution_;
  return {cellIndex(c.x()), cellIndex(c.y())};
}

Eigen::Vector2d OccupancyMap::centerOf(int cx, int cy) const {
  return origin_ + resolution_ * Eigen::Vector2d(cx + 0.5, cy + 0.5);
}

bool OccupancyMap::isFree(const Eigen::Vector2d& p) const {
  if (!p.allFinite()) return false;
  const Eigen::Vector2i c = cellOf(p);
  return contains(c.x(), c.y()) && at(c.x(), c.y()) == Cell::kFree;
}

}  // namespace da_bsp
