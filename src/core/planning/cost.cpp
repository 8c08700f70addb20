#include "da_bsp_planner/core/planning/cost.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "da_bsp_planner/core/belief/pose_report.h"
#include "da_bsp_planner/core/common/same_place.h"
#include "da_bsp_planner/core/common/se2.h"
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

AmbiguityCost parseAmbiguityCost(const std::string& name) {
  if (name == "kl_inverse") return AmbiguityCost::kKlInverse;
  if (name == "mode_entropy") return AmbiguityCost::kModeEntropy;
  throw std::invalid_argument("ambiguity cost must be kl_inverse or mode_entropy (got '" + name + "')");
}

const char* toString(AmbiguityCost c) {
  return c == AmbiguityCost::kKlInverse ? "kl_inverse" : "mode_entropy";
}

namespace {

// The entropy of the modes' weights: components grouped into modes heaviest first, as the pose
// report groups them (same floor, within same_mode_xy, and same_mode_yaw where there is a heading).
bool oneMode(const Component& c, const Component& at) {
  const PoseReportOptions o;
  if (c.floor != at.floor || c.mean.size() < 2) return false;
  if (c.mean.size() < 3) return (c.mean.head(2) - at.mean.head(2)).norm() < o.same_mode_xy;  // no heading
  return samePlace(c.mean, at.mean, {o.same_mode_xy, o.same_mode_yaw});
}

double modeEntropy(const Gmm& gmm) {
  std::vector<const Component*> left;
  for (const Component& c : gmm.components) left.push_back(&c);
  std::sort(left.begin(), left.end(), [](const Component* a, const Component* b) { return a->weight > b->weight; });
  double total = 0.0;
  for (const Component* c : left) total += c->weight;
  if (!(total > 0.0)) return 0.0;
  std::vector<bool> taken(left.size(), false);
  double h = 0.0;
  for (std::size_t i = 0; i < left.size(); ++i) {
    if (taken[i]) continue;
    double w = 0.0;
    for (std::size_t j = i; j < left.size(); ++j)
      if (!taken[j] && oneMode(*left[j], *left[i])) {
        taken[j] = true;
        w += left[j]->weight;
      }
    const double p = w / total;
    if (p > 0.0) h -= p * std::log(p);
  }
  return h;
}

}  // namespace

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
  t.ambiguity = options.ambiguity_cost == AmbiguityCost::kKlInverse ? 1.0 / (t.kl_association + options.ambiguity_epsilon)
                                                                    : modeEntropy(posterior);
  t.total = options.control_weight * t.control + options.goal_weight * t.goal + options.uncertainty_weight * t.uncertainty +
            options.ambiguity_weight * t.ambiguity;
  return t;
}

}  // namespace da_bsp
