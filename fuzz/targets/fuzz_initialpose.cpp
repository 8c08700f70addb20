// An initial pose (pose, x-y-yaw covariance) as the node receives it, through checkInitialPose, then
// set (narrow) or split by a global search (wide) as onInitialPose does, and one scan.
#include "fuzz_common.h"

#include "da_bsp_planner/core/belief/belief_io.h"
#include "da_bsp_planner/core/inference/input_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace da_bsp;
  da_bsp_fuzz::Models& m = da_bsp_fuzz::models();
  static const LaserScan scan = m.laser.expectedScan(Pose2{3.0, 1.8, 0.0}, 0);
  da_bsp_fuzz::Reader in{data, size};
  const Pose2 p = in.pose();
  Eigen::Matrix3d cov = in.covariance();
  const InitialPoseCheck check = checkInitialPose(m.world, 0, p, cov);
  if (!check.error.empty()) return 0;
  if (check.no_covariance) {
    const BeliefDefaults d;
    cov = Eigen::Vector3d(d.initial_sigma_xy * d.initial_sigma_xy, d.initial_sigma_xy * d.initial_sigma_xy,
                          d.initial_sigma_yaw * d.initial_sigma_yaw)
              .asDiagonal();
  }
  Component c;
  c.mean = p.vector();
  c.cov = cov;
  // One tracker for every input (its global search grids are built once), reset per input.
  static BeliefTracker tracker(m.events, m.motion, BeliefTrackerOptions());
  tracker.setInitialPose(c);  // the node's path: narrow, one component; wide, split by a global search
  tracker.onScan(m.laser, scan, Pose2{0.0, 0.0, 0.0});
  da_bsp_fuzz::requireValid(tracker.belief());
  return 0;
}
