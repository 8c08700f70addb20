// The immediate cost of a posterior mixture, eq:overall_cost:
//   c = M_u c_u + M_G c_G + M_Sigma tr(Sigma) + M_w / (KL_A + eps).
// KL_A is the paper's KL_u taken over the whole association space of the update (|A| * M_k outcomes,
// zeros included), not over the surviving components (KL_u, as the belief and the tables report
// it): over those, a single certain mode has KL_u = 0 and would be charged the largest ambiguity
// cost. KL_A = log(|A| M_k) - H(xi): it falls as the
// posterior weights spread out, which is what the ambiguity term is meant to penalise.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>

#include "da_bsp_planner/core/belief/gmm.h"
#include "da_bsp_planner/core/common/state_space.h"

namespace da_bsp {

enum class CovarianceCost {
  kWorstCase,  // max_r tr(Sigma_r)
  kMaxWeight,  // tr(Sigma) of the heaviest component
  kCollapsed,  // tr(Sigma) of the moment-matched single Gaussian
};
CovarianceCost parseCovarianceCost(const std::string& name);  // "worst", "max_weight", "collapsed"
const char* toString(CovarianceCost c);

enum class AmbiguityCost {
  kKlInverse,    // the paper's: 1 / (KL_A + eps)
  kModeEntropy,  // the entropy [nats] of the weights of the modes (pose_report.h's): 0 for one mode,
                 // log 2 for an even pair, whatever the number of scenes (KL_A's range shrinks
                 // with it: log 56 against log 28 separates one mode from two in four_floors)
};
AmbiguityCost parseAmbiguityCost(const std::string& name);  // "kl_inverse", "mode_entropy"
const char* toString(AmbiguityCost c);

struct CostOptions {
  double control_weight = 0.1;      // M_u, per unit of control cost
  double goal_weight = 1.0;         // M_G, per metre of expected distance to the goal
  double uncertainty_weight = 1.0;  // M_Sigma, per unit of covariance trace
  double ambiguity_weight = 1.0;    // M_w
  double ambiguity_epsilon = 0.1;   // eps of c_w = 1 / (KL_u + eps), > 0
  CovarianceCost covariance_cost = CovarianceCost::kWorstCase;
  AmbiguityCost ambiguity_cost = AmbiguityCost::kKlInverse;

  void validate() const;
};

struct CostTerms {
  double control = 0.0;         // c_u
  double goal = 0.0;            // c_G (0 without a goal)
  double uncertainty = 0.0;     // c_Sigma = tr(Sigma)
  double ambiguity = 0.0;       // c_w
  double kl_association = 0.0;  // KL_A: of the weights from uniform over the association space
  double total = 0.0;           // c
};

double covarianceTrace(const Gmm& gmm, CovarianceCost which, const StateSpace& space);

// `support`: the size of the association space (UpdateResult::support; >= gmm.size()).
// `goal`: a target for the first goal->size() coordinates, or none.
CostTerms evaluateCost(const Gmm& posterior, std::size_t support, double control_cost, const std::optional<Eigen::VectorXd>& goal,
                       const StateSpace& space, const CostOptions& options);

}  // namespace da_bsp
