#include "da_bsp_planner/ros/aliased_world_sim_node.h"

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>

#include <cmath>
#include <stdexcept>

#include "da_bsp_planner/GroundTruth.h"
#include "da_bsp_planner/core/common/validation.h"
#include "da_bsp_planner/core/inference/input_checks.h"
#include "da_bsp_planner/core/sim/scenario.h"
#include "da_bsp_planner/ros/msg_conversion.h"
#include "da_bsp_planner/ros/params.h"

namespace da_bsp_ros {

AliasedWorldSimOptions AliasedWorldSimOptions::fromParams(const ros::NodeHandle& pnh) {
  return fromParams(NodeHandleParams(pnh));
}

AliasedWorldSimOptions AliasedWorldSimOptions::fromParams(const ParamSource& pnh) {
  AliasedWorldSimOptions o;
  DA_BSP_LOAD(pnh, o, scenario);
  DA_BSP_LOAD(pnh, o, true_start);
  const bool has_world = pnh.has("world");
  DA_BSP_LOAD(pnh, o, world);
  DA_BSP_LOAD(pnh, o, start_x);
  DA_BSP_LOAD(pnh, o, start_y);
  DA_BSP_LOAD(pnh, o, start_yaw);
  DA_BSP_LOAD(pnh, o, start_floor);
  if (!o.scenario.empty()) {
    if (has_world) throw std::invalid_argument("set scenario or world, not both (the scenario names its world)");
    const da_bsp::Scenario scenario = da_bsp::loadScenario(o.scenario);
    const da_bsp::TrueStart& start = scenario.start(o.true_start);
    o.world = scenario.world;
    o.start_x = start.pose.x;
    o.start_y = start.pose.y;
    o.start_yaw = start.pose.yaw;
    o.start_floor = start.floor;
  } else if (!o.true_start.empty()) {
    throw std::invalid_argument("true_start needs a scenario");
  } else if (!has_world) {
    throw std::invalid_argument("world (the world YAML) or scenario is required");
  }
  DA_BSP_LOAD(pnh, o, odom_rate);
  DA_BSP_LOAD(pnh, o, scan_rate);
  DA_BSP_LOAD(pnh, o, sim_step);
  DA_BSP_LOAD(pnh, o, publish_clock);
  DA_BSP_LOAD(pnh, o, real_time_factor);
  DA_BSP_LOAD(pnh, o, odom_frame);
  DA_BSP_LOAD(pnh, o, base_frame);
  DA_BSP_LOAD(pnh, o, laser_frame);
  DA_BSP_LOAD(pnh, o, laser_x);
  DA_BSP_LOAD(pnh, o, laser_y);
  DA_BSP_LOAD(pnh, o, laser_yaw);
  DA_BSP_LOAD(pnh, o, laser_beams);
  DA_BSP_LOAD(pnh, o, laser_angle_min);
  DA_BSP_LOAD(pnh, o, laser_angle_max);
  DA_BSP_LOAD(pnh, o, laser_range_min);
  DA_BSP_LOAD(pnh, o, laser_range_max);
  da_bsp::DiffDriveSimOptions& r = o.robot;
  DA_BSP_LOAD(pnh, r, max_linear_speed);
  DA_BSP_LOAD(pnh, r, max_angular_speed);
  DA_BSP_LOAD(pnh, r, max_linear_accel);
  DA_BSP_LOAD(pnh, r, max_angular_accel);
  DA_BSP_LOAD(pnh, r, robot_radius);
  DA_BSP_LOAD(pnh, r, command_timeout);
  DA_BSP_LOAD(pnh, r, odom_alpha_rot_rot);
  DA_BSP_LOAD(pnh, r, odom_alpha_rot_trans);
  DA_BSP_LOAD(pnh, r, odom_alpha_trans_trans);
  DA_BSP_LOAD(pnh, r, odom_alpha_trans_rot);
  DA_BSP_LOAD(pnh, r, odom_scale_error);
  DA_BSP_LOAD(pnh, r, odom_yaw_bias);
  DA_BSP_LOAD(pnh, r, range_noise);
  DA_BSP_LOAD(pnh, r, seed);
  DA_BSP_LOAD_AS(pnh, "mismatch_", o.mismatch, added_per_100m2);
  DA_BSP_LOAD_AS(pnh, "mismatch_", o.mismatch, removed_per_100m2);
  DA_BSP_LOAD_AS(pnh, "mismatch_", o.mismatch, object_size);
  DA_BSP_LOAD_AS(pnh, "mismatch_", o.mismatch, seed);
  o.validate();
  return o;
}

void AliasedWorldSimOptions::validate() const {
  using namespace da_bsp;
  requireFinite("start_x", start_x);
  requireFinite("start_y", start_y);
  requireFinite("start_yaw", start_yaw);
  requireAtLeast("start_floor", start_floor, 0);
  requirePositive("odom_rate", odom_rate);
  requirePositive("scan_rate", scan_rate);
  requirePositive("sim_step", sim_step);
  requireNonNegative("real_time_factor", real_time_factor);
  if (!publish_clock && real_time_factor != 1.0)
    throw std::invalid_argument("real_time_factor needs publish_clock (got " + std::to_string(real_time_factor) + ")");
  if (sim_step > 0.5 / std::max(odom_rate, scan_rate))
    throw std::invalid_argument("sim_step must be at most half the period of odom_rate and scan_rate");
  requireFinite("laser_x", laser_x);
  requireFinite("laser_y", laser_y);
  requireFinite("laser_yaw", laser_yaw);
  requireAtLeast("laser_beams", laser_beams, 2);
  if (!(laser_angle_min < laser_angle_max)) throw std::invalid_argument("laser_angle_min must be below laser_angle_max");
  requireNonNegative("laser_range_min", laser_range_min);
  if (!(laser_range_min < laser_range_max)) throw std::invalid_argument("laser_range_min must be below laser_range_max");
  robot.validate();
  mismatch.validate();
  if (odom_frame.empty() || base_frame.empty() || laser_frame.empty())
    throw std::invalid_argument("frame names must not be empty");
}

AliasedWorldSimNode::AliasedWorldSimNode(ros::NodeHandle nh, ros::NodeHandle pnh, AliasedWorldSimOptions options)
    : nh_(nh), pnh_(pnh), options_(std::move(options)), world_(da_bsp::loadWorld(options_.world)) {
  const da_bsp::LaserScan layout =
      da_bsp::makeScanLayout(static_cast<std::size_t>(options_.laser_beams), options_.laser_angle_min, options_.laser_angle_max,
                             options_.laser_range_min, options_.laser_range_max);
  if (options_.start_floor >= static_cast<int>(world_.floors.size()))
    throw std::invalid_argument("start_floor " + std::to_string(options_.start_floor) + " is not a floor of " + options_.world);
  if (options_.mismatch.any()) {
    truth_ = da_bsp::mismatchWorld(world_, options_.mismatch, options_.start_floor,
                                   Eigen::Vector2d(options_.start_x, options_.start_y));
    ROS_INFO("aliased_world_sim: the world is not its map: %zu objects added, %zu removed (seed %lu)", truth_->added,
             truth_->removed, static_cast<unsigned long>(options_.mismatch.seed));
  }
  sim_ = std::make_unique<da_bsp::DiffDriveSim>(
      truth_ ? truth_->world : world_, layout, da_bsp::Pose2{options_.laser_x, options_.laser_y, options_.laser_yaw},
      options_.robot, da_bsp::Pose2{options_.start_x, options_.start_y, options_.start_yaw}, options_.start_floor);
  cmd_sub_ = nh_.subscribe("cmd_vel", 10, &AliasedWorldSimNode::onCmdVel, this);
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 50);
  scan_pub_ = nh_.advertise<sensor_msgs::LaserScan>("scan", 10);
  truth_pub_ = nh_.advertise<da_bsp_planner::GroundTruth>("ground_truth", 50);
  if (options_.publish_clock) clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  teleport_srv_ = nh_.advertiseService("teleport", &AliasedWorldSimNode::onTeleport, this);

