// AMCL's parameter names, for a launch file written for AMCL (amcl_drop_in.launch): before the
// options are loaded, each AMCL name that is set and has a meaning here is written to the
// parameter it maps to (with its units converted), and each one that has none is warned about by
// name with the reason, so that nothing a user set is ignored in silence. docs/ros_api.md, "Coming
// from AMCL", has the table.
#pragma once

#include <geometry_msgs/PoseWithCovariance.h>
#include <ros/node_handle.h>

#include <string>
#include <vector>

namespace da_bsp_ros {

struct AmclNamesRead {
  std::vector<std::string> mapped;   // "laser_max_beams -> max_beams (30)"
  std::vector<std::string> ignored;  // "min_particles: a mixture, not particles"
};

// Reads pnh's AMCL names into ours (setParam on pnh) and logs each; throws std::invalid_argument
// naming a mapped parameter of the wrong type.
AmclNamesRead readAmclNames(ros::NodeHandle& pnh);

// `pose` as AMCL's ~initial_pose_x, _y, _a and ~initial_cov_xx, _yy, _aa (save_pose_rate), so that a
// node restarted in the same parameter server starts where this one was; false when its orientation
// is not a unit quaternion (nothing written).
bool saveInitialPose(ros::NodeHandle& pnh, const geometry_msgs::PoseWithCovariance& pose);

}  // namespace da_bsp_ros
