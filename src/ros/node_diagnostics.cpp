#include "da_bsp_planner/ros/node_diagnostics.h"

#include <diagnostic_msgs/DiagnosticStatus.h>

#include <algorithm>
#include <stdexcept>

namespace da_bsp_ros {

NodeDiagnostics::NodeDiagnostics(ros::NodeHandle nh, ros::NodeHandle pnh,
                                 std::function<void(diagnostic_updater::DiagnosticStatusWrapper&)> fill)
    : nh_(nh), updater_(nh, pnh) {
  if (const double period = updater_.getPeriod(); !(period > 0.0 && period <= 3600.0))
    throw std::invalid_argument("diagnostic_period " + std::to_string(period) + " s: must be in (0, 3600]");
  updater_.setHardwareID("none");
  updater_.add("inference", std::move(fill));
  timer_ = nh_.createWallTimer(ros::WallDuration(updater_.getPeriod()), [this](const ros::WallTimerEvent&) {
    // A /clock at the end of ROS time (secs 2^32 - 1) puts the Updater's next time out of range: that
    // report is skipped, and the timer goes on to the next.
    try {
      updater_.force_update();
    } catch (const std::runtime_error& e) {
      ROS_WARN_THROTTLE(2.0, "da_bsp_planner: /diagnostics skipped at ROS time %.0f s: %s", ros::Time::now().toSec(), e.what());
    }
  });
}

void NodeCounters::countStep(const da_bsp::TrackStep& step, const da_bsp::BeliefTracker& tracker, double search_s,
                             int global_hypotheses) {
  if (step.global || step.recovered || step.researched || step.confirmed) {
    ++global_searches;
    last_search_s = search_s;
  }
  if (step.global) {
    global_dropped_mass = step.global_dropped_mass;
    ROS_INFO("da_bsp_planner: global localization: %s, heaviest %.3f", step.message.c_str(),
             da_bsp::heaviest(tracker.belief()).weight);
  } else if (tracker.globalPending() || (!step.updated && !step.message.empty())) {
    ROS_WARN_THROTTLE(2.0, "da_bsp_planner: %s", step.message.c_str());
  }
  if (step.global_dropped_mass > 0.0)
    ROS_WARN("da_bsp_planner: global localization: the cap of %d hypotheses dropped %.3f of the mass", global_hypotheses,
             step.global_dropped_mass);
  if (step.mount_suspect && !mount_suspect)
    ROS_ERROR("da_bsp_planner: the laser or its tf is likely wrong (%s): %s", mount.c_str(), step.message.c_str());
  mount_suspect = step.mount_suspect;
  if (step.recovered) {
    ++recoveries;
    ROS_WARN("da_bsp_planner: %s", step.message.c_str());
  }
  if (!step.updated) return;
  pruned_mass = step.pruned_mass;
  explained = step.explained;
  repeated_share = step.repeated_share;
  ++updates;
}

void NodeCounters::addUpdate(double ms) {
  last_update_ms = ms;
  if (update_ms_.size() >= 2000) update_ms_.erase(update_ms_.begin(), update_ms_.begin() + 1000);
  update_ms_.push_back(ms);
}

double NodeCounters::updatePercentile(double p) const {
  if (update_ms_.empty()) return 0.0;
  std::vector<double> sorted = update_ms_;
  const std::size_t k = std::min(sorted.size() - 1, static_cast<std::size_t>(p / 100.0 * static_cast<double>(sorted.size())));
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(k), sorted.end());
  return sorted[k];
}

void fillInferenceStatus(const NodeCounters& c, const da_bsp::BeliefTracker& tracker, da_bsp::LocalizationState state,
                         diagnostic_updater::DiagnosticStatusWrapper& s) {
  using diagnostic_msgs::DiagnosticStatus;
  const da_bsp::Gmm& gmm = tracker.belief();
  if (tracker.mountSuspect())
    s.summaryf(DiagnosticStatus::ERROR,
               "the scans fit no place for the laser's mount (%s): its tf is likely wrong, or the robot is off the map; "
               "recoveries back off",
               c.mount.c_str());
  else if (c.odom_gap > 0.0)
    s.summaryf(DiagnosticStatus::WARN, "no usable odometry for %.1f s: the covariance grows", c.odom_gap);
  else if (gmm.empty())
    s.summary(DiagnosticStatus::WARN, "no belief yet");
  else
    s.summary(DiagnosticStatus::OK, c.dropped ? "running; some input dropped" : "running");
  s.add("scans", c.scans);
  s.add("global searches", c.global_searches);
  s.add("last global search [s]", c.last_search_s);
  s.add("updates", c.updates);
  s.add("dropped", c.dropped);
  s.add("last dropped", c.last_drop);
  s.add("components", gmm.size());
  s.add("localization state", da_bsp::toString(state));
  s.add("pruned mass (last update)", c.pruned_mass);
  s.add("explained (last scan)", c.explained);
  s.add("explained (fast average)", tracker.smoothedExplained());
  s.add("returns seen before (last update)", c.repeated_share);
  s.add("explained (slow average)", tracker.usualExplained());
  s.add("recoveries", c.recoveries);
  s.add("laser mount", c.mount);
  s.add("mount suspect", tracker.mountSuspect());
  s.add("odometry jumps", c.odom_jumps);
  s.add("odometry gap [s]", c.odom_gap);
  if (!c.amcl_ignored.empty()) s.add("AMCL parameters ignored", c.amcl_ignored);
  s.add("time jumps", c.time_jumps);
  s.add("callback errors", c.callback_errors);
  s.add("rejected updates", c.rejected_updates);
  s.add("laser changes", c.laser_changes);
  s.add("global localization dropped mass", c.global_dropped_mass);
  s.add("unrepresented mass", tracker.unrepresented());
  s.add("last update [ms]", c.last_update_ms);
  if (c.updates > 0) {
    s.add("update p50 [ms]", c.updatePercentile(50.0));
    s.add("update p99 [ms]", c.updatePercentile(99.0));
  }
}

}  // namespace da_bsp_ros
