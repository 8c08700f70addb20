// da_bsp_planner: DA-aware inference on laser scans and odometry, and DA-BSP planning over motion
// primitives. The core does the work (association.h, planner.h, laser_model.h); this class wires it
// to ROS.
//
// Parameters (private, ~): every one is in config/da_bsp_planner.yaml with its unit and default. Required:
//   world (world YAML), primitives (primitives YAML). A bad value stops start-up naming it.
// Subscribes: scan (sensor_msgs/LaserScan), odom (nav_msgs/Odometry), initialpose
//   (geometry_msgs/PoseWithCovarianceStamped, on floor `initialpose_floor`). Malformed messages are
//   dropped with a throttled warning, counted in the diagnostics.
// Publishes: belief (da_bsp_planner/GmmBelief), pose (geometry_msgs/PoseWithCovarianceStamped: a mode
//   with the mixture's spread about it, pose_report.h), localization_state (std_msgs/String, latched),
//   belief_markers and plan_markers (visualization_msgs/MarkerArray), plan_result (da_bsp_planner/PlanResult,
//   latched: every successful plan_action's scores, for viewers),
//   map/<floor> (nav_msgs/OccupancyGrid, latched), scan_fit (std_msgs/Float64: the fraction of the
//   last scan's returns within fit_distance of the map's obstacles at the heaviest component),
//   /diagnostics (node_diagnostics.h); tf map->odom for pose's mode (tf_bridge.h). Looks up base->laser
//   on tf. The inference loop is the core's BeliefTracker.
// Services: plan_action (da_bsp_planner/PlanAction), on its own queue and thread so scans keep
//   flowing during a plan; global_localization (std_srvs/Empty): global hypotheses from the next scan;
//   request_nomotion_update (std_srvs/Empty): the next scan updates the belief without motion (as AMCL);
//   set_map (nav_msgs/SetMap, as AMCL): a new one-floor map and a pose on it; the node starts again on
//   them (takeMapSwitch: main builds the node anew).
#pragma once

#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <message_filters/subscriber.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/SetMap.h>
#include <ros/ros.h>
#include <ros/topic.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/message_filter.h>

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "da_bsp_planner/core/belief/pose_report.h"
#include "da_bsp_planner/core/inference/association.h"
#include "da_bsp_planner/core/inference/belief_tracker.h"
#include "da_bsp_planner/core/inference/input_checks.h"
#include "da_bsp_planner/core/inference/scan_pairing.h"
#include "da_bsp_planner/core/inference/track_report.h"
#include "da_bsp_planner/core/laser/aliasing_map.h"
#include "da_bsp_planner/core/laser/global_search.h"
#include "da_bsp_planner/core/laser/laser_model.h"
#include "da_bsp_planner/core/models/se2_motion_model.h"
#include "da_bsp_planner/core/planning/planner.h"
#include "da_bsp_planner/core/world/scene_events.h"
#include "da_bsp_planner/ros/amcl_params.h"
#include "da_bsp_planner/ros/belief_publisher.h"
#include "da_bsp_planner/ros/laser_source.h"
#include "da_bsp_planner/ros/map_publisher.h"
#include "da_bsp_planner/ros/node_diagnostics.h"
#include "da_bsp_planner/ros/node_options.h"
#include "da_bsp_planner/ros/plan_service.h"
#include "da_bsp_planner/ros/sensor_bridge.h"
#include "da_bsp_planner/ros/tf_bridge.h"

namespace da_bsp_ros {

class DaBspPlannerNode {
 public:
  // With `switched`, its world and start instead of the options' world and start belief.
  DaBspPlannerNode(ros::NodeHandle nh, ros::NodeHandle pnh, DaBspPlannerOptions options,
                   std::optional<MapSwitch> switched = std::nullopt);
  // A callback threw `what` (main's spin loop caught it): counted, in the diagnostics, logged.
  // What readAmclNames did with a launch file's AMCL names, shown in /diagnostics.
  void setAmclNamesRead(const AmclNamesRead& read);
  void callbackFailed(const std::string& what);
  // The map set_map accepted, once (the node cannot replace its world under its own callbacks).
  std::optional<MapSwitch> takeMapSwitch();

 private:
  void onScan(const sensor_msgs::LaserScan::ConstPtr& msg);
  void applyScan(const da_bsp::PairedScan& paired);  // belief_mutex_ held
  void onOdom(const nav_msgs::Odometry::ConstPtr& msg);
  void onInitialPose(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg);
  PlanService::Start planStart();  // what plan_action plans from, under belief_mutex_
  bool onGlobalLocalization(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  bool onNoMotionUpdate(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  bool onSetMap(nav_msgs::SetMap::Request& req, nav_msgs::SetMap::Response& res);
  // With belief_mutex_ held. `odom`: odom->base at `stamp`, so that `pose` between updates is the
  // last update's mode carried by the odometry to it (never an old pose under a new stamp).
  void publish(const ros::Time& stamp, const std::optional<da_bsp::Pose2>& odom = std::nullopt);
  void savePose(const ros::WallTimerEvent&);
  void drop(const std::string& why);
  bool timeJumped();  // with belief_mutex_ held; resets the belief when the clock jumped back or far ahead

  ros::NodeHandle nh_, pnh_;
  DaBspPlannerOptions options_;
  da_bsp::World world_;
  da_bsp::SceneEvents events_;
  da_bsp::Se2MotionModel motion_;
  std::vector<da_bsp::Primitive> primitives_;
  da_bsp::BeliefTracker tracker_;  // the belief and the inference loop; guarded by belief_mutex_
  LaserSource laser_;              // the model of the scans' laser, for its frame, mount and layout
  da_bsp::Gmm start_belief_;       // initial_components, restored when time jumps back

  std::mutex belief_mutex_;      // guards everything below
  SensorBridge sensors_;         // messages to core inputs or a drop reason; the clock's jumps
  da_bsp::ScanPairing pairing_;  // each scan with the odometry of its stamp
  NodeCounters counters_;        // for /diagnostics

  TfBridge tf_;  // the laser mount, map->odom
  // Scans wait in a tf2 MessageFilter until base->laser is known at their stamp.
  message_filters::Subscriber<sensor_msgs::LaserScan> scan_sub_;
  std::unique_ptr<tf2_ros::MessageFilter<sensor_msgs::LaserScan>> scan_filter_;
  ros::Subscriber odom_sub_, initialpose_sub_;
  std::unique_ptr<BeliefPublisher> beliefs_;  // belief, pose, localization_state, markers, particlecloud, scan_fit
  std::unique_ptr<MapPublisher> maps_;        // map/<floor>, aliasing_map/<floor>, `map`
  da_bsp::TrackReporter reporter_;            // pose, state and map->odom, as the whole-run evaluation says them
  ros::ServiceServer global_srv_, nomotion_srv_, set_map_srv_;
  std::optional<MapSwitch> map_switch_;                         // guarded by belief_mutex_
  std::unique_ptr<NodeDiagnostics> diagnostics_;                // /diagnostics (after what it reads: destroyed first)
  ros::WallTimer save_pose_timer_;                              // save_pose_rate: ~initial_pose_* for a restart, as AMCL's
  std::optional<geometry_msgs::PoseWithCovariance> last_pose_;  // the last published `pose`
  std::unique_ptr<PlanService> plan_;                           // its own thread; last, so that it stops first
};

}  // namespace da_bsp_ros
