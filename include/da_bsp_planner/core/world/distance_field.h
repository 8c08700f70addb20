// The likelihood field of a floor: the distance [m] from each cell centre to the nearest occupied cell
// centre (exact Euclidean distance transform), capped at max_distance, with a bicubic interpolation
// that Ceres can differentiate. Maps built from laser data mark the cells where returns fell, so a
// return lies about its cell's centre: distance 0 there (the ray caster returns such ranges). Being
// interpolated, the field is flat along a straight wall, so a corridor does not invent information
// along its axis. It also keeps which cells the map never saw (unknown, or off the map): a return
// that ends there contradicts nothing the map holds (BeamModelOptions::unmapped_hit_share).
#pragma once

#include <ceres/cubic_interpolation.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "da_bsp_planner/core/world/occupancy_map.h"

namespace da_bsp {

class DistanceField {
 public:
  DistanceField(const OccupancyMap& map, double max_distance);

  double maxDistance() const { return max_distance_; }
  double resolution() const { return resolution_; }

  // The value of the cell holding p; max_distance outside the map.
  double at(const Eigen::Vector2d& p) const;
  // Whether the cell holding (x, y) is unknown to the map or off it.
  bool unmapped(double x, double y) const {
    const double c = std::floor((x - origin_.x()) * inv_resolution_), r = std::floor((y - origin_.y()) * inv_resolution_);
    if (!(c >= 0.0 && r >= 0.0 && c < map_width_ && r < map_height_)) return true;  // NaN too
    return unmapped_[static_cast<std::size_t>(r) * map_width_ + static_cast<std::size_t>(c)] != 0;
  }
  // Bilinear between cell centres (cheap: coarse searches).
  double bilinear(double x, double y) const;
  // Bicubic between cell centres, for doubles or Ceres Jets (scan matching, beam likelihoods). Outside
  // the map it is max_distance (the grid is padded with it).
  // Bicubic value and gradient [m / m] at (x, y), for analytic Jacobians. The same Catmull-Rom
  // spline as ceres::BiCubicInterpolator, written out here so that it inlines: through Ceres' exported
  // CubicHermiteSpline it was a fifth of a scan match.
  double distance(double x, double y, double* d_dx, double* d_dy) const {
    double value, d_drow, d_dcol;
    // Times the inverse resolution: four divisions a call were a sixth of a scan match.
    evaluate((y - origin_.y()) * inv_resolution_ - (0.5 - kPad), (x - origin_.x()) * inv_resolution_ - (0.5 - kPad), &value,
             &d_drow, &d_dcol);
    *d_dx = d_dcol * inv_resolution_;
    *d_dy = d_drow * inv_resolution_;
    return value;
  }
  double distance(double x, double y) const {
    double d_dx, d_dy;
    return distance(x, y, &d_dx, &d_dy);
  }
  // distance(x[k], y[k], ...) for k < n, the same to the bit: the scan cost's hot loop. The stencils
  // are gathered first and the splines then run over many points at once, which the compiler
  // vectorises (and, on x86-64, clones for AVX2: without FMA, so every lane rounds as the scalar does).
  void distances(std::size_t n, const double* x, const double* y, double* value, double* d_dx, double* d_dy) const;
  // The value of cell (cx, cy) of the map, which must be inside it (hot loops: the ray caster).
  double atCell(int cx, int cy) const { return values_[static_cast<std::size_t>(cy + kPad) * width_ + cx + kPad]; }

  // For Ceres Jets (tests of the Jacobians against automatic differentiation).
  template <typename T>
  T distance(const T& x, const T& y) const {
    const T col = (x - T(origin_.x())) / T(resolution_) - T(0.5 - kPad);
    const T row = (y - T(origin_.y())) / T(resolution_) - T(0.5 - kPad);
    T value;
    interpolator_->Evaluate(row, col, &value);
    return value;
  }

