#include "da_bsp_planner/ros/msg_conversion.h"

#include <cmath>

namespace da_bsp_ros {

da_bsp::LaserScan fromMsg(const sensor_msgs::LaserScan& msg) {
  da_bsp::LaserScan s;
  s.angle_min = msg.angle_min;
  s.angle_max = msg.angle_max;
  s.angle_increment = msg.angle_increment;
  s.range_min = msg.range_min;
  s.range_max = msg.range_max;
  s.ranges = msg.ranges;
  return s;
}

sensor_msgs::LaserScan toMsg(const da_bsp::LaserScan& scan) {
  sensor_msgs::LaserScan msg;
  msg.angle_min = static_cast<float>(scan.angle_min);
  msg.angle_max = static_cast<float>(scan.angle_max);
  msg.angle_increment = static_cast<float>(scan.angle_increment);
  msg.range_min = static_cast<float>(scan.range_min);
  msg.range_max = static_cast<float>(scan.range_max);
  msg.ranges = scan.ranges;
  return msg;
}

geometry_msgs::Pose toPoseMsg(const da_bsp::Pose2& pose, double z) {
  geometry_msgs::Pose p;
  p.position.x = pose.x;
  p.position.y = pose.y;
  p.position.z = z;
  p.orientation.z = std::sin(0.5 * pose.yaw);
  p.orientation.w = std::cos(0.5 * pose.yaw);
  return p;
}

geometry_msgs::Transform toTransformMsg(const da_bsp::Pose2& pose, double z) {
  const geometry_msgs::Pose p = toPoseMsg(pose, z);
  geometry_msgs::Transform t;
  t.translation.x = p.position.x;
  t.translation.y = p.position.y;
  t.translation.z = p.position.z;
  t.rotation = p.orientation;
  return t;
}

bool yawFromQuaternion(double x, double y, double z, double w, double* yaw) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || !std::isfinite(w)) return false;
  if (std::abs(x * x + y * y + z * z + w * w - 1.0) > 1e-3) return false;
  *yaw = std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
  return true;
}

Eigen::Matrix3d planarCovariance(const boost::array<double, 36>& m) {
  Eigen::Matrix3d c;
  c << m[0], m[1], m[5], m[6], m[7], m[11], m[30], m[31], m[35];
  return c;
}

void setPlanarCovariance(const Eigen::Matrix3d& planar, boost::array<double, 36>& cov) {
  const int index[3] = {0, 1, 5};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) cov[index[i] * 6 + index[j]] = planar(i, j);
}

bool planarMount(double x, double y, double z, double w, double* yaw, bool* upside_down) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || !std::isfinite(w)) return false;
  if (std::abs(x * x + y * y + z * z + w * w - 1.0) > 1e-3) return false;
  const double zz = 1.0 - 2.0 * (x * x + y * y);  // the z component of the laser's z axis
  if (std::abs(zz) < 0.99) return false;
  *upside_down = zz < 0.0;
  *yaw = std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
  return true;
}

da_bsp::LaserScan mirrored(da_bsp::LaserScan scan) {
  scan.angle_min = -scan.angle_min;
  scan.angle_max = -scan.angle_max;
  scan.angle_increment = -scan.angle_increment;
  return scan;
}

}  // namespace da_bsp_ros
