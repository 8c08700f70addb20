#include "da_bsp_planner/core/world/raycaster.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace da_bsp {

Raycaster::Raycaster(const OccupancyMap& map, const DistanceField& field)
    : width_(map.width()),
      height_(map.height()),
      resolution_(map.resolution()),
      origin_(map.origin()),
      clearance_(static_cast<std::size_t>(map.width()) * map.height()) {
  for (int cy = 0; cy < height_; ++cy)
    for (int cx = 0; cx < width_; ++cx) {
      // Rounded down, so every sphere step below stays conservative; an occupied cell is 0, a free one >= 1.
      const double cells = map.at(cx, cy) == Cell::kOccupied ? 0.0 : std::max(1.0, field.atCell(cx, cy) / resolution_);
      clearance_[static_cast<std::size_t>(cy) * width_ + cx] = static_cast<std::uint8_t>(std::min(255.0, std::floor(cells)));
    }
}

double Raycaster::cast(const Eigen::Vector2d& origin, double angle, double max_range) const {
  return cast(origin, Eigen::Vector2d(std::cos(angle), std::sin(angle)), max_range);
}

double Raycaster::cast(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction, double max_range) const {
  const double inf = std::numeric_limits<double>::infinity();
  const double res = resolution_, inv_res = 1.0 / res;
  const int width = width_, height = height_;
  const std::uint8_t* clearance = clearance_.data();
  // Everything in cell units from here on.
  const double ox = (origin.x() - origin_.x()) * inv_res, oy = (origin.y() - origin_.y()) * inv_res;
  const double dx = direction.x(), dy = direction.y();
  const int step_x = dx > 0.0 ? 1 : -1, step_y = dy > 0.0 ? 1 : -1;
  const double delta_x = dx != 0.0 ? std::abs(1.0 / dx) : inf, delta_y = dy != 0.0 ? std::abs(1.0 / dy) : inf;
  const double t_max = max_range * inv_res;
  // The return is half a cell past where the ray enters an occupied cell: a map built from returns
  // marks the cells they fell in.
  auto hit = [&](double t) { return t + 0.5 <= t_max ? (t + 0.5) * res : inf; };
  double t = 0.0;
  while (t <= t_max) {
    const double fx = ox + t * dx, fy = oy + t * dy;
    if (!(fx >= 0.0 && fy >= 0.0 && fx < width && fy < height)) return inf;
    int cx = static_cast<int>(fx), cy = static_cast<int>(fy);
    const int d = clearance[static_cast<std::size_t>(cy) * width + cx];  // cells to the nearest occupied centre
    if (d == 0) return hit(t);
    // Sphere steps far from walls; cell steps near them, where sphere steps would shrink at grazing
    // angles (the thresholds, in cells, were tuned on willow-full-0.05).
    if (d >= 8) {
      // Any occupied cell is at least d - |point - its cell's centre| - sqrt(2)/2 away.
      const double ex = fx - cx - 0.5, ey = fy - cy - 0.5;
      t += d - std::sqrt(ex * ex + ey * ey) - 0.7072;
      continue;
    }
    // Next to a wall: walk cell by cell (Amanatides-Woo), so no corner is clipped, until clear again.
    double next_x = dx > 0.0 ? (cx + 1 - fx) * delta_x : (dx < 0.0 ? (fx - cx) * delta_x : inf);
    double next_y = dy > 0.0 ? (cy + 1 - fy) * delta_y : (dy < 0.0 ? (fy - cy) * delta_y : inf);
    while (true) {
      double dt;
      if (next_x < next_y) {
        cx += step_x;
        dt = next_x;
        next_x += delta_x;
      } else {
        cy += step_y;
        dt = next_y;
        next_y += delta_y;
      }
      const double t_cell = t + dt;  // where the ray enters cell (cx, cy)
      if (t_cell > t_max || cx < 0 || cy < 0 || cx >= width || cy >= height) return inf;
      const int c = clearance[static_cast<std::size_t>(cy) * width + cx];
      if (c == 0) return hit(t_cell);
      if (c >= 12) {
        t = t_cell + 1e-9;
        break;
      }
    }
  }
  return inf;
}

std::vector<float> Raycaster::castScan(const Pose2& base, const Pose2& base_to_laser, const LaserScan& layout) const {
  const Pose2 laser = compose(base, base_to_laser);
  std::vector<float> ranges(layout.ranges.size());
  // Beam directions by rotating the first one by the increment: two trigonometric calls per scan.
  Eigen::Vector2d direction(std::cos(laser.yaw + layout.angle_min), std::sin(laser.yaw + layout.angle_min));
  const double c = std::cos(layout.angle_increment), s = std::sin(layout.angle_increment);
  for (std::size_t k = 0; k < ranges.size(); ++k) {
    const double r = cast({laser.x, laser.y}, direction, layout.range_max);
    ranges[k] = (r >= layout.range_min && r <= layout.range_max) ? static_cast<float>(r) : std::numeric_limits<float>::infinity();
    direction = Eigen::Vector2d(c * direction.x() - s * direction.y(), s * direction.x() + c * direction.y());
  }
  return ranges;
}

}  // namespace da_bsp
