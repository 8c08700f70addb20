#include "da_bsp_planner/ros/da_bsp_planner_node.h"

#include <nav_msgs/OccupancyGrid.h>

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "da_bsp_planner/core/inference/input_checks.h"
#include "da_bsp_planner/ros/msg_conversion.h"
#include "da_bsp_planner/ros/params.h"

namespace da_bsp_ros {

namespace {
constexpr uint32_t kScanQueue = 100;   // scans: 10 s of a 10 Hz laser
constexpr uint32_t kOdomQueue = 1000;  // odometry: 10 s at 100 Hz

// The first grid on `topic` (latched by map_server), as a one-floor world.
da_bsp::World waitForMap(ros::NodeHandle& nh, const std::string& topic) {
  ROS_INFO("da_bsp_planner: waiting for the map on %s", topic.c_str());
  nav_msgs::OccupancyGrid::ConstPtr grid;
  while (ros::ok() && !grid) grid = ros::topic::waitForMessage<nav_msgs::OccupancyGrid>(topic, nh, ros::Duration(5.0));
  if (!grid) throw std::runtime_error("no map on " + topic);
  return toWorld(*grid);
}
}  // namespace

DaBspPlannerNode::DaBspPlannerNode(ros::NodeHandle nh, ros::NodeHandle pnh, DaBspPlannerOptions options,
                                   std::optional<MapSwitch> switched)
    : nh_(nh),
      pnh_(pnh),
      options_(std::move(options)),
      world_(switched                     ? std::move(switched->world)
             : options_.map_topic.empty() ? da_bsp::loadWorld(options_.world)
                                          : waitForMap(nh, options_.map_topic)),
      events_(world_, options_.events),
      motion_(options_.motion),
      primitives_(da_bsp::loadPrimitives(options_.primitives)),
      tracker_(events_, motion_, options_.tracker),
      laser_(world_, options_.laser),
      sensors_(options_.base_frame, options_.max_stamp_offset, options_.max_odom_jump, options_.max_odom_speed),
      pairing_(options_.odom_tolerance, options_.odom_timeout),
      tf_(nh_, options_.base_frame, options_.odom_frame, world_.frame, options_.transform_tolerance),
      reporter_(options_.report) {
  if (options_.initialpose_floor >= static_cast<int>(world_.floors.size()))
    throw std::invalid_argument("initialpose_floor " + std::to_string(options_.initialpose_floor) + " is not a floor of " +
                                options_.world);
  if (switched) {
    options_.world.clear();  // the world is set_map's: no world file, no aliasing map of one
    options_.aliasing_map.clear();
    tracker_.setInitialPose(switched->start);
    start_belief_ = tracker_.belief();
  } else if (const da_bsp::Gmm start = loadInitialBelief(pnh_, options_, static_cast<int>(world_.floors.size()));
             !start.empty()) {
    tracker_.setBelief(start);
    start_belief_ = tracker_.belief();
  }
  beliefs_ = std::make_unique<BeliefPublisher>(nh_, world_, options_.particlecloud_size);
  maps_ = std::make_unique<MapPublisher>(nh_, world_, options_.world, options_.aliasing_map, options_.map_topic.empty());
  // Queues deep enough for a global search's second or two inside the scan callback (AMCL's scan
  // queue is 100): one spinner thread runs the callbacks in arrival order, so every queued scan is
  // applied after the odometry that came before it, and a search drops none of them.
  scan_sub_.subscribe(nh_, "scan", kScanQueue);
  scan_filter_ = std::make_unique<tf2_ros::MessageFilter<sensor_msgs::LaserScan>>(scan_sub_, tf_.buffer(), options_.base_frame,
                                                                                  kScanQueue, nh_);
  scan_filter_->registerCallback([this](const sensor_msgs::LaserScan::ConstPtr& m) { onScan(m); });
  scan_filter_->registerFailureCallback(
      [this](const sensor_msgs::LaserScan::ConstPtr& m, tf2_ros::filter_failure_reasons::FilterFailureReason) {
        std::lock_guard<std::mutex> lock(belief_mutex_);
        drop("no transform " + options_.base_frame + " -> '" + m->header.frame_id + "' at the scan's stamp");
      });
  odom_sub_ = nh_.subscribe("odom", kOdomQueue, &DaBspPlannerNode::onOdom, this);
  initialpose_sub_ = nh_.subscribe("initialpose", 2, &DaBspPlannerNode::onInitialPose, this);
  global_srv_ = nh_.advertiseService("global_localization", &DaBspPlannerNode::onGlobalLocalization, this);
  nomotion_srv_ = nh_.advertiseService("request_nomotion_update", &DaBspPlannerNode::onNoMotionUpdate, this);
  set_map_srv_ = nh_.advertiseService("set_map", &DaBspPlannerNode::onSetMap, this);
  diagnostics_ = std::make_unique<NodeDiagnostics>(nh_, pnh_, [this](diagnostic_updater::DiagnosticStatusWrapper& s) {
    std::lock_guard<std::mutex> lock(belief_mutex_);
    fillInferenceStatus(counters_, tracker_, beliefs_->state(), s);
  });
  if (options_.save_pose_rate > 0.0) {
    if (pnh_.hasParam("initial_components"))
      throw std::invalid_argument("save_pose_rate writes ~initial_pose_*, and initial_components is set: set one");
    save_pose_timer_ = nh_.createWallTimer(ros::WallDuration(1.0 / options_.save_pose_rate), &DaBspPlannerNode::savePose, this);
  }

  plan_ = std::make_unique<PlanService>(nh_, world_, motion_, events_, primitives_, maps_->aliasing(), options_,
                                        [this] { return planStart(); });
  const std::string source = options_.map_topic.empty() ? options_.world : "the map on " + options_.map_topic;
  ROS_INFO("da_bsp_planner: %s (%zu floors, %zu scenes), %zu primitives, policy %s, %zu initial components", source.c_str(),
           world_.floors.size(), world_.scenes.size(), primitives_.size(), da_bsp::toString(options_.tracker.update.policy),
           tracker_.belief().size());
}

void DaBspPlannerNode::callbackFailed(const std::string& what) {
  std::lock_guard<std::mutex> lock(belief_mutex_);
  ++counters_.callback_errors;
  counters_.last_drop = "a callback threw: " + what;
  ROS_ERROR_THROTTLE(2.0, "da_bsp_planner: a callback threw (its message is lost): %s", what.c_str());
}

void DaBspPlannerNode::drop(const std::string& why) {
  ++counters_.dropped;
  counters_.last_drop = why;
  ROS_WARN_THROTTLE(2.0, "da_bsp_planner: dropped: %s", why.c_str());
}

bool DaBspPlannerNode::timeJumped() {
  // The clock went back (a bag looped with --clock, a simulator restarted) or leapt ahead by more
  // than a day: every stamp and the odometry chain before it belong to another run.
  double by = 0.0;
  const da_bsp::ClockJump jump = sensors_.clockJumped(&by);
  if (jump == da_bsp::ClockJump::kNone) return false;
  ++counters_.time_jumps;
  sensors_.reset();
  pairing_.reset();
  reporter_.reset();
  tf_.reset();
  const char* how = jump == da_bsp::ClockJump::kBack ? "back" : "forward";
  if (tracker_.restart(start_belief_))
    ROS_WARN("da_bsp_planner: time jumped %s by %.1f s; the belief is reset to the start belief (%zu components)", how, by,
             start_belief_.size());
  else
    ROS_WARN("da_bsp_planner: time jumped %s by %.1f s; the belief is reset by a global localization at the next scan", how, by);
  return true;
}

void DaBspPlannerNode::onOdom(const nav_msgs::Odometry::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(belief_mutex_);
  timeJumped();
  OdometryInput odom;
  if (const std::string why = sensors_.odometry(*msg, &odom); !why.empty()) return drop(why);
  if (!odom.jump.empty()) {
    // The odometry frame moved under the robot (a driver reset, a fault) or the robot was carried:
    // either way the motion since the last update is unknown. Anchor on the new pose and treat it
    // as a kidnap (global hypotheses join the belief at the next scan).
    ++counters_.odom_jumps;
    ROS_WARN_THROTTLE(2.0, "da_bsp_planner: %s: treated as a kidnap", odom.jump.c_str());
    counters_.last_drop = odom.jump;
    tracker_.reportKidnap();
  }
  const double gap = pairing_.gap();
  std::optional<da_bsp::PairedScan> ready = pairing_.addOdometry(odom.stamp, odom.pose, !odom.jump.empty());
  if (gap > 0.0) ROS_INFO("da_bsp_planner: odometry usable again after %.1f s", gap);  // the next scan tightens the belief
  counters_.odom_gap = 0.0;
  if (ready) applyScan(*ready);
}

void DaBspPlannerNode::onInitialPose(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(belief_mutex_);
  da_bsp::Component c;
  bool defaulted = false;
  const double sxy = options_.initial.initial_sigma_xy, syaw = options_.initial.initial_sigma_yaw;
  if (const std::string why = initialPose(*msg, world_, options_.initialpose_floor, sxy, syaw, &c, &defaulted); !why.empty())
    return drop(why);
  if (defaulted)
    ROS_WARN("da_bsp_planner: initialpose without covariance: sigma %.2f m, %.2f rad (initial_sigma_xy, initial_sigma_yaw)", sxy,
             syaw);
  reporter_.reset();
  bool split = false;
  try {
    split = tracker_.setInitialPose(c);
  } catch (const std::exception& e) {
    return drop(std::string("initialpose: ") + e.what());
  }
  if (split) {
    ROS_INFO(
        "da_bsp_planner: initialpose (%.2f, %.2f, %.2f) is wider than one place: global hypotheses inside it at the next scan",
        c.mean[0], c.mean[1], c.mean[2]);
    return;
  }
  ROS_INFO("da_bsp_planner: belief set from initialpose (%.2f, %.2f, %.2f) on %s", c.mean[0], c.mean[1], c.mean[2],
           world_.floors[c.floor].name.c_str());
}

bool DaBspPlannerNode::onGlobalLocalization(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  std::lock_guard<std::mutex> lock(belief_mutex_);
  tracker_.requestGlobalLocalization();
  ROS_INFO("da_bsp_planner: global localization at the next scan");
  return true;
}

bool DaBspPlannerNode::onSetMap(nav_msgs::SetMap::Request& req, nav_msgs::SetMap::Response& res) {
  // SetMap's answer is a bool: the reason for a refusal goes to the log, as a bad message's does.
  res.success = false;
  MapSwitch next;
  bool defaulted = false;
  const std::string why =
      mapSwitch(req, options_.initial.initial_sigma_xy, options_.initial.initial_sigma_yaw, &next, &defaulted);
  if (!why.empty()) {
    ROS_WARN("da_bsp_planner: set_map refused: %s", why.c_str());
    return true;
  }
  const Eigen::Vector3d& p = next.start.mean;
  ROS_INFO("da_bsp_planner: set_map: a %u x %u map at %.3f m, the pose (%.2f, %.2f, %.2f): starting again on them",
           req.map.info.width, req.map.info.height, req.map.info.resolution, p[0], p[1], p[2]);
  std::lock_guard<std::mutex> lock(belief_mutex_);
  map_switch_ = std::move(next);
  res.success = true;
  return true;
}

std::optional<MapSwitch> DaBspPlannerNode::takeMapSwitch() {
  std::lock_guard<std::mutex> lock(belief_mutex_);
  std::optional<MapSwitch> out = std::move(map_switch_);
  map_switch_.reset();
  return out;
}

bool DaBspPlannerNode::onNoMotionUpdate(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  std::lock_guard<std::mutex> lock(belief_mutex_);
  tracker_.requestUpdate();
  return true;
}

void DaBspPlannerNode::onScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(belief_mutex_);
  ++counters_.scans;
  timeJumped();
  da_bsp::LaserScan scan;
  if (const std::string why = sensors_.scan(*msg, &scan); !why.empty()) return drop(why);
  bool rebuilt = false;
  if (const std::string why = laser_.update(tf_, *msg, scan, &rebuilt); !why.empty()) return drop(why);
  if (rebuilt) {
    tracker_.laserChanged();
    counters_.mount = laser_.mount();
    counters_.laser_changes = laser_.changes();
  }
  if (!pairing_.hasOdometry()) return drop("no odometry yet");
  if (!tracker_.hasBelief() && !tracker_.globalPending()) return;  // not initialised: nothing to update
  for (const da_bsp::PairedScan& paired :
       pairing_.addScan({static_cast<std::int64_t>(msg->header.stamp.toNSec()), std::move(scan), laser_.model()}))
    applyScan(paired);
}

