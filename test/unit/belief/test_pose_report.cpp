// What pose and map->odom report: a real mode, the mixture's spread, no flip on a near-tie.
#include <gtest/gtest.h>

#include "da_bsp_planner/core/belief/pose_report.h"
#include "test_helpers.h"

namespace da_bsp {
namespace {

Gmm twoOffices(double wa) {
  Gmm g;
  const Eigen::Matrix3d tight = Eigen::Vector3d(0.02 * 0.02, 0.02 * 0.02, 0.01 * 0.01).asDiagonal();
  g.components = {makeComponent(wa, Eigen::Vector3d(3.0, 5.5, 1.2), tight),
                  makeComponent(1.0 - wa, Eigen::Vector3d(10.0, 5.5, 1.2), tight)};
  return g;
}

TEST(PoseReport, TwoModesReportTheirSpreadNotEitherModesSigma) {
  PoseReporter reporter;
  const PoseReport r = reporter.report(twoOffices(0.5003), std::nullopt, 0);
  EXPECT_NEAR(r.mean.x(), 3.0, 1e-9);      // a real mode, not the blend at 6.5
  EXPECT_GT(std::sqrt(r.cov(0, 0)), 3.0);  // 7 m apart at 0.5 / 0.5: 3.5 m about either mode
  EXPECT_LT(std::sqrt(r.cov(1, 1)), 0.05);
  EXPECT_EQ(reporter.state(r, false), LocalizationState::kAmbiguous);
  EXPECT_EQ(reporter.state(r, true), LocalizationState::kLost);
}

TEST(PoseReport, OneHeavyTightModeIsLocalized) {
  PoseReporter reporter;
  const PoseReport r = reporter.report(twoOffices(0.999), std::nullopt, 0);
  EXPECT_LT(std::sqrt(r.cov(0, 0)), 0.5);
  EXPECT_EQ(reporter.state(r, false), LocalizationState::kLocalized);
}

TEST(PoseReport, ANearTieDoesNotFlipTheReportedMode) {
  PoseReporter reporter;
  const PoseReport first = reporter.report(twoOffices(0.5003), std::nullopt, 0);
  ASSERT_NEAR(first.mean.x(), 3.0, 1e-9);
  // The other office now leads by 0.0006, then by 0.3: only the clear lead moves the report.
  const Pose2 previous = Pose2::fromVector(first.mean);
  EXPECT_NEAR(reporter.report(twoOffices(0.4997), previous, 0).mean.x(), 3.0, 1e-9);
  EXPECT_NEAR(reporter.report(twoOffices(0.35), previous, 0).mean.x(), 10.0, 1e-9);
}

TEST(PoseReport, ABeliefSharedByTwoFloorsHasAWideZ) {
  Gmm g = twoOffices(0.25);
  g.components[1].floor = 2;
  const std::vector<double> elevations{0.0, 3.0, 6.0};
  EXPECT_NEAR(floorVariance(g, elevations, 0), 0.75 * 36.0, 1e-9);  // 0.75 of it 6 m above floor 0
  EXPECT_NEAR(floorVariance(g, elevations, 2), 0.25 * 36.0, 1e-9);
  g.components[1].floor = 0;
  EXPECT_EQ(floorVariance(g, elevations, 0), 0.0);
}

TEST(PoseReport, TheShownFloorMovesOnlyOnAClearLead) {
  Gmm g = twoOffices(0.45);
  g.components[1].floor = 1;           // floor 1 leads, 0.55 / 0.45
  EXPECT_EQ(shownFloor(g, 2, -1), 1);  // none shown yet: the heaviest
  EXPECT_EQ(shownFloor(g, 2, 0), 0);   // a lead of 0.1 or less keeps floor 0
  g = twoOffices(0.3);
  g.components[1].floor = 1;
  EXPECT_EQ(shownFloor(g, 2, 0), 1);  // 0.7 / 0.3
  EXPECT_EQ(shownFloor(Gmm(), 2, 0), 0);
}

}  // namespace
}  // namespace da_bsp
