#include "da_bsp_planner/ros/amcl_params.h"

#include <ros/console.h>

#include <cmath>
#include <stdexcept>
#include <utility>

#include "da_bsp_planner/ros/msg_conversion.h"
#include "da_bsp_planner/ros/params.h"

namespace da_bsp_ros {

namespace {

struct Mapped {
  const char* amcl;
  const char* ours;
  bool root;  // AMCL's odometry alphas are variances per unit of motion; ours standard deviations
};

// AMCL's names with a meaning here. Those with the same name (update_min_d, update_min_a,
// transform_tolerance, initial_pose_*, initial_cov_*, save_pose_rate) are read as they are.
constexpr Mapped kMapped[] = {
    {"laser_max_beams", "max_beams", false},
    {"laser_max_range", "laser_range_max", false},
    {"laser_z_hit", "z_hit", false},
    {"laser_z_rand", "z_rand", false},
    {"laser_z_max", "z_max", false},
    {"laser_sigma_hit", "sigma_hit", false},
    {"odom_alpha1", "odom_alpha_rot_rot", true},
    {"odom_alpha2", "odom_alpha_rot_trans", true},
    {"odom_alpha3", "odom_alpha_trans_trans", true},
    {"odom_alpha4", "odom_alpha_trans_rot", true},
    {"odom_frame_id", "odom_frame", false},
    {"base_frame_id", "base_frame", false},
};

// AMCL's names without one, and why.
const std::pair<const char*, const char*> kIgnored[] = {
    {"min_particles", "a mixture, not particles: max_components caps it"},
    {"max_particles", "a mixture, not particles: max_components caps it"},
    {"kld_err", "no particle count to adapt"},
    {"kld_z", "no particle count to adapt"},
    {"resample_interval", "no resampling: components are pruned (prune_relative)"},
    {"selective_resampling", "no resampling"},
    {"recovery_alpha_slow", "lost detection is explained_slow_smoothing / explained_drop"},
    {"recovery_alpha_fast", "lost detection is explained_smoothing / lost_explained"},
    {"odom_alpha5", "the omni model's; the motion model is differential"},
    {"odom_model_type", "the motion model is differential (diff)"},
    {"laser_model_type", "the beam model is the likelihood field with a free-space check"},
    {"laser_z_short", "no short-reading part in the beam model"},
    {"laser_lambda_short", "no short-reading part in the beam model"},
    {"laser_likelihood_max_dist", "the world's max_distance (2 m for a map_server YAML)"},
    {"laser_min_range", "each scan's range_min is used"},
    {"gui_publish_rate", "belief_markers come with every belief"},
    {"tf_broadcast", "map->odom is always published"},
    {"global_frame_id", "the frame is the world's `frame` (map for a map_server YAML)"},
    {"use_map_topic", "amcl_drop_in.launch's use_map_topic argument sets map_topic"},
    {"first_map_only", "with map_topic only the first map is used"},
};

}  // namespace

AmclNamesRead readAmclNames(ros::NodeHandle& pnh) {
  AmclNamesRead read;
  for (const Mapped& m : kMapped) {
    if (!pnh.hasParam(m.amcl)) continue;
    XmlRpc::XmlRpcValue v;
    pnh.getParam(m.amcl, v);
    std::string shown;
    if (v.getType() == XmlRpc::XmlRpcValue::TypeString) {
      std::string s;
      load(pnh, m.amcl, s);
      pnh.setParam(m.ours, s);
      shown = s;
    } else if (std::string(m.ours) == "max_beams") {
      int n = 0;
      load(pnh, m.amcl, n);
      pnh.setParam(m.ours, n);
      shown = std::to_string(n);
    } else {
      double x = 0.0;
      load(pnh, m.amcl, x);
      if (std::string(m.amcl) == "laser_max_range" && x <= 0.0) {  // AMCL's -1: the scan's own
        read.ignored.push_back("laser_max_range " + std::to_string(x) + ": laser_range_max stays");
        continue;
      }
      if (m.root && !(x >= 0.0)) throw std::invalid_argument(paramName(pnh, m.amcl) + " must be a variance >= 0");
      const double ours = m.root ? std::sqrt(x) : x;
      pnh.setParam(m.ours, ours);
      shown = std::to_string(ours) + (m.root ? " (the square root of AMCL's " + std::to_string(x) + ")" : "");
    }
    read.mapped.push_back(std::string(m.amcl) + " -> " + m.ours + " " + shown);
    ROS_INFO("da_bsp_planner: AMCL's %s read as %s = %s", m.amcl, m.ours, shown.c_str());
  }
  for (const auto& [name, why] : kIgnored) {
    if (!pnh.hasParam(name)) continue;
    read.ignored.push_back(std::string(name) + ": " + why);
    ROS_WARN("da_bsp_planner: AMCL's parameter %s has no meaning here and is ignored (%s)", paramName(pnh, name).c_str(), why);
  }
  return read;
}

bool saveInitialPose(ros::NodeHandle& pnh, const geometry_msgs::PoseWithCovariance& pose) {
  const geometry_msgs::Quaternion& q = pose.pose.orientation;
  double yaw = 0.0;
  if (!yawFromQuaternion(q.x, q.y, q.z, q.w, &yaw)) return false;
  pnh.setParam("initial_pose_x", pose.pose.position.x);
  pnh.setParam("initial_pose_y", pose.pose.position.y);
  pnh.setParam("initial_pose_a", yaw);
  pnh.setParam("initial_cov_xx", pose.covariance[0]);
  pnh.setParam("initial_cov_yy", pose.covariance[7]);
  pnh.setParam("initial_cov_aa", pose.covariance[35]);
  return true;
}

}  // namespace da_bsp_ros
