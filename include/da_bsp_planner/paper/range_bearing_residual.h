// The Ceres residual of a range-bearing measurement of a point landmark from an SE(2) pose (the paper's
// nonlinear example), templated for automatic differentiation and whitened.
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <cmath>

#include "da_bsp_planner/core/common/se2_prior_residual.h"  // wrapAngleT

namespace da_bsp {

// Range and bearing from an SE(2) pose to a point landmark: r = sqrt_info * (z - h(x)), bearing wrapped.
struct RangeBearingResidual {
  RangeBearingResidual(const Eigen::Vector2d& landmark, const Eigen::Vector2d& z, const Eigen::Matrix2d& sqrt_info)
      : landmark_(landmark), z_(z), sqrt_info_(sqrt_info) {}

  template <typename T>
  static Eigen::Matrix<T, 2, 1> predict(const T* const x, const Eigen::Vector2d& landmark) {
    using std::atan2;
    using std::sqrt;
    const T dx = T(landmark.x()) - x[0];
    const T dy = T(landmark.y()) - x[1];
    // sqrt is not differentiable at 0: a landmark under the robot gives an infinite Jacobian, so the
    // range is floored at 1 mm.
    const T range = sqrt(dx * dx + dy * dy + T(1e-6));
    return {range, wrapAngleT(atan2(dy, dx) - x[2])};
  }

  template <typename T>
  bool operator()(const T* const x, T* residual) const {
    const Eigen::Matrix<T, 2, 1> h = predict(x, landmark_);
    Eigen::Matrix<T, 2, 1> d(T(z_.x()) - h.x(), wrapAngleT(T(z_.y()) - h.y()));
    Eigen::Map<Eigen::Matrix<T, 2, 1>> r(residual);
    r = sqrt_info_.cast<T>() * d;
    return true;
  }

  static ceres::CostFunction* create(const Eigen::Vector2d& landmark, const Eigen::Vector2d& z,
                                     const Eigen::Matrix2d& sqrt_info) {
    return new ceres::AutoDiffCostFunction<RangeBearingResidual, 2, 3>(new RangeBearingResidual(landmark, z, sqrt_info));
  }

 private:
  Eigen::Vector2d landmark_;
  Eigen::Vector2d z_;
  Eigen::Matrix2d sqrt_info_;
};

}  // namespace da_bsp
