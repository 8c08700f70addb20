// Global hypotheses from one scan over every floor: the GMM prior of a kidnapped robot. A coarse
// correlative search (free positions on a grid x yaw bins, a smoothed beam model on a few beams)
// keeps the best poses; each is refined on a finer grid with the full model, then by the Ceres scan
// matcher, which gives its Laplace covariance. The K best distinct poses become the components,
// weighted by their Laplace evidence, so aliased places come back with similar weights.
#pragma once

#include "da_bsp_planner/core/gmm.h"
#include "da_bsp_planner/core/laser_model.h"

namespace da_bsp {

struct GlobalSearchOptions {
  int max_hypotheses = 8;           // K
  double coarse_step = 0.4;         // [m]
  int yaw_bins = 48;
  int coarse_beams = 24;
  double coarse_sigma = 0.4;        // [m] sigma of the smoothed model of the coarse pass
  int refine_top = 120;             // coarse poses refined
  double fine_step = 0.1;           // [m]
  double min_separation = 1.0;      // [m] hypotheses closer than this (and in yaw) are one
  double min_separation_yaw = 0.5;  // [rad]
  double prior_sigma_xy = 10.0;     // [m] the uninformative prior of the final match
  double prior_sigma_yaw = 3.0;     // [rad]

  void validate() const;
};

// Throws std::invalid_argument for a scan checkScan rejects. Returns an empty belief when the scan
// has too few returns to localise.
Gmm globalHypotheses(const LaserModel& model, const LaserScan& scan, const GlobalSearchOptions& options);

}  // namespace da_bsp
