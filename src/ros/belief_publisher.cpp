#include "da_bsp_planner/ros/belief_publisher.h"

#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <std_msgs/Float64.h>
#include <std_msgs/String.h>
#include <visualization_msgs/MarkerArray.h>

#include "da_bsp_planner/GmmBelief.h"
#include "da_bsp_planner/core/belief/gmm_samples.h"
#include "da_bsp_planner/ros/markers.h"
#include "da_bsp_planner/ros/msg_conversion.h"

namespace da_bsp_ros {

BeliefPublisher::BeliefPublisher(ros::NodeHandle& nh, const da_bsp::World& world, int particlecloud_size)
    : world_(world), particlecloud_size_(particlecloud_size) {
  for (const da_bsp::Floor& f : world_.floors) elevations_.push_back(f.elevation);
  belief_pub_ = nh.advertise<da_bsp_planner::GmmBelief>("belief", 5);
  pose_pub_ = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("pose", 5, true);
  markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("belief_markers", 2);
  cloud_pub_ = nh.advertise<geometry_msgs::PoseArray>("particlecloud", 2, true);
  fit_pub_ = nh.advertise<std_msgs::Float64>("scan_fit", 5);
  state_pub_ = nh.advertise<std_msgs::String>("localization_state", 1, true);
  std_msgs::String state;
  state.data = da_bsp::toString(state_);
  state_pub_.publish(state);
}

geometry_msgs::PoseWithCovariance BeliefPublisher::publish(const da_bsp::Gmm& gmm, const da_bsp::TrackReport& tracked,
                                                           const ros::Time& stamp, const std::optional<da_bsp::Pose2>& odom,
                                                           std::uint64_t seed) {
  da_bsp_planner::GmmBelief belief = toBeliefMsg(gmm, world_);
  belief.header.stamp = stamp;
  belief_pub_.publish(belief);
  const da_bsp::PoseReport& report = tracked.pose;
  geometry_msgs::PoseWithCovarianceStamped pose;
  pose.header = belief.header;
  const da_bsp::Pose2 mode =
      odom && tracked.map_to_odom ? da_bsp::compose(*tracked.map_to_odom, *odom) : da_bsp::Pose2::fromVector(report.mean);
  pose.pose.pose = toPoseMsg(mode, elevations_[report.floor]);
  setPlanarCovariance(report.cov, pose.pose.covariance);
  pose.pose.covariance[2 * 6 + 2] = da_bsp::floorVariance(gmm, elevations_, report.floor);
  pose_pub_.publish(pose);
  if (tracked.state != state_) {
    ROS_INFO("da_bsp_planner: localization state %s -> %s (mode weight %.3f)", da_bsp::toString(state_),
             da_bsp::toString(tracked.state), report.weight);
    state_ = tracked.state;
    std_msgs::String msg;
    msg.data = da_bsp::toString(state_);
    state_pub_.publish(msg);
  }
  markers_pub_.publish(beliefMarkers(gmm, world_, stamp));
  if (particlecloud_size_ > 0 && cloud_pub_.getNumSubscribers() > 0) {
    geometry_msgs::PoseArray cloud;
    cloud.header = belief.header;
    cloud.header.frame_id = world_.frame;
    for (const da_bsp::PoseSample& s : da_bsp::samplePoses(gmm, static_cast<std::size_t>(particlecloud_size_), seed))
      cloud.poses.push_back(toPoseMsg(s.pose, elevations_[s.floor]));
    cloud_pub_.publish(cloud);
  }
  return pose.pose;
}

void BeliefPublisher::publishFit(double fit) {
  std_msgs::Float64 msg;
  msg.data = fit;
  fit_pub_.publish(msg);
}

}  // namespace da_bsp_ros
