// aliased_world_sim: a simulated diff-drive robot with a 2D laser on a world YAML (no Gazebo or Stage
// here). The physics, odometry and ray casting are the core's DiffDriveSim; this class is the ROS
// side.
//
// Parameters (private, ~): see config/aliased_world_sim.yaml for every one with its unit and default.
//   world (string) or scenario and true_start (strings: the world and start pose from a scenario file),
//   start_x, start_y, start_yaw [m, m, rad], start_floor (int),
//   odom_rate, scan_rate [Hz], sim_step [s], publish_clock (bool), real_time_factor,
//   odom_frame, base_frame, laser_frame, laser_x, laser_y, laser_yaw [m, m, rad],
//   laser_beams, laser_angle_min, laser_angle_max [rad], laser_range_min, laser_range_max [m],
//   and the DiffDriveSimOptions fields (max_linear_speed, ..., range_noise, seed).
// Subscribes: cmd_vel (geometry_msgs/Twist); non-finite commands are dropped, too large ones clamped,
//   with a throttled warning either way.
// Publishes: odom (nav_msgs/Odometry), scan (sensor_msgs/LaserScan), ground_truth
//   (da_bsp_planner/GroundTruth), tf odom->base_link, static tf base_link->laser, /clock when
//   publish_clock is set (the simulation then runs real_time_factor times faster than real time).
// Services: teleport (da_bsp_planner/Teleport).
#pragma once

#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <memory>
#include <optional>
#include <string>

#include "da_bsp_planner/Teleport.h"
#include "da_bsp_planner/core/sim/diff_drive_sim.h"
#include "da_bsp_planner/core/sim/map_mismatch.h"
#include "da_bsp_planner/core/world/world.h"
#include "da_bsp_planner/ros/params.h"

namespace da_bsp_ros {

struct AliasedWorldSimOptions {
  std::string world;
  std::string scenario, true_start;                      // when scenario is set, the world and start_* come from it
  double start_x = 2.0, start_y = 0.0, start_yaw = 0.0;  // [m, m, rad]
  int start_floor = 0;
  double odom_rate = 50.0;  // [Hz]
  double scan_rate = 10.0;  // [Hz]
  double sim_step = 0.005;  // [s] physics step
  bool publish_clock = false;
  double real_time_factor = 1.0;  // with publish_clock: simulated seconds per wall second (0: as fast as possible)
  std::string odom_frame = "odom", base_frame = "base_link", laser_frame = "laser";
  double laser_x = 0.1, laser_y = 0.0, laser_yaw = 0.0;            // base->laser [m, m, rad]
  int laser_beams = 181;                                           // SICK LMS200
  double laser_angle_min = -M_PI / 2, laser_angle_max = M_PI / 2;  // [rad]
  double laser_range_min = 0.05, laser_range_max = 8.0;            // [m]
  da_bsp::DiffDriveSimOptions robot;
  da_bsp::MapMismatchOptions mismatch;  // the true world's changes from the map (none by default)

  static AliasedWorldSimOptions fromParams(const ros::NodeHandle& pnh);  // throws naming the parameter
  static AliasedWorldSimOptions fromParams(const ParamSource& pnh);
  void validate() const;
};

class AliasedWorldSimNode {
 public:
  AliasedWorldSimNode(ros::NodeHandle nh, ros::NodeHandle pnh, AliasedWorldSimOptions options);
  // Runs until shutdown: steps the simulation, publishes at the configured rates, serves callbacks.
  void run();

 private:
  void onCmdVel(const geometry_msgs::Twist::ConstPtr& msg);
  bool onTeleport(da_bsp_planner::Teleport::Request& req, da_bsp_planner::Teleport::Response& res);
  void publishOdometry(const ros::Time& stamp);
  void publishScan(const ros::Time& stamp);
  ros::Time now() const;

  ros::NodeHandle nh_, pnh_;
  AliasedWorldSimOptions options_;
  da_bsp::World world_;                       // the map
  std::optional<da_bsp::MapMismatch> truth_;  // the world the robot is in, when it is not the map
  std::unique_ptr<da_bsp::DiffDriveSim> sim_;
  ros::Subscriber cmd_sub_;
  ros::Publisher odom_pub_, scan_pub_, truth_pub_, clock_pub_;
  ros::ServiceServer teleport_srv_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  double sim_time_ = 0.0;  // [s], with publish_clock
};

}  // namespace da_bsp_ros
