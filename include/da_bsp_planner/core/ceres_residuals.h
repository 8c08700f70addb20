// Ceres cost functors, header-only and templated for automatic differentiation. Each residual is
// whitened (multiplied by the square root of the information matrix), so the squared norm is the
// negative log density up to a constant.
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <cmath>

#include "da_bsp_planner/core/distance_field.h"

namespace da_bsp {

template <typename T>
T wrapAngleT(const T& a) {
  using std::atan2;
  using std::cos;
  using std::sin;
  return atan2(sin(a), cos(a));
}

// Prior on an SE(2) pose x = (x, y, yaw): r = sqrt_info * (x - mean), yaw wrapped.
struct Se2PriorResidual {
  Se2PriorResidual(const Eigen::Vector3d& mean, const Eigen::Matrix3d& sqrt_info)
      : mean_(mean), sqrt_info_(sqrt_info) {}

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
    return new ceres::AutoDiffCostFunction<RangeBearingResidual, 2, 3>(
        new RangeBearingResidual(landmark, z, sqrt_info));
  }

 private:
  Eigen::Vector2d landmark_;
  Eigen::Vector2d z_;
  Eigen::Matrix2d sqrt_info_;
};

// One laser return against the likelihood field: r = d(x (+) p) / sigma, with d the distance from the
// endpoint to the nearest obstacle and p the endpoint in the base frame.
struct LikelihoodFieldResidual {
  LikelihoodFieldResidual(const DistanceField& field, const Eigen::Vector2d& point, double inv_sigma)
      : field_(field), point_(point), inv_sigma_(inv_sigma) {}

  template <typename T>
  bool operator()(const T* const x, T* residual) const {
    using std::cos;
    using std::sin;
    const T c = cos(x[2]), s = sin(x[2]);
    const T px = x[0] + c * T(point_.x()) - s * T(point_.y());
    const T py = x[1] + s * T(point_.x()) + c * T(point_.y());
    residual[0] = field_.distance(px, py) * T(inv_sigma_);
    return true;
  }

  static ceres::CostFunction* create(const DistanceField& field, const Eigen::Vector2d& point, double inv_sigma) {
    return new ceres::AutoDiffCostFunction<LikelihoodFieldResidual, 1, 3>(
        new LikelihoodFieldResidual(field, point, inv_sigma));
  }

 private:
  const DistanceField& field_;
  Eigen::Vector2d point_;
  double inv_sigma_;
};

}  // namespace da_bsp
