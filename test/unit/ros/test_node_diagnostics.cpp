// The node's /diagnostics status (node_diagnostics.h): what a user watching rqt_runtime_monitor sees.
#include <gtest/gtest.h>

#include <diagnostic_msgs/DiagnosticStatus.h>

#include <algorithm>
#include <random>
#include <string>

#include "da_bsp_planner/ros/node_diagnostics.h"
#include "laser_fixtures.h"
#include "test_helpers.h"

namespace da_bsp_ros {
namespace {

using da_bsp::Pose2;

std::string valueOf(const diagnostic_updater::DiagnosticStatusWrapper& s, const std::string& key) {
  for (const auto& kv : s.values)
    if (kv.key == key) return kv.value;
  return "(missing)";
}

// An upside-down laser read the right way up (its ranges reversed) raises the mount alarm (here at
// the first recovery: a belief in the corridor, the robot in an office); the status is then ERROR
// and names the mount used.
TEST(NodeDiagnostics, TheMountAlarmIsAnErrorNamingTheMount) {
  const da_bsp::TwoRoomsModels m;
  auto statusAfterOneRecovery = [&](int alarm_recoveries) {
    da_bsp::BeliefTrackerOptions o;
    o.mount_alarm_recoveries = alarm_recoveries;
    da_bsp::BeliefTracker tracker(m.events, m.motion, o);
    std::mt19937_64 rng(5);
    const Pose2 truth{3.0, 5.0, 0.5}, wrong{3.0, 1.5, 0.0};  // in office_a, its boxes to either side; in the corridor
    da_bsp::Gmm g;
    g.components = {da_bsp::makeComponent(1.0, wrong.vector(), Eigen::Vector3d(0.01, 0.01, 0.0025).asDiagonal(), 0)};
    tracker.setBelief(g);
    int recoveries = 0;
    for (int k = 0; k < 3; ++k) {
      da_bsp::LaserScan upside_down = da_bsp::noisyScan(m.laser, truth, 0, 0.01, rng);
      std::reverse(upside_down.ranges.begin(), upside_down.ranges.end());
      recoveries += tracker.onScan(m.laser, upside_down, Pose2{0.3 * k, 0.0, 0.0}).recovered;
    }
    EXPECT_EQ(recoveries, 1);
    NodeCounters c;
    c.mount = "frame laser at (0.100 m, 0.000 m, 0.000 rad)";
    diagnostic_updater::DiagnosticStatusWrapper s;
    fillInferenceStatus(c, tracker, da_bsp::LocalizationState::kLost, s);
    return s;
  };
  const auto alarmed = statusAfterOneRecovery(1), quiet = statusAfterOneRecovery(0);
  EXPECT_EQ(alarmed.level, diagnostic_msgs::DiagnosticStatus::ERROR) << alarmed.message;
  EXPECT_NE(alarmed.message.find("frame laser at (0.100 m"), std::string::npos) << alarmed.message;
  EXPECT_EQ(valueOf(alarmed, "mount suspect"), "True");
  EXPECT_EQ(valueOf(alarmed, "laser mount"), "frame laser at (0.100 m, 0.000 m, 0.000 rad)");
  EXPECT_EQ(quiet.level, diagnostic_msgs::DiagnosticStatus::OK) << quiet.message;
  EXPECT_EQ(valueOf(quiet, "mount suspect"), "False");
}

}  // namespace
}  // namespace da_bsp_ros
