// A simple polygon in the plane: scene regions.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace da_bsp {

class Polygon {
 public:
  // Throws std::invalid_argument for fewer than 3 vertices, non-finite ones, zero area or
  // self-intersection.
  explicit Polygon(std::vector<Eigen::Vector2d> vertices);
  static Polygon box(const Eigen::Vector2d& min, const Eigen::Vector2d& max);

  bool contains(const Eigen::Vector2d& p) const;
  const Eigen::Vector2d& min() const { return min_; }
  const Eigen::Vector2d& max() const { return max_; }
  Eigen::Vector2d centroid() const;
  double area() const;
  const std::vector<Eigen::Vector2d>& vertices() const { return vertices_; }
  // The point of the bounding box nearest p (p itself when inside the box).
  Eigen::Vector2d clampToBox(const Eigen::Vector2d& p) const;

 private:
  std::vector<Eigen::Vector2d> vertices_;
  Eigen::Vector2d min_, max_;
};

}  // namespace da_bsp
