// The Ceres residual of a Gaussian prior on an SE(2) pose, templated for automatic differentiation and
// whitened (multiplied by the square root of the information matrix), so that its squared norm is the
// negative log density up to a constant. Every MAP solve of a pose (the scan matcher, the paper's
// range-bearing model) adds it.
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <cmath>

namespace da_bsp {

// An angle wrapped to (-pi, pi], for doubles and Ceres Jets alike.
template <typename T>
T wrapAngleT(const T& a) {
  using std::atan2;
  using std::cos;
  using std::sin;
  return atan2(sin(a), cos(a));
}

// Prior on an SE(2) pose x = (x, y, yaw): r = sqrt_info * (x - mean), yaw wrapped.
struct Se2PriorResidual {
  Se2PriorResidual(const Eigen::Vector3d& mean, const Eigen::Matrix3d& sqrt_info) : mean_(mean), sqrt_info_(sqrt_info) {}

  template <typename T>
  bool operator()(const T* const x, T* residual) const {
    Eigen::Matrix<T, 3, 1> d(x[0] - T(mean_.x()), x[1] - T(mean_.y()), wrapAngleT(x[2] - T(mean_.z())));
    Eigen::Map<Eigen::Matrix<T, 3, 1>> r(residual);
    r = sqrt_info_.cast<T>() * d;
    return true;
  }

  static ceres::CostFunction* create(const Eigen::Vector3d& mean, const Eigen::Matrix3d& sqrt_info) {
    return new ceres::AutoDiffCostFunction<Se2PriorResidual, 3, 3>(new Se2PriorResidual(mean, sqrt_info));
  }

 private:
  Eigen::Vector3d mean_;
  Eigen::Matrix3d sqrt_info_;
};

}  // namespace da_bsp
