// Messages to the core's inputs, or the reason each is dropped (in words for the log and
// /diagnostics): stamps against the clock and the last message of their kind, odometry's frame,
// quaternion and pose, the step from the last odometry, and the clock's own jumps. The checks are the
// core's (input_checks.h, checkScan); this class holds what they compare with.
#pragma once

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/SetMap.h>
#include <sensor_msgs/LaserScan.h>

#include <optional>
#include <string>

#include "da_bsp_planner/core/belief/gmm.h"
#include "da_bsp_planner/core/common/laser_scan.h"
#include "da_bsp_planner/core/common/se2.h"
#include "da_bsp_planner/core/inference/input_checks.h"
#include "da_bsp_planner/core/world/world.h"

namespace da_bsp_ros {

struct OdometryInput {
  double stamp = 0.0;  // [s]
  da_bsp::Pose2 pose;  // odom->base
  std::string jump;    // not empty: the step from the last message is no motion a robot makes (why)
};

// A pose to start from (initialpose, set_map's pose) as a component on `floor` of `world`: empty, or
// why not (another frame than the world's, not a unit quaternion, checkInitialPose). An empty frame
// is the world's only when `empty_frame_is_world` (set_map's pose, whose map has no frame to name). A
// pose with no covariance gets `sigma_xy` [m] and `sigma_yaw` [rad] (*defaulted).
std::string startComponent(const geometry_msgs::PoseWithCovarianceStamped& msg, const da_bsp::World& world, int floor,
                           bool empty_frame_is_world, double sigma_xy, double sigma_yaw, da_bsp::Component* out, bool* defaulted);

// An initialpose message as a component on the floor its z names (initialPoseFloor; z 0 is
// `configured_floor`): empty, or why it is dropped. As startComponent otherwise.
std::string initialPose(const geometry_msgs::PoseWithCovarianceStamped& msg, const da_bsp::World& world, int configured_floor,
                        double sigma_xy, double sigma_yaw, da_bsp::Component* out, bool* defaulted);

// A set_map request that passed its checks: the world from its grid and the start on it.
struct MapSwitch {
  da_bsp::World world;
  da_bsp::Component start;
};
// Empty and *out set, or why the request is refused (a malformed grid, a pose off it).
std::string mapSwitch(const nav_msgs::SetMap::Request& req, double sigma_xy, double sigma_yaw, MapSwitch* out, bool* defaulted);

class SensorBridge {
 public:
  // `max_stamp_offset` [s]: a stamp this far from the clock is refused; `max_odom_jump` [m],
  // `max_odom_speed` [m/s]: a step beyond either is a jump.
  SensorBridge(std::string base_frame, double max_stamp_offset, double max_odom_jump, double max_odom_speed);

  // Whether the ROS clock jumped back, or further ahead than a day, since the last call (then *by
  // [s]); from then on every stamp before belongs to another run: reset().
  da_bsp::ClockJump clockJumped(double* by);
  void reset();  // forgets the last stamps and odometry pose

  // Empty and *out set, or why the message is dropped.
  std::string odometry(const nav_msgs::Odometry& msg, OdometryInput* out);
  std::string scan(const sensor_msgs::LaserScan& msg, da_bsp::LaserScan* out);

 private:
  std::string checkStamp(const ros::Time& stamp, double last, const char* what) const;

  const std::string base_frame_;
  const double max_stamp_offset_, max_odom_jump_, max_odom_speed_;
  double last_now_ = 0.0;                                 // [s] the clock at the last call, to see it jump
  double last_scan_stamp_ = 0.0, last_odom_stamp_ = 0.0;  // [s] 0: none yet
  std::optional<da_bsp::Pose2> odom_;                     // the last odometry pose taken
};

}  // namespace da_bsp_ros
