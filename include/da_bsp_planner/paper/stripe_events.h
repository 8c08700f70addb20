// Event likelihood by stripes: scene i is observed from the poses whose coordinate `axis` lies in
// [lower_i, upper_i) (the abstract example's figure "Event likelihood"). E[P] under a Gaussian has a
// closed form (a normal CDF difference).
#pragma once

#include <vector>

#include "da_bsp_planner/core/models/event_likelihood.h"

namespace da_bsp {

struct Stripe {
  double lower;  // inclusive; may be -infinity
  double upper;  // exclusive; may be +infinity
};

class StripeEvents final : public EventLikelihood {
 public:
  // Throws std::invalid_argument for an empty list, lower >= upper, NaN bounds or overlapping stripes.
  StripeEvents(int axis, std::vector<Stripe> stripes);

  int numScenes() const override { return static_cast<int>(stripes_.size()); }
  double probability(int scene, const Eigen::VectorXd& x) const override;
  double expectedProbability(int scene, const Gaussian& g) const override;
  std::vector<int> candidateScenes(const Component& c, double n_sigma) const override;

 private:
  int axis_;
  std::vector<Stripe> stripes_;
};

}  // namespace da_bsp
