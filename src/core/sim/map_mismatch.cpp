#include "da_bsp_planner/core/sim/map_mismatch.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "da_bsp_planner/core/common/validation.h"

namespace da_bsp {

void MapMismatchOptions::validate() const {
  requireNonNegative("mismatch_added_per_100m2", added_per_100m2);
  requireNonNegative("mismatch_removed_per_100m2", removed_per_100m2);
  requirePositive("mismatch_object_size", object_size);
  requireNonNegative("mismatch_keep_clear", keep_clear);
  if (added_per_100m2 > 100.0 || removed_per_100m2 > 100.0)
    throw std::invalid_argument("mismatch rates must be at most 100 per 100 m2");
}

MapMismatch mismatchWorld(const World& map, const MapMismatchOptions& o, int keep_clear_floor,
                          const Eigen::Vector2d& keep_clear_of) {
  o.validate();
  MapMismatch out;
  out.world.frame = map.frame;
  out.world.laser_height = map.laser_height;
  std::mt19937_64 rng(o.seed);
  for (std::size_t f = 0; f < map.floors.size(); ++f) {
    const OccupancyMap& m = *map.floors[f].map;
    std::vector<Cell> cells(static_cast<std::size_t>(m.width()) * m.height());
    std::vector<int> free, occupied;
    for (int y = 0; y < m.height(); ++y)
      for (int x = 0; x < m.width(); ++x) {
        const int k = y * m.width() + x;
        cells[k] = m.at(x, y);
        if (cells[k] == Cell::kFree) free.push_back(k);
        if (cells[k] == Cell::kOccupied) occupied.push_back(k);
      }
    const double area = free.size() * m.resolution() * m.resolution();
    const int half = std::max(0, static_cast<int>(std::lround(0.5 * o.object_size / m.resolution())));
    auto box = [&](int k, Cell value, bool only_occupied) {
      const int cx = k % m.width(), cy = k / m.width();
      for (int y = cy - half; y <= cy + half; ++y)
        for (int x = cx - half; x <= cx + half; ++x) {
          if (!m.contains(x, y)) continue;
          Cell& c = cells[static_cast<std::size_t>(y) * m.width() + x];
          if (!only_occupied || c == Cell::kOccupied) c = value;
        }
    };
    std::poisson_distribution<int> n_added(o.added_per_100m2 * area / 100.0), n_removed(o.removed_per_100m2 * area / 100.0);
    const int adds = free.empty() ? 0 : n_added(rng), removes = occupied.empty() ? 0 : n_removed(rng);
    for (int a = 0; a < adds; ++a) {
      const int k = free[std::uniform_int_distribution<std::size_t>(0, free.size() - 1)(rng)];
      const Eigen::Vector2d p = m.centerOf(k % m.width(), k / m.width());
      if (static_cast<int>(f) == keep_clear_floor && (p - keep_clear_of).norm() < o.keep_clear + o.object_size) continue;
      box(k, Cell::kOccupied, false);
      ++out.added;
    }
    for (int r = 0; r < removes; ++r) {
      box(occupied[std::uniform_int_distribution<std::size_t>(0, occupied.size() - 1)(rng)], Cell::kFree, true);
      ++out.removed;
    }
    addFloor(out.world, map.floors[f].name, map.floors[f].elevation,
             OccupancyMap(m.width(), m.height(), m.resolution(), m.origin(), std::move(cells)),
             map.floors[f].field->maxDistance());
  }
  out.world.scenes = map.scenes;
  return out;
}

}  // namespace da_bsp
