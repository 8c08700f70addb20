#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "da_bsp_planner/core/inference/odometry_buffer.h"

namespace da_bsp {
namespace {

// A robot driving at 1 m/s while turning at 0.5 rad/s; odometry at 20 Hz stamped 50 ms after the
// scans' 10 Hz ticks (a real laser and its odometry are stamped tens of milliseconds apart).
Pose2 truth(double t) {
  return {t, 0.0, wrapAngle(0.5 * t)};
}

TEST(OdometryBuffer, AScanTakesThePoseOfItsOwnStamp) {
  OdometryBuffer buffer;
  double worst_newest = 0.0, worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double t_odom = 0.05 * k + 0.05;
    buffer.add(t_odom, truth(t_odom));
    if (k % 2 == 1) {
      const double t_scan = t_odom - 0.05;  // the scan of this tick, 50 ms before its odometry
      std::string why;
      const auto pose = buffer.at(t_scan, 0.5, &why);
      ASSERT_TRUE(pose) << why;
      worst = std::max(worst, std::hypot(pose->x - truth(t_scan).x, pose->y - truth(t_scan).y));
      EXPECT_NEAR(wrapAngle(pose->yaw - truth(t_scan).yaw), 0.0, 1e-9);
      // The newest message, as the node paired them before: 5 cm and 25 mrad off at 1 m/s.
      worst_newest = std::max(worst_newest, std::hypot(buffer.newestPose().x - truth(t_scan).x, 0.0));
    }
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(worst_newest, 0.05, 1e-9);
}

TEST(OdometryBuffer, YawIsInterpolatedAlongTheShorterArc) {
  OdometryBuffer buffer;
  buffer.add(1.0, {0.0, 0.0, M_PI - 0.1});
  buffer.add(2.0, {0.0, 0.0, -M_PI + 0.1});
  const auto pose = buffer.at(1.5, 0.5, nullptr);
  ASSERT_TRUE(pose);
  EXPECT_NEAR(std::abs(pose->yaw), M_PI, 1e-9);  // through pi, not through 0
}

TEST(OdometryBuffer, AScanOutsideWhatIsKeptIsRefusedWithTheReason) {
  OdometryBuffer buffer(10.0);
  std::string why;
  EXPECT_FALSE(buffer.at(1.0, 0.5, &why));
  EXPECT_EQ(why, "no odometry yet");
  for (int k = 0; k <= 300; ++k) buffer.add(0.1 * k + 1.0, {0.1 * k, 0.0, 0.0});  // to 31 s
  EXPECT_TRUE(buffer.at(31.4, 0.5, &why));  // within odom_tolerance past the newest: the newest
  EXPECT_FALSE(buffer.at(32.0, 0.5, &why));
  EXPECT_NE(why.find("odom_tolerance"), std::string::npos) << why;
  EXPECT_FALSE(buffer.at(5.0, 0.5, &why));  // 16 s behind the newest: no longer kept
  EXPECT_NE(why.find("older than the odometry kept"), std::string::npos) << why;
  buffer.add(20.0, {});  // older than the newest: ignored
  EXPECT_DOUBLE_EQ(buffer.newest(), 31.0);
}

}  // namespace
}  // namespace da_bsp
