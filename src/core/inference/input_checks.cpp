#include "da_bsp_planner/core/inference/input_checks.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "da_bsp_planner/core/common/validation.h"

namespace da_bsp {
namespace {

bool allZero(const Eigen::Matrix3d& m) {
  return (m.array() == 0.0).all();
}

// Finite, symmetric, and positive semi-definite (a driver's odometry may report a zero variance);
// variances past kMaxCoordinate^2 are no measurement.
std::string checkCovariance(const Eigen::Matrix3d& cov, bool definite) {
  if (!cov.allFinite()) return "its covariance has NaN or inf";
  if (cov.cwiseAbs().maxCoeff() > kMaxCoordinate * kMaxCoordinate)
    return "its covariance exceeds (" + numberText(kMaxCoordinate) + " m)^2";
  if ((cov - cov.transpose()).cwiseAbs().maxCoeff() > 1e-9 * std::max(1.0, cov.cwiseAbs().maxCoeff()))
    return "its covariance is not symmetric";
  const Eigen::Vector3d eig =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(0.5 * (cov + cov.transpose()), Eigen::EigenvaluesOnly).eigenvalues();
  if (!definite) {
    if (eig.minCoeff() < -1e-9 * std::max(1.0, eig.maxCoeff()))
      return "its covariance is not positive semi-definite (eigenvalue " + numberText(eig.minCoeff()) + ")";
    return {};
  }
  // A belief's covariance: what setBelief accepts (isCovariance), and no variance below a micrometre
  // or microradian squared, which no pose estimate has and whose inverse overflows.
  if (!(eig.minCoeff() >= kMinVariance) || !isCovariance(cov))
    return "its covariance is not positive definite with variances of at least " + numberText(kMinVariance) +
           " (smallest eigenvalue " + numberText(eig.minCoeff()) + ")";
  return {};
}

std::string checkPosition(const Pose2& p) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw)) return "its pose is not finite";
  if (std::abs(p.x) > kMaxCoordinate || std::abs(p.y) > kMaxCoordinate)
    return "its position (" + numberText(p.x) + ", " + numberText(p.y) + ") is more than " + numberText(kMaxCoordinate) +
           " m from the origin";
  return {};
}

}  // namespace

std::string checkStamp(double stamp, double now, double max_offset, double last) {
  if (!std::isfinite(stamp) || stamp <= 0.0) return "stamp is zero";
  if (stamp > kRosTimeEnd - kStampHeadroom) return "stamped at the end of ROS time (" + numberText(stamp) + " s)";
  if (now > 0.0) {
    const double offset = stamp - now;
    if (std::abs(offset) > max_offset)
      return "stamped " + numberText(offset) + " s from now (more than max_stamp_offset " + numberText(max_offset) +
             " s; play bags with --clock)";
  }
  if (last > 0.0 && stamp < last) return "older than the last one by " + numberText(last - stamp) + " s (out of order)";
  return {};
}

ClockJump clockJump(double last_now, double now, double max_forward) {
  if (!(last_now > 0.0)) return ClockJump::kNone;
  if (now + 1.0 < last_now) return ClockJump::kBack;
  if (now - last_now > max_forward) return ClockJump::kForward;
  return ClockJump::kNone;
}

std::string checkOdometry(const Pose2& pose, const Eigen::Matrix3d& cov) {
  std::string why = checkPosition(pose);
  if (why.empty() && !allZero(cov)) why = checkCovariance(cov, false);
  return why.empty() ? why : "odometry: " + why;
}

std::string checkOdometryStep(const Pose2& a, const Pose2& b, double dt, double max_jump, double max_speed) {
  const double d = std::hypot(b.x - a.x, b.y - a.y);
  const double bound = max_jump + max_speed * std::max(0.0, dt);
  if (!(d <= bound))
    return "odometry jumped " + numberText(d) + " m in " + numberText(dt) +
           " s (more than max_odom_jump + max_odom_speed * dt = " + numberText(bound) + " m)";
  return {};
}

InitialPoseCheck checkInitialPose(const World& world, int floor, const Pose2& pose, const Eigen::Matrix3d& cov) {
  InitialPoseCheck c;
  if (floor < 0 || floor >= static_cast<int>(world.floors.size())) {
    c.error = "initialpose: floor " + std::to_string(floor) + " is not a floor of the world";
    return c;
  }
  if (std::string why = checkPosition(pose); !why.empty()) {
    c.error = "initialpose: " + why;
    return c;
  }
  const OccupancyMap& map = *world.floors[floor].map;
  const Eigen::Vector2i cell = map.cellOf(Eigen::Vector2d(pose.x, pose.y));
  if (!map.contains(cell.x(), cell.y())) {
    c.error =
        "initialpose (" + numberText(pose.x) + ", " + numberText(pose.y) + ") is outside the map of " + world.floors[floor].name;
    return c;
  }
  if (map.at(cell.x(), cell.y()) == Cell::kOccupied) {
    c.error = "initialpose (" + numberText(pose.x) + ", " + numberText(pose.y) + ") is in an occupied cell of " +
              world.floors[floor].name;
    return c;
  }
  if (allZero(cov)) {
    c.no_covariance = true;
    return c;
  }
  if (std::string why = checkCovariance(cov, true); !why.empty()) c.error = "initialpose: " + why;
  return c;
}

int initialPoseFloor(const World& world, int configured, double z, std::string* why) {
  constexpr double kTolerance = 0.5;  // [m]
  const bool valid = configured >= 0 && configured < static_cast<int>(world.floors.size());
  if (valid && (z == 0.0 || std::abs(z - world.floors[configured].elevation) <= kTolerance)) return configured;
  std::string elevations;
  for (std::size_t f = 0; f < world.floors.size(); ++f) {
    if (std::isfinite(z) && std::abs(z - world.floors[f].elevation) <= kTolerance) return static_cast<int>(f);
    elevations += (f ? ", " : "") + world.floors[f].name + " " + numberText(world.floors[f].elevation) + " m";
  }
  if (why) *why = "initialpose at z = " + numberText(z) + " m is on no floor (" + elevations + ")";
  return -1;
}

}  // namespace da_bsp
