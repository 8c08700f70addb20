#include "da_bsp_planner/core/common/polygon.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace da_bsp {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

bool segmentsCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

}  // namespace

Polygon::Polygon(std::vector<Eigen::Vector2d> vertices) : vertices_(std::move(vertices)) {
  if (vertices_.size() < 3) throw std::invalid_argument("polygon needs at least 3 vertices");
  min_ = max_ = vertices_[0];
  for (const auto& v : vertices_) {
    if (!v.allFinite()) throw std::invalid_argument("polygon vertices must be finite");
    min_ = min_.cwiseMin(v);
    max_ = max_.cwiseMax(v);
  }
  const std::size_t n = vertices_.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      if (segmentsCross(vertices_[i], vertices_[(i + 1) % n], vertices_[j], vertices_[(j + 1) % n]))
        throw std::invalid_argument("polygon is self-intersecting (edges " + std::to_string(i) + " and " + std::to_string(j) +
                                    ")");
    }
  if (!(area() > 0.0)) throw std::invalid_argument("polygon has zero area");
}

Polygon Polygon::box(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  return Polygon({lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}});
}

bool Polygon::contains(const Eigen::Vector2d& p) const {
  if (p.x() < min_.x() || p.y() < min_.y() || p.x() >= max_.x() || p.y() >= max_.y()) return false;
  bool inside = false;
  const std::size_t n = vertices_.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = vertices_[i];
    const Eigen::Vector2d& b = vertices_[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

double Polygon::area() const {
  double a = 0.0;
  for (std::size_t i = 0, n = vertices_.size(); i < n; ++i) a += cross(vertices_[i], vertices_[(i + 1) % n]);
  return 0.5 * std::abs(a);
}

Eigen::Vector2d Polygon::centroid() const {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  double a = 0.0;
  for (std::size_t i = 0, n = vertices_.size(); i < n; ++i) {
    const double w = cross(vertices_[i], vertices_[(i + 1) % n]);
    a += w;
    c += w * (vertices_[i] + vertices_[(i + 1) % n]);
  }
  return c / (3.0 * a);
}

Eigen::Vector2d Polygon::clampToBox(const Eigen::Vector2d& p) const {
  return p.cwiseMax(min_).cwiseMin(max_);
}

}  // namespace da_bsp
