// The belief: a Gaussian mixture whose components carry the floor and the scene that produced them.
// Every operation leaves the weights normalised, or throws if they cannot be.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "da_bsp_planner/core/common/gaussian.h"
#include "da_bsp_planner/core/common/state_space.h"

namespace da_bsp {

struct Component {
  double weight = 1.0;
  Eigen::VectorXd mean;
  Eigen::MatrixXd cov;
  int floor = 0;   // index of the floor the component lies on
  int scene = -1;  // scene A_i of the last update that produced it (-1: none yet)

  Gaussian gaussian() const { return {mean, cov}; }
};

struct Gmm {
  std::vector<Component> components;

  bool empty() const { return components.empty(); }
  std::size_t size() const { return components.size(); }
};

// Throws std::invalid_argument unless every component has the dimension `dim`, a finite mean, a
// covariance (symmetric positive definite), a finite non-negative weight, and the weights a positive sum.
void checkGmm(const Gmm& gmm, int dim);

// Scales the weights to sum to 1. Throws std::domain_error when their sum is not finite and positive.
void normalize(Gmm& gmm);
// Drops components lighter than `relative` times the heaviest; renormalises. relative in [0, 1).
// Returns the share of the weight it dropped.
double pruneRelative(Gmm& gmm, double relative);
// Merges, heaviest first, every component on the same floor whose mean lies within squared
// Mahalanobis distance `gate2` of the heavier one, by moment matching. Weights keep summing to 1.
void mergeWithin(Gmm& gmm, const StateSpace& space, double gate2);
// Keeps the `max_components` heaviest; renormalises. Returns the weight dropped, before renormalising.
double capComponents(Gmm& gmm, std::size_t max_components);
// Moment-matched single Gaussian (mean and covariance of the mixture).
Gaussian collapse(const Gmm& gmm, const StateSpace& space);
const Component& heaviest(const Gmm& gmm);
// The component whose covariance has the largest trace.
const Component& worstCovariance(const Gmm& gmm);
// KL divergence of `weights` (normalised) from the uniform distribution over `support` outcomes;
// outcomes beyond weights.size() have weight 0. Equals log(support) - entropy: 0 when uniform.
double klFromUniform(const std::vector<double>& weights, std::size_t support);
// KL_u over the mixture's own components: 0 for one component.
double klFromUniform(const Gmm& gmm);
// Number of components of weight at least `min_weight`.
std::size_t modeCount(const Gmm& gmm, double min_weight = 0.0);
std::vector<double> weights(const Gmm& gmm);

}  // namespace da_bsp
