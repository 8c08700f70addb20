#include "da_bsp_planner/ros/laser_source.h"

#include <ros/console.h>

#include <cstdio>

#include "da_bsp_planner/ros/msg_conversion.h"

namespace da_bsp_ros {

std::string LaserSource::update(TfBridge& tf, const sensor_msgs::LaserScan& msg, da_bsp::LaserScan& scan, bool* rebuilt) {
  *rebuilt = false;
  da_bsp::Pose2 mount;
  bool upside_down = false;
  if (const std::string why = tf.mount(msg.header.frame_id, msg.header.stamp, &mount, &upside_down); !why.empty()) return why;
  if (scan.angle_increment < 0.0)
    ROS_WARN_ONCE("da_bsp_planner: the scans' angle_increment is negative (readings taken clockwise)");
  if (upside_down) scan = mirrored(std::move(scan));
  if (model_ && frame_ == msg.header.frame_id && upside_down_ == upside_down && model_->isFor(mount, scan)) return {};
  if (model_) {
    ++changes_;
    ROS_WARN("da_bsp_planner: the laser changed (frame %s, mount (%.3f, %.3f, %.3f)%s, %zu readings): its model is rebuilt",
             msg.header.frame_id.c_str(), mount.x, mount.y, mount.yaw, upside_down ? ", upside down" : "", scan.ranges.size());
  }
  model_ = std::make_shared<const da_bsp::LaserModel>(world_, mount, scan, options_);
  char said[160];
  std::snprintf(said, sizeof said, "frame %s at (%.3f m, %.3f m, %.3f rad)%s", msg.header.frame_id.c_str(), mount.x, mount.y,
                mount.yaw, upside_down ? ", upside down" : "");
  mount_ = said;
  frame_ = msg.header.frame_id;
  upside_down_ = upside_down;
  *rebuilt = true;
  return {};
}

}  // namespace da_bsp_ros
