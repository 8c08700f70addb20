// Global hypotheses from one scan over every floor: the GMM prior of a kidnapped robot. A coarse
// correlative search (positions on a grid x yaw bins, a smoothed beam model on a few beams, the map's
// presence prior) ranks the places; the best distinct ones are refined on a finer grid with the full
// model, then by the Ceres scan matcher, which gives its Laplace covariance. Every distinct optimum
// whose evidence is within `evidence_ratio` of the best's becomes a component (not a fixed top K),
// weighted by its Laplace evidence with the tempered beam model, so aliased places come back with
// similar weights. A cap bounds the mixture; the mass it drops is reported.
#pragma once

#include <cstddef>

#include "da_bsp_planner/core/gmm.h"
#include "da_bsp_planner/core/laser_model.h"
#include "da_bsp_planner/core/scene_events.h"

namespace da_bsp {

struct GlobalSearchOptions {
  double evidence_ratio = 1e4;      // keep every optimum whose evidence is at least 1/ratio of the best's
  int max_hypotheses = 32;          // cap on the components; the mass beyond it is dropped and reported
  double coarse_step = 0.4;         // [m]
  int yaw_bins = 48;
  int coarse_beams = 24;
  double coarse_sigma = 0.4;        // [m] sigma of the smoothed model of the coarse pass
  int refine_top = 120;             // distinct coarse poses refined
  double fine_step = 0.1;           // [m]
  double min_separation = 1.0;      // [m] hypotheses closer than this (and in yaw) are one
  double min_separation_yaw = 0.5;  // [rad]
  double prior_sigma_xy = 10.0;     // [m] the uninformative prior of the final match
  double prior_sigma_yaw = 3.0;     // [rad]

  void validate() const;
};

struct GlobalHypotheses {
  Gmm belief;                  // empty when the scan has too few returns to localise
  std::size_t within_ratio = 0;  // distinct optima within evidence_ratio of the best (kept or not)
  double dropped_mass = 0.0;     // weight of those beyond max_hypotheses, before renormalising
};

// Throws std::invalid_argument for a scan checkScan rejects.
GlobalHypotheses globalHypotheses(const LaserModel& model, const SceneEvents& events, const LaserScan& scan,
                                  const GlobalSearchOptions& options);

}  // namespace da_bsp
