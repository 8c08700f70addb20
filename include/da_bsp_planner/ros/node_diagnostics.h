// The planner node's /diagnostics, on diagnostic_updater (the ROS standard: status "<node>:
// inference", hardware id, ~diagnostic_period): what it took in, dropped and why, what the belief
// did, and how long updates take. The node counts into NodeCounters under its own mutex; the status
// is filled from them under it.
#pragma once

#include <diagnostic_updater/DiagnosticStatusWrapper.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "da_bsp_planner/core/belief/pose_report.h"
#include "da_bsp_planner/core/inference/belief_tracker.h"

namespace da_bsp_ros {

struct NodeCounters {
  std::size_t scans = 0, updates = 0, dropped = 0, rejected_updates = 0, callback_errors = 0;
  std::size_t global_searches = 0;  // scans whose step ran the global search (requested, lost, re-search)
  std::size_t recoveries = 0, odom_jumps = 0, time_jumps = 0, laser_changes = 0;
  std::string last_drop;
  std::string amcl_ignored;          // AMCL's parameters set and ignored (readAmclNames)
  std::string mount;                 // the laser's frame and mount the model declares
  bool mount_suspect = false;        // after the last step (its rise is logged)
  double last_search_s = 0.0;        // [s] of wall time the last global search took
  double pruned_mass = 0.0;          // weight the last update pruned, before renormalising
  double explained = 0.0;            // the last scan's (BeliefTracker)
  double repeated_share = 0.0;       // of the last update's returns, seen before: not in the weights
  double global_dropped_mass = 0.0;  // weight the last global localization's cap dropped
  double odom_gap = 0.0;             // [s] of no usable odometry while scans came (0: none)
  double last_update_ms = 0.0;

  void addUpdate(double ms);
  // What a scan's step did to `tracker` (`search_s`: the step's wall time when it ran a global
  // search), with its log lines; the caller holds the node's mutex.
  void countStep(const da_bsp::TrackStep& step, const da_bsp::BeliefTracker& tracker, double search_s, int global_hypotheses);
  // The p-th percentile (0-100) of the last updates' durations [ms]; 0 before the first.
  double updatePercentile(double p) const;

 private:
  std::vector<double> update_ms_;  // the last 1000 to 2000 updates' durations
};

// The node's diagnostic_updater: `~diagnostic_period` checked (outside (0, 3600] s start-up stops
// naming it), one status "inference" filled by `fill`, sent on a wall timer so that it goes on while a
// bag's /clock stands still (the Updater's own period is on ROS time).
class NodeDiagnostics {
 public:
  NodeDiagnostics(ros::NodeHandle nh, ros::NodeHandle pnh,
                  std::function<void(diagnostic_updater::DiagnosticStatusWrapper&)> fill);

 private:
  ros::NodeHandle nh_;  // the timer's (it lives as long as a handle it was made from)
  diagnostic_updater::Updater updater_;
  ros::WallTimer timer_;
};

// The "inference" status: OK while running, WARN with no belief or no usable odometry, ERROR when the
// scans fit no place for the laser's mount (BeliefTracker::mountSuspect), every counter.
void fillInferenceStatus(const NodeCounters& counters, const da_bsp::BeliefTracker& tracker, da_bsp::LocalizationState state,
                         diagnostic_updater::DiagnosticStatusWrapper& status);

}  // namespace da_bsp_ros
