#include "da_bsp_planner/core/laser/beam_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "da_bsp_planner/core/common/validation.h"

namespace da_bsp {

void BeamModelOptions::validate() const {
  requirePositive("sigma_hit", sigma_hit);
  requireNonNegative("z_hit", z_hit);
  requireNonNegative("z_rand", z_rand);
  requireNonNegative("z_max", z_max);
  if (std::abs(z_hit + z_rand + z_max - 1.0) > 1e-6) throw std::invalid_argument("z_hit + z_rand + z_max must sum to 1");
  if (!(z_hit > 0.0)) throw std::invalid_argument("z_hit must be positive");
  requirePositive("laser_range_max", laser_range_max);
  requireAtLeast("max_beams", static_cast<long>(max_beams), 1);
  requireNonNegative("see_through_margin", see_through_margin);
  requireNonNegative("see_through_tolerance", see_through_tolerance);
  requireNonNegative("effective_beams", effective_beams);
}

BeamModel::BeamModel(BeamModelOptions options) : options_(options) {
  options_.validate();
  hit_norm_ = options_.z_hit / (std::sqrt(2.0 * M_PI) * options_.sigma_hit);
  rand_ = options_.z_rand / options_.laser_range_max;
  inv_sigma_ = 1.0 / options_.sigma_hit;
  if (rand_ > 0.0) {
    log_rand_ = std::log(rand_);
    // Where hit_norm exp(-u^2 / 2) < 1e-9 rand: log(hit + rand) is log(rand) within 1e-9.
    const double end = std::sqrt(2.0 * std::log(std::max(1.0, hit_norm_ / (1e-9 * rand_))));
    if (end < 64.0) {
      const std::size_t n = static_cast<std::size_t>(std::ceil(end * kTableSteps)) + 1;
      table_.resize(n + 1);
      for (std::size_t k = 0; k <= n; ++k) table_[k] = exactLogBeam(options_.sigma_hit * static_cast<double>(k) / kTableSteps);
      table_end_ = static_cast<double>(n) / kTableSteps;
    }
  }
}

double BeamModel::exactLogBeam(double d) const {
  const double u = d / options_.sigma_hit;
  return std::log(hit_norm_ * std::exp(-0.5 * u * u) + rand_);
}

double BeamModel::tempering(std::size_t n) const {
  const double e = options_.effective_beams;
  return (e > 0.0 && static_cast<double>(n) > e) ? e / static_cast<double>(n) : 1.0;
}

namespace {

// Whether the ray meets an obstacle within `length`, by a margin of half a cell: a ray that grazes a
// corner or runs along a wall at a pose a hair from the true one would otherwise flip between
// passing and blocked, and one such flip (log p_hit - log p_rand, 6 nats) decides between two
// places that are the same (two_corridors: 0.5 / 0.5 became 0.998 / 0.002 on one scan). Blocked
// only when the parallel rays half a cell to either side are blocked too.
bool throughObstacle(const Raycaster& raycaster, const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, double length,
                     double tolerance) {
  if (!(raycaster.cast(origin, dir, length) < length)) return false;
  const Eigen::Vector2d side = std::max(tolerance, 0.5 * raycaster.resolution()) * Eigen::Vector2d(-dir.y(), dir.x());
  return raycaster.cast(origin + side, dir, length) < length && raycaster.cast(origin - side, dir, length) < length;
}

}  // namespace

double BeamModel::logLikelihood(const BeamSet& beams, const Pose2& x, const DistanceField& field,
                                const Raycaster* raycaster) const {
  const double c = std::cos(x.yaw), s = std::sin(x.yaw);
  const bool check = raycaster && options_.see_through_margin > 0.0;
  const Eigen::Vector2d origin(x.x + c * beams.origin.x() - s * beams.origin.y(),
                               x.y + s * beams.origin.x() + c * beams.origin.y());
  const double random = std::log(rand_);
  double sum = 0.0;
  for (const Eigen::Vector2d& p : beams.points) {
    const Eigen::Vector2d end(x.x + c * p.x() - s * p.y(), x.y + s * p.x() + c * p.y());
    if (check) {
      const Eigen::Vector2d ray = end - origin;
      const double range = ray.norm();
      if (range > options_.see_through_margin &&
          throughObstacle(*raycaster, origin, ray / range, range - options_.see_through_margin, options_.see_through_tolerance)) {
        sum += random;  // the beam went through an obstacle of this map
        continue;
      }
    }
    sum += logBeam(field.distance(end.x(), end.y()));
  }
  return tempering(beams.points.size()) * sum;
}

}  // namespace da_bsp
