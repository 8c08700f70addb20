// Property test: random mixtures and observations, NaN, inf, huge and tiny covariances and zero
// weights among them, never give a non-finite or unnormalised posterior. An invalid prior is rejected
// with std::invalid_argument; an unexplainable observation leaves the belief as it was.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "da_bsp_planner/core/inference/association.h"
#include "da_bsp_planner/paper/linear_gaussian_model.h"
#include "da_bsp_planner/paper/range_bearing_model.h"
#include "da_bsp_planner/paper/stripe_events.h"
#include "test_helpers.h"

namespace da_bsp {
namespace {

const double kNan = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

double pick(std::mt19937_64& rng, std::initializer_list<double> values) {
  std::uniform_int_distribution<std::size_t> d(0, values.size() - 1);
  return *(values.begin() + d(rng));
}

// With allow_invalid, some components get a NaN / infinite mean or a NaN / negative variance; *invalid
// says whether any did (the test's oracle, independent of checkGmm).
Gmm randomGmm(std::mt19937_64& rng, int dim, bool allow_invalid, bool* invalid) {
  std::uniform_int_distribution<int> count(1, 6);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  Gmm g;
  *invalid = false;
  const int n = count(rng);
  for (int k = 0; k < n; ++k) {
    Component c;
    c.weight = pick(rng, {0.0, 1e-300, 0.3, 1.0, 7.0});
    c.mean = Eigen::VectorXd(dim);
    for (int d = 0; d < dim; ++d) c.mean[d] = u(rng);
    const double scale = pick(rng, {1e-8, 1e-2, 1.0, 1e4, 1e8});
    Eigen::MatrixXd A(dim, dim);
    for (int i = 0; i < A.size(); ++i) A(i) = u(rng) / 5.0;
    c.cov = scale * (A * A.transpose() + 0.1 * Eigen::MatrixXd::Identity(dim, dim));
    if (allow_invalid && u(rng) > 4.0) {
      c.mean[0] = pick(rng, {kNan, kInf});
      *invalid = true;
    }
    if (allow_invalid && u(rng) > 4.5) {
      c.cov(0, 0) = pick(rng, {kNan, -1.0});
      *invalid = true;
    }
    c.floor = k % 2;
    g.components.push_back(c);
  }
  g.components[0].weight = std::max(g.components[0].weight, 0.5);  // a positive sum, unless invalid
  return g;
}

void checkOne(const Gmm& prior, bool invalid, const ObservationLikelihood& lik, const EventLikelihood& events,
              const StateSpace& space, AssociationPolicy policy) {
  UpdateOptions o;
  o.policy = policy;
  if (invalid) {
    EXPECT_THROW(update(prior, lik, events, space, o), std::invalid_argument);
    return;
  }
  const UpdateResult r = update(prior, lik, events, space, o);
  EXPECT_TRUE(isValidBelief(r.posterior, space.dim())) << toString(policy);
  if (r.informative) {
    EXPECT_TRUE(std::isfinite(r.log_evidence));
  } else {
    EXPECT_EQ(r.posterior.size(), prior.size());
  }
}

TEST(Property, LinearModelPosteriorsStayFiniteAndNormalised) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(-6.0, 6.0);
  LinearGaussianSpec spec;
  spec.H = Eigen::Matrix2d::Identity();
  spec.R = Eigen::Matrix2d::Identity() * 0.01;
  spec.offsets = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 3)};
  const LinearGaussianModel model(spec);
  const StripeEvents stripes(0, {{-kInf, -0.5}, {-0.5, 0.5}, {0.5, kInf}});
  const UniformEvents everywhere(3);
  const StateSpace plane = StateSpace::euclidean(2);
  for (int trial = 0; trial < 400; ++trial) {
    bool invalid = false;
    const Gmm prior = randomGmm(rng, 2, true, &invalid);
    Eigen::Vector2d z(u(rng), u(rng));
    if (trial % 7 == 0) z[trial % 2] = pick(rng, {kNan, kInf, -kInf, 1e300});
    const auto lik = model.bind(z);
    for (AssociationPolicy p : {AssociationPolicy::kDa, AssociationPolicy::kMl, AssociationPolicy::kPoint}) {
      checkOne(prior, invalid, *lik, stripes, plane, p);
      checkOne(prior, invalid, *lik, everywhere, plane, p);
    }
  }
}

TEST(Property, RangeBearingPosteriorsStayFiniteAndNormalised) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  RangeBearingSpec spec;
  spec.landmarks = {Eigen::Vector2d(4, 1), Eigen::Vector2d(4, -1), Eigen::Vector2d(-3, 0)};
  const RangeBearingModel model(spec);
  const UniformEvents everywhere(3);
  const StateSpace se2 = StateSpace::se2();
  for (int trial = 0; trial < 150; ++trial) {
    bool invalid = false;
    const Gmm prior = randomGmm(rng, 3, true, &invalid);
    Eigen::Vector2d z(std::abs(u(rng)) + 0.5, u(rng));
    if (trial % 5 == 0) z[trial % 2] = pick(rng, {kNan, kInf, 1e300});
    const auto lik = model.bind(z);
    for (AssociationPolicy p : {AssociationPolicy::kDa, AssociationPolicy::kMl, AssociationPolicy::kPoint})
      checkOne(prior, invalid, *lik, everywhere, se2, p);
  }
}

}  // namespace
}  // namespace da_bsp
