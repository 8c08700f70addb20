// What the node says of a BeliefTracker's belief after each scan, ROS-free so that the node and the
// whole-run evaluation (paper/whole_run.h) say exactly the same: the reported mode (pose_report.h,
// with hysteresis) with the places the mixture does not hold taken off its weight, the localization
// state, and map->odom = map->base of the reported mode * (odom->base at the last update)^-1
// (REP-105), whose mode is the incumbent of the next report.
#pragma once

#include <optional>

#include "da_bsp_planner/core/belief/pose_report.h"
#include "da_bsp_planner/core/inference/belief_tracker.h"

namespace da_bsp {

struct TrackReport {
  PoseReport pose;  // weight: the mode's share of the whole belief, unrepresented weight included
  LocalizationState state = LocalizationState::kUninitialized;
  std::optional<Pose2> map_to_odom;  // empty until the tracker has an odometry reference
};

class TrackReporter {
 public:
  explicit TrackReporter(PoseReportOptions options = PoseReportOptions()) : reporter_(options) {}
  // The report of the tracker's belief; throws std::invalid_argument when it has none.
  TrackReport report(const BeliefTracker& tracker);
  // A new belief (a global localization, a user's pose): no incumbent mode.
  void reset() { map_to_odom_.reset(); }
  const std::optional<Pose2>& mapToOdom() const { return map_to_odom_; }
  const PoseReportOptions& options() const { return reporter_.options(); }

 private:
  PoseReporter reporter_;
  std::optional<Pose2> map_to_odom_;
  int floor_ = 0;
};

}  // namespace da_bsp
