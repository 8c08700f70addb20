// The DA-aware belief update (paper sec. "Computing the term (b)") and its baselines, one entry point
// with a policy each. For every prior component j and candidate scene i it solves the local posterior
// b[X^{ij+}] and its weight w_ij (eq:wi_def, eq:WeightGMMcomponent) by Laplace's method:
//   log w_ij = log p(z | x*) + log N(x*; mu_j, Sigma_j) + 1/2 log|2 pi Sigma_ij| + log E[P(A_i | x)],
// exact for linear-Gaussian models. Posterior weights xi_ij ~ xi_j w_ij are normalised over ALL (i, j):
// normalising per j (the sentence after eq:WeightGMMcomponent) would leave the relative weights of the
// prior components untouched by z, so no observation could ever tell two floors apart.
#pragma once

#include <cstddef>
#include <string>

#include "da_bsp_planner/core/belief/gmm.h"
#include "da_bsp_planner/core/common/state_space.h"
#include "da_bsp_planner/core/models/event_likelihood.h"
#include "da_bsp_planner/core/models/observation_model.h"

namespace da_bsp {

enum class AssociationPolicy {
  kDa,     // data-association aware: every candidate scene spawns a weighted component
  kMl,     // BSP with association given: per prior component, only its most likely scene
  kPoint,  // Agarwal et al. 2015: hypotheses weighted by the likelihood at the prior mean only
};
AssociationPolicy parsePolicy(const std::string& name);  // "da", "ml", "point"; throws otherwise
const char* toString(AssociationPolicy policy);

struct UpdateOptions {
  AssociationPolicy policy = AssociationPolicy::kDa;
  double candidate_sigma = 3.0;         // scenes meeting this many sigma of a component are candidates
  double prune_relative = 1e-3;         // drop components below this fraction of the heaviest, (0, 1)
  double merge_gate_squared = 1.0;      // squared Mahalanobis distance under which components merge
  int max_components = 32;              // keep at most this many (the heaviest)
  double min_event_probability = 1e-6;  // E[P(A_i|x)] below this: the hypothesis is impossible

  void validate() const;
};

struct UpdateResult {
  Gmm posterior;
  std::size_t hypotheses = 0;  // (i, j) pairs solved
  std::size_t support = 0;     // |A| * M_k: the association space the weights are a distribution over
  double log_evidence = 0.0;   // log p(z | H^-) = log sum_ij xi_j w_ij (w_s of Algorithm 1)
  double log_best = 0.0;       // max_ij log w_ij: the best hypothesis' evidence, without its prior weight
  double pruned_mass = 0.0;    // posterior weight dropped by pruning and the max_components cap, before renormalising
  bool informative = false;    // false: no hypothesis explained z; the posterior is the prior
  std::string message;         // why not informative
};

// Throws std::invalid_argument for an invalid prior (see checkGmm) or options; never for z itself:
// an observation no hypothesis can explain returns the prior unchanged with informative = false.
UpdateResult update(const Gmm& prior, const ObservationLikelihood& likelihood, const EventLikelihood& events,
                    const StateSpace& space, const UpdateOptions& options);

}  // namespace da_bsp
