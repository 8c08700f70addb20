#include "da_bsp_planner/core/common/se2.h"

#include <cmath>

namespace da_bsp {

double wrapAngle(double angle) {
  if (!std::isfinite(angle)) return angle;
  double a = std::fmod(angle + M_PI, 2.0 * M_PI);
  if (a < 0.0) a += 2.0 * M_PI;
  return a - M_PI;
}

Pose2 compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, wrapAngle(a.yaw + b.yaw)};
}

Pose2 inverse(const Pose2& p) {
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  return {-c * p.x - s * p.y, s * p.x - c * p.y, wrapAngle(-p.yaw)};
}

Pose2 between(const Pose2& a, const Pose2& b) {
  return compose(inverse(a), b);
}

Eigen::Matrix3d composeJacobianFirst(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  Eigen::Matrix3d J = Eigen::Matrix3d::Identity();
  J(0, 2) = -s * b.x - c * b.y;
  J(1, 2) = c * b.x - s * b.y;
  return J;
}

Eigen::Matrix3d composeJacobianSecond(const Pose2& a) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  Eigen::Matrix3d J = Eigen::Matrix3d::Identity();
  J.topLeftCorner<2, 2>() << c, -s, s, c;
  return J;
}

Eigen::Matrix3d composeCovariance(const Pose2& a, const Eigen::Matrix3d& cov_a, const Pose2& b, const Eigen::Matrix3d& cov_b) {
  const Eigen::Matrix3d Ja = composeJacobianFirst(a, b);
  const Eigen::Matrix3d Jb = composeJacobianSecond(a);
  const Eigen::Matrix3d cov = Ja * cov_a * Ja.transpose() + Jb * cov_b * Jb.transpose();
  return 0.5 * (cov + cov.transpose());
}

}  // namespace da_bsp
