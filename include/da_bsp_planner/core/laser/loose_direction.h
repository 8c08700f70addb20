// Laplace's method along a direction a scan leaves loose (a corridor's axis). There the likelihood is
// a near-flat plateau, and Laplace's spread is the inverse of its curvature at one point, which moves
// with where on the plateau that point lies: two copies of one corridor 8 cm apart got 0.99 m and
// 0.63 m, 1.1 nats of evidence between them. Along that direction the integral is summed over a line
// of poses instead.
#pragma once

#include <Eigen/Core>
#include <functional>

namespace da_bsp {

struct LooseProfile {
  double log_correction = 0.0;  // log of the summed integral over Laplace's, along the direction
  Eigen::Vector3d mean;         // moved along it to the profile's mean
  Eigen::Matrix3d cov;          // its variance along it the profile's
  int evaluations = 0;
};

// Along the widest direction v of `cov` (variance lambda), from `mean` where `score` (a log density,
// up to a constant) is `peak`: exp(score - peak) summed on both sides in steps of
// max(min_step, reach / max_steps, sigma_fraction sqrt(lambda)), out to reach = 3 sigmas of `extent`
// along v or until it falls 12 nats below the peak.
struct LooseSteps {
  double min_step = 0.0;        // [m]
  int max_steps = 100;          // a side, at most
  double sigma_fraction = 0.0;  // of Laplace's sigma along v
};
LooseProfile profileAlongLoosest(const std::function<double(const Eigen::Vector3d&)>& score, const Eigen::Vector3d& mean,
                                 const Eigen::Matrix3d& cov, double peak, const Eigen::Matrix3d& extent, const LooseSteps& steps);

}  // namespace da_bsp
