#include <gtest/gtest.h>

#include <random>

#include "da_bsp_planner/core/common/same_place.h"
#include "da_bsp_planner/core/common/se2.h"

namespace da_bsp {
namespace {

TEST(Se2, WrapAngleMapsIntoHalfOpenInterval) {
  EXPECT_NEAR(wrapAngle(3.0 * M_PI), -M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(-3.0 * M_PI / 2.0), M_PI / 2.0, 1e-12);
  EXPECT_NEAR(wrapAngle(0.3), 0.3, 1e-15);
  EXPECT_NEAR(wrapAngle(2.0 * M_PI + 0.1), 0.1, 1e-12);
}

TEST(Se2, ComposeWithInverseIsIdentity) {
  const Pose2 a{1.0, -2.0, 0.7};
  const Pose2 e = compose(a, inverse(a));
  EXPECT_NEAR(e.x, 0.0, 1e-12);
  EXPECT_NEAR(e.y, 0.0, 1e-12);
  EXPECT_NEAR(e.yaw, 0.0, 1e-12);
}

TEST(Se2, BetweenRecoversTheIncrement) {
  const Pose2 a{1.0, 2.0, M_PI / 2.0};
  const Pose2 step{0.5, 0.0, 0.1};
  const Pose2 b = compose(a, step);
  EXPECT_NEAR(b.x, 1.0, 1e-12);  // moving forward along +y
  EXPECT_NEAR(b.y, 2.5, 1e-12);
  const Pose2 d = between(a, b);
  EXPECT_NEAR(d.x, step.x, 1e-12);
  EXPECT_NEAR(d.y, step.y, 1e-12);
  EXPECT_NEAR(d.yaw, step.yaw, 1e-12);
}

TEST(Se2, ComposeCovarianceMatchesMonteCarlo) {
  const Pose2 a{1.0, 0.5, 0.4};
  const Pose2 b{2.0, -0.3, 0.2};
  const Eigen::Matrix3d Ca = Eigen::Vector3d(0.01, 0.02, 0.005).asDiagonal();
  const Eigen::Matrix3d Cb = Eigen::Vector3d(0.02, 0.01, 0.002).asDiagonal();
  const Eigen::Matrix3d predicted = composeCovariance(a, Ca, b, Cb);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n;
  const int N = 200000;
  std::vector<Eigen::Vector3d> xs;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int k = 0; k < N; ++k) {
    const Pose2 pa{a.x + 0.1 * n(rng), a.y + std::sqrt(0.02) * n(rng), a.yaw + std::sqrt(0.005) * n(rng)};
    const Pose2 pb{b.x + std::sqrt(0.02) * n(rng), b.y + 0.1 * n(rng), b.yaw + std::sqrt(0.002) * n(rng)};
    xs.push_back(compose(pa, pb).vector());
    mean += xs.back() / N;
  }
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& x : xs) cov += (x - mean) * (x - mean).transpose() / (N - 1);
  EXPECT_LT((cov - predicted).cwiseAbs().maxCoeff(), 0.1 * predicted.cwiseAbs().maxCoeff());
}

TEST(SamePlace, PositionAndWrappedYawUnderTheirBounds) {
  const PlaceBounds b{1.0, 0.5};
  EXPECT_TRUE(samePlace(Pose2{0.0, 0.0, 3.1}, Pose2{0.6, 0.6, -3.1}, b));  // 0.85 m, 0.08 rad across +-pi
  EXPECT_FALSE(samePlace(Pose2{0.0, 0.0, 0.0}, Pose2{0.8, 0.8, 0.0}, b));  // 1.13 m
  EXPECT_FALSE(samePlace(Pose2{0.0, 0.0, 0.0}, Pose2{0.0, 0.0, 0.6}, b));
  EXPECT_FALSE(samePlace(Pose2{0.0, 0.0, 0.0}, Pose2{1.0, 0.0, 0.0}, b));  // the bounds are open
  const Eigen::VectorXd mean = Eigen::Vector3d(2.0, 1.0, -3.0);
  EXPECT_TRUE(samePlace(mean, Pose2{2.3, 1.0, 3.0}.vector(), b));
}

}  // namespace
}  // namespace da_bsp
