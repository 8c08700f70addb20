// SE(2) pose algebra: compose, inverse, between, angle wrapping and first-order covariance transport.
#pragma once

#include <Eigen/Core>

namespace da_bsp {

// Wraps an angle to [-pi, pi).
double wrapAngle(double angle);

struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  Eigen::Vector3d vector() const { return {x, y, yaw}; }
  static Pose2 fromVector(const Eigen::Vector3d& v) { return {v.x(), v.y(), wrapAngle(v.z())}; }
};

// a (+) b: b expressed in the frame of a.
Pose2 compose(const Pose2& a, const Pose2& b);
Pose2 inverse(const Pose2& p);
// a^-1 (+) b: the increment that takes a to b (odometry increments).
Pose2 between(const Pose2& a, const Pose2& b);

// Jacobians of compose(a, b) with respect to a and to b.
Eigen::Matrix3d composeJacobianFirst(const Pose2& a, const Pose2& b);
Eigen::Matrix3d composeJacobianSecond(const Pose2& a);

// Covariance of compose(a, b) for independent a ~ (a, cov_a) and b ~ (b, cov_b), to first order.
Eigen::Matrix3d composeCovariance(const Pose2& a, const Eigen::Matrix3d& cov_a, const Pose2& b, const Eigen::Matrix3d& cov_b);

}  // namespace da_bsp
