// Ceres MAP of a pose given a scan and a Gaussian prior: likelihood-field residuals under a robust
// (Cauchy) loss (ScanCost) plus the prior residual. The covariance is Laplace's: the inverse Gauss-Newton Hessian
// at the optimum. The status says whether the scan constrained every direction.
#pragma once

#include "da_bsp_planner/core/common/gaussian.h"
#include "da_bsp_planner/core/common/laser_scan.h"
#include "da_bsp_planner/core/laser/beam_model.h"
#include "da_bsp_planner/core/laser/beam_set.h"
#include "da_bsp_planner/core/models/observation_model.h"
#include "da_bsp_planner/core/world/distance_field.h"

namespace da_bsp {

struct ScanMatcherOptions {
  double robust_scale = 2.0;  // Cauchy loss scale, in units of sigma_hit
  int max_iterations = 15;
  double function_tolerance = 1e-5;   // relative cost change at which the solve stops
  double parameter_tolerance = 1e-5;  // relative step at which the solve stops
  double degenerate_sigma = 0.5;      // [m] a scan leaving a direction looser than this is degenerate
  int min_returns = 10;               // fewer returns: no information

  void validate() const;
};

struct ScanMatch {
  Gaussian posterior;  // MAP and Laplace covariance
  SolveStatus status = SolveStatus::kNoInformation;
  int iterations = 0;
};

class ScanMatcher {
 public:
  ScanMatcher(const BeamModel& model, ScanMatcherOptions options);  // the model is borrowed
  // `initial` is where the optimisation starts (the prior mean, or a search's best cell).
  ScanMatch match(const BeamSet& beams, const DistanceField& field, const Gaussian& prior, const Pose2& initial) const;
  const ScanMatcherOptions& options() const { return options_; }

 private:
  const BeamModel& model_;
  ScanMatcherOptions options_;
};

}  // namespace da_bsp
