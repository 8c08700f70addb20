#include <gtest/gtest.h>

#include <cstdio>

#include "da_bsp_planner/core/global_search.h"
#include "laser_fixtures.h"

namespace da_bsp {
namespace {

bool holds(const Gmm& g, const Pose2& truth, int floor, double tol_xy, double tol_yaw) {
  for (const Component& c : g.components)
    if (c.floor == floor && std::hypot(c.mean[0] - truth.x, c.mean[1] - truth.y) < tol_xy &&
        std::abs(wrapAngle(c.mean[2] - truth.yaw)) < tol_yaw)
      return true;
  return false;
}

TEST(GlobalSearch, FindsTheTruePoseOnWillow) {
  // 360-degree scans ray-cast at random free poses: the truth is among the K = 8 hypotheses (within
  // 0.3 m and 0.1 rad) in at least 80% of the trials.
  const World w = loadWorld(sourcePath("config/worlds/willow.yaml"));
  const LaserModel model(w, Pose2{}, makeScanLayout(360, -M_PI, M_PI - M_PI / 180, 0.05, 10.0), simulatedLaserOptions());
  std::mt19937_64 rng(21);
  int found = 0;
  const int trials = 20;
  for (int k = 0; k < trials; ++k) {
    const Pose2 truth = sampleFreePose(w, 0, rng, 0.5);
    const Gmm g = globalHypotheses(model, SceneEvents(w), noisyScan(model, truth, 0, 0.01, rng), GlobalSearchOptions()).belief;
    ASSERT_FALSE(g.empty());
    found += holds(g, truth, 0, 0.3, 0.1);
  }
  std::printf("[global] willow: true pose among the %d hypotheses in %d of %d trials\n",
              GlobalSearchOptions().max_hypotheses, found, trials);
  EXPECT_GE(found, trials * 8 / 10) << found << " of " << trials;
}

TEST(GlobalSearch, TwoIdenticalOfficesBothComeBack) {
  const World w = loadWorld(sourcePath("config/worlds/two_rooms.yaml"));
  const LaserModel model(w, Pose2{}, sickLayout(), simulatedLaserOptions());
  std::mt19937_64 rng(5);
  const Pose2 truth{3.0, 5.5, 1.2};  // inside office A, facing the back wall
  const Gmm g = globalHypotheses(model, SceneEvents(w), noisyScan(model, truth, 0, 0.01, rng), GlobalSearchOptions()).belief;
  const Pose2 twin{truth.x + 7.0, truth.y, truth.yaw};  // the same spot in office B
  ASSERT_TRUE(holds(g, truth, 0, 0.2, 0.05));
  ASSERT_TRUE(holds(g, twin, 0, 0.2, 0.05));
  double wa = 0, wb = 0;
  for (const Component& c : g.components) {
    if (std::hypot(c.mean[0] - truth.x, c.mean[1] - truth.y) < 0.2) wa = c.weight;
    if (std::hypot(c.mean[0] - twin.x, c.mean[1] - twin.y) < 0.2) wb = c.weight;
  }
  EXPECT_GT(wa, 0.2);
  EXPECT_GT(wb, 0.2);
}

}  // namespace
}  // namespace da_bsp
