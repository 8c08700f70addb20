// tf for the planner node: the laser's mount (base -> laser at a scan's stamp, as the 2D model needs
// it) and map->odom (REP-105). While a scan holds the callback thread for long (a global search: a
// second or so on a real building), a thread of its own sends the last map->odom again, stamped now,
// every 0.1 s, so that tf users (move_base, RViz) do not see it go stale.
#pragma once

#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "da_bsp_planner/core/common/se2.h"

namespace da_bsp_ros {

class TfBridge {
 public:
  // `transform_tolerance` [s]: map->odom is stamped this far ahead of its scan, as AMCL's.
  TfBridge(ros::NodeHandle nh, std::string base_frame, std::string odom_frame, std::string map_frame, double transform_tolerance);
  ~TfBridge();
  TfBridge(const TfBridge&) = delete;
  TfBridge& operator=(const TfBridge&) = delete;

  tf2_ros::Buffer& buffer() { return buffer_; }
  // The mount of the laser of `frame` in the base frame at `stamp`: empty, or why it cannot be used
  // (no transform, not level, more than 10 m from the base). A scan in the base frame is at its origin.
  std::string mount(const std::string& frame, const ros::Time& stamp, da_bsp::Pose2* mount, bool* upside_down);
  // map->odom at height `z` for a scan of `stamp`.
  void sendMapToOdom(const da_bsp::Pose2& map_to_odom, double z, const ros::Time& stamp);
  // After a clock jump: nothing from before it. A new listener too, since tf2's own measures the jump
  // as a ros::Duration, which a jump beyond 68 years overflows (it would throw at every message).
  void reset();

  // While one lives, the callback thread is busy with a scan (see the file comment).
  class Busy {
   public:
    explicit Busy(std::atomic<std::int64_t>& since);
    ~Busy() { since_ = 0; }

   private:
    std::atomic<std::int64_t>& since_;
  };
  Busy busy() { return Busy(busy_since_); }

 private:
  void keep();  // the keeper thread's loop

  ros::NodeHandle nh_;
  const std::string base_frame_, odom_frame_, map_frame_;
  const double transform_tolerance_;
  tf2_ros::Buffer buffer_;
  std::unique_ptr<tf2_ros::TransformListener> listener_;
  tf2_ros::TransformBroadcaster broadcaster_;
  std::mutex mutex_;  // guards last_
  std::optional<geometry_msgs::TransformStamped> last_;
  std::atomic<std::int64_t> busy_since_{0};  // [ns, steady clock] when the scan being applied began; 0: none
  std::atomic<bool> stopping_{false};
  std::thread keeper_;
};

}  // namespace da_bsp_ros
