#include "da_bsp_planner/core/inference/mount_check.h"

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
  double best_yaw = 0.0;
  const int n = static_cast<int>(std::lround(kExtent / kStep)), n_yaw = static_cast<int>(std::lround(kYaw / kYawStep));
  for (int k = -n_yaw; k <= n_yaw; ++k) {
    const double dyaw = k * kYawStep;
    fit.declared = std::max(fit.declared, score(declared, dyaw));
    for (int i = -n; i <= n; ++i)
      for (int j = -n; j <= n; ++j) {
        const Pose2 mount{declared.x + i * kStep, declared.y + j * kStep, declared.yaw};
        const double e = score(mount, dyaw);
        if (e > fit.explained) {
          fit.explained = e;
          fit.mount = mount;
          best_yaw = dyaw;
        }
      }
  }
  const Pose2 coarse = fit.mount;
  const int m = static_cast<int>(std::lround(kStep / kFine));
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j) {
      const Pose2 mount{coarse.x + i * kFine, coarse.y + j * kFine, declared.yaw};
      const double e = score(mount, best_yaw);
      if (e > fit.explained) {
        fit.explained = e;
        fit.mount = mount;
      }
    }
  return fit;
}

std::optional<Pose2> agreedMount(const std::vector<Pose2>& fits, int count, double agree) {
  if (count < 1 || static_cast<int>(fits.size()) < count) return std::nullopt;
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  std::vector<double> xs, ys;
  for (const Pose2& f : fits) {
    xs.push_back(f.x);
    ys.push_back(f.y);
  }
  const Pose2 mid{median(xs), median(ys), fits.front().yaw};
  const int near = static_cast<int>(
      std::count_if(fits.begin(), fits.end(), [&](const Pose2& f) { return std::hypot(f.x - mid.x, f.y - mid.y) <= agree; }));
  if (near < count) return std::nullopt;
  return mid;
}

}  // namespace da_bsp
