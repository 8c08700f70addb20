// An initial pose (pose, x-y-yaw covariance) as the node receives it, through checkInitialPose, then
// set (narrow) or split by a global search (wide) as onInitialPose does, and one scan.
#include "fuzz_common.h"

#include <Eigen/Eigenvalues>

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
  if (check.no_covariance) cov = Eigen::Vector3d(0.09, 0.09, 0.01).asDiagonal();
  Component c;
  c.mean = p.vector();
  c.cov = cov;
  // One tracker for every input (its global search grids are built once), reset per input.
  static BeliefTracker tracker(m.events, m.motion, BeliefTrackerOptions());
  const double sigma_xy =
      std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cov.topLeftCorner<2, 2>()).eigenvalues().maxCoeff());
  if (sigma_xy > 1.0 || std::sqrt(cov(2, 2)) > 0.5) {
    tracker.clear();
    tracker.requestGlobalLocalization(c);
  } else {
    Gmm g;
    g.components = {c};
    tracker.setBelief(g);
  }
  tracker.onScan(m.laser, scan, Pose2{0.0, 0.0, 0.0});
  da_bsp_fuzz::requireValid(tracker.belief());
  return 0;
}
