// Is the laser where its tf says? A laser mounted elsewhere than declared (a tf 0.6 m off) leaves each
// scan explainable on its own: a global search finds the laser's place, and while the robot drives
// straight the tracker follows it, its base pose off by the error. A turn gives it away: the odometry
// turns the base, and the declared mount puts the laser (R - I) e away from where it went, beyond the
// scan matcher's reach, so the tracker is lost after turns. Across a turn the mount is observable: the
// laser's pose before it (a well-explained update) and the odometry predict the laser's pose after it
// for every mount, and the scan after it fits the map at the true one. Odometry that slipped in one
// turn fits some other mount; only a wrong tf fits the same one turn after turn (agreedMount).
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "da_bsp_planner/core/common/se2.h"

namespace da_bsp {

struct MountFit {
  Pose2 mount;             // base->laser whose prediction the scan after the turn fits best (the declared yaw)
  double explained = 0.0;  // the scan's `explained` there (BeliefTracker's scale)
  double declared = 0.0;   // the same with the declared mount
};

// `laser_before`: the laser's pose on `floor` at the well-explained update before the turn; `motion`:
// the odometry's base motion since; `explained(base, floor)`: the scan after the turn's `explained` at
// a base pose, its returns placed by the declared mount. Mounts within 1 m of the declared one, and
// the predicted yaw within 0.1 rad (the odometry's own error over a turn).
MountFit fitMountAcrossTurn(const Pose2& declared, const Pose2& laser_before, int floor, const Pose2& motion,
                            const std::function<double(const Pose2&, int)>& explained);

// The mount at least `count` of `fits` agree on (each within `agree` [m] of their median), or nullopt.
std::optional<Pose2> agreedMount(const std::vector<Pose2>& fits, int count, double agree);

}  // namespace da_bsp