  geometry_msgs::TransformStamped mount;
  mount.header.frame_id = options_.base_frame;
  mount.child_frame_id = options_.laser_frame;
  mount.transform = toTransformMsg(sim_->baseToLaser(), world_.laser_height);
  sim_time_ = 1.0;  // ROS reads time 0 as "unset"
  mount.header.stamp = now();
  static_tf_.sendTransform(mount);
  ROS_INFO("aliased_world_sim: %s, %zu floors, start (%.2f, %.2f, %.2f) on %s%s", options_.world.c_str(), world_.floors.size(),
           options_.start_x, options_.start_y, options_.start_yaw, world_.floors[options_.start_floor].name.c_str(),
           options_.publish_clock ? ", publishing /clock" : "");
}

ros::Time AliasedWorldSimNode::now() const {
  return options_.publish_clock ? ros::Time(sim_time_) : ros::Time::now();
}

void AliasedWorldSimNode::onCmdVel(const geometry_msgs::Twist::ConstPtr& msg) {
  bool clamped = false;
  std::string why;
  if (!sim_->command(msg->linear.x, msg->angular.z, now().toSec(), &clamped, &why)) {
    ROS_WARN_THROTTLE(1.0, "aliased_world_sim: dropped cmd_vel: %s", why.c_str());
  } else if (clamped) {
    ROS_WARN_THROTTLE(1.0, "aliased_world_sim: cmd_vel (%.3g m/s, %.3g rad/s) clamped to the limits (%.2f m/s, %.2f rad/s)",
                      msg->linear.x, msg->angular.z, options_.robot.max_linear_speed, options_.robot.max_angular_speed);
  }
}

