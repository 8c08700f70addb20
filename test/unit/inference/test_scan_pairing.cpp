#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "da_bsp_planner/core/inference/scan_pairing.h"

namespace da_bsp {
namespace {

constexpr double kTolerance = 0.5, kTimeout = 1.0;

StampedScan scanAt(double t) {
  StampedScan s;
  s.stamp_ns = std::llround(t * 1e9);
  return s;
}

// A robot at 1 m/s along x, odometry at 20 Hz.
Pose2 at(double t) {
  return {t, 0.0, 0.0};
}

TEST(ScanPairing, AScanAheadOfTheOdometryWaitsForItsOwnStamp) {
  ScanPairing pairing(kTolerance, kTimeout);
  EXPECT_FALSE(pairing.addOdometry(1.0, at(1.0), false));
  // The laser is stamped 30 ms before the odometry of the same instant: the scan waits.
  EXPECT_TRUE(pairing.addScan(scanAt(1.02)).empty());
  EXPECT_FALSE(pairing.addOdometry(1.01, at(1.01), false));  // still before the scan's stamp
  const std::optional<PairedScan> paired = pairing.addOdometry(1.05, at(1.05), false);
  ASSERT_TRUE(paired);
  ASSERT_TRUE(paired->odom) << paired->why;
  EXPECT_NEAR(paired->odom->x, 1.02, 1e-9);  // interpolated, not the newest message's 1.05
  EXPECT_EQ(paired->scan.stamp_ns, 1020000000);
}

TEST(ScanPairing, ASecondScanSendsTheWaitingOneOnWithTheNewestOdometry) {
  ScanPairing pairing(kTolerance, kTimeout);
  pairing.addOdometry(1.0, at(1.0), false);
  EXPECT_TRUE(pairing.addScan(scanAt(1.1)).empty());
  const std::vector<PairedScan> ready = pairing.addScan(scanAt(1.2));
  ASSERT_EQ(ready.size(), 1u);  // the first, with the newest odometry (0.1 s past it); the second waits
  EXPECT_EQ(ready[0].scan.stamp_ns, 1100000000);
  ASSERT_TRUE(ready[0].odom);
  EXPECT_NEAR(ready[0].odom->x, 1.0, 1e-9);
  const std::optional<PairedScan> second = pairing.addOdometry(1.25, at(1.25), false);
  ASSERT_TRUE(second && second->odom);
  EXPECT_NEAR(second->odom->x, 1.2, 1e-9);
}

TEST(ScanPairing, SilentOdometryPastTheTimeoutReportsItsGapUntilOdometryComes) {
  ScanPairing pairing(kTolerance, kTimeout);
  pairing.addOdometry(1.0, at(1.0), false);
  std::vector<double> gaps, last;
  for (double t = 1.3; t < 4.0; t += 0.5) {  // scans at 2 Hz, no odometry after 1.0 s
    for (const PairedScan& p : pairing.addScan(scanAt(t))) {
      gaps.push_back(p.gap);
      last.push_back(p.last_gap);
      if (p.scan.stamp() > 1.0 + kTolerance) {
        EXPECT_FALSE(p.odom);
      }
    }
  }
  // 1.3 (waits) 1.8 2.3 2.8 3.3 3.8: the ones sent on are 1.3 .. 3.3, each by the next.
  ASSERT_EQ(gaps.size(), 5u);
  EXPECT_DOUBLE_EQ(gaps[0], 0.0);  // 1.3: within the tolerance, paired
  EXPECT_DOUBLE_EQ(gaps[1], 0.0);  // 1.8: not paired, silent 0.8 s: within the timeout
  EXPECT_NEAR(gaps[2], 1.3, 1e-9);
  EXPECT_NEAR(gaps[4], 2.3, 1e-9);
  EXPECT_NEAR(last[4], 1.8, 1e-9);  // the motion missed since the last report is the difference
  EXPECT_NEAR(pairing.gap(), 2.3, 1e-9);
  pairing.addOdometry(4.0, at(4.0), false);
  EXPECT_DOUBLE_EQ(pairing.gap(), 0.0);
}

TEST(ScanPairing, NoScanIsWeighedAcrossAnOdometryJump) {
  ScanPairing pairing(kTolerance, kTimeout);
  pairing.addOdometry(1.0, at(1.0), false);
  pairing.addOdometry(1.1, at(1.1), false);
  pairing.addOdometry(1.2, {50.0, 0.0, 0.0}, true);  // the odometry frame moved
  const std::vector<PairedScan> ready = pairing.addScan(scanAt(1.15));
  ASSERT_EQ(ready.size(), 1u);
  EXPECT_FALSE(ready[0].odom);  // between the two sides of the jump: no pose for it
  EXPECT_FALSE(ready[0].why.empty());
}

TEST(ScanPairing, ResetForgetsTheOdometryAndTheWaitingScan) {
  ScanPairing pairing(kTolerance, kTimeout);
  pairing.addOdometry(1.0, at(1.0), false);
  pairing.addScan(scanAt(1.1));
  pairing.reset();
  EXPECT_FALSE(pairing.hasOdometry());
  EXPECT_FALSE(pairing.addOdometry(0.5, at(0.5), false));  // the scan before the reset is gone
}

}  // namespace
}  // namespace da_bsp
