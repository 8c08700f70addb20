#include "da_bsp_planner/core/inference/association.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "da_bsp_planner/core/common/validation.h"

namespace da_bsp {

AssociationPolicy parsePolicy(const std::string& name) {
  if (name == "da") return AssociationPolicy::kDa;
  if (name == "ml") return AssociationPolicy::kMl;
  if (name == "point") return AssociationPolicy::kPoint;
  throw std::invalid_argument("association policy must be da, ml or point (got '" + name + "')");
}

const char* toString(AssociationPolicy policy) {
  switch (policy) {
    case AssociationPolicy::kDa:
      return "da";
    case AssociationPolicy::kMl:
      return "ml";
    case AssociationPolicy::kPoint:
      return "point";
  }
  return "?";
}

const char* toString(SolveStatus status) {
  switch (status) {
    case SolveStatus::kConverged:
      return "converged";
    case SolveStatus::kNotConverged:
      return "not converged";
    case SolveStatus::kDegenerate:
      return "degenerate";
    case SolveStatus::kFailed:
      return "failed";
    case SolveStatus::kNoInformation:
      return "no information";
  }
  return "?";
}

void UpdateOptions::validate() const {
  requirePositive("candidate_sigma", candidate_sigma);
  requireOpenUnit("prune_relative", prune_relative);
  requireNonNegative("merge_gate_squared", merge_gate_squared);
  requireAtLeast("max_components", max_components, 1);
  requireOpenUnit("min_event_probability", min_event_probability);
}

namespace {

struct Hypothesis {
  int prior_index;
  int scene;
  double log_weight;  // log xi_j + log w_ij
  LocalPosterior local;
};

// Hypotheses this far below the best by Laplace's evidence are pruned whatever a refine makes of
// either (prune_relative's 7 nats at 1e-3, and a refine moves an evidence by a few nats at most).
constexpr double kRefineMargin = 15.0;

// Scores the bound-only hypotheses (LocalPosterior::bound_only: their log weight an upper bound),
// highest `key` first, while their key reaches `bar`, each scored one raising the bar to its exact
// key less `slack`. A score only lowers a key, so every hypothesis whose exact key reaches the final
// bar is scored, the best one with it.
template <typename Key, typename Rescore>
void scoreDownTo(std::vector<Hypothesis>& hypotheses, const Key& key, double bar, double slack, const Rescore& rescore) {
  std::vector<std::size_t> open;
  for (std::size_t k = 0; k < hypotheses.size(); ++k)
    if (hypotheses[k].local.bound_only) open.push_back(k);
  std::sort(open.begin(), open.end(), [&](std::size_t a, std::size_t b) {
    const double ka = key(hypotheses[a]), kb = key(hypotheses[b]);
    return ka > kb || (ka == kb && a < b);
  });
  for (std::size_t k : open) {
    Hypothesis& h = hypotheses[k];
    if (!(key(h) >= bar)) break;
    rescore(h);
    bar = std::max(bar, key(h) - slack);
  }
}

// log w_ij of one hypothesis under `policy`, or -inf when it cannot explain z.
double logWeight(AssociationPolicy policy, const Component& prior, int scene, const LocalPosterior& local,
                 const ObservationLikelihood& likelihood, const EventLikelihood& events, const StateSpace& space,
                 double min_event_probability) {
  const double minus_inf = -std::numeric_limits<double>::infinity();
  if (policy == AssociationPolicy::kPoint) {
    // No pose uncertainty inside a hypothesis: the likelihood at the prior mean decides.
    const double p = events.probability(scene, prior.mean);
    if (!(p >= min_event_probability)) return minus_inf;
    return likelihood.logLikelihood(prior.mean, scene) - likelihood.repeatedLogLikelihood(prior.mean, scene) + std::log(p);
  }
  const double p = events.expectedProbability(scene, local.posterior);
  if (!(p >= min_event_probability)) return minus_inf;
  // The returns whose part of the scene earlier updates weighed already count in those weights (a
  // bound-only log-likelihood bounds what is left without them).
  const double repeated = local.bound_only ? 0.0 : likelihood.repeatedLogLikelihood(local.posterior.mean, scene);
  if (local.log_evidence) return *local.log_evidence - repeated + std::log(p);
  // Laplace's method for the integral of eq:wi_def around the MAP x*.
  return local.log_likelihood - repeated + logDensity(prior.gaussian(), local.posterior.mean, space) +
         0.5 * logDet2Pi(local.posterior.cov) + std::log(p);
}

}  // namespace

UpdateResult update(const Gmm& prior, const ObservationLikelihood& likelihood, const EventLikelihood& events,
                    const StateSpace& space, const UpdateOptions& options) {
  options.validate();
  checkGmm(prior, space.dim());
  Gmm normalized_prior = prior;
  normalize(normalized_prior);

  UpdateResult result;
  result.support = static_cast<std::size_t>(events.numScenes()) * prior.size();
  std::vector<Hypothesis> hypotheses;
  bool informed = false;  // some hypothesis's solve had the returns to say something
  const auto rescore = [&](Hypothesis& h) {
    const Component& c = normalized_prior.components[h.prior_index];
    likelihood.score(h.scene, &h.local);
    h.log_weight = std::log(c.weight) +
                   logWeight(options.policy, c, h.scene, h.local, likelihood, events, space, options.min_event_probability);
  };
  for (std::size_t j = 0; j < normalized_prior.size(); ++j) {
    const Component& c = normalized_prior.components[j];
    if (!(c.weight > 0.0)) continue;
    std::vector<Hypothesis> from_j;
    for (int i : events.candidateScenes(c, options.candidate_sigma)) {
      // The point policy keeps one hypothesis per scene: its weight does not look at the optimum.
      const std::vector<LocalPosterior> locals = options.policy == AssociationPolicy::kPoint
                                                     ? std::vector<LocalPosterior>{likelihood.solve(c.gaussian(), i)}
                                                     : likelihood.solveAll(c.gaussian(), i);
      for (const LocalPosterior& local : locals) {
        ++result.hypotheses;
        informed = informed || local.status != SolveStatus::kNoInformation;
        if (!local.usable() || !local.posterior.mean.allFinite() || !isCovariance(local.posterior.cov)) continue;
        const double log_w = logWeight(options.policy, c, i, local, likelihood, events, space, options.min_event_probability);
        if (!std::isfinite(log_w)) continue;
        from_j.push_back({static_cast<int>(j), i, std::log(c.weight) + log_w, local});
      }
    }
    if (options.policy == AssociationPolicy::kMl) {
      for (Hypothesis& h : from_j)
        if (h.local.bound_only) rescore(h);
      from_j.erase(std::remove_if(from_j.begin(), from_j.end(), [](const Hypothesis& h) { return !std::isfinite(h.log_weight); }),
                   from_j.end());
    }
    if (options.policy == AssociationPolicy::kMl && from_j.size() > 1) {
      const auto best = std::max_element(from_j.begin(), from_j.end(),
                                         [](const Hypothesis& a, const Hypothesis& b) { return a.log_weight < b.log_weight; });
      from_j = {*best};
    }
    hypotheses.insert(hypotheses.end(), from_j.begin(), from_j.end());
  }
  const auto drop = [&](auto what) {
    hypotheses.erase(std::remove_if(hypotheses.begin(), hypotheses.end(), what), hypotheses.end());
  };
  const auto not_finite = [](const Hypothesis& h) { return !std::isfinite(h.log_weight); };
  // The hypotheses that may keep weight, scored exactly (within the margin of the best that neither a
  // refine nor the pruning crosses), then integrated where the model does better than Laplace.
  if (options.policy != AssociationPolicy::kPoint && !hypotheses.empty()) {
    const double minus_inf = -std::numeric_limits<double>::infinity();
    const auto weight = [](const Hypothesis& h) { return h.log_weight; };
    const auto evidence = [&](const Hypothesis& h) {
      return h.log_weight - std::log(normalized_prior.components[h.prior_index].weight);
    };
    const double margin = std::max(kRefineMargin, -std::log(options.prune_relative));
    double best = minus_inf;
    for (const Hypothesis& h : hypotheses)
      if (!h.local.bound_only) best = std::max(best, h.log_weight);
    scoreDownTo(hypotheses, weight, best - margin, margin, rescore);
    drop(not_finite);
    best = minus_inf;
    for (const Hypothesis& h : hypotheses) best = std::max(best, h.log_weight);
    for (Hypothesis& h : hypotheses) {
      if (h.local.bound_only || h.log_weight < best - kRefineMargin) continue;
      const Component& c = normalized_prior.components[h.prior_index];
      likelihood.refine(c.gaussian(), h.scene, &h.local);
      if (h.local.log_evidence)
        h.log_weight = std::log(c.weight) +
                       logWeight(options.policy, c, h.scene, h.local, likelihood, events, space, options.min_event_probability);
    }
    drop(not_finite);
    // And those whose evidence may be the best (UpdateResult::log_best, the weight without the
    // prior's); the others would be pruned.
    double best_evidence = minus_inf;
    for (const Hypothesis& h : hypotheses)
      if (!h.local.bound_only) best_evidence = std::max(best_evidence, evidence(h));
    scoreDownTo(hypotheses, evidence, best_evidence, 0.0, rescore);
    drop([](const Hypothesis& h) { return h.local.bound_only || !std::isfinite(h.log_weight); });
  }

  if (hypotheses.empty()) {
    result.posterior = normalized_prior;
    // A scan of open space (too few returns for any match) is not a scan that no place explains.
    result.message = informed || result.hypotheses == 0 ? "no hypothesis explains the observation; belief unchanged"
                                                        : "too few returns to inform any hypothesis; belief unchanged";
    return result;
  }
  // Normalise over all (i, j) in log space: the weights of far-off hypotheses underflow exp().
  double max_log = -std::numeric_limits<double>::infinity();
  for (const Hypothesis& h : hypotheses) max_log = std::max(max_log, h.log_weight);
  double sum = 0.0;
  for (const Hypothesis& h : hypotheses) sum += std::exp(h.log_weight - max_log);
  result.log_evidence = max_log + std::log(sum);
  result.log_best = -std::numeric_limits<double>::infinity();
  for (const Hypothesis& h : hypotheses)
    result.log_best = std::max(result.log_best, h.log_weight - std::log(normalized_prior.components[h.prior_index].weight));

  for (const Hypothesis& h : hypotheses) {
    Component c;
    c.weight = std::exp(h.log_weight - result.log_evidence);
    c.mean = h.local.posterior.mean;
    c.cov = h.local.posterior.cov;
    c.floor = normalized_prior.components[h.prior_index].floor;
    c.scene = h.scene;
    result.posterior.components.push_back(std::move(c));
  }
  normalize(result.posterior);
  result.pruned_mass = pruneRelative(result.posterior, options.prune_relative);
  mergeWithin(result.posterior, space, options.merge_gate_squared);
  // The cap's share of what pruning left, as a share of the whole: the diagnostics' pruned mass.
  const double capped = capComponents(result.posterior, static_cast<std::size_t>(options.max_components));
  result.pruned_mass += (1.0 - result.pruned_mass) * capped;
  result.informative = true;
  return result;
}

}  // namespace da_bsp
