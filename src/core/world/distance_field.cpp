#include "da_bsp_planner/core/world/distance_field.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "da_bsp_planner/core/common/vector_clones.h"

namespace da_bsp {
namespace {

// 1D squared-distance transform of f (Felzenszwalb & Huttenlocher 2012) into d. Cells without an
// obstacle hold kFar rather than infinity, which keeps the parabola intersections finite.
constexpr double kFar = 1e20;

void transform1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v, std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
    double s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * q - 2.0 * v[k]);
    while (s <= z[k]) {
      --k;
      s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * q - 2.0 * v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    d[q] = double(q - v[k]) * (q - v[k]) + f[v[k]];
  }
}

}  // namespace

DistanceField::DistanceField(const OccupancyMap& map, double max_distance)
    : max_distance_(max_distance),
      resolution_(map.resolution()),
      inv_resolution_(1.0 / map.resolution()),
      origin_(map.origin()),
      width_(map.width() + 2 * kPad),
      height_(map.height() + 2 * kPad),
      last_row_(height_ + 1.0),
      last_col_(width_ + 1.0),
      map_width_(map.width()),
      map_height_(map.height()) {
  if (!(max_distance > 0.0)) throw std::invalid_argument("distance field max_distance must be > 0");
  const int w = map.width(), h = map.height();
  unmapped_.resize(static_cast<std::size_t>(w) * h);
  for (int cy = 0; cy < h; ++cy)
    for (int cx = 0; cx < w; ++cx) unmapped_[static_cast<std::size_t>(cy) * w + cx] = map.at(cx, cy) == Cell::kUnknown;
  std::vector<double> sq(static_cast<std::size_t>(w) * h, kFar);
  for (int cy = 0; cy < h; ++cy)
    for (int cx = 0; cx < w; ++cx)
      if (map.at(cx, cy) == Cell::kOccupied) sq[static_cast<std::size_t>(cy) * w + cx] = 0.0;
  const int n = std::max(w, h);
  std::vector<double> f(n), d(n), z(n + 1);
  std::vector<int> v(n);
  f.resize(h);
  d.resize(h);
  for (int cx = 0; cx < w; ++cx) {  // columns, then rows
    for (int cy = 0; cy < h; ++cy) f[cy] = sq[static_cast<std::size_t>(cy) * w + cx];
    transform1d(f, d, v, z);
    for (int cy = 0; cy < h; ++cy) sq[static_cast<std::size_t>(cy) * w + cx] = d[cy];
  }
  f.resize(w);
  d.resize(w);
  values_.assign(static_cast<std::size_t>(width_) * height_, static_cast<float>(max_distance_));
  for (int cy = 0; cy < h; ++cy) {
    std::copy(sq.begin() + static_cast<std::ptrdiff_t>(cy) * w, sq.begin() + static_cast<std::ptrdiff_t>(cy + 1) * w, f.begin());
    transform1d(f, d, v, z);
    for (int cx = 0; cx < w; ++cx)
      values_[static_cast<std::size_t>(cy + kPad) * width_ + cx + kPad] =
          static_cast<float>(std::min(max_distance_, std::sqrt(d[cx]) * resolution_));
  }
  grid_ = std::make_unique<Grid>(values_.data(), 0, height_, 0, width_);
  interpolator_ = std::make_unique<ceres::BiCubicInterpolator<Grid>>(*grid_);
}

double DistanceField::at(const Eigen::Vector2d& p) const {
  const int cx = static_cast<int>(std::floor((p.x() - origin_.x()) / resolution_)) + kPad;
  const int cy = static_cast<int>(std::floor((p.y() - origin_.y()) / resolution_)) + kPad;
  if (cx < 0 || cy < 0 || cx >= width_ || cy >= height_) return max_distance_;
  return values_[static_cast<std::size_t>(cy) * width_ + cx];
}

double DistanceField::bilinear(double x, double y) const {
  const double c = (x - origin_.x()) / resolution_ - 0.5 + kPad;
  const double r = (y - origin_.y()) / resolution_ - 0.5 + kPad;
  if (!(c >= 0.0 && r >= 0.0 && c < width_ - 1 && r < height_ - 1)) return max_distance_;
  const int c0 = static_cast<int>(c), r0 = static_cast<int>(r);
  const double fc = c - c0, fr = r - r0;
  const float* row0 = &values_[static_cast<std::size_t>(r0) * width_ + c0];
  const float* row1 = row0 + width_;
  return (1 - fr) * ((1 - fc) * row0[0] + fc * row0[1]) + fr * ((1 - fc) * row1[0] + fc * row1[1]);
}

DA_BSP_VECTOR_CLONES
void DistanceField::distances(std::size_t n, const double* x, const double* y, double* value, double* d_dx, double* d_dy) const {
  constexpr std::size_t kBlock = 64;  // the stencils of a block stay in L1
  float cells[16 * kBlock];
  double fr[kBlock], fc[kBlock];
  for (std::size_t start = 0; start < n; start += kBlock) {
    const std::size_t m = std::min(kBlock, n - start);
    for (std::size_t k = 0; k < m; ++k)
      stencil((y[start + k] - origin_.y()) * inv_resolution_ - (0.5 - kPad),
              (x[start + k] - origin_.x()) * inv_resolution_ - (0.5 - kPad), cells + k, kBlock, &fr[k], &fc[k]);
    for (std::size_t k = 0; k < m; ++k) {
      double f, dfdr, dfdc;
      spline(cells + k, kBlock, fr[k], fc[k], &f, &dfdr, &dfdc);
      value[start + k] = f;
      d_dx[start + k] = dfdc * inv_resolution_;
      d_dy[start + k] = dfdr * inv_resolution_;
    }
  }
}

}  // namespace da_bsp
