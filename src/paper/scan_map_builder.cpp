#include "da_bsp_planner/paper/scan_map_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "da_bsp_planner/core/common/validation.h"

namespace da_bsp {

void ScanMapOptions::validate() const {
  requirePositive("resolution", resolution);
  requirePositive("max_range", max_range);
  requireOpenUnit("occupied_ratio", occupied_ratio);
  requireNonNegative("margin", margin);
}

OccupancyMap buildScanMap(const std::vector<PosedScan>& scans, const ScanMapOptions& o) {
  o.validate();
  // Returns in the map frame, and the bounding box.
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> rays;
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const PosedScan& s : scans) {
    if (!checkScan(s.scan).empty()) continue;
    const Eigen::Vector2d origin(s.laser.x, s.laser.y);
    for (std::size_t k = 0; k < s.scan.ranges.size(); ++k) {
      if (!isReturn(s.scan, k) || s.scan.ranges[k] > o.max_range) continue;
      const double a = s.laser.yaw + s.scan.angle(k);
      const Eigen::Vector2d end = origin + s.scan.ranges[k] * Eigen::Vector2d(std::cos(a), std::sin(a));
      rays.emplace_back(origin, end);
      lo = lo.cwiseMin(end).cwiseMin(origin);
      hi = hi.cwiseMax(end).cwiseMax(origin);
    }
  }
  if (rays.empty()) throw std::invalid_argument("buildScanMap: no scan has a usable return");
  lo -= Eigen::Vector2d::Constant(o.margin);
  hi += Eigen::Vector2d::Constant(o.margin);
  const int w = static_cast<int>(std::ceil((hi.x() - lo.x()) / o.resolution));
  const int h = static_cast<int>(std::ceil((hi.y() - lo.y()) / o.resolution));
  std::vector<std::uint32_t> hits(static_cast<std::size_t>(w) * h, 0), misses(hits.size(), 0);
  auto cell = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2i(static_cast<int>(std::floor((p.x() - lo.x()) / o.resolution)),
                           static_cast<int>(std::floor((p.y() - lo.y()) / o.resolution)));
  };
  for (const auto& [origin, end] : rays) {
    // Cells along the ray, sampled at half a cell, up to (not including) the endpoint's cell.
    const Eigen::Vector2i e = cell(end);
    const double length = (end - origin).norm();
    const int steps = static_cast<int>(length / (0.5 * o.resolution));
    Eigen::Vector2i last(-1, -1);
    for (int k = 0; k < steps; ++k) {
      const Eigen::Vector2i c = cell(origin + (end - origin) * (static_cast<double>(k) / steps));
      if (c == last || c == e) continue;
      last = c;
      ++misses[static_cast<std::size_t>(c.y()) * w + c.x()];
    }
    ++hits[static_cast<std::size_t>(e.y()) * w + e.x()];
  }
  std::vector<Cell> cells(hits.size(), Cell::kUnknown);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const double seen = static_cast<double>(hits[k]) + misses[k];
    if (hits[k] > 0 && hits[k] >= o.occupied_ratio * seen)
      cells[k] = Cell::kOccupied;
    else if (misses[k] > 0)
      cells[k] = Cell::kFree;
  }
  return OccupancyMap(w, h, o.resolution, lo, std::move(cells));
}

}  // namespace da_bsp
