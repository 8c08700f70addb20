// A 2D occupancy grid: one floor of a building at laser height. Cell (0, 0) is the lower-left cell;
// `origin` is the world position of its lower-left corner (map_server's convention, yaw 0).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace da_bsp {

enum class Cell : std::uint8_t { kFree, kOccupied, kUnknown };

class OccupancyMap {
 public:
  // Throws std::invalid_argument for a non-positive size or resolution, a non-finite origin, or a cell
  // count that does not match width * height.
  OccupancyMap(int width, int height, double resolution, Eigen::Vector2d origin, std::vector<Cell> cells);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }  // [m / cell]
  const Eigen::Vector2d& origin() const { return origin_; }

  bool contains(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width_ && cy < height_; }
  Cell at(int cx, int cy) const { return cells_[static_cast<std::size_t>(cy) * width_ + cx]; }
  // The cell holding world point p (may lie outside the map: check contains(); at most 1e9 cells off).
  Eigen::Vector2i cellOf(const Eigen::Vector2d& p) const;
  Eigen::Vector2d centerOf(int cx, int cy) const;
  // Unknown or outside the map counts as not free.
  bool isFree(const Eigen::Vector2d& p) const;
  Eigen::Vector2d minCorner() const { return origin_; }
  Eigen::Vector2d maxCorner() const { return origin_ + resolution_ * Eigen::Vector2d(width_, height_); }

 private:
  int width_;
  int height_;
  double resolution_;
  Eigen::Vector2d origin_;
  std::vector<Cell> cells_;
};

}  // namespace da_bsp
