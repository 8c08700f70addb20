#include "da_bsp_planner/core/belief/gmm.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "da_bsp_planner/core/common/validation.h"

namespace da_bsp {

void checkGmm(const Gmm& gmm, int dim) {
  if (gmm.empty()) throw std::invalid_argument("belief has no components");
  double sum = 0.0;
  for (std::size_t r = 0; r < gmm.size(); ++r) {
    const Component& c = gmm.components[r];
    const std::string name = "component " + std::to_string(r);
    if (c.mean.size() != dim || c.cov.rows() != dim || c.cov.cols() != dim)
      throw std::invalid_argument(name + " has the wrong dimension (expected " + std::to_string(dim) + ")");
    requireFinite(name + " mean", c.mean);
    requireCovariance(name + " covariance", c.cov);
    requireNonNegative(name + " weight", c.weight);
    sum += c.weight;
  }
  if (!(sum > 0.0) || !std::isfinite(sum)) throw std::invalid_argument("belief weights must have a positive sum");
}

void normalize(Gmm& gmm) {
  double sum = 0.0;
  for (const Component& c : gmm.components) sum += c.weight;
  if (!(sum > 0.0) || !std::isfinite(sum)) throw std::domain_error("cannot normalise weights summing to " + std::to_string(sum));
  for (Component& c : gmm.components) c.weight /= sum;
}

double pruneRelative(Gmm& gmm, double relative) {
  if (gmm.empty()) return 0.0;
  const double top = heaviest(gmm).weight;
  auto& cs = gmm.components;
  double total = 0.0, dropped = 0.0;
  for (const Component& c : cs) {
    total += c.weight;
    if (c.weight < relative * top) dropped += c.weight;
  }
  cs.erase(std::remove_if(cs.begin(), cs.end(), [&](const Component& c) { return c.weight < relative * top; }), cs.end());
  normalize(gmm);
  return dropped / total;
}

void mergeWithin(Gmm& gmm, const StateSpace& space, double gate2) {
  std::vector<Component> rest = gmm.components;
  std::sort(rest.begin(), rest.end(), [](const Component& a, const Component& b) { return a.weight > b.weight; });
  std::vector<Component> merged;
  while (!rest.empty()) {
    const Component head = rest.front();
    Gmm group;
    std::vector<Component> keep;
    for (const Component& c : rest) {
      const bool close = c.floor == head.floor && mahalanobis2(head.gaussian(), c.mean, space) <= gate2;
      (close ? group.components : keep).push_back(c);
    }
    Component m = head;
    if (group.size() > 1) {
      double w = 0.0;
      for (const Component& c : group.components) w += c.weight;
      const Gaussian g = collapse(group, space);  // collapse normalises internally
      m.weight = w;
      m.mean = g.mean;
      m.cov = g.cov;
    }
    merged.push_back(m);
    rest.swap(keep);
  }
  gmm.components = std::move(merged);
  normalize(gmm);
}

double capComponents(Gmm& gmm, std::size_t max_components) {
  if (gmm.size() <= max_components) return 0.0;
  auto& cs = gmm.components;
  std::partial_sort(cs.begin(), cs.begin() + max_components, cs.end(),
                    [](const Component& a, const Component& b) { return a.weight > b.weight; });
  double total = 0.0, kept = 0.0;
  for (std::size_t k = 0; k < cs.size(); ++k) (k < max_components ? kept : total) += cs[k].weight;
  total += kept;
  cs.resize(max_components);
  normalize(gmm);
  return total > 0.0 ? 1.0 - kept / total : 0.0;
}

Gaussian collapse(const Gmm& gmm, const StateSpace& space) {
  if (gmm.empty()) throw std::invalid_argument("cannot collapse an empty mixture");
  // Moments about the heaviest mean, so that angles average on the short arc.
  const Eigen::VectorXd ref = heaviest(gmm).mean;
  double total = 0.0;
  Eigen::VectorXd d_mean = Eigen::VectorXd::Zero(ref.size());
  for (const Component& c : gmm.components) {
    total += c.weight;
    d_mean += c.weight * space.difference(c.mean, ref);
  }
  if (!(total > 0.0)) throw std::domain_error("cannot collapse a mixture of zero weight");
  d_mean /= total;
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(ref.size(), ref.size());
  for (const Component& c : gmm.components) {
    const Eigen::VectorXd d = space.difference(c.mean, ref) - d_mean;
    cov += (c.weight / total) * (c.cov + d * d.transpose());
  }
  return {space.normalized(ref + d_mean), 0.5 * (cov + cov.transpose())};
}

const Component& heaviest(const Gmm& gmm) {
  if (gmm.empty()) throw std::invalid_argument("empty mixture has no heaviest component");
  return *std::max_element(gmm.components.begin(), gmm.components.end(),
                           [](const Component& a, const Component& b) { return a.weight < b.weight; });
}

const Component& worstCovariance(const Gmm& gmm) {
  if (gmm.empty()) throw std::invalid_argument("empty mixture has no worst covariance");
  return *std::max_element(gmm.components.begin(), gmm.components.end(),
                           [](const Component& a, const Component& b) { return a.cov.trace() < b.cov.trace(); });
}

double klFromUniform(const std::vector<double>& w, std::size_t support) {
  if (support < w.size()) throw std::invalid_argument("KL support smaller than the number of weights");
  const double sum = std::accumulate(w.begin(), w.end(), 0.0);
  if (!(sum > 0.0)) return 0.0;
  double kl = 0.0;
  for (double wi : w) {
    const double p = wi / sum;
    if (p > 0.0) kl += p * std::log(p * static_cast<double>(support));
  }
  return std::max(0.0, kl);  // rounding can leave -1e-17 for a uniform distribution
}

double klFromUniform(const Gmm& gmm) {
  return klFromUniform(weights(gmm), gmm.size());
}

std::size_t modeCount(const Gmm& gmm, double min_weight) {
  return static_cast<std::size_t>(
      std::count_if(gmm.components.begin(), gmm.components.end(), [&](const Component& c) { return c.weight >= min_weight; }));
}

std::vector<double> weights(const Gmm& gmm) {
  std::vector<double> w;
  w.reserve(gmm.size());
  for (const Component& c : gmm.components) w.push_back(c.weight);
  return w;
}

}  // namespace da_bsp
