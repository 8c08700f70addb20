// The node's options: the core's Options structs (their member initialisers are the defaults) and the
// node's own, read from the private parameters. A bad value or type stops start-up naming the
// parameter. Every parameter is in config/da_bsp_planner.yaml with its unit.
#pragma once

#include <ros/node_handle.h>

#include <string>

#include "da_bsp_planner/core/belief/belief_io.h"
#include "da_bsp_planner/core/belief/pose_report.h"
#include "da_bsp_planner/core/inference/belief_tracker.h"
#include "da_bsp_planner/core/inference/input_checks.h"
#include "da_bsp_planner/core/laser/laser_model.h"
#include "da_bsp_planner/core/models/se2_motion_model.h"
#include "da_bsp_planner/core/planning/plan_request.h"
#include "da_bsp_planner/core/planning/planner.h"
#include "da_bsp_planner/core/planning/viewpoints.h"
#include "da_bsp_planner/core/world/scene_events.h"
#include "da_bsp_planner/ros/params.h"

namespace da_bsp_ros {

struct DaBspPlannerOptions {
  std::string world, primitives;
  // A scenario file (config/scenarios): the world and the start belief from it, instead of world and
  // initial_components (setting either as well is an error). Its true starts are not read.
  std::string scenario;
  // Or the topic of a map_server grid (AMCL's use_map_topic): the node waits for it at start-up and
  // localises on that one floor (not with world or scenario); it then publishes no `map` of its own.
  std::string map_topic;
  // The aliasing map the aliasing_map tool wrote for this world (its PREFIX): each floor's layer found
  // (PREFIX_<floor>.yaml) is published latched on aliasing_map/<floor>. Empty: none.
  std::string aliasing_map;
  std::string odom_frame = "odom", base_frame = "base_link";
  double transform_tolerance = 0.1;       // [s] map->odom is stamped this far ahead (as AMCL)
  double max_stamp_offset = 10.0;         // [s] scans and odometry stamped farther from now are dropped
  double odom_tolerance = 0.5;            // [s] a scan this far past the newest odometry takes its pose; farther: dropped
  int particlecloud_size = 200;           // poses drawn from the mixture on particlecloud per belief; 0: none
  double save_pose_rate = 0.0;            // [Hz] writes ~initial_pose_* / ~initial_cov_* (AMCL's: 0.5); 0: never
  double odom_timeout = 1.0;              // [s] no usable odometry this long while scans come: the covariance grows
  double max_odom_jump = 0.5;             // [m] odometry moving more than this + max_odom_speed * dt between
  double max_odom_speed = 3.0;            // [m/s]   two messages jumped: a kidnap
  da_bsp::PlanRequestLimits plan_limits;  // max_samples, max_plan_primitives, max_plan_updates
  int initialpose_floor = 0;
  // initial_sigma_xy [m], initial_sigma_yaw [rad]: of initial components and initial poses that give none
  da_bsp::BeliefDefaults initial;
  // initial_components (a list of {x, y, yaw, floor, sigma_xy, sigma_yaw, weight}): loadInitialBelief.
  da_bsp::LaserModelOptions laser;
  da_bsp::BeliefTrackerOptions tracker;  // gating, the update, global search, lost detection
  da_bsp::PlannerOptions planner;        // planner.update is set from tracker.update
  da_bsp::ViewpointOptions viewpoints;   // plan_action's candidate paths from the map, besides the primitives
  da_bsp::Se2MotionOptions motion;
  da_bsp::SceneEventsOptions events;
  da_bsp::PoseReportOptions report;

  DaBspPlannerOptions() { planner.plan_timeout = 5.0; }  // [s] plan_timeout: the node answers or says why

  static DaBspPlannerOptions fromParams(const ros::NodeHandle& pnh);  // throws naming the parameter
  static DaBspPlannerOptions fromParams(const ParamSource& pnh);
  void validate() const;
};

// The start belief: the scenario's initial_components when options.scenario is set, else the
// parameter initial_components (the same format, core/belief/belief_io.h, one parser for both); empty
// when neither is set or the list is empty. Throws naming the component and field.
da_bsp::Gmm loadInitialBelief(const ros::NodeHandle& pnh, const DaBspPlannerOptions& options, int num_floors);
da_bsp::Gmm loadInitialBelief(const ParamSource& pnh, const DaBspPlannerOptions& options, int num_floors);

}  // namespace da_bsp_ros
