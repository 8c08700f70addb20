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
  requireAtMost("laser_range_max", laser_range_max, kMaxLaserRange,
                "farther than a laser reads; it sizes the global search's grids");
  requireAtLeast("max_beams", static_cast<long>(max_beams), 1);
  requireNonNegative("see_through_margin", see_through_margin);
  requireNonNegative("see_through_tolerance", see_through_tolerance);
  requireNonNegative("effective_beams", effective_beams);
  requireNonNegative("unmapped_hit_share", unmapped_hit_share);
  requireAtMost("unmapped_hit_share", unmapped_hit_share, 1.0, "a share of the hit part's peak");
}

BeamModel::BeamModel(BeamModelOptions options) : options_(options) {
  options_.validate();
  hit_norm_ = options_.z_hit / (std::sqrt(2.0 * M_PI) * options_.sigma_hit);
  rand_ = options_.z_rand / options_.laser_range_max;
  inv_sigma_ = 1.0 / options_.sigma_hit;
  unmapped_ = options_.unmapped_hit_share > 0.0;
  log_unmapped_ = std::log(options_.unmapped_hit_share * hit_norm_ + rand_);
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

// The share of a return that went through an obstacle of this map: 0 unless its ray meets one more
// than `length` short of its endpoint, by a margin of half a cell (the parallel rays half a cell, or
// `tolerance`, to either side are blocked too: a ray that grazes a corner at a pose a hair from the
// true one would flip). A ray that runs along a wall enters it within millimetres of the pose's
// error and stays at its face to the endpoint (two_corridors: such a flip, 6 nats, moved two places
// that are the same from 0.30 / 0.46 to 0.82 / 0.002 on one scan), where a ray through a wall
// crosses the room behind it and one into a shelf in front of a wall ends deep inside obstacles. So
// the share grows with how far from every obstacle the ray gets beyond the one it met (0 within half
// a sigma_hit, 1 from one and a half on), and is 1 for an endpoint with no unoccupied cell beside it.
double throughShare(const Raycaster& raycaster, const DistanceField& field, const Eigen::Vector2d& origin,
                    const Eigen::Vector2d& dir, double length, double range, double tolerance, double sigma) {
  const double hit = raycaster.cast(origin, dir, length);
  if (!(hit < length)) return 0.0;
  const double res = raycaster.resolution();
  const Eigen::Vector2d side = std::max(tolerance, 0.5 * res) * Eigen::Vector2d(-dir.y(), dir.x());
  if (!(raycaster.cast(origin + side, dir, length) < length && raycaster.cast(origin - side, dir, length) < length)) return 0.0;
  const Eigen::Vector2d end = origin + range * dir;
  bool at_face = false;
  for (const Eigen::Vector2d& d : {Eigen::Vector2d(0, 0), Eigen::Vector2d(res, 0), Eigen::Vector2d(-res, 0),
                                   Eigen::Vector2d(0, res), Eigen::Vector2d(0, -res)})
    at_face = at_face || field.at(end + d) > 0.0;
  if (!at_face) return 1.0;
  const double lo = 0.5 * sigma, hi = 1.5 * sigma;
  // The field along the ray in half cells from the hit, to the endpoint or until clear; in chunks
  // through the field's batch.
  double clear = 0.0;
  constexpr int kChunk = 16;
  double px[kChunk], py[kChunk], d[kChunk], d_dx[kChunk], d_dy[kChunk];
  for (double t = hit; t <= range && clear < hi;) {
    int m = 0;
    for (; m < kChunk && t <= range; ++m, t += 0.5 * res) {
      const Eigen::Vector2d p = origin + t * dir;
      px[m] = p.x();
      py[m] = p.y();
    }
    field.distances(static_cast<std::size_t>(m), px, py, d, d_dx, d_dy);
    for (int k = 0; k < m && clear < hi; ++k) clear = std::max(clear, d[k]);
  }
  return std::clamp((clear - lo) / (hi - lo), 0.0, 1.0);
}

}  // namespace

double BeamModel::logLikelihood(const BeamSet& beams, const Pose2& x, const DistanceField& field, const Raycaster* raycaster,
                                bool credit_unmapped) const {
  const double c = std::cos(x.yaw), s = std::sin(x.yaw);
  const bool check = raycaster && options_.see_through_margin > 0.0;
  const Eigen::Vector2d origin(x.x + c * beams.origin.x() - s * beams.origin.y(),
                               x.y + s * beams.origin.x() + c * beams.origin.y());
  const double random = std::log(rand_);
  double sum = 0.0;
  // In blocks: the field's batch of endpoints (DistanceField::distances), then the returns in order.
  constexpr std::size_t kBlock = 64;
  double ex[kBlock], ey[kBlock], d[kBlock], gx[kBlock], gy[kBlock];
  const std::size_t n = beams.points.size();
  for (std::size_t start = 0; start < n; start += kBlock) {
    const std::size_t m = std::min(kBlock, n - start);
    const Eigen::Vector2d* p = beams.points.data() + start;
    for (std::size_t k = 0; k < m; ++k) {
      ex[k] = x.x + c * p[k].x() - s * p[k].y();
      ey[k] = x.y + s * p[k].x() + c * p[k].y();
    }
    field.distances(m, ex, ey, d, gx, gy);
    for (std::size_t k = 0; k < m; ++k) {
      const double hit = credit_unmapped ? logEndpoint(d[k], ex[k], ey[k], field) : logBeam(d[k]);
      if (!check) {
        sum += hit;
        continue;
      }
      const Eigen::Vector2d ray = Eigen::Vector2d(ex[k], ey[k]) - origin;
      const double range = ray.norm();
      // The share of the return that went through an obstacle of this map scores as random.
      const double through = range > options_.see_through_margin
                                 ? throughShare(*raycaster, field, origin, ray / range, range - options_.see_through_margin,
                                                range, options_.see_through_tolerance, options_.sigma_hit)
                                 : 0.0;
      sum += through > 0.0 ? hit + through * (random - hit) : hit;  // 0 x -inf is NaN where z_rand is 0
    }
  }
  return tempering(beams.points.size()) * sum;
}

}  // namespace da_bsp
