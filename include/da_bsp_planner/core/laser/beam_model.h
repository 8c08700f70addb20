// The likelihood-field beam model (Thrun et al., as AMCL's likelihood_field): each return's endpoint
// is scored by the distance d to the nearest obstacle, p = z_hit N(d; 0, sigma_hit) + z_rand / laser_range_max.
// No-return readings contribute the constant max-range term and carry no information on the pose.
// A likelihood field alone never sees that a beam went through an obstacle of the map, so a map with
// more obstacles explains any scan as well as the right one (a floor with shelves explains the scan of
// the floor without). With a ray caster, a return whose ray meets an obstacle more than
// see_through_margin before its endpoint is scored as a random reading instead, in part when the ray
// stays at the obstacle's face beyond it (a ray along a wall: beam_model.cpp, throughShare).
//
// Returns are not independent: neighbouring beams hit the same wall, and a map error (a door drawn
// 10 cm off, a chair that moved) moves many of them together. Summing n beams as if independent makes
// two look-alike places differ by factors of 1e-6 to 1e-130 on real data, so that any small map
// error decides. The scan's log-likelihood is therefore tempered to `effective_beams` independent
// returns: log p(z | x) = min(1, n_eff / n) * sum_k log p(z_k | x). The Laplace covariance of the
// scan matcher is tempered alike, so weights and covariances tell the same story. n_eff was chosen
// by measurement (the calibrate tool; README, "Calibrated evidence").
//
// A map made at another time, or from part of a run, leaves rooms and corners unknown. A return that
// ends there contradicts nothing the map holds, unlike one that ends in space the map saw free, so it
// scores at least as a hit would at `unmapped_hit_share` of the hit part's peak. Without it the truth
// whose scan reaches into what the map never saw scored below a look-alike whose scan the map
// contradicts (docs/calibration.md, "What the map never saw").
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "da_bsp_planner/core/common/laser_scan.h"
#include "da_bsp_planner/core/common/se2.h"
#include "da_bsp_planner/core/laser/beam_set.h"
#include "da_bsp_planner/core/world/distance_field.h"
#include "da_bsp_planner/core/world/raycaster.h"

namespace da_bsp {

struct BeamModelOptions {
  double sigma_hit = 0.1;  // [m] std. dev. of the endpoint's distance to the obstacle
  double z_hit = 0.9;      // mixture weights of the hit, random and max-range parts; sum to 1
  double z_rand = 0.05;
  double z_max = 0.05;
  double laser_range_max = 8.0;     // [m] range of the random part's uniform density
  std::size_t max_beams = 60;       // returns used per scan (evenly subsampled), >= 1
  double see_through_margin = 0.3;  // [m]; 0 turns the free-space check off
  // [m] ... and only when the parallel rays this far to either side (at least half a cell) are blocked
  // too: a ray that grazes a door jamb at a pose a hair (or, in the simulator, a few cm) from the truth
  // would flip to "through", one return's 6 nats between two places that are the same. On a real map
  // most see-throughs are real disagreement (Olin: update ECE 0.074 at 0, 0.094 at 0.05 m); in the
  // simulator, whose world is the map, they are pose error (0.05 m: no confident-wrong global
  // localization in 500, 2 at 0).
  double see_through_tolerance = 0.0;
  double effective_beams = 4.0;  // independent returns a scan is worth to the DA update; 0: every return independent
  // [0, 1] an endpoint on an unknown cell or off the map scores at least log(z_hit u N(0; 0, sigma_hit) + random
  // part); 0: by the distance to the nearest mapped obstacle alone, as AMCL's likelihood field. Chosen by
  // leaving one building out (docs/calibration.md).
  double unmapped_hit_share = 0.01;

  void validate() const;
};

class BeamModel {
 public:
  explicit BeamModel(BeamModelOptions options);
  const BeamModelOptions& options() const { return options_; }
  // log p(z | x) over the beams (endpoints in the base frame) on one floor; with `raycaster`, the
  // free-space check too. `credit_unmapped` false: what the map holds alone (unmapped_hit_share 0), the
  // tracker's `explained`, so that a scan into what the map never saw does not read as explained.
  double logLikelihood(const BeamSet& beams, const Pose2& x, const DistanceField& field, const Raycaster* raycaster = nullptr,
                       bool credit_unmapped = true) const;
  // log p of one endpoint at distance d from the nearest obstacle. From a table in d / sigma_hit,
  // linearly interpolated (within 1e-4 nats of the formula; log and exp were 40% of a plan's time);
  // beyond it, where the hit part is below 1e-9 of the random one, the random part's log.
  double logBeam(double d) const {
    const double u = std::abs(d) * inv_sigma_;
    if (u < table_end_) {
      const double t = u * kTableSteps;
      const std::size_t i = static_cast<std::size_t>(t);
      return table_[i] + (t - static_cast<double>(i)) * (table_[i + 1] - table_[i]);
    }
    return table_end_ > 0.0 ? log_rand_ : exactLogBeam(d);
  }
  double exactLogBeam(double d) const;
  // log p of a return scored as random (-inf with z_rand 0): no return scores below it.
  double logRandom() const { return std::log(rand_); }
  // The least log p of a return that ends where the map never saw (unmapped_hit_share); logRandom()
  // when that is 0.
  double logUnmapped() const { return log_unmapped_; }
  // logBeam(d) of an endpoint at (x, y) of `field`, raised to logUnmapped() where the map never saw.
  double logEndpoint(double d, double x, double y, const DistanceField& field) const {
    const double hit = logBeam(d);
    return unmapped_ && field.unmapped(x, y) ? std::max(hit, log_unmapped_) : hit;
  }
  // The factor min(1, effective_beams / n) that tempers the sum over n returns.
  double tempering(std::size_t n) const;

 private:
  BeamModelOptions options_;
  double hit_norm_;                        // z_hit / (sqrt(2 pi) sigma_hit)
  double rand_;                            // z_rand / laser_range_max
  static constexpr int kTableSteps = 128;  // entries per sigma_hit
  double inv_sigma_ = 0.0, log_rand_ = 0.0;
  bool unmapped_ = false;  // unmapped_hit_share > 0
  double log_unmapped_ = 0.0;
  double table_end_ = 0.0;     // in sigmas; 0: no table (z_rand 0, or a hit part that never fades below it)
  std::vector<double> table_;  // logBeam at u = k / kTableSteps
};

}  // namespace da_bsp
