// The calibration's scoring: the claim it scores is the one the node's pose report makes.
#include <gtest/gtest.h>

#include <cmath>

#include "da_bsp_planner/paper/calibration.h"
#include "da_bsp_planner/paper/calibration_trials.h"

namespace da_bsp {
namespace {

Component at(double w, double x, double y, double sigma = 0.05) {
  Component c;
  c.weight = w;
  c.mean = Eigen::Vector3d(x, y, 0.0);
  c.cov = Eigen::Vector3d(sigma * sigma, sigma * sigma, 0.01).asDiagonal();
  return c;
}

// Two optima of one place (0.6 m apart, one holding the truth) and a look-alike 8 m away: the report
// claims the place at 0.8, and is right.
TEST(Calibration, ScoresThePoseReportsModeAtItsWeight) {
  Gmm g;
  g.components = {at(0.35, 0.0, 0.0), at(0.45, 0.6, 0.0), at(0.2, 8.0, 0.0)};
  CalibrationRecorder r;
  r.add(g, Pose2{0.1, 0.0, 0.0}, 0);
  const CalibrationSummary s = r.summary();
  ASSERT_EQ(s.trials, 1u);
  EXPECT_EQ(s.right, 1u);
  // One prediction at 0.8, right: its bin's mean confidence is the mode's weight, not the heaviest's 0.45.
  double confidence = -1.0;
  for (const ReliabilityBin& b : s.bins)
    if (b.count > 0) confidence = b.mean_confidence;
  EXPECT_NEAR(confidence, 0.8, 1e-9);
  EXPECT_NEAR(s.ece, 0.2, 1e-9);
}

// A global search whose cap dropped 0.3 of the mass: the node reports the mode at 0.7 of its share
// (track_report.h), and that is the claim scored.
TEST(Calibration, TheMassAGlobalSearchDroppedIsInNoClaim) {
  Gmm g;
  g.components = {at(1.0, 0.0, 0.0)};
  CalibrationRecorder r;
  r.add(g, Pose2{0.1, 0.0, 0.0}, 0, 0.3);
  const CalibrationSummary s = r.summary();
  EXPECT_EQ(s.right, 1u);
  EXPECT_NEAR(s.ece, 0.3, 1e-9);
  EXPECT_NEAR(s.mean_weight_on_truth, 0.7, 1e-9);
}

// The ECE's sampling noise: n claims at 0.5 that are right exactly half the time read
// |binomial(n, 0.5) / n - 0.5|, on average 0.5 sqrt(2 / (pi n)) (0.033 at 150 trials), a quarter of
// that at sixteen times the trials; certain claims have no noise.
TEST(Calibration, TheFloorIsTheECEOfExactlyCalibratedClaimsWithTheseTrials) {
  auto floorOf = [](int n, double w) {
    CalibrationRecorder r;
    Gmm g;
    g.components = {at(w, 0.0, 0.0), at(1.0 - w, 8.0, 0.0)};
    for (int k = 0; k < n; ++k) r.add(g, Pose2{k % 2 ? 0.1 : 8.1, 0.0, 0.0}, 0);
    return r.summary();
  };
  const CalibrationSummary few = floorOf(150, 0.5), many = floorOf(2400, 0.5), certain = floorOf(150, 1.0);
  EXPECT_NEAR(few.ece, 0.0, 1e-9);  // right in exactly half
  EXPECT_NEAR(few.ece_floor, 0.5 * std::sqrt(2.0 / (M_PI * 150)), 0.006);
  EXPECT_NEAR(many.ece_floor, few.ece_floor / 4, 0.003);
  EXPECT_EQ(certain.ece_floor, 0.0);
  // |N(0, 0.25 / n)| has its 95th percentile at 1.96 sigmas, 2.46 times its mean.
  EXPECT_NEAR(few.ece_floor_p95, 1.96 * 0.5 / std::sqrt(150.0), 0.012);
  EXPECT_EQ(certain.ece_floor_p95, 0.0);
}

// A hypothesis spread along a corridor holds a truth 2 m from its mean; a tight one does not.
TEST(Calibration, AHypothesisSpreadAlongACorridorHoldsTheTruthWithinItsSpread) {
  Component corridor = at(1.0, 0.0, 0.0);
  corridor.cov(0, 0) = 1.5 * 1.5;
  EXPECT_TRUE(holdsTruth(corridor, Pose2{2.0, 0.0, 0.0}, 0));
  EXPECT_FALSE(holdsTruth(corridor, Pose2{0.0, 1.5, 0.0}, 0));
  EXPECT_FALSE(holdsTruth(at(1.0, 0.0, 0.0), Pose2{2.0, 0.0, 0.0}, 0));
  EXPECT_FALSE(holdsTruth(corridor, Pose2{2.0, 0.0, 0.0}, 0, {1.0, 0.5, 0.9, 0.0}));
}

// A building's test scans are fewer than the trials asked: each is used once (its global
// localization would give the same claim again), spread over the run when there are more.
TEST(Calibration, TrialsUseEachScanOnceSpreadOverTheRun) {
  std::vector<TrialCase> scans;
  for (int k = 0; k < 69; ++k) scans.push_back({Pose2{static_cast<double>(k), 0.0, 0.0}, 0, LaserScan()});
  EXPECT_EQ(evenlyAtMost(scans, 400).size(), 69u);
  const std::vector<TrialCase> some = evenlyAtMost(scans, 10);
  ASSERT_EQ(some.size(), 10u);
  EXPECT_EQ(some.front().truth.x, 0.0);
  EXPECT_GE(some.back().truth.x, 60.0);
  for (std::size_t k = 1; k < some.size(); ++k) EXPECT_GT(some[k].truth.x, some[k - 1].truth.x);
}

}  // namespace
}  // namespace da_bsp
