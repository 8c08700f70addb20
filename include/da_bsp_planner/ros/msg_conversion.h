// Conversions between ROS messages and the core's types. Checks that a message is usable belong
// to the core (checkScan); these only translate.
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>
#include <sensor_msgs/LaserScan.h>

#include "da_bsp_planner/core/laser_scan.h"
#include "da_bsp_planner/core/se2.h"

namespace da_bsp_ros {

da_bsp::LaserScan fromMsg(const sensor_msgs::LaserScan& msg);
sensor_msgs::LaserScan toMsg(const da_bsp::LaserScan& scan);

geometry_msgs::Pose toPoseMsg(const da_bsp::Pose2& pose, double z = 0.0);
geometry_msgs::Transform toTransformMsg(const da_bsp::Pose2& pose, double z = 0.0);
// Yaw of a quaternion; false when it is not a finite unit quaternion (within 1e-3).
bool yawFromQuaternion(double x, double y, double z, double w, double* yaw);

}  // namespace da_bsp_ros
