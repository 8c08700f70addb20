// Odometry messages as the node receives them (pose, x-y-yaw covariance, time since the last),
// through checkOdometry and checkOdometryStep, the accepted ones driving the BeliefTracker as the
// node does (a jump is a kidnap).
#include "fuzz_common.h"

#include "da_bsp_planner/core/inference/input_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace da_bsp;
  da_bsp_fuzz::Models& m = da_bsp_fuzz::models();
  static const LaserScan scan = m.laser.expectedScan(Pose2{3.0, 1.8, 0.0}, 0);
  da_bsp_fuzz::Reader in{data, size};
  // One tracker for every input (its global search grids are built once), reset per input.
  static BeliefTracker tracker(m.events, m.motion, BeliefTrackerOptions());
  tracker.setBelief(da_bsp_fuzz::startBelief());
  std::optional<Pose2> last;
  for (int k = 0; k < 4 && in.left() > 0; ++k) {
    const Pose2 p = in.pose();
    const Eigen::Matrix3d cov = in.covariance();
    const double dt = in.next<double>();
    if (!checkOdometry(p, cov).empty()) continue;
    if (last && !checkOdometryStep(*last, p, dt, 0.5, 3.0).empty()) tracker.reportKidnap();
    last = p;
    tracker.onScan(m.laser, scan, p);
    da_bsp_fuzz::requireValid(tracker.belief());
  }
  return 0;
}
