#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "da_bsp_planner/core/inference/mount_check.h"

namespace da_bsp {
namespace {

// The laser's poses before and after a base motion, for a laser at `mount`.
TurnObservation turn(const Pose2& base_before, const Pose2& motion, const Pose2& mount) {
  return {compose(base_before, mount), compose(compose(base_before, motion), mount), motion};
}

TEST(MountCheck, TurnsGiveTheMountTheLaserIsAt) {
  const Pose2 truth{0.1, -0.05, 0.0};
  std::mt19937_64 rng(2);
  std::normal_distribution<double> cm(0.0, 0.01);
  std::vector<TurnObservation> turns;
  for (const double yaw : {0.3, -0.5, 0.8, -0.25}) {
    TurnObservation t = turn(Pose2{3.0 * yaw, 2.0, yaw}, Pose2{0.2, 0.0, yaw}, truth);
    t.laser_after.x += cm(rng);  // the matcher's centimetre
    t.laser_after.y += cm(rng);
    turns.push_back(t);
  }
  const auto e = estimateMount(turns, 0.0, 3, 0.1);
  ASSERT_TRUE(e);
  EXPECT_NEAR(e->mount.x, truth.x, 0.05);
  EXPECT_NEAR(e->mount.y, truth.y, 0.05);
  EXPECT_EQ(e->turns, 4);
}

TEST(MountCheck, TurnsThatAgreeOnNoMountGiveNone) {
  // Each turn as a laser at another place would give it (odometry that slipped differently each time).
  std::vector<TurnObservation> turns;
  const std::vector<Pose2> mounts{{0.6, 0.0, 0.0}, {-0.4, 0.3, 0.0}, {0.1, -0.6, 0.0}, {0.0, 0.5, 0.0}};
  for (std::size_t k = 0; k < mounts.size(); ++k)
    turns.push_back(turn(Pose2{1.0 * k, 0.0, 0.2 * k}, Pose2{0.1, 0.0, k % 2 ? 0.5 : -0.5}, mounts[k]));
  EXPECT_FALSE(estimateMount(turns, 0.0, 3, 0.1));
}

TEST(MountCheck, ATurnThatMissesIsDroppedAndSmallTurnsAreNoEvidence) {
  const Pose2 truth{0.7, 0.0, 0.0};
  std::vector<TurnObservation> turns{turn({0, 0, 0}, {0.2, 0, 0.5}, truth), turn({1, 0, 1}, {0.2, 0, -0.6}, truth),
                                     turn({2, 1, 2}, {0.1, 0, 0.4}, truth), turn({3, 1, 0}, {0.2, 0, 0.5}, {0, 0.5, 0})};
  const auto e = estimateMount(turns, 0.0, 3, 0.1);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->turns, 3);
  EXPECT_NEAR(e->mount.x, 0.7, 1e-6);
  // Turns below 0.2 rad pin the mount down too loosely to count.
  const std::vector<TurnObservation> straight{turn({0, 0, 0}, {0.3, 0, 0.1}, truth), turn({1, 0, 1}, {0.3, 0, -0.1}, truth),
                                              turn({2, 1, 2}, {0.3, 0, 0.05}, truth)};
  EXPECT_FALSE(estimateMount(straight, 0.0, 3, 0.1));
}

}  // namespace
}  // namespace da_bsp
