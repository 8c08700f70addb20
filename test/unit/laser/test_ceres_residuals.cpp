#include <ceres/gradient_checker.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "da_bsp_planner/core/common/se2.h"
#include "da_bsp_planner/core/common/se2_prior_residual.h"
#include "da_bsp_planner/core/laser/scan_cost.h"
#include "da_bsp_planner/paper/range_bearing_residual.h"

namespace da_bsp {
namespace {

// Checks the autodiff Jacobian of `cost` against numeric differences at `x`.
void expectJacobiansMatchNumeric(const ceres::CostFunction* cost, Eigen::Vector3d x, double precision = 1e-7) {
  ceres::NumericDiffOptions numeric;
  // GradientChecker differentiates with Ridders, from an initial step of 1% of the parameter: on a
  // field only C1 between cells that spans several cells, so start it small.
  numeric.ridders_relative_initial_step_size = 1e-5;
  const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
  ceres::GradientChecker checker(cost, no_manifolds, numeric);
  ceres::GradientChecker::ProbeResults results;
  std::vector<double*> params = {x.data()};
  EXPECT_TRUE(checker.Probe(params.data(), precision, &results)) << results.error_log;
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

TEST(CeresResiduals, ScanCostMatchesNumericDerivatives) {
  // A ring of radius 2.5 m at 0.05 m cells, and scattered posts: no straight wall, along which the
  // field's derivative would be exactly 0 (numeric differences give 1e-12 there, which GradientChecker
  // scores as a relative error of 1).
  const int n = 120;
  std::vector<Cell> cells(n * n, Cell::kFree);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double r = std::hypot(x + 0.5 - 60.0, y + 0.5 - 60.0) * 0.05;
      if (std::abs(r - 2.5) < 0.04 || (x * 7 + y * 13) % 97 == 0) cells[y * n + x] = Cell::kOccupied;
    }
  const OccupancyMap map(n, n, 0.05, Eigen::Vector2d(-3.0, -3.0), cells);
  const DistanceField field(map, 5.0);  // no cap inside the room: no flat, zero-gradient patches
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 20; ++k) {
    std::vector<Eigen::Vector2d> points;
    for (int b = 0; b < 30; ++b) points.emplace_back(2.0 * u(rng), 2.0 * u(rng));
    const ScanCost cost(field, points, 0.05, 2.0);
    // The field is only C1 across cell borders: numeric differences agree to 1e-6 mostly, 1e-3 at worst.
    expectJacobiansMatchNumeric(&cost, Eigen::Vector3d(0.5 * u(rng), 0.5 * u(rng), M_PI * u(rng)), 1e-3);
  }
}

// What the scan matcher's solver gets instead of the residuals and Jacobian is their normal
// equations: they must be J^T J, J^T r and r^T r of Ceres' Evaluate at the same pose, for a return
// count that fills neither the batch's blocks of 64 nor its four lanes, and 0 for a scan whose
// returns all land far from every wall (no gradient: the field is flat there).
TEST(CeresResiduals, ScanCostsNormalEquationsAreThoseOfItsResidualsAndJacobian) {
  const int n = 120;
  std::vector<Cell> cells(n * n, Cell::kFree);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      if (std::abs(std::hypot(x + 0.5 - 60.0, y + 0.5 - 60.0) * 0.05 - 2.5) < 0.04) cells[y * n + x] = Cell::kOccupied;
  const DistanceField field(OccupancyMap(n, n, 0.05, Eigen::Vector2d(-3.0, -3.0), cells), 1.0);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 10; ++k) {
    std::vector<Eigen::Vector2d> points;
    for (int b = 0; b < 131; ++b) points.emplace_back(2.5 * u(rng), 2.5 * u(rng));
    const ScanCost cost(field, points, 0.05, 2.0, 0.3);
    const Eigen::Vector3d x(0.3 * u(rng), 0.3 * u(rng), M_PI * u(rng));
    Eigen::VectorXd r(points.size());
    Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> J(points.size(), 3);
    const double* params[] = {x.data()};
    double* jacobians[] = {J.data()};
    ASSERT_TRUE(cost.Evaluate(params, r.data(), jacobians));
    ScanCost::NormalEquations ne;
    cost.normalEquations(x.data(), &ne);
    const Eigen::Matrix3d jtj = J.transpose() * J;
    EXPECT_LT((ne.jtj - jtj).norm(), 1e-12 * jtj.norm()) << "pose " << k;
    EXPECT_GT(jtj.norm(), 0.0);
    EXPECT_LT((ne.jtr - J.transpose() * r).norm(), 1e-12 * (J.transpose() * r).norm() + 1e-300) << "pose " << k;
    EXPECT_NEAR(ne.rtr, r.squaredNorm(), 1e-12 * r.squaredNorm()) << "pose " << k;
  }
  // Every return 10 m out, beyond the map: the field's flat edge.
  const ScanCost far(field, std::vector<Eigen::Vector2d>(70, Eigen::Vector2d(10.0, 0.0)), 0.05, 2.0);
  ScanCost::NormalEquations ne;
  const Eigen::Vector3d origin(0.0, 0.0, 0.0);
  far.normalEquations(origin.data(), &ne);
  EXPECT_EQ(ne.jtj.norm(), 0.0);
  EXPECT_EQ(ne.jtr.norm(), 0.0);
  EXPECT_GT(ne.rtr, 0.0);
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
