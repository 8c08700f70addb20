#include "da_bsp_planner/ros/tf_bridge.h"

#include <chrono>
#include <cmath>

#include "da_bsp_planner/core/inference/input_checks.h"
#include "da_bsp_planner/ros/msg_conversion.h"

namespace da_bsp_ros {

namespace {
using Clock = std::chrono::steady_clock;
std::int64_t nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
}
constexpr std::int64_t kBusy = 100000000;  // [ns] a scan applied for longer than this is a long one
}  // namespace

TfBridge::Busy::Busy(std::atomic<std::int64_t>& since) : since_(since) {
  since_ = nowNs();
}

TfBridge::TfBridge(ros::NodeHandle nh, std::string base_frame, std::string odom_frame, std::string map_frame,
                   double transform_tolerance)
    : nh_(nh),
      base_frame_(std::move(base_frame)),
      odom_frame_(std::move(odom_frame)),
      map_frame_(std::move(map_frame)),
      transform_tolerance_(transform_tolerance),
      // Its callbacks on the node's queue (not a thread of its own): main's spin loop catches what
      // tf2 throws on a clock beyond a ros::Duration, and reset() replaces it.
      listener_(std::make_unique<tf2_ros::TransformListener>(buffer_, nh_, false)),
      keeper_([this] { keep(); }) {}

TfBridge::~TfBridge() {
  stopping_ = true;
  if (keeper_.joinable()) keeper_.join();
}

void TfBridge::reset() {
  listener_.reset();
  buffer_.clear();
  listener_ = std::make_unique<tf2_ros::TransformListener>(buffer_, nh_, false);
}

std::string TfBridge::mount(const std::string& frame, const ros::Time& stamp, da_bsp::Pose2* mount, bool* upside_down) {
  *mount = da_bsp::Pose2();
  *upside_down = false;
  if (frame == base_frame_) {
    ROS_WARN_ONCE("da_bsp_planner: scans are in base_frame %s: the laser is taken to sit at the base's origin",
                  base_frame_.c_str());
    return {};
  }
  geometry_msgs::TransformStamped t;
  try {
    t = buffer_.lookupTransform(base_frame_, frame, stamp);
  } catch (const tf2::TransformException& e) {
    return "no transform " + base_frame_ + " -> " + frame + ": " + e.what();
  }
  const auto& q = t.transform.rotation;
  if (!planarMount(q.x, q.y, q.z, q.w, &mount->yaw, upside_down))
    return "the laser mount " + base_frame_ + " -> " + frame + " is not level (or not a unit quaternion)";
  mount->x = t.transform.translation.x;
  mount->y = t.transform.translation.y;
  if (!std::isfinite(mount->x) || !std::isfinite(mount->y) || std::hypot(mount->x, mount->y) > 10.0)
    return "the laser mount is not on the robot (more than 10 m from the base)";
  return {};
}

void TfBridge::sendMapToOdom(const da_bsp::Pose2& map_to_odom, double z, const ros::Time& stamp) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp + ros::Duration(transform_tolerance_);
  t.header.frame_id = map_frame_;
  t.child_frame_id = odom_frame_;
  t.transform = toTransformMsg(map_to_odom, z);
  broadcaster_.sendTransform(t);
  std::lock_guard<std::mutex> lock(mutex_);
  last_ = t;
}

void TfBridge::keep() {
  std::int64_t last_sent = 0;
  while (!stopping_) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // 20 wakeups a second: ~0.1 ms of CPU
    const std::int64_t since = busy_since_.load(), now = nowNs();
    if (since == 0 || now - since < kBusy || now - last_sent < kBusy) continue;
    std::optional<geometry_msgs::TransformStamped> t;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      t = last_;
    }
    // In double seconds first: a clock near the end of ROS time plus the tolerance is no ros::Time.
    const double stamp = ros::Time::now().toSec() + transform_tolerance_;
    if (!t || !(stamp < da_bsp::kRosTimeEnd - 1.0)) continue;
    t->header.stamp = ros::Time(stamp);
    broadcaster_.sendTransform(*t);
    last_sent = now;
  }
}

}  // namespace da_bsp_ros
