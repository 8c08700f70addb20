#include <gtest/gtest.h>

#include <limits>

#include "da_bsp_planner/core/sim/diff_drive_sim.h"
#include "laser_fixtures.h"

namespace da_bsp {
namespace {

class Sim : public ::testing::Test {
 protected:
  World world = loadWorld(sourcePath("config/worlds/four_floors.yaml"));
  DiffDriveSim sim{world, sickLayout(), Pose2{0.1, 0.0, 0.0}, DiffDriveSimOptions(), Pose2{2.0, 0.0, 0.0}, 1};

  // Drives (v, w) for `seconds` at 200 Hz, commanding every step.
  void drive(double v, double w, double seconds, double* t) {
    for (int k = 0; k < static_cast<int>(seconds * 200); ++k) {
      sim.command(v, w, *t);
      sim.step(0.005, *t);
      *t += 0.005;
    }
  }
};

TEST_F(Sim, ScansAgreeWithTheCoreRayCaster) {
  DiffDriveSimOptions quiet;
  quiet.range_noise = 0.0;
  DiffDriveSim exact(world, sickLayout(), Pose2{0.1, 0.0, 0.0}, quiet, Pose2{5.0, 0.3, 0.2}, 2);
  const LaserScan scan = exact.scan();
  const auto expected = world.floors[2].raycaster->castScan(Pose2{5.0, 0.3, 0.2}, Pose2{0.1, 0.0, 0.0}, sickLayout());
  ASSERT_EQ(scan.ranges.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_EQ(scan.ranges[k], expected[k]) << k;
  // With noise: within 5 sigma of the ray caster wherever both return.
  const LaserScan noisy = sim.scan();
  const auto truth = world.floors[1].raycaster->castScan(sim.truth(), sim.baseToLaser(), sickLayout());
  for (std::size_t k = 0; k < truth.size(); ++k) {
    if (std::isfinite(noisy.ranges[k]) && std::isfinite(truth[k])) {
      EXPECT_NEAR(noisy.ranges[k], truth[k], 0.05);
    }
  }
}

TEST_F(Sim, RespectsSpeedAndAccelerationLimits) {
  double t = 0.0;
  bool clamped = false;
  EXPECT_TRUE(sim.command(50.0, -30.0, t, &clamped));
  EXPECT_TRUE(clamped);
  sim.step(0.1, t);
  EXPECT_NEAR(sim.linearVelocity(), 0.05, 1e-12);  // 0.5 m/s^2 for 0.1 s
  EXPECT_NEAR(sim.angularVelocity(), -0.175, 1e-12);
  drive(50.0, 0.0, 3.0, &t);
  EXPECT_NEAR(sim.linearVelocity(), 0.75, 1e-12);
  std::string why;
  EXPECT_FALSE(sim.command(std::nan(""), 0.0, t, nullptr, &why));
  EXPECT_FALSE(why.empty());
  EXPECT_FALSE(sim.command(0.1, std::numeric_limits<double>::infinity(), t));
}

TEST_F(Sim, StopsWithoutCommands) {
  double t = 0.0;
  drive(0.5, 0.0, 2.0, &t);
  EXPECT_GT(sim.linearVelocity(), 0.4);
  for (int k = 0; k < 400; ++k) sim.step(0.005, t += 0.005);  // no command for 2 s
  EXPECT_EQ(sim.linearVelocity(), 0.0);
}

TEST_F(Sim, NeverDrivesThroughAWall) {
  double t = 0.0;
  drive(0.0, 1.0, M_PI / 2.0 + 0.25, &t);  // turn to face the left wall (+y) and accelerate into it
  drive(0.75, 0.0, 10.0, &t);
  EXPECT_TRUE(sim.bumped());
  EXPECT_LT(sim.truth().y, 1.5 - sim.options().robot_radius + 0.05);
  EXPECT_TRUE(world.floors[1].map->isFree({sim.truth().x, sim.truth().y}));
}

TEST_F(Sim, OdometryIntegratesToTheTruthWithinTheNoise) {
  double t = 0.0;
  const Pose2 start = sim.truth();
  drive(0.5, 0.0, 8.0, &t);
  drive(0.3, 0.4, 3.0, &t);
  const Pose2 truth = between(start, sim.truth());
  const Pose2 odom = sim.odometry();  // starts at the origin
  const double travelled = std::hypot(truth.x, truth.y);
  EXPECT_GT(travelled, 3.0);
  // Drift (1% scale, 0.005 rad/m) and noise (2%): a few percent of the distance.
  EXPECT_LT(std::hypot(odom.x - truth.x, odom.y - truth.y), 0.06 * travelled);
  EXPECT_LT(std::abs(wrapAngle(odom.yaw - truth.yaw)), 0.1);
  EXPECT_GT(std::hypot(odom.x - truth.x, odom.y - truth.y), 0.0);  // it does drift
}

TEST_F(Sim, TeleportMovesOrSaysWhyNot) {
  std::string why;
  EXPECT_TRUE(sim.teleport(Pose2{10.0, -0.5, 1.0}, 3, &why)) << why;
  EXPECT_EQ(sim.floor(), 3);
  EXPECT_EQ(sim.truth().x, 10.0);
  EXPECT_FALSE(sim.teleport(Pose2{10.0, 1.5, 0.0}, 3, &why));  // in the wall
  EXPECT_NE(why.find("not free"), std::string::npos);
  EXPECT_FALSE(sim.teleport(Pose2{10.0, 0.0, 0.0}, 7, &why));
  EXPECT_NE(why.find("unknown floor"), std::string::npos);
  EXPECT_FALSE(sim.teleport(Pose2{std::nan(""), 0.0, 0.0}, 0, &why));
  EXPECT_EQ(sim.floor(), 3);  // a refused teleport changes nothing
  EXPECT_EQ(sim.truth().x, 10.0);
}

TEST_F(Sim, DeterministicForASeed) {
  DiffDriveSim a(world, sickLayout(), Pose2{}, DiffDriveSimOptions(), Pose2{2.0, 0.0, 0.0}, 0);
  DiffDriveSim b(world, sickLayout(), Pose2{}, DiffDriveSimOptions(), Pose2{2.0, 0.0, 0.0}, 0);
  for (int k = 0; k < 300; ++k) {
    a.command(0.4, 0.2, k * 0.01);
    b.command(0.4, 0.2, k * 0.01);
    a.step(0.01, k * 0.01);
    b.step(0.01, k * 0.01);
  }
  EXPECT_EQ(a.odometry().x, b.odometry().x);
  EXPECT_EQ(a.scan().ranges, b.scan().ranges);
}

}  // namespace
}  // namespace da_bsp
