// What the planner node says about its belief: `belief` (the mixture), `pose` (the reported mode with
// the mixture's spread about it, latched as AMCL's amcl_pose), `localization_state` (latched, on each
// change), `belief_markers`, `particlecloud` (poses drawn from the mixture, while someone listens) and
// `scan_fit`.
#pragma once

#include <geometry_msgs/PoseWithCovariance.h>
#include <ros/ros.h>

#include <cstdint>
#include <optional>
#include <vector>

#include "da_bsp_planner/core/belief/gmm.h"
#include "da_bsp_planner/core/belief/pose_report.h"
#include "da_bsp_planner/core/inference/track_report.h"
#include "da_bsp_planner/core/world/world.h"

namespace da_bsp_ros {

class BeliefPublisher {
 public:
  // `particlecloud_size`: poses per particlecloud message (0: none). `world` must outlive this.
  BeliefPublisher(ros::NodeHandle& nh, const da_bsp::World& world, int particlecloud_size);
  // The belief and its report at `stamp`; `odom`, odom->base at `stamp`, carries the report's mode to
  // it (never an old pose under a new stamp). `seed` draws the particlecloud. Returns the pose sent.
  geometry_msgs::PoseWithCovariance publish(const da_bsp::Gmm& belief, const da_bsp::TrackReport& report, const ros::Time& stamp,
                                            const std::optional<da_bsp::Pose2>& odom, std::uint64_t seed);
  void publishFit(double fit);
  da_bsp::LocalizationState state() const { return state_; }

 private:
  const da_bsp::World& world_;
  const int particlecloud_size_;
  std::vector<double> elevations_;  // [m] of each floor
  ros::Publisher belief_pub_, pose_pub_, state_pub_, markers_pub_, cloud_pub_, fit_pub_;
  da_bsp::LocalizationState state_ = da_bsp::LocalizationState::kUninitialized;
};

}  // namespace da_bsp_ros