 private:
  // Catmull-Rom through p0..p3 at x in [0, 1] between p1 and p2: value and derivative.
  static void hermite(double p0, double p1, double p2, double p3, double x, double* f, double* dfdx) {
    const double a = 0.5 * (-p0 + 3.0 * p1 - 3.0 * p2 + p3);
    const double b = 0.5 * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3);
    const double c = 0.5 * (-p0 + p2);
    *f = p1 + x * (c + x * (b + x * a));
    *dfdx = c + x * (2.0 * b + 3.0 * a * x);
  }
  // The 4 x 4 cells about fractional (r, c) of the padded grid, clamped to its edge as ceres::Grid2D
  // does, into cells[(4 * row + col) * stride], and (r, c)'s fractions within its cell.
  void stencil(double r, double c, float* cells, std::size_t stride, double* fr, double* fc) const {
    // Beyond the stencil's reach of the grid every point reads its flat edge; so do a point far off
    // and one that is not a number (a diverged solver's step), within an int.
    r = r >= -2.0 ? std::min(r, last_row_) : -2.0;
    c = c >= -2.0 ? std::min(c, last_col_) : -2.0;
    const int row = static_cast<int>(std::floor(r)), col = static_cast<int>(std::floor(c));
    *fr = r - row;
    *fc = c - col;
    if (row >= 1 && col >= 1 && row + 2 < height_ && col + 2 < width_) {
      // The stencil inside the grid (almost every point: the padding is flat): no clamp per cell.
      const float* line = values_.data() + static_cast<std::size_t>(row - 1) * width_ + (col - 1);
      for (int k = 0; k < 4; ++k, line += width_)
        for (int i = 0; i < 4; ++i) cells[(4 * k + i) * stride] = line[i];
      return;
    }
    int cols[4];
    for (int k = 0; k < 4; ++k) cols[k] = std::min(std::max(col - 1 + k, 0), width_ - 1);
    for (int k = 0; k < 4; ++k) {
      const float* line = values_.data() + static_cast<std::size_t>(std::min(std::max(row - 1 + k, 0), height_ - 1)) * width_;
      for (int i = 0; i < 4; ++i) cells[(4 * k + i) * stride] = line[cols[i]];
    }
  }
  // Catmull-Rom over a stencil: the value and its derivatives along rows and along columns.
  static void spline(const float* cells, std::size_t stride, double fr, double fc, double* f, double* dfdr, double* dfdc) {
    double rows_f[4], rows_dc[4];
    for (int k = 0; k < 4; ++k)
      hermite(cells[4 * k * stride], cells[(4 * k + 1) * stride], cells[(4 * k + 2) * stride], cells[(4 * k + 3) * stride], fc,
              &rows_f[k], &rows_dc[k]);
    hermite(rows_f[0], rows_f[1], rows_f[2], rows_f[3], fr, f, dfdr);
    double unused;
    hermite(rows_dc[0], rows_dc[1], rows_dc[2], rows_dc[3], fr, dfdc, &unused);
  }
  void evaluate(double r, double c, double* f, double* dfdr, double* dfdc) const {
    float cells[16];
    double fr, fc;
    stencil(r, c, cells, 1, &fr, &fc);
    spline(cells, 1, fr, fc, f, dfdr, dfdc);
  }

  static constexpr int kPad = 2;  // cells of max_distance around the map, so the border is flat
  using Grid = ceres::Grid2D<float, 1>;
  double max_distance_;
  double resolution_;
  double inv_resolution_;
  Eigen::Vector2d origin_;
  int width_;                   // padded
  int height_;                  // padded
  double last_row_, last_col_;  // height_ + 1, width_ + 1: beyond them evaluate() reads the edge alone
  std::vector<float> values_;   // row-major, padded; float: half the memory traffic of the hot bicubic
  int map_width_, map_height_;
  std::vector<std::uint8_t> unmapped_;  // per map cell (not padded): 1 where unknown
  std::unique_ptr<Grid> grid_;
  std::unique_ptr<ceres::BiCubicInterpolator<Grid>> interpolator_;
};

}  // namespace da_bsp
