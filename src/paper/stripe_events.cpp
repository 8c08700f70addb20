#include "da_bsp_planner/paper/stripe_events.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace da_bsp {
namespace {

double normalCdf(double t) {
  return 0.5 * std::erfc(-t / std::sqrt(2.0));
}

}  // namespace

StripeEvents::StripeEvents(int axis, std::vector<Stripe> stripes) : axis_(axis), stripes_(std::move(stripes)) {
  if (axis < 0) throw std::invalid_argument("stripe axis must be non-negative");
  if (stripes_.empty()) throw std::invalid_argument("stripe events need at least one stripe");
  for (std::size_t i = 0; i < stripes_.size(); ++i) {
    const Stripe& s = stripes_[i];
    if (std::isnan(s.lower) || std::isnan(s.upper) || !(s.lower < s.upper))
      throw std::invalid_argument("stripe " + std::to_string(i) + " needs lower < upper");
    for (std::size_t k = 0; k < i; ++k)
      if (s.lower < stripes_[k].upper && stripes_[k].lower < s.upper)
        throw std::invalid_argument("stripes " + std::to_string(k) + " and " + std::to_string(i) + " overlap");
  }
}

double StripeEvents::probability(int scene, const Eigen::VectorXd& x) const {
  const Stripe& s = stripes_.at(scene);
  const double v = x[axis_];
  return (v >= s.lower && v < s.upper) ? 1.0 : 0.0;
}

double StripeEvents::expectedProbability(int scene, const Gaussian& g) const {
  const Stripe& s = stripes_.at(scene);
  const double mu = g.mean[axis_];
  const double sigma = std::sqrt(g.cov(axis_, axis_));
  if (!(sigma > 0.0)) return probability(scene, g.mean);
  return std::max(0.0, normalCdf((s.upper - mu) / sigma) - normalCdf((s.lower - mu) / sigma));
}

std::vector<int> StripeEvents::candidateScenes(const Component& c, double n_sigma) const {
  const double mu = c.mean[axis_];
  const double half = n_sigma * std::sqrt(c.cov(axis_, axis_));
  std::vector<int> out;
  for (int i = 0; i < numScenes(); ++i)
    if (stripes_[i].lower <= mu + half && mu - half < stripes_[i].upper) out.push_back(i);
  return out;
}

}  // namespace da_bsp
