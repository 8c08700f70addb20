#include "da_bsp_planner/core/planning/cost.h"

#include <stdexcept>

#include "da_bsp_planner/core/common/validation.h"

namespace da_bsp {

CovarianceCost parseCovarianceCost(const std::string& name) {
  if (name == "worst") return CovarianceCost::kWorstCase;
  if (name == "max_weight") return CovarianceCost::kMaxWeight;
  if (name == "collapsed") return CovarianceCost::kCollapsed;
  throw std::invalid_argument("covariance cost must be worst, max_weight or collapsed (got '" + name + "')");
}

const char* toString(CovarianceCost c) {
  switch (c) {
    case CovarianceCost::kWorstCase:
      return "worst";
    case CovarianceCost::kMaxWeight:
      return "max_weight";
    case CovarianceCost::kCollapsed:
      return "collapsed";
  }
  return "?";
}

void CostOptions::validate() const {
  requireNonNegative("control_weight", control_weight);
  requireNonNegative("goal_weight", goal_weight);
  requireNonNegative("uncertainty_weight", uncertainty_weight);
  requireNonNegative("ambiguity_weight", ambiguity_weight);
  requirePositive("ambiguity_epsilon", ambiguity_epsilon);
}

double covarianceTrace(const Gmm& gmm, CovarianceCost which, const StateSpace& space) {
  switch (which) {
    case CovarianceCost::kWorstCase:
      return worstCovariance(gmm).cov.trace();
    case CovarianceCost::kMaxWeight:
      return heaviest(gmm).cov.trace();
    case CovarianceCost::kCollapsed:
      return collapse(gmm, space).cov.trace();
  }
  throw std::invalid_argument("unknown covariance cost");
}

CostTerms evaluateCost(const Gmm& posterior, std::size_t support, double control_cost, const std::optional<Eigen::VectorXd>& goal,
                       const StateSpace& space, const CostOptions& options) {
  CostTerms t;
  t.control = control_cost;
  if (goal) {
    const Eigen::Index n = goal->size();
    if (n > space.dim()) throw std::invalid_argument("goal has more coordinates than the state");
    for (const Component& c : posterior.components) t.goal += c.weight * (c.mean.head(n) - *goal).norm();
  }
  t.uncertainty = covarianceTrace(posterior, options.covariance_cost, space);
  t.kl_association = klFromUniform(weights(posterior), std::max(support, posterior.size()));
  t.ambiguity = 1.0 / (t.kl_association + options.ambiguity_epsilon);
  t.total = options.control_weight * t.control + options.goal_weight * t.goal + options.uncertainty_weight * t.uncertainty +
            options.ambiguity_weight * t.ambiguity;
  return t;
}

}  // namespace da_bsp
