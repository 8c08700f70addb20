// The likelihood field of a floor: the distance [m] from each cell centre to the nearest occupied cell
// centre (exact Euclidean distance transform), capped at max_distance, with a bicubic interpolation
// that Ceres can differentiate. Maps built from laser data mark the cells where returns fell, so a
// return lies about its cell's centre: distance 0 there (the ray caster returns such ranges). Being
// interpolated, the field is flat along a straight wall, so a corridor does not invent information
// along its axis.
#pragma once

#include <ceres/cubic_interpolation.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "da_bsp_planner/core/occupancy_map.h"

namespace da_bsp {

class DistanceField {
 public:
  DistanceField(const OccupancyMap& map, double max_distance);

  double maxDistance() const { return max_distance_; }
  double resolution() const { return resolution_; }

  // The value of the cell holding p; max_distance outside the map.
  double at(const Eigen::Vector2d& p) const;
  // Bilinear between cell centres (cheap: coarse searches).
  double bilinear(double x, double y) const;
  // Bicubic between cell centres, for doubles or Ceres Jets (scan matching, beam likelihoods). Outside
  // the map it is max_distance (the grid is padded with it).
  // Bicubic value and gradient [m / m] at (x, y), for analytic Jacobians.
  double distance(double x, double y, double* d_dx, double* d_dy) const {
    const double col = (x - origin_.x()) / resolution_ - (0.5 - kPad);
    const double row = (y - origin_.y()) / resolution_ - (0.5 - kPad);
    double value, d_drow, d_dcol;
    interpolator_->Evaluate(row, col, &value, &d_drow, &d_dcol);
    *d_dx = d_dcol / resolution_;
    *d_dy = d_drow / resolution_;
    return value;
  }
  // The value of cell (cx, cy) of the map, which must be inside it (hot loops: the ray caster).
  double atCell(int cx, int cy) const { return values_[static_cast<std::size_t>(cy + kPad) * width_ + cx + kPad]; }

  template <typename T>
  T distance(const T& x, const T& y) const {
    const T col = (x - T(origin_.x())) / T(resolution_) - T(0.5 - kPad);
    const T row = (y - T(origin_.y())) / T(resolution_) - T(0.5 - kPad);
    T value;
    interpolator_->Evaluate(row, col, &value);
    return value;
  }

 private:
  static constexpr int kPad = 2;  // cells of max_distance around the map, so the border is flat
  using Grid = ceres::Grid2D<double, 1>;
  double max_distance_;
  double resolution_;
  Eigen::Vector2d origin_;
  int width_;   // padded
  int height_;  // padded
  std::vector<double> values_;  // row-major, padded
  std::unique_ptr<Grid> grid_;
  std::unique_ptr<ceres::BiCubicInterpolator<Grid>> interpolator_;
};

}  // namespace da_bsp
