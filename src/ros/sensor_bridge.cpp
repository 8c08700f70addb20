#include "da_bsp_planner/ros/sensor_bridge.h"

#include <ros/time.h>

#include <exception>
#include <string>

#include "da_bsp_planner/ros/msg_conversion.h"

namespace da_bsp_ros {

SensorBridge::SensorBridge(std::string base_frame, double max_stamp_offset, double max_odom_jump, double max_odom_speed)
    : base_frame_(std::move(base_frame)),
      max_stamp_offset_(max_stamp_offset),
      max_odom_jump_(max_odom_jump),
      max_odom_speed_(max_odom_speed) {}

da_bsp::ClockJump SensorBridge::clockJumped(double* by) {
  // In double seconds: the difference of two ROS times may not fit a ros::Duration.
  const double now = ros::Time::now().toSec();
  const da_bsp::ClockJump jump = da_bsp::clockJump(last_now_, now, da_bsp::kMaxTimeParameter);
  *by = now - last_now_;
  last_now_ = now;
  return jump;
}

void SensorBridge::reset() {
  last_scan_stamp_ = last_odom_stamp_ = 0.0;
  odom_.reset();
}

std::string SensorBridge::checkStamp(const ros::Time& stamp, double last, const char* what) const {
  // Before the first /clock message (use_sim_time) now is zero: only the stamp itself is checked.
  const std::string why = da_bsp::checkStamp(stamp.toSec(), ros::Time::now().toSec(), max_stamp_offset_, last);
  return why.empty() ? why : std::string(what) + " " + why;
}

std::string SensorBridge::odometry(const nav_msgs::Odometry& msg, OdometryInput* out) {
  if (!msg.child_frame_id.empty() && msg.child_frame_id != base_frame_)
    return "odometry of child frame '" + msg.child_frame_id + "', not base_frame " + base_frame_;
  if (std::string why = checkStamp(msg.header.stamp, last_odom_stamp_, "odometry"); !why.empty()) return why;
  const auto& p = msg.pose.pose;
  double yaw;
  if (!yawFromQuaternion(p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w, &yaw))
    return "odometry with a non-unit quaternion";
  const da_bsp::Pose2 pose{p.position.x, p.position.y, yaw};
  if (std::string why = da_bsp::checkOdometry(pose, planarCovariance(msg.pose.covariance)); !why.empty()) return why;
  out->stamp = msg.header.stamp.toSec();
  out->pose = pose;
  out->jump = odom_ && last_odom_stamp_ > 0.0
                  ? da_bsp::checkOdometryStep(*odom_, pose, out->stamp - last_odom_stamp_, max_odom_jump_, max_odom_speed_)
                  : std::string();
  odom_ = pose;
  last_odom_stamp_ = out->stamp;
  return {};
}

std::string SensorBridge::scan(const sensor_msgs::LaserScan& msg, da_bsp::LaserScan* out) {
  *out = fromMsg(msg);
  if (std::string why = da_bsp::checkScan(*out); !why.empty()) return why;
  if (std::string why = checkStamp(msg.header.stamp, last_scan_stamp_, "scan"); !why.empty()) return why;
  last_scan_stamp_ = msg.header.stamp.toSec();
  return {};
}

std::string startComponent(const geometry_msgs::PoseWithCovarianceStamped& msg, const da_bsp::World& world, int floor,
                           bool empty_frame_is_world, double sigma_xy, double sigma_yaw, da_bsp::Component* out,
                           bool* defaulted) {
  *defaulted = false;
  if (!(msg.header.frame_id.empty() && empty_frame_is_world) && msg.header.frame_id != world.frame)
    return "the pose is in frame '" + msg.header.frame_id + "', not the map's " + world.frame;
  const auto& p = msg.pose.pose;
  double yaw;
  if (!yawFromQuaternion(p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w, &yaw))
    return "the pose has a non-unit quaternion";
  Eigen::Matrix3d cov = planarCovariance(msg.pose.covariance);
  const da_bsp::InitialPoseCheck check = da_bsp::checkInitialPose(world, floor, {p.position.x, p.position.y, yaw}, cov);
  if (!check.error.empty()) return check.error;
  if (check.no_covariance) {
    cov = Eigen::Vector3d(sigma_xy * sigma_xy, sigma_xy * sigma_xy, sigma_yaw * sigma_yaw).asDiagonal();
    *defaulted = true;
  }
  out->mean = Eigen::Vector3d(p.position.x, p.position.y, yaw);
  out->cov = cov;
  out->floor = floor;
  return {};
}

std::string initialPose(const geometry_msgs::PoseWithCovarianceStamped& msg, const da_bsp::World& world, int configured_floor,
                        double sigma_xy, double sigma_yaw, da_bsp::Component* out, bool* defaulted) {
  std::string why;
  const int floor = da_bsp::initialPoseFloor(world, configured_floor, msg.pose.pose.position.z, &why);
  if (floor < 0) return why;
  why = startComponent(msg, world, floor, false, sigma_xy, sigma_yaw, out, defaulted);
  return why.empty() ? why : "initialpose: " + why;
}

std::string mapSwitch(const nav_msgs::SetMap::Request& req, double sigma_xy, double sigma_yaw, MapSwitch* out, bool* defaulted) {
  try {
    out->world = toWorld(req.map);
  } catch (const std::exception& e) {
    return std::string("the map: ") + e.what();
  }
  return startComponent(req.initial_pose, out->world, 0, true, sigma_xy, sigma_yaw, &out->start, defaulted);
}

}  // namespace da_bsp_ros
