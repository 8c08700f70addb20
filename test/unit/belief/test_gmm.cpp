#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "da_bsp_planner/core/belief/gmm.h"
#include "da_bsp_planner/core/belief/gmm_samples.h"
#include "da_bsp_planner/core/planning/planner.h"
#include "test_helpers.h"

namespace da_bsp {
namespace {

const StateSpace kPlane = StateSpace::euclidean(2);

Gmm threeComponents() {
  Gmm g;
  g.components = {makeComponent(0.6, Eigen::Vector2d(0, 0), Eigen::Matrix2d::Identity() * 0.1),
                  makeComponent(0.3, Eigen::Vector2d(3, 0), Eigen::Matrix2d::Identity() * 0.4),
                  makeComponent(0.1, Eigen::Vector2d(0, 4), Eigen::Matrix2d::Identity() * 0.2)};
  return g;
}

TEST(Gmm, NormalizeScalesToOneAndRejectsZeroSum) {
  Gmm g = threeComponents();
  for (auto& c : g.components) c.weight *= 7.0;
  normalize(g);
  EXPECT_TRUE(isValidBelief(g, 2));
  EXPECT_NEAR(g.components[0].weight, 0.6, 1e-12);
  for (auto& c : g.components) c.weight = 0.0;
  EXPECT_THROW(normalize(g), std::domain_error);
}

TEST(Gmm, PruneDropsLightComponentsAndRenormalises) {
  Gmm g = threeComponents();
  pruneRelative(g, 0.2);  // 0.1 < 0.2 * 0.6
  ASSERT_EQ(g.size(), 2u);
  EXPECT_TRUE(isValidBelief(g, 2));
  EXPECT_NEAR(g.components[0].weight, 0.6 / 0.9, 1e-12);
}

TEST(Gmm, MergeCombinesCloseComponentsByMomentMatching) {
  Gmm g;
  g.components = {makeComponent(0.5, Eigen::Vector2d(0.0, 0), Eigen::Matrix2d::Identity() * 0.5),
                  makeComponent(0.3, Eigen::Vector2d(0.2, 0), Eigen::Matrix2d::Identity() * 0.5),
                  makeComponent(0.2, Eigen::Vector2d(5.0, 0), Eigen::Matrix2d::Identity() * 0.5)};
  const Gaussian expected = collapse(Gmm{{g.components[0], g.components[1]}}, kPlane);
  mergeWithin(g, kPlane, 1.0);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_TRUE(isValidBelief(g, 2));
  EXPECT_NEAR(g.components[0].weight, 0.8, 1e-12);
  EXPECT_LT((g.components[0].mean - expected.mean).norm(), 1e-12);
  EXPECT_LT((g.components[0].cov - expected.cov).norm(), 1e-12);
}

TEST(Gmm, MergeNeverJoinsDifferentFloors) {
  Gmm g;
  g.components = {makeComponent(0.5, Eigen::Vector2d(0, 0), Eigen::Matrix2d::Identity(), 0),
                  makeComponent(0.5, Eigen::Vector2d(0, 0), Eigen::Matrix2d::Identity(), 1)};
  mergeWithin(g, kPlane, 100.0);
  EXPECT_EQ(g.size(), 2u);
  EXPECT_TRUE(isValidBelief(g, 2));
}

TEST(Gmm, CapKeepsTheHeaviest) {
  Gmm g = threeComponents();
  EXPECT_NEAR(capComponents(g, 1), 0.4, 1e-12);  // the weight dropped, for the diagnostics' pruned mass
  ASSERT_EQ(g.size(), 1u);
  EXPECT_DOUBLE_EQ(g.components[0].weight, 1.0);
  EXPECT_EQ(g.components[0].mean, Eigen::Vector2d(0, 0));
}

TEST(Gmm, CollapseMatchesTheMomentsOfSamples) {
  const Gmm g = threeComponents();
  const Gaussian c = collapse(g, kPlane);
  std::mt19937_64 rng(11);
  const int N = 400000;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  std::vector<Eigen::VectorXd> xs;
  for (int k = 0; k < N; ++k) {
    xs.push_back(sampleFrom(g, kPlane, rng));
    mean += xs.back() / N;
  }
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& x : xs) cov += (x - mean) * (x - mean).transpose() / (N - 1);
  EXPECT_LT((mean - c.mean).norm(), 0.01);
  EXPECT_LT((cov - c.cov).cwiseAbs().maxCoeff(), 0.03);
}

TEST(Gmm, CollapseAveragesYawOnTheShortArc) {
  Gmm g;
  g.components = {makeComponent(0.5, Eigen::Vector3d(0, 0, M_PI - 0.1), Eigen::Matrix3d::Identity() * 0.01),
                  makeComponent(0.5, Eigen::Vector3d(0, 0, -M_PI + 0.1), Eigen::Matrix3d::Identity() * 0.01)};
  const Gaussian c = collapse(g, StateSpace::se2());
  EXPECT_NEAR(std::abs(c.mean[2]), M_PI, 1e-9);
  EXPECT_NEAR(c.cov(2, 2), 0.01 + 0.01, 1e-9);  // spread of +-0.1 about pi, not about 0
}

TEST(Gmm, KlFromUniformAtItsExtremes) {
  EXPECT_NEAR(klFromUniform({0.25, 0.25, 0.25, 0.25}, 4), 0.0, 1e-15);
  EXPECT_NEAR(klFromUniform({1.0}, 4), std::log(4.0), 1e-15);
  EXPECT_NEAR(klFromUniform({1.0, 0.0, 0.0}, 3), std::log(3.0), 1e-15);
  Gmm one;
  one.components = {makeComponent(1.0, Eigen::Vector2d(0, 0), Eigen::Matrix2d::Identity())};
  EXPECT_EQ(klFromUniform(one), 0.0);
  EXPECT_NEAR(klFromUniform(threeComponents()), 0.6 * std::log(1.8) + 0.3 * std::log(0.9) + 0.1 * std::log(0.3), 1e-12);
  EXPECT_THROW(klFromUniform({0.5, 0.5}, 1), std::invalid_argument);
}

TEST(Gmm, WorstCovarianceHeaviestAndModes) {
  const Gmm g = threeComponents();
  EXPECT_EQ(worstCovariance(g).mean, Eigen::Vector2d(3, 0));
  EXPECT_EQ(heaviest(g).mean, Eigen::Vector2d(0, 0));
  EXPECT_EQ(modeCount(g), 3u);
  EXPECT_EQ(modeCount(g, 0.2), 2u);
}

TEST(Gmm, CheckRejectsBadComponentsByName) {
  Gmm g = threeComponents();
  g.components[1].cov(0, 0) = -1.0;
  try {
    checkGmm(g, 2);
    FAIL() << "a negative variance was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("component 1 covariance"), std::string::npos) << e.what();
  }
  g = threeComponents();
  g.components[2].mean[0] = std::nan("");
  EXPECT_THROW(checkGmm(g, 2), std::invalid_argument);
  EXPECT_THROW(checkGmm(threeComponents(), 3), std::invalid_argument);
  EXPECT_THROW(checkGmm(Gmm(), 2), std::invalid_argument);
}

// The particle cloud of a mixture: shared by weight (0.75 / 0.25 of 200: 150 and 50), each drawn
// about its own component on its floor, and the same cloud for the same seed.
TEST(GmmSamples, PosesAreSharedByWeightAndDrawnFromEachComponent) {
  Gmm g;
  g.components = {makeComponent(0.75, Eigen::Vector3d(1.0, 2.0, 0.5), Eigen::Vector3d(0.01, 0.04, 0.0025).asDiagonal(), 0),
                  makeComponent(0.25, Eigen::Vector3d(-5.0, 0.0, -3.0), Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal(), 2)};
  const std::vector<PoseSample> cloud = samplePoses(g, 200, 7);
  ASSERT_EQ(cloud.size(), 200u);
  int first = 0;
  double sx = 0.0, sy = 0.0;
  for (const PoseSample& s : cloud) {
    const bool near_first = std::hypot(s.pose.x - 1.0, s.pose.y - 2.0) < 1.0;
    EXPECT_EQ(s.floor, near_first ? 0 : 2);
    if (near_first) {
      ++first;
      sx += (s.pose.x - 1.0) * (s.pose.x - 1.0);
      sy += (s.pose.y - 2.0) * (s.pose.y - 2.0);
    } else {
      EXPECT_LT(std::hypot(s.pose.x + 5.0, s.pose.y), 1.0);
    }
  }
  EXPECT_EQ(first, 150);
  EXPECT_NEAR(std::sqrt(sx / first), 0.1, 0.03);  // its own spread: 0.1 m in x, 0.2 m in y
  EXPECT_NEAR(std::sqrt(sy / first), 0.2, 0.05);
  const std::vector<PoseSample> again = samplePoses(g, 200, 7);
  EXPECT_EQ(again.front().pose.x, cloud.front().pose.x);
  EXPECT_TRUE(samplePoses(Gmm(), 10, 1).empty());
}

}  // namespace
}  // namespace da_bsp
