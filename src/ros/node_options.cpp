#include "da_bsp_planner/ros/node_options.h"

#include <stdexcept>

#include "da_bsp_planner/core/common/validation.h"
#include "da_bsp_planner/ros/params.h"

namespace da_bsp_ros {

PlannerNodeOptions PlannerNodeOptions::fromParams(const ros::NodeHandle& pnh) {
  PlannerNodeOptions o;
  if (!pnh.getParam("world", o.world)) throw std::invalid_argument("world (the world YAML) is required");
  if (!pnh.getParam("primitives", o.primitives)) throw std::invalid_argument("primitives (the primitives YAML) is required");
  load(pnh, "odom_frame", o.odom_frame);
  load(pnh, "base_frame", o.base_frame);
  da_bsp::BeliefTrackerOptions& t = o.tracker;
  load(pnh, "update_min_d", t.update_min_d);
  load(pnh, "update_min_a", t.update_min_a);
  load(pnh, "transform_tolerance", o.transform_tolerance);
  load(pnh, "max_stamp_offset", o.max_stamp_offset);
  load(pnh, "max_odom_jump", o.max_odom_jump);
  load(pnh, "max_odom_speed", o.max_odom_speed);
  load(pnh, "max_samples", o.plan_limits.max_samples);
  load(pnh, "max_plan_primitives", o.plan_limits.max_primitives);
  load(pnh, "max_plan_evaluations", o.plan_limits.max_evaluations);
  load(pnh, "plan_timeout", o.planner.time_budget);
  load(pnh, "fit_distance", t.fit_distance);
  load(pnh, "explained_smoothing", t.explained_smoothing);
  load(pnh, "explained_slow_smoothing", t.explained_slow_smoothing);
  load(pnh, "explained_drop", t.explained_drop);
  load(pnh, "lost_explained", t.lost_explained);
  load(pnh, "recover", t.recover);
  load(pnh, "recovery_share", t.recovery_share);
  load(pnh, "recovery_cooldown", t.recovery_cooldown);
  load(pnh, "initialpose_floor", o.initialpose_floor);
  load(pnh, "initial_sigma_xy", o.initial.sigma_xy);
  load(pnh, "initial_sigma_yaw", o.initial.sigma_yaw);
  da_bsp::BeamModelOptions& b = o.laser.beams;
  load(pnh, "sigma_hit", b.sigma_hit);
  load(pnh, "z_hit", b.z_hit);
  load(pnh, "z_rand", b.z_rand);
  load(pnh, "z_max", b.z_max);
  load(pnh, "laser_range_max", b.range_max);
  load(pnh, "max_beams", b.max_beams);
  load(pnh, "see_through_margin", b.see_through_margin);
  load(pnh, "effective_beams", b.effective_beams);
  load(pnh, "unknown_prior", o.events.unknown_prior);
  load(pnh, "occupied_prior", o.events.occupied_prior);
  load(pnh, "match_basin", o.laser.match_basin);
  load(pnh, "search_step", o.laser.search_step);
  load(pnh, "robust_scale", o.laser.matcher.robust_scale);
  load(pnh, "max_iterations", o.laser.matcher.max_iterations);
  load(pnh, "degenerate_sigma", o.laser.matcher.degenerate_sigma);
  load(pnh, "min_clearance", o.laser.min_clearance);
  std::string policy = da_bsp::toString(t.update.policy);
  load(pnh, "policy", policy);
  t.update.policy = da_bsp::parsePolicy(policy);
  load(pnh, "candidate_sigma", t.update.candidate_sigma);
  load(pnh, "prune_relative", t.update.prune_relative);
  load(pnh, "merge_gate_squared", t.update.merge_gate_squared);
  load(pnh, "max_components", t.update.max_components);
  load(pnh, "samples", o.planner.samples);
  load(pnh, "seed", o.planner.seed);
  load(pnh, "threads", o.planner.threads);
  da_bsp::CostOptions& c = o.planner.cost;
  load(pnh, "control_weight", c.control_weight);
  load(pnh, "goal_weight", c.goal_weight);
  load(pnh, "uncertainty_weight", c.uncertainty_weight);
  load(pnh, "ambiguity_weight", c.ambiguity_weight);
  load(pnh, "ambiguity_epsilon", c.ambiguity_epsilon);
  std::string covariance = da_bsp::toString(c.covariance);
  load(pnh, "covariance_cost", covariance);
  c.covariance = da_bsp::parseCovarianceCost(covariance);
  load(pnh, "odom_alpha_rot_rot", o.motion.odom_alpha_rot_rot);
  load(pnh, "odom_alpha_rot_trans", o.motion.odom_alpha_rot_trans);
  load(pnh, "odom_alpha_trans_trans", o.motion.odom_alpha_trans_trans);
  load(pnh, "odom_alpha_trans_rot", o.motion.odom_alpha_trans_rot);
  load(pnh, "global_hypotheses", t.global.max_hypotheses);
  load(pnh, "global_evidence_ratio", t.global.evidence_ratio);
  load(pnh, "mode_switch_margin", o.report.switch_margin);
  load(pnh, "localized_weight", o.report.localized_weight);
  load(pnh, "localized_sigma_xy", o.report.localized_sigma_xy);
  o.planner.update = t.update;
  o.validate();
  return o;
}

void PlannerNodeOptions::validate() const {
  using namespace da_bsp;
  requireNonNegative("transform_tolerance", transform_tolerance);
  requirePositive("max_stamp_offset", max_stamp_offset);
  requirePositive("max_odom_jump", max_odom_jump);
  requirePositive("max_odom_speed", max_odom_speed);
  requireAtLeast("max_samples", plan_limits.max_samples, 1);
  requireAtLeast("max_plan_primitives", plan_limits.max_primitives, 1);
  requireAtLeast("max_plan_evaluations", plan_limits.max_evaluations, 1);
  if (!(planner.time_budget > 0.0)) throw std::invalid_argument("plan_timeout must be positive (got " + std::to_string(planner.time_budget) + ")");
  requireAtLeast("initialpose_floor", initialpose_floor, 0);
  requirePositive("initial_sigma_xy", initial.sigma_xy);
  requirePositive("initial_sigma_yaw", initial.sigma_yaw);
  laser.validate();
  tracker.validate();
  planner.validate();
  motion.validate();
  events.validate();
  report.validate();
  if (odom_frame.empty() || base_frame.empty()) throw std::invalid_argument("odom_frame and base_frame must not be empty");
}

da_bsp::Gmm loadInitialBelief(const ros::NodeHandle& pnh, int num_floors, const da_bsp::BeliefDefaults& defaults) {
  XmlRpc::XmlRpcValue list;
  if (!pnh.getParam("initial_components", list)) return {};
  return da_bsp::parseBelief(toYaml(list), num_floors, "initial_components", defaults);
}

}  // namespace da_bsp_ros
