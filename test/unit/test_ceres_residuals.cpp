#include <ceres/gradient_checker.h>
#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "da_bsp_planner/core/ceres_residuals.h"
#include "da_bsp_planner/core/se2.h"

namespace da_bsp {
namespace {

// Checks the autodiff Jacobian of `cost` against numeric differences at `x`.
void expectJacobiansMatchNumeric(const ceres::CostFunction* cost, Eigen::Vector3d x) {
  ceres::NumericDiffOptions numeric;
  const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
  ceres::GradientChecker checker(cost, no_manifolds, numeric);
  ceres::GradientChecker::ProbeResults results;
  std::vector<double*> params = {x.data()};
  EXPECT_TRUE(checker.Probe(params.data(), 1e-7, &results)) << results.error_log;
}

TEST(CeresResiduals, Se2PriorMatchesNumericDerivatives) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  Eigen::Matrix3d sqrt_info;
  sqrt_info << 2.0, 0.1, 0.0, 0.0, 3.0, 0.2, 0.0, 0.0, 5.0;
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector3d mean(u(rng), u(rng), u(rng));
    std::unique_ptr<ceres::CostFunction> cost(Se2PriorResidual::create(mean, sqrt_info));
    // Yaw within 2.7 rad of the mean (the wrapped residual jumps at +-pi, where no derivative exists),
    // and in [-pi, pi) as the solver keeps it.
    expectJacobiansMatchNumeric(cost.get(), Eigen::Vector3d(u(rng), u(rng), wrapAngle(mean.z() + 0.9 * u(rng))));
  }
}

TEST(CeresResiduals, RangeBearingMatchesNumericDerivatives) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  const Eigen::Matrix2d sqrt_info = Eigen::Vector2d(10.0, 20.0).asDiagonal();
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector2d landmark(u(rng) + 5.0, u(rng));
    std::unique_ptr<ceres::CostFunction> cost(
        RangeBearingResidual::create(landmark, Eigen::Vector2d(4.0, 0.2 * u(rng)), sqrt_info));
    expectJacobiansMatchNumeric(cost.get(), Eigen::Vector3d(u(rng), u(rng), 0.3 * u(rng)));
  }
}

TEST(CeresResiduals, ResidualIsZeroAtTheTruth) {
  const Eigen::Vector3d x(1.0, 2.0, 0.5);
  const Eigen::Vector2d landmark(4.0, 6.0);
  const Eigen::Vector2d z = RangeBearingResidual::predict(x.data(), landmark);
  EXPECT_NEAR(z.x(), 5.0, 1e-6);
  const RangeBearingResidual f(landmark, z, Eigen::Matrix2d::Identity());
  Eigen::Vector2d r;
  f(x.data(), r.data());
  EXPECT_LT(r.norm(), 1e-12);
}

}  // namespace
}  // namespace da_bsp
