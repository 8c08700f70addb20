#include <gtest/gtest.h>

#include <cmath>

#include "da_bsp_planner/core/common/gaussian.h"
#include "da_bsp_planner/core/inference/association.h"
#include "da_bsp_planner/paper/linear_gaussian_model.h"
#include "da_bsp_planner/paper/range_bearing_model.h"
#include "test_helpers.h"

namespace da_bsp {
namespace {

const StateSpace kPlane = StateSpace::euclidean(2);

TEST(Gaussian, LogDensityOfStandardNormal) {
  const Gaussian g{Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity()};
  EXPECT_NEAR(logDensity(g, Eigen::Vector2d(1.0, 0.0), kPlane), -std::log(2.0 * M_PI) - 0.5, 1e-12);
}

TEST(Gaussian, ProductMatchesNumericIntegrationOnAGrid) {
  Eigen::Matrix2d cov_a, cov_b;
  cov_a << 0.30, 0.08, 0.08, 0.20;
  cov_b << 0.15, -0.04, -0.04, 0.25;
  const Gaussian a{Eigen::Vector2d(0.2, -0.1), cov_a};
  const Gaussian b{Eigen::Vector2d(0.6, 0.3), cov_b};
  const GaussianProduct p = multiply(a, b, kPlane);
  // Integrate N(x;a) N(x;b) and its first two moments on a fine grid.
  double mass = 0.0;
  Eigen::Vector2d m1 = Eigen::Vector2d::Zero();
  Eigen::Matrix2d m2 = Eigen::Matrix2d::Zero();
  const double h = 0.01;
  for (double x = -4.0; x <= 4.0; x += h)
    for (double y = -4.0; y <= 4.0; y += h) {
      const Eigen::Vector2d v(x, y);
      const double f = std::exp(logDensity(a, v, kPlane) + logDensity(b, v, kPlane)) * h * h;
      mass += f;
      m1 += f * v;
      m2 += f * v * v.transpose();
    }
  m1 /= mass;
  const Eigen::Matrix2d cov = m2 / mass - m1 * m1.transpose();
  EXPECT_NEAR(std::exp(p.log_scale), mass, 1e-4 * mass);
  EXPECT_LT((m1 - p.product.mean).norm(), 1e-6);
  EXPECT_LT((cov - p.product.cov).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(Gaussian, LinearLaplaceEvidenceMatchesGridIntegral) {
  LinearGaussianSpec spec;
  spec.H = Eigen::Matrix2d::Identity();
  spec.R = Eigen::Matrix2d::Identity() * 0.04;
  spec.offsets = {Eigen::Vector2d(0.0, 0.0)};
  const LinearGaussianModel model(spec);
  Gmm prior;
  Eigen::Matrix2d cov;
  cov << 0.25, 0.05, 0.05, 0.16;
  prior.components = {makeComponent(1.0, Eigen::Vector2d(0.1, 0.2), cov)};
  const Eigen::Vector2d z(0.5, -0.1);
  const UniformEvents events(1);
  const UpdateResult r = update(prior, *model.bind(z), events, kPlane, UpdateOptions());
  ASSERT_TRUE(r.informative);
  // p(z) = integral of p(z | x) N(x; prior) P(A|x) dx on a grid.
  const auto lik = model.bind(z);
  double integral = 0.0;
  const double h = 0.01;
  for (double x = -3.0; x <= 3.0; x += h)
    for (double y = -3.0; y <= 3.0; y += h) {
      const Eigen::Vector2d v(x, y);
      integral += std::exp(lik->logLikelihood(v, 0) + logDensity(prior.components[0].gaussian(), v, kPlane)) * h * h;
    }
  EXPECT_NEAR(r.log_evidence, std::log(integral), 1e-4);
}

TEST(Gaussian, NonlinearLaplaceEvidenceIsCloseToGridIntegral) {
  RangeBearingSpec spec;
  spec.landmarks = {Eigen::Vector2d(3.0, 1.0)};
  spec.R = Eigen::Vector2d(0.1 * 0.1, 0.05 * 0.05).asDiagonal();
  const RangeBearingModel model(spec);
  const StateSpace se2 = StateSpace::se2();
  Gmm prior;
  prior.components = {makeComponent(1.0, Eigen::Vector3d(0.0, 0.0, 0.1), Eigen::Vector3d(0.04, 0.04, 0.01).asDiagonal())};
  const Eigen::Vector2d z = model.predict(Eigen::Vector3d(0.1, -0.05, 0.05), 0);
  const UniformEvents events(1);
  const auto lik = model.bind(z);
  const UpdateResult r = update(prior, *lik, events, se2, UpdateOptions());
  ASSERT_TRUE(r.informative);
  double integral = 0.0;
  const double hx = 0.01, ht = 0.01;
  for (double x = -0.8; x <= 0.8; x += hx)
    for (double y = -0.8; y <= 0.8; y += hx)
      for (double t = -0.4; t <= 0.6; t += ht) {
        const Eigen::Vector3d v(x, y, t);
        integral += std::exp(lik->logLikelihood(v, 0) + logDensity(prior.components[0].gaussian(), v, se2)) * hx * hx * ht;
      }
  // Laplace is exact only for linear models; for range-bearing at this noise it is within 5%.
  EXPECT_NEAR(r.log_evidence, std::log(integral), 0.05);
}

}  // namespace
}  // namespace da_bsp
