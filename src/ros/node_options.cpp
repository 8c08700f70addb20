#include "da_bsp_planner/ros/node_options.h"

#include <cmath>
#include <stdexcept>

#include "da_bsp_planner/core/belief/belief_io.h"
#include "da_bsp_planner/core/common/validation.h"
#include "da_bsp_planner/core/inference/input_checks.h"
#include "da_bsp_planner/core/sim/scenario.h"
#include "da_bsp_planner/ros/params.h"

namespace da_bsp_ros {

namespace {

// Each Options struct from the private parameters named as its fields (as fuse's loadFromROS); a
// parameter not set keeps the field's default, one of the wrong type throws naming it.

void loadFromParams(const ParamSource& pnh, da_bsp::BeamModelOptions& o) {
  DA_BSP_LOAD(pnh, o, sigma_hit);
  DA_BSP_LOAD(pnh, o, z_hit);
  DA_BSP_LOAD(pnh, o, z_rand);
  DA_BSP_LOAD(pnh, o, z_max);
  DA_BSP_LOAD(pnh, o, laser_range_max);
  DA_BSP_LOAD(pnh, o, max_beams);
  DA_BSP_LOAD(pnh, o, see_through_margin);
  DA_BSP_LOAD(pnh, o, see_through_tolerance);
  DA_BSP_LOAD(pnh, o, unmapped_hit_share);
  DA_BSP_LOAD(pnh, o, effective_beams);
}

void loadFromParams(const ParamSource& pnh, da_bsp::LaserModelOptions& o) {
  loadFromParams(pnh, o.beams);
  DA_BSP_LOAD(pnh, o, global_effective_beams);
  DA_BSP_LOAD(pnh, o, match_basin);
  DA_BSP_LOAD(pnh, o, search_step);
  DA_BSP_LOAD(pnh, o, min_clearance);
  DA_BSP_LOAD(pnh, o.matcher, robust_scale);
  DA_BSP_LOAD(pnh, o.matcher, max_iterations);
  DA_BSP_LOAD(pnh, o.matcher, degenerate_sigma);
}

void loadFromParams(const ParamSource& pnh, da_bsp::UpdateOptions& o) {
  std::string policy = da_bsp::toString(o.policy);
  load(pnh, "policy", policy);
  o.policy = da_bsp::parsePolicy(policy);
  DA_BSP_LOAD(pnh, o, candidate_sigma);
  DA_BSP_LOAD(pnh, o, prune_relative);
  DA_BSP_LOAD(pnh, o, merge_gate_squared);
  DA_BSP_LOAD(pnh, o, max_components);
}

void loadFromParams(const ParamSource& pnh, da_bsp::GlobalSearchOptions& o) {
  DA_BSP_LOAD(pnh, o, global_hypotheses);
  DA_BSP_LOAD(pnh, o, global_evidence_ratio);
}

void loadFromParams(const ParamSource& pnh, da_bsp::BeliefTrackerOptions& o) {
  DA_BSP_LOAD(pnh, o, update_min_d);
  DA_BSP_LOAD(pnh, o, update_min_a);
  DA_BSP_LOAD(pnh, o, fit_distance);
  DA_BSP_LOAD(pnh, o, explained_smoothing);
  DA_BSP_LOAD(pnh, o, explained_slow_smoothing);
  DA_BSP_LOAD(pnh, o, explained_drop);
  DA_BSP_LOAD(pnh, o, lost_explained);
  DA_BSP_LOAD(pnh, o, recover);
  DA_BSP_LOAD(pnh, o, recovery_share);
  DA_BSP_LOAD(pnh, o, confirm_weight);
  DA_BSP_LOAD(pnh, o, max_unrepresented);
  DA_BSP_LOAD(pnh, o, recovery_cooldown);
  DA_BSP_LOAD(pnh, o, mount_alarm_recoveries);
  DA_BSP_LOAD(pnh, o, mount_alarm_window);
  DA_BSP_LOAD(pnh, o, view_cell);
  DA_BSP_LOAD(pnh, o, view_memory);
  DA_BSP_LOAD(pnh, o, unseen_speed);
  DA_BSP_LOAD(pnh, o, unseen_yaw_rate);
  DA_BSP_LOAD(pnh, o, look_alike_window);
  DA_BSP_LOAD(pnh, o, look_alike_margin);
  DA_BSP_LOAD(pnh, o, look_alike_floor);
  loadFromParams(pnh, o.update);
  loadFromParams(pnh, o.global);
}

void loadFromParams(const ParamSource& pnh, da_bsp::CostOptions& o) {
  DA_BSP_LOAD(pnh, o, control_weight);
  DA_BSP_LOAD(pnh, o, goal_weight);
  DA_BSP_LOAD(pnh, o, uncertainty_weight);
  DA_BSP_LOAD(pnh, o, ambiguity_weight);
  DA_BSP_LOAD(pnh, o, ambiguity_epsilon);
  std::string covariance = da_bsp::toString(o.covariance_cost);
  load(pnh, "covariance_cost", covariance);
  o.covariance_cost = da_bsp::parseCovarianceCost(covariance);
  std::string ambiguity = da_bsp::toString(o.ambiguity_cost);
  load(pnh, "ambiguity_cost", ambiguity);
  o.ambiguity_cost = da_bsp::parseAmbiguityCost(ambiguity);
}

void loadFromParams(const ParamSource& pnh, da_bsp::PlannerOptions& o) {
  DA_BSP_LOAD(pnh, o, samples);
  DA_BSP_LOAD(pnh, o, seed);
  DA_BSP_LOAD(pnh, o, threads);
  DA_BSP_LOAD(pnh, o, plan_timeout);
  DA_BSP_LOAD(pnh, o, horizon);
  DA_BSP_LOAD(pnh, o, hypothesis_budget);
  DA_BSP_LOAD(pnh, o, branch_and_bound);
  DA_BSP_LOAD(pnh, o, max_collision_risk);
  loadFromParams(pnh, o.cost);
}

void loadFromParams(const ParamSource& pnh, da_bsp::ViewpointOptions& o) {
  DA_BSP_LOAD(pnh, o, viewpoints);
  DA_BSP_LOAD(pnh, o, viewpoint_max_length);
  DA_BSP_LOAD(pnh, o, viewpoint_min_length);
  DA_BSP_LOAD(pnh, o, viewpoint_lattice);
  DA_BSP_LOAD(pnh, o, viewpoint_clearance);
}

void loadFromParams(const ParamSource& pnh, da_bsp::Se2MotionOptions& o) {
  DA_BSP_LOAD(pnh, o, odom_alpha_rot_rot);
  DA_BSP_LOAD(pnh, o, odom_alpha_rot_trans);
  DA_BSP_LOAD(pnh, o, odom_alpha_trans_trans);
  DA_BSP_LOAD(pnh, o, odom_alpha_trans_rot);
}

void loadFromParams(const ParamSource& pnh, da_bsp::SceneEventsOptions& o) {
  DA_BSP_LOAD(pnh, o, unknown_prior);
  DA_BSP_LOAD(pnh, o, occupied_prior);
}

void loadFromParams(const ParamSource& pnh, da_bsp::PoseReportOptions& o) {
  DA_BSP_LOAD(pnh, o, mode_switch_margin);
  DA_BSP_LOAD(pnh, o, localized_weight);
  DA_BSP_LOAD(pnh, o, localized_sigma_xy);
}

void loadFromParams(const ParamSource& pnh, da_bsp::PlanRequestLimits& o) {
  DA_BSP_LOAD(pnh, o, max_samples);
  DA_BSP_LOAD(pnh, o, max_plan_primitives);
  DA_BSP_LOAD(pnh, o, max_plan_updates);
}

void loadFromParams(const ParamSource& pnh, da_bsp::BeliefDefaults& o) {
  DA_BSP_LOAD(pnh, o, initial_sigma_xy);
  DA_BSP_LOAD(pnh, o, initial_sigma_yaw);
}

}  // namespace

DaBspPlannerOptions DaBspPlannerOptions::fromParams(const ros::NodeHandle& pnh) {
  return fromParams(NodeHandleParams(pnh));
}

DaBspPlannerOptions DaBspPlannerOptions::fromParams(const ParamSource& pnh) {
  DaBspPlannerOptions o;
  DA_BSP_LOAD(pnh, o, scenario);
  DA_BSP_LOAD(pnh, o, map_topic);
  DA_BSP_LOAD(pnh, o, aliasing_map);
  DA_BSP_LOAD(pnh, o, world);
  const bool has_world = !o.world.empty();
  if (!o.map_topic.empty()) {
    if (has_world || !o.scenario.empty()) throw std::invalid_argument("set map_topic or world / scenario, not both");
  } else if (!o.scenario.empty()) {
    if (has_world) throw std::invalid_argument("set scenario or world, not both (the scenario names its world)");
    if (pnh.has("initial_components"))
      throw std::invalid_argument("set scenario or initial_components, not both (the scenario holds the start belief)");
    o.world = da_bsp::loadScenario(o.scenario).world;
  } else if (!has_world) {
    throw std::invalid_argument("world (the world YAML), scenario or map_topic is required");
  }
  DA_BSP_LOAD(pnh, o, primitives);
  if (o.primitives.empty()) throw std::invalid_argument("primitives (the primitives YAML) is required");
  DA_BSP_LOAD(pnh, o, odom_frame);
  DA_BSP_LOAD(pnh, o, base_frame);
  DA_BSP_LOAD(pnh, o, transform_tolerance);
  DA_BSP_LOAD(pnh, o, max_stamp_offset);
  DA_BSP_LOAD(pnh, o, odom_tolerance);
  DA_BSP_LOAD(pnh, o, odom_timeout);
  DA_BSP_LOAD(pnh, o, save_pose_rate);
  DA_BSP_LOAD(pnh, o, particlecloud_size);
  DA_BSP_LOAD(pnh, o, max_odom_jump);
  DA_BSP_LOAD(pnh, o, max_odom_speed);
  DA_BSP_LOAD(pnh, o, initialpose_floor);
  loadFromParams(pnh, o.initial);
  loadFromParams(pnh, o.laser);
  loadFromParams(pnh, o.tracker);
  loadFromParams(pnh, o.planner);
  loadFromParams(pnh, o.viewpoints);
  loadFromParams(pnh, o.motion);
  loadFromParams(pnh, o.events);
  loadFromParams(pnh, o.report);
  loadFromParams(pnh, o.plan_limits);
  o.planner.update = o.tracker.update;  // inference and planning run the same update
  o.validate();
  return o;
}

#undef DA_BSP_LOAD

void DaBspPlannerOptions::validate() const {
  using namespace da_bsp;
  requireNonNegative("transform_tolerance", transform_tolerance);
  requireAtMost("transform_tolerance", transform_tolerance, 10.0,
                "map->odom is stamped this far ahead, and every tf listener takes it as valid until then");
  requirePositive("max_stamp_offset", max_stamp_offset);
  requireAtMost("max_stamp_offset", max_stamp_offset, kMaxTimeParameter, "a day; a clock further off is a wrong clock");
  requirePositive("odom_tolerance", odom_tolerance);
  requireAtMost("odom_tolerance", odom_tolerance, 10.0,
                "the odometry kept: a scan takes the pose of at most this long before it");
  requireAtLeast("particlecloud_size", particlecloud_size, 0);
  requireAtMost("particlecloud_size", particlecloud_size, 100000, "poses per message");
  requireNonNegative("save_pose_rate", save_pose_rate);
  if (save_pose_rate > 0.0 && save_pose_rate < 1.0 / kMaxTimeParameter)
    throw std::invalid_argument("save_pose_rate must be 0 (off) or at least once a day (" +
                                std::to_string(1.0 / kMaxTimeParameter) + " Hz), got " + std::to_string(save_pose_rate));
  requireAtMost("save_pose_rate", save_pose_rate, 100.0, "a parameter-server write per scan at most");
  if (!(odom_timeout >= odom_tolerance))  // below it a scan still takes the newest pose
    throw std::invalid_argument("odom_timeout must be at least odom_tolerance (" + std::to_string(odom_tolerance) + " s), got " +
                                std::to_string(odom_timeout));
  requireAtMost("odom_timeout", odom_timeout, kMaxTimeParameter, "a day");
  requirePositive("max_odom_jump", max_odom_jump);
  requirePositive("max_odom_speed", max_odom_speed);
  requireAtLeast("max_samples", plan_limits.max_samples, 1);
  requireAtLeast("max_plan_primitives", plan_limits.max_plan_primitives, 1);
  requireAtLeast("max_plan_updates", plan_limits.max_plan_updates, 1);
  if (!(planner.plan_timeout > 0.0))
    throw std::invalid_argument("plan_timeout must be positive (got " + std::to_string(planner.plan_timeout) + ")");
  requireAtLeast("initialpose_floor", initialpose_floor, 0);
  initial.validate();
  laser.validate();
  tracker.validate();
  planner.validate();
  viewpoints.validate();
  motion.validate();
  events.validate();
  report.validate();
  if (odom_frame.empty() || base_frame.empty()) throw std::invalid_argument("odom_frame and base_frame must not be empty");
  if (odom_frame == base_frame)
    throw std::invalid_argument("odom_frame and base_frame are both '" + odom_frame + "' (odometry is odom_frame -> base_frame)");
}

da_bsp::Gmm loadInitialBelief(const ros::NodeHandle& pnh, const DaBspPlannerOptions& options, int num_floors) {
  return loadInitialBelief(NodeHandleParams(pnh), options, num_floors);
}

da_bsp::Gmm loadInitialBelief(const ParamSource& pnh, const DaBspPlannerOptions& options, int num_floors) {
  if (!options.scenario.empty()) return da_bsp::loadBelief(options.scenario, num_floors, options.initial);
  const bool amcl = pnh.has("initial_pose_x") || pnh.has("initial_pose_y") || pnh.has("initial_pose_a");
  XmlRpc::XmlRpcValue list;
  if (pnh.get("initial_components", list)) {
    if (amcl) throw std::invalid_argument("set initial_components or AMCL's initial_pose_x/y/a, not both");
    return da_bsp::parseBelief(toYaml(list), num_floors, "initial_components", options.initial);
  }
  if (!amcl) return {};
  // AMCL's start pose, with AMCL's defaults (0, 0, 0; 0.5 m, 0.5 m, pi/12 rad of sigma), on
  // initialpose_floor.
  double x = 0.0, y = 0.0, a = 0.0, xx = 0.25, yy = 0.25, aa = std::pow(M_PI / 12.0, 2);
  load(pnh, "initial_pose_x", x);
  load(pnh, "initial_pose_y", y);
  load(pnh, "initial_pose_a", a);
  load(pnh, "initial_cov_xx", xx);
  load(pnh, "initial_cov_yy", yy);
  load(pnh, "initial_cov_aa", aa);
  for (const auto& [name, v] :
       {std::pair<const char*, double>{"initial_pose_x", x}, {"initial_pose_y", y}, {"initial_pose_a", a}})
    if (!(std::abs(v) <= da_bsp::kMaxCoordinate)) throw std::invalid_argument(pnh.fullName(name) + " must be finite, within 1e6");
  for (const auto& [name, v] :
       {std::pair<const char*, double>{"initial_cov_xx", xx}, {"initial_cov_yy", yy}, {"initial_cov_aa", aa}})
    if (!(v >= da_bsp::kMinSigma * da_bsp::kMinSigma && v <= da_bsp::kMaxSigma * da_bsp::kMaxSigma))
      throw std::invalid_argument(pnh.fullName(name) + " must be a variance in [1e-12, 1e12]");
  da_bsp::Component c;
  c.weight = 1.0;
  c.mean = Eigen::Vector3d(x, y, da_bsp::wrapAngle(a));
  c.cov = Eigen::Vector3d(xx, yy, aa).asDiagonal();
  c.floor = options.initialpose_floor;
  da_bsp::Gmm g;
  g.components = {c};
  ROS_INFO(
      "da_bsp_planner: start belief from AMCL's initial_pose_x/y/a (%.3f m, %.3f m, %.3f rad), initial_cov_xx/yy/aa "
      "(%.3g m2, %.3g m2, %.3g rad2), on floor %d",
      x, y, a, xx, yy, aa, options.initialpose_floor);
  return g;
}

}  // namespace da_bsp_ros
