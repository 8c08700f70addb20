// Is the laser where its tf says? A laser mounted elsewhere than declared (a tf 0.6 m off) leaves each
// scan explainable on its own: a global search finds the laser's place, and while the robot drives
// straight the tracker follows it, its base pose off by the error. A turn gives it away: the odometry
// turns the base, and the declared mount puts the laser (R - I) e away from where it went, beyond the
// scan matcher's reach, so the tracker is lost after turns. Across a turn the mount is observable: with
// the laser's pose before it (L1, a well-explained update), after it (L2) and the base's odometry
// motion between (rotation R, translation t), a laser at u in the base frame (the declared yaw phi) has
//   (R - I) u = R_phi R1^T (t2 - t1) - t.
// One turn of angle a pins u down to within the laser's error over 2 sin(a / 2); odometry that slipped
// in a turn fits some other u each time, and only a wrong tf fits the same u turn after turn
// (estimateMount's residuals).
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "da_bsp_planner/core/common/se2.h"

namespace da_bsp {

struct MountFit {
  Pose2 mount;             // base->laser whose prediction the scan after the turn fits best (the declared yaw)
  Pose2 laser_after;       // that prediction: the laser's pose after the turn
  double explained = 0.0;  // the scan's `explained` there (BeliefTracker's scale)
  double declared = 0.0;   // the same with the declared mount
};

// `laser_before`: the laser's pose on `floor` at the well-explained update before the turn; `motion`:
// the odometry's base motion since; `explained(base, floor)`: the scan after the turn's `explained` at
// a base pose, its returns placed by the declared mount. Mounts within 1 m of the declared one, and
// the predicted yaw within 0.1 rad (the odometry's own error over a turn).
MountFit fitMountAcrossTurn(const Pose2& declared, const Pose2& laser_before, int floor, const Pose2& motion,
                            const std::function<double(const Pose2&, int)>& explained);

// One turn's evidence on the mount (see above).
struct TurnObservation {
  Pose2 laser_before, laser_after;  // in the map
  Pose2 motion;                     // of the base, by the odometry
};
struct MountEstimate {
  Pose2 mount;                // the translation that explains the turns best (least squares), the declared yaw
  double worst_residual = 0;  // [m] of laser position, over the turns it used
  int turns = 0;              // the turns it used
};
// The mount at least `count` of the turns (each of 0.2 rad or more) agree on, each within `tolerance`
// [m] of laser position; nullopt when fewer do.
std::optional<MountEstimate> estimateMount(const std::vector<TurnObservation>& turns, double declared_yaw, int count,
                                           double tolerance);

}  // namespace da_bsp
