// The raw odometry of the real CARMEN logs (paper/carmen_odometry.h): orebro's log has none (its ODOM
// lines echo the corrected poses), the four others have it; a log without it borrows their errors,
// so that its run moves as the robot did, with a real robot's odometry error.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "da_bsp_planner/paper/carmen_odometry.h"
#include "laser_fixtures.h"

namespace da_bsp {
namespace {

std::vector<CarmenScan> shared(const std::string& name) {
  return readCarmenLog(sharedPath("recordings/" + name + "-corrected.log.gz"));
}

std::vector<OdometryError> othersErrors() {
  std::vector<OdometryError> errors;
  for (const char* name : {"intel", "csail", "freiburg-101", "seattle"}) {
    const std::vector<OdometryError> e = odometryErrors(shared(name));
    errors.insert(errors.end(), e.begin(), e.end());
  }
  return errors;
}

TEST(CarmenOdometry, OrebroHasNoRawOdometryAndTheOthersDo) {
  SKIP_WITHOUT_SHARED_DATA();
  EXPECT_GT(stillOdometryShare(shared("orebro")), 0.9);
  for (const char* name : {"intel", "csail", "freiburg-101", "seattle"})
    EXPECT_LT(stillOdometryShare(shared(name)), 0.05) << name;
}

// The run of a log that borrows: it moves as the corrected poses do (its path length within 10%), its
// odometry is not the corrected poses (a real robot's error), and one seed gives one run.
TEST(CarmenOdometry, ALogWithoutOdometryBorrowsRealErrorsAndMoves) {
  SKIP_WITHOUT_SHARED_DATA();
  const std::vector<OdometryError> errors = othersErrors();
  std::vector<CarmenScan> log = shared("orebro");
  borrowOdometry(log, errors, 1);
  EXPECT_LT(stillOdometryShare(log), 0.05);
  double corrected = 0.0, odometry = 0.0, yaw_error = 0.0;
  for (std::size_t k = 1; k < log.size(); ++k) {
    const Pose2 c = between(log[k - 1].pose, log[k].pose), o = between(log[k - 1].pose, log[k].odometry);
    corrected += std::hypot(c.x, c.y);
    odometry += std::hypot(o.x, o.y);
    yaw_error += std::abs(wrapAngle(o.yaw - c.yaw));
  }
  EXPECT_NEAR(odometry / corrected, 1.0, 0.1);
  EXPECT_GT(yaw_error / (log.size() - 1), 0.005);  // [rad] per scan: not the corrected poses

  std::vector<CarmenScan> again = shared("orebro"), other = shared("orebro");
  borrowOdometry(again, errors, 1);
  borrowOdometry(other, errors, 2);
  std::size_t same = 0, differ = 0;
  for (std::size_t k = 1; k < log.size(); ++k) {
    same += again[k].odometry.x == log[k].odometry.x && again[k].odometry.yaw == log[k].odometry.yaw;
    differ += other[k].odometry.x != log[k].odometry.x;
  }
  EXPECT_EQ(same, log.size() - 1);
  EXPECT_GT(differ, log.size() / 2);
}

TEST(CarmenOdometry, NothingToBorrowIsRefused) {
  std::vector<CarmenScan> log(3);
  EXPECT_THROW(borrowOdometry(log, {}), std::invalid_argument);
}

}  // namespace
}  // namespace da_bsp
