// The measurement model z = h(x, A_i) + v, seen by the DA update through two interfaces:
// ObservationLikelihood is p(z | x, A_i) for one fixed z (a real scan, or a simulated one), with the
// per-hypothesis MAP solve; ObservationModel draws z (for planning) and binds it. Inference and
// planning both reach the update through ObservationLikelihood, so they share one code path.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "da_bsp_planner/core/common/gaussian.h"

namespace da_bsp {

// kDegenerate: solved, but the observation leaves a direction unconstrained (a corridor along its
// axis); the prior keeps the posterior proper. kFailed: no posterior. kNoInformation: nothing in z.
enum class SolveStatus { kConverged, kNotConverged, kDegenerate, kFailed, kNoInformation };
const char* toString(SolveStatus status);

// The posterior of one prior component given z and one scene: MAP mean, Laplace covariance, and the
// measurement log-likelihood log p(z | mean, A_i) at the MAP.
struct LocalPosterior {
  Gaussian posterior;
  double log_likelihood = 0.0;
  SolveStatus status = SolveStatus::kNoInformation;
  // log of the integral of p(z | x) N(x; prior) over x, where the model sums it better than Laplace's
  // method at the optimum does (a scan's loose direction); empty: Laplace's.
  std::optional<double> log_evidence;
  // log_likelihood holds only an upper bound of log_likelihood - repeatedLogLikelihood at the mean,
  // cheaper than them (the laser's returns without their see-through ray casts, which only lower
  // them), until ObservationLikelihood::score. The update scores only the hypotheses that may keep
  // weight (association.cpp).
  bool bound_only = false;

  bool usable() const {
    return status == SolveStatus::kConverged || status == SolveStatus::kNotConverged || status == SolveStatus::kDegenerate;
  }
};

class ObservationLikelihood {
 public:
  virtual ~ObservationLikelihood() = default;
  // log p(z | x, A_scene), with its normalising constant (weights of different scenes are compared).
  virtual double logLikelihood(const Eigen::VectorXd& x, int scene) const = 0;
  // argmax_x p(z | x, A_scene) N(x; prior) and the inverse Hessian there.
  virtual LocalPosterior solve(const Gaussian& prior, int scene) const = 0;
  // Every local optimum worth a hypothesis: a wide prior over a scene may hold several places the
  // observation fits (a corridor's doors), and keeping only the best one can drop the truth. By
  // default, the one of solve().
  virtual std::vector<LocalPosterior> solveAll(const Gaussian& prior, int scene) const { return {solve(prior, scene)}; }
  // Where the model integrates better than Laplace's method at the optimum (a scan's loose
  // direction), sets local's log_evidence and moves its posterior to the integral's. The update calls
  // it on the hypotheses that may keep weight only. By default, nothing.
  virtual void refine(const Gaussian& /*prior*/, int /*scene*/, LocalPosterior* /*local*/) const {}
  // The part of logLikelihood(x, scene) that comes from parts of the scene earlier updates already
  // weighed (the same wall, the same map error, seen again a step later): the update takes it out of
  // the hypotheses' weights, not their poses (belief_tracker.h, "Evidence per newly seen part").
  // By default, nothing was seen before.
  virtual double repeatedLogLikelihood(const Eigen::VectorXd& /*x*/, int /*scene*/) const { return 0.0; }
  // Makes a bound_only local's log_likelihood exact. By default solves leave none bound only.
  virtual void score(int /*scene*/, LocalPosterior* /*local*/) const {}
};

class ObservationModel {
 public:
  virtual ~ObservationModel() = default;
  // Draws z = h(x, A_scene) + v and returns p(z | ., .) bound to it.
  virtual std::unique_ptr<ObservationLikelihood> simulate(const Eigen::VectorXd& x, int scene, std::mt19937_64& rng) const = 0;
  // Whether the robot can be at x on `floor` at all (not inside a wall): planning draws its simulated
  // true poses only where this holds. Without a map: everywhere.
  virtual bool admissible(const Eigen::VectorXd& /*x*/, int /*floor*/) const { return true; }
};

}  // namespace da_bsp
