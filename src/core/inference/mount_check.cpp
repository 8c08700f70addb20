#include "da_bsp_planner/core/inference/mount_check.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace da_bsp {

namespace {
// The laser's pose after `motion` of the base, for a laser at `mount` that was at `laser_before`,
// its yaw turned by `dyaw` more (about the laser).
Pose2 laserAfter(const Pose2& laser_before, const Pose2& motion, const Pose2& mount, double dyaw) {
  Pose2 after = compose(compose(compose(laser_before, inverse(mount)), motion), mount);
  after.yaw = wrapAngle(after.yaw + dyaw);
  return after;
}
}  // namespace

MountFit fitMountAcrossTurn(const Pose2& declared, const Pose2& laser_before, int floor, const Pose2& motion,
                            const std::function<double(const Pose2&, int)>& explained) {
  constexpr double kExtent = 1.0, kStep = 0.1, kFine = 0.02, kYaw = 0.1, kYawStep = 0.025;
  const Pose2 to_laser = inverse(declared);
  // The scan's explained with its returns where a laser at `mount` would have put them: at the base
  // pose that puts the declared laser at the laser's predicted pose.
  auto score = [&](const Pose2& mount, double dyaw) {
    return explained(compose(laserAfter(laser_before, motion, mount, dyaw), to_laser), floor);
  };
  MountFit fit;
  fit.mount = declared;
  fit.explained = fit.declared = -1e300;
  // The mounts of the square grid of (2 half + 1)^2 about `centre`, `step` apart, at the yaw offset
  // dyaw: the best into `fit`; true when one beat it.
  auto grid = [&](const Pose2 centre, double step, int half, double dyaw) {
    bool better = false;
    for (int i = -half; i <= half; ++i)
      for (int j = -half; j <= half; ++j) {
        const Pose2 mount{centre.x + i * step, centre.y + j * step, declared.yaw};
        const double e = score(mount, dyaw);
        if (e > fit.explained) {
          fit.explained = e;
          fit.mount = mount;
          better = true;
        }
      }
    return better;
  };
  double best_yaw = 0.0;
  const int n = static_cast<int>(std::lround(kExtent / kStep)), n_yaw = static_cast<int>(std::lround(kYaw / kYawStep));
  for (int k = -n_yaw; k <= n_yaw; ++k) {
    const double dyaw = k * kYawStep;
    fit.declared = std::max(fit.declared, score(declared, dyaw));
    if (grid(declared, kStep, n, dyaw)) best_yaw = dyaw;
  }
  grid(fit.mount, kFine, static_cast<int>(std::lround(kStep / kFine)), best_yaw);  // finer about the best
  fit.laser_after = laserAfter(laser_before, motion, fit.mount, best_yaw);
  return fit;
}

std::optional<MountEstimate> estimateMount(const std::vector<TurnObservation>& turns, double declared_yaw, int count,
                                           double tolerance) {
  constexpr double kMinTurn = 0.2;  // [rad]: 2 sin(a / 2) = 0.2, an error of the laser's pose five times over in u
  std::vector<Eigen::Matrix2d> as;
  std::vector<Eigen::Vector2d> bs;
  const Eigen::Matrix2d r_phi = Eigen::Rotation2Dd(declared_yaw).toRotationMatrix();
  for (const TurnObservation& t : turns) {
    if (std::abs(t.motion.yaw) < kMinTurn) continue;
    const Eigen::Matrix2d r1 = Eigen::Rotation2Dd(t.laser_before.yaw).toRotationMatrix();
    as.push_back(Eigen::Rotation2Dd(t.motion.yaw).toRotationMatrix() - Eigen::Matrix2d::Identity());
    bs.push_back(r_phi * r1.transpose() *
                     Eigen::Vector2d(t.laser_after.x - t.laser_before.x, t.laser_after.y - t.laser_before.y) -
                 Eigen::Vector2d(t.motion.x, t.motion.y));
  }
  // Least squares, the worst turn dropped while it misses by more than `tolerance`: a turn whose
  // start or end was a look-alike's pose, or whose odometry slipped, is not evidence on the mount.
  while (static_cast<int>(as.size()) >= std::max(1, count)) {
    Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
    Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
    for (std::size_t k = 0; k < as.size(); ++k) {
      normal += as[k].transpose() * as[k];
      rhs += as[k].transpose() * bs[k];
    }
    const Eigen::Vector2d u = normal.ldlt().solve(rhs);
    std::size_t worst = 0;
    double worst_residual = 0.0;
    for (std::size_t k = 0; k < as.size(); ++k) {
      const double r = (as[k] * u - bs[k]).norm();
      if (r > worst_residual) {
        worst_residual = r;
        worst = k;
      }
    }
    if (worst_residual <= tolerance)
      return MountEstimate{Pose2{u.x(), u.y(), declared_yaw}, worst_residual, static_cast<int>(as.size())};
    as.erase(as.begin() + static_cast<std::ptrdiff_t>(worst));
    bs.erase(bs.begin() + static_cast<std::ptrdiff_t>(worst));
  }
  return std::nullopt;
}

}  // namespace da_bsp
