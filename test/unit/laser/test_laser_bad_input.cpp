// Bad laser input: each case gives a clear error or a "no information" result, never a crash or a
// non-finite output.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "da_bsp_planner/core/inference/association.h"
#include "da_bsp_planner/core/laser/global_search.h"
#include "da_bsp_planner/core/world/scene_events.h"
#include "laser_fixtures.h"
#include "test_helpers.h"

namespace da_bsp {
namespace {

class LaserBadInput : public ::testing::Test {
 protected:
  World world = loadWorld(sourcePath("config/worlds/two_rooms.yaml"));
  LaserModel model{world, Pose2{}, sickLayout(), LaserModelOptions()};
  SceneEvents events{world};
  Gmm prior = [] {
    Gmm g;
    g.components = {makeComponent(1.0, Eigen::Vector3d(3.0, 5.5, 1.2), Eigen::Vector3d(0.04, 0.04, 0.01).asDiagonal())};
    return g;
  }();
  LaserScan good = model.expectedScan(Pose2{3.0, 5.5, 1.2}, 0);

  // The update keeps the belief valid; `informative` says whether the scan was used.
  UpdateResult run(const LaserScan& scan) {
    const auto z = model.bind(scan);
    const UpdateResult r = update(prior, *z, events, StateSpace::se2(), UpdateOptions());
    EXPECT_TRUE(isValidBelief(r.posterior, 3));
    return r;
  }
};

// The node rebuilds its model when the laser it sees is another: a moved mount or another layout.
TEST_F(LaserBadInput, AModelIsForItsMountAndLayoutOnly) {
  EXPECT_TRUE(model.isFor(Pose2{}, sickLayout()));
  EXPECT_TRUE(model.isFor(Pose2{0.0005, 0.0, 2.0 * M_PI}, sickLayout()));  // within 1 mm, the same yaw
  EXPECT_FALSE(model.isFor(Pose2{0.6, 0.0, 0.0}, sickLayout()));
  EXPECT_FALSE(model.isFor(Pose2{0.0, 0.0, 0.01}, sickLayout()));
  LaserScan other = sickLayout();
  other.range_max = 30.0;
  EXPECT_FALSE(model.isFor(Pose2{}, other));
  other = sickLayout();
  other.ranges.pop_back();
  EXPECT_FALSE(model.isFor(Pose2{}, other));
}

// docs/bad_input.md: a scan whose limits and readings are absurd but finite
// (range_max 3e38, every range 1e30) once crashed the node (SIGSEGV).
TEST_F(LaserBadInput, AScanOfAbsurdlyFarReadingsIsRefusedOrHarmless) {
  LaserScan scan = good;
  scan.range_max = 3e38f;
  for (float& r : scan.ranges) r = 1e30f;
  EXPECT_NE(checkScan(scan).find("range_max"), std::string::npos) << checkScan(scan);
  EXPECT_FALSE(model.bind(scan)->error().empty());
  const UpdateResult r = run(scan);
  EXPECT_FALSE(r.informative);
  scan.range_max = 999.0f;  // within the bound: readings beyond range_max are no returns
  EXPECT_TRUE(checkScan(scan).empty());
  EXPECT_FALSE(run(scan).informative);
}

TEST_F(LaserBadInput, NanAndInfRangesAreNoReturn) {
  LaserScan scan = good;
  for (std::size_t k = 0; k < scan.ranges.size(); k += 2) scan.ranges[k] = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t k = 1; k < scan.ranges.size(); k += 4) scan.ranges[k] = std::numeric_limits<float>::infinity();
  EXPECT_TRUE(run(scan).informative);  // the remaining quarter still localises
  for (float& r : scan.ranges) r = std::numeric_limits<float>::quiet_NaN();
  const UpdateResult r = run(scan);
  EXPECT_FALSE(r.informative);
  EXPECT_EQ(r.posterior.components[0].mean, prior.components[0].mean);
}

TEST_F(LaserBadInput, EmptyScanAndBadMetadataAreRejectedWithAReason) {
  LaserScan empty = good;
  empty.ranges.clear();
  EXPECT_NE(checkScan(empty).find("no ranges"), std::string::npos);
  EXPECT_FALSE(run(empty).informative);
  LaserScan mismatch = good;
  mismatch.ranges.resize(100);
  EXPECT_NE(checkScan(mismatch).find("angles imply"), std::string::npos) << checkScan(mismatch);
  EXPECT_FALSE(model.bind(mismatch)->error().empty());
  EXPECT_FALSE(run(mismatch).informative);
  LaserScan limits = good;
  std::swap(limits.range_min, limits.range_max);
  EXPECT_NE(checkScan(limits).find("range_min"), std::string::npos);
  EXPECT_FALSE(run(limits).informative);
  LaserScan nan_angle = good;
  nan_angle.angle_increment = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(checkScan(nan_angle).empty());
  EXPECT_THROW(globalHypotheses(model, events, empty, GlobalSearchOptions()), std::invalid_argument);
}

// A scan of open space (a few returns, the rest beyond range: mac_1st_floor's hall) informs no
// hypothesis; it is not one that no place explains, and the message says which (the tracker's log
// and /diagnostics show it).
TEST_F(LaserBadInput, AScanWithTooFewReturnsSaysSo) {
  LaserScan scan = good;
  int kept = 0;
  for (std::size_t k = 0; k < scan.ranges.size(); ++k)
    if (std::isfinite(scan.ranges[k]) && kept < model.matcher().options().min_returns - 1)
      ++kept;
    else
      scan.ranges[k] = std::numeric_limits<float>::infinity();
  const UpdateResult r = run(scan);
  EXPECT_FALSE(r.informative);
  EXPECT_NE(r.message.find("too few returns"), std::string::npos) << r.message;
  EXPECT_EQ(r.posterior.components[0].mean, prior.components[0].mean);
}

TEST_F(LaserBadInput, OutOfRangeReadingsAreNoReturn) {
  LaserScan scan = good;
  for (float& r : scan.ranges) r = static_cast<float>(scan.range_max + 5.0);
  EXPECT_FALSE(run(scan).informative);
  for (float& r : scan.ranges) r = -1.0f;
  EXPECT_FALSE(run(scan).informative);
}

TEST_F(LaserBadInput, APoseOutsideTheMapStaysFinite) {
  const auto z = model.bind(good);
  const double ll = z->logLikelihood(Eigen::Vector3d(-50.0, 300.0, 0.0), 0);
  EXPECT_TRUE(std::isfinite(ll));
  EXPECT_LT(ll, z->logLikelihood(Eigen::Vector3d(3.0, 5.5, 1.2), 0));
  Gmm far = prior;
  far.components[0].mean = Eigen::Vector3d(-50.0, 300.0, 0.0);
  const UpdateResult r = update(far, *z, events, StateSpace::se2(), UpdateOptions());
  EXPECT_TRUE(isValidBelief(r.posterior, 3));
  EXPECT_FALSE(r.informative);  // no scene is observable from there
  const LaserScan outside = model.expectedScan(Pose2{-50.0, 300.0, 0.0}, 0);
  for (float v : outside.ranges) EXPECT_TRUE(std::isinf(v));
}

}  // namespace
}  // namespace da_bsp