bool AliasedWorldSimNode::onTeleport(da_bsp_planner::Teleport::Request& req, da_bsp_planner::Teleport::Response& res) {
  std::string why;
  res.success = sim_->teleport(da_bsp::Pose2{req.x, req.y, req.yaw}, req.floor, &why);
  res.message = res.success ? "teleported" : why;
  if (res.success) ROS_INFO("aliased_world_sim: teleported to (%.2f, %.2f, %.2f) on floor %d", req.x, req.y, req.yaw, req.floor);
  return true;
}

void AliasedWorldSimNode::publishOdometry(const ros::Time& stamp) {
  const da_bsp::Pose2& o = sim_->odometry();
  nav_msgs::Odometry odom;
  odom.header.stamp = stamp;
  odom.header.frame_id = options_.odom_frame;
  odom.child_frame_id = options_.base_frame;
  odom.pose.pose = toPoseMsg(o);
  odom.twist.twist.linear.x = sim_->linearVelocity();
  odom.twist.twist.angular.z = sim_->angularVelocity();
  // A diagonal covariance of the order of the drift model's, so consumers see finite numbers.
  for (int i : {0, 7}) odom.pose.covariance[i] = 0.01;
  odom.pose.covariance[35] = 0.01;
  for (int i : {0, 7, 35}) odom.twist.covariance[i] = 0.01;
  for (int i : {14, 21, 28}) odom.pose.covariance[i] = odom.twist.covariance[i] = 1e6;  // unused 3D parts
  odom_pub_.publish(odom);

  geometry_msgs::TransformStamped t;
  t.header = odom.header;
  t.child_frame_id = options_.base_frame;
  t.transform = toTransformMsg(o);
  tf_.sendTransform(t);

  da_bsp_planner::GroundTruth truth;
  truth.header.stamp = stamp;
  truth.header.frame_id = world_.frame;
  truth.floor = sim_->floor();
  truth.floor_name = world_.floors[sim_->floor()].name;
  truth.pose = toPoseMsg(sim_->truth(), world_.floors[sim_->floor()].elevation);
  truth_pub_.publish(truth);
}

void AliasedWorldSimNode::publishScan(const ros::Time& stamp) {
  sensor_msgs::LaserScan msg = toMsg(sim_->scan());
  msg.header.stamp = stamp;
  msg.header.frame_id = options_.laser_frame;
  msg.scan_time = static_cast<float>(1.0 / options_.scan_rate);
  msg.time_increment = 0.0f;  // the simulated laser takes the whole scan at once
  scan_pub_.publish(msg);
}

void AliasedWorldSimNode::run() {
  const double dt = options_.sim_step;
  const double odom_period = 1.0 / options_.odom_rate, scan_period = 1.0 / options_.scan_rate;
  double next_odom = 0.0, next_scan = 0.0, t = 0.0;  // simulated seconds since start
  const ros::WallTime wall_start = ros::WallTime::now();
  // Stamps in double seconds, checked before a ros::Time is built from them: another node's /clock
  // near the end of ROS time would make ros::Time throw.
  const double ros_start = ros::Time::now().toSec();
  while (ros::ok()) {
    ros::spinOnce();
    sim_->step(dt, options_.publish_clock ? sim_time_ : ros_start + t);
    t += dt;
    sim_time_ += dt;
    const double after_s = options_.publish_clock ? sim_time_ : ros_start + t;
    if (after_s > da_bsp::kRosTimeEnd - da_bsp::kStampHeadroom) {
      ROS_ERROR_THROTTLE(5.0, "aliased_world_sim: the clock is at %.0f s, the end of ROS time: nothing is published", after_s);
    } else {
      const ros::Time after(after_s);
      if (options_.publish_clock) {
        rosgraph_msgs::Clock clock;
        clock.clock = after;
        clock_pub_.publish(clock);
      }
      if (t + 1e-9 >= next_odom) {
        publishOdometry(after);
        next_odom += odom_period;
      }
      if (t + 1e-9 >= next_scan) {
        publishScan(after);
        next_scan += scan_period;
      }
    }
    // Pace: real time, real_time_factor times real time, or (0) as fast as possible.
    const double factor = options_.publish_clock ? options_.real_time_factor : 1.0;
    if (factor > 0.0) {
      const ros::WallTime due = wall_start + ros::WallDuration(t / factor);
      const ros::WallDuration wait = due - ros::WallTime::now();
      if (wait > ros::WallDuration(0)) wait.sleep();
    }
  }
}

}  // namespace da_bsp_ros