void DaBspPlannerNode::applyScan(const da_bsp::PairedScan& paired) {
  const auto start = std::chrono::steady_clock::now();
  const TfBridge::Busy busy = tf_.busy();  // however this scan ends
  ros::Time stamp;
  stamp.fromNSec(static_cast<std::uint64_t>(paired.scan.stamp_ns));
  if (!paired.odom) {
    // Scans come and odometry does not (dropped, silent): the robot may be moving unseen. Past
    // odom_timeout the belief's covariance grows with the gap, so its state stops saying `localized`.
    if (paired.gap > 0.0 && tracker_.hasBelief()) {
      tracker_.missedMotion(paired.last_gap, paired.gap);
      counters_.odom_gap = paired.gap;
      ROS_WARN_THROTTLE(2.0, "da_bsp_planner: no usable odometry for %.1f s (last dropped: %s): the belief's covariance grows",
                        paired.gap, counters_.last_drop.c_str());
      publish(stamp);
    }
    return drop(paired.why);
  }
  const da_bsp::Pose2& odom = *paired.odom;
  const da_bsp::TrackStep step = tracker_.onScan(*paired.scan.laser, paired.scan.scan, odom);
  if (step.rejected) {
    ++counters_.rejected_updates;
    return drop(step.message);
  }
  counters_.countStep(step, tracker_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                      options_.tracker.global.global_hypotheses);
  if (step.global) reporter_.reset();  // a new belief: no incumbent mode
  if (!step.updated) return publish(stamp, odom);
  if (!step.global && !step.informative) drop("scan explained by no hypothesis: " + step.message);
  counters_.addUpdate(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  beliefs_->publishFit(step.scan_fit);
  publish(stamp, odom);
}

void DaBspPlannerNode::publish(const ros::Time& stamp, const std::optional<da_bsp::Pose2>& odom) {
  const da_bsp::Gmm& gmm = tracker_.belief();
  if (gmm.empty()) return;
  // The reported mode with the mixture's spread about it, with hysteresis (track_report.h).
  const da_bsp::TrackReport tracked = reporter_.report(tracker_);
  last_pose_ = beliefs_->publish(gmm, tracked, stamp, odom, counters_.updates);
  maps_->follow(gmm);
  if (tracked.map_to_odom) tf_.sendMapToOdom(*tracked.map_to_odom, world_.floors[tracked.pose.floor].elevation, stamp);
}

PlanService::Start DaBspPlannerNode::planStart() {
  std::lock_guard<std::mutex> lock(belief_mutex_);
  if (!tracker_.hasBelief())
    return {{}, nullptr, "no belief yet (set initial_components, send initialpose or call global_localization)"};
  if (!laser_.model()) return {{}, nullptr, "no scan yet: the laser model is not set up"};
  return {tracker_.belief(), laser_.model(), ""};
}

void DaBspPlannerNode::setAmclNamesRead(const AmclNamesRead& read) {
  std::lock_guard<std::mutex> lock(belief_mutex_);
  counters_.amcl_ignored.clear();
  for (const std::string& s : read.ignored) counters_.amcl_ignored += (counters_.amcl_ignored.empty() ? "" : "; ") + s;
}

void DaBspPlannerNode::savePose(const ros::WallTimerEvent&) {
  std::lock_guard<std::mutex> lock(belief_mutex_);
  if (last_pose_) saveInitialPose(pnh_, *last_pose_);
}

}  // namespace da_bsp_ros
