#include "da_bsp_planner/paper/carmen_odometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace da_bsp {

namespace {

Pose2 rawIncrement(const std::vector<CarmenScan>& log, std::size_t k) {
  return between(log[k - 1].pose, log[k].odometry);  // the chain restarts at the corrected pose (carmen_log.h)
}

}  // namespace

double stillOdometryShare(const std::vector<CarmenScan>& log) {
  std::size_t moved = 0, still = 0;
  for (std::size_t k = 1; k < log.size(); ++k) {
    const Pose2 c = between(log[k - 1].pose, log[k].pose);
    if (std::hypot(c.x, c.y) <= 0.1 && std::abs(c.yaw) <= 0.1) continue;
    ++moved;
    const Pose2 o = rawIncrement(log, k);
    still += std::hypot(o.x, o.y) < 1e-6 && std::abs(o.yaw) < 1e-6;
  }
  return moved ? static_cast<double>(still) / moved : std::numeric_limits<double>::quiet_NaN();
}

std::vector<OdometryError> odometryErrors(const std::vector<CarmenScan>& log) {
  std::vector<OdometryError> out;
  for (std::size_t k = 1; k < log.size(); ++k) {
    const Pose2 c = between(log[k - 1].pose, log[k].pose);
    out.push_back({c, between(c, rawIncrement(log, k))});
  }
  return out;
}

void borrowOdometry(std::vector<CarmenScan>& log, const std::vector<OdometryError>& errors, std::uint64_t seed,
                    std::size_t nearest) {
  if (errors.empty()) throw std::invalid_argument("borrowOdometry: no odometry errors to borrow");
  nearest = std::clamp<std::size_t>(nearest, 1, errors.size());
  std::mt19937_64 rng(seed);
  std::vector<std::pair<double, std::size_t>> alike(errors.size());
  for (std::size_t k = 1; k < log.size(); ++k) {
    const Pose2 c = between(log[k - 1].pose, log[k].pose);
    for (std::size_t i = 0; i < errors.size(); ++i) {
      const Pose2& e = errors[i].increment;
      alike[i] = {std::hypot(c.x - e.x, c.y - e.y) + std::abs(wrapAngle(c.yaw - e.yaw)), i};
    }
    std::partial_sort(alike.begin(), alike.begin() + nearest, alike.end());
    const std::size_t pick = alike[std::uniform_int_distribution<std::size_t>(0, nearest - 1)(rng)].second;
    log[k].odometry = compose(log[k - 1].pose, compose(c, errors[pick].error));
  }
}

}  // namespace da_bsp
