#include "da_bsp_planner/core/planning/plan_request.h"

#include <algorithm>
#include <optional>

#include "da_bsp_planner/core/common/validation.h"

namespace da_bsp {
namespace {}  // namespace

std::string checkPlanRequest(const PlanRequest& request, const std::vector<Primitive>& primitives, int configured_samples,
                             const World& world, const PlanRequestLimits& limits, std::vector<Primitive>* candidates,
                             int configured_horizon) {
  candidates->clear();
  if (request.primitives.size() > static_cast<std::size_t>(limits.max_plan_primitives))
    return "too many primitives: " + std::to_string(request.primitives.size()) + " (at most max_plan_primitives " +
           std::to_string(limits.max_plan_primitives) + ")";
  if (request.samples < 0 || request.samples > limits.max_samples)
    return "samples must be 0 (the parameter) to " + std::to_string(limits.max_samples) + ", got " +
           std::to_string(request.samples);
  if (request.primitives.empty()) *candidates = primitives;
  for (const std::string& name : request.primitives) {
    const auto it = std::find_if(primitives.begin(), primitives.end(), [&](const Primitive& a) { return a.name == name; });
    if (it == primitives.end()) return "unknown primitive '" + name + "'";
    candidates->push_back(*it);
  }
  if (request.horizon < 0 || request.horizon > limits.max_horizon)
    return "horizon must be 0 (the parameter) to " + std::to_string(limits.max_horizon) + ", got " +
           std::to_string(request.horizon);
  const long samples = request.samples > 0 ? request.samples : configured_samples;
  const int horizon = request.horizon > 0 ? request.horizon : configured_horizon;
  // Simulated updates: a step-h outcome per sequence prefix of length h, per sample.
  double updates = 0.0, prefixes = 1.0;
  for (int h = 0; h < horizon; ++h) updates += (prefixes *= static_cast<double>(candidates->size()));
  if (updates * static_cast<double>(samples) > static_cast<double>(limits.max_plan_updates))
    return std::to_string(candidates->size()) + " primitives, horizon " + std::to_string(horizon) + " x " +
           std::to_string(samples) + " samples is more than max_plan_updates " + std::to_string(limits.max_plan_updates) +
           " simulated updates";
  if (request.has_goal) {
    if (!request.goal_frame.empty() && request.goal_frame != world.frame)
      return "goal in unknown frame '" + request.goal_frame + "' (only " + world.frame + ")";
    if (!request.goal.allFinite()) return "goal is not finite";
    // A goal must be on some floor's map: beyond it the goal term is meaningless (and overflows).
    bool on_map = false;
    for (const Floor& f : world.floors) {
      const Eigen::Vector2d lo = f.map->minCorner(), hi = f.map->maxCorner();
      on_map = on_map || ((request.goal.array() >= lo.array()).all() && (request.goal.array() <= hi.array()).all());
    }
    if (!on_map) return "goal (" + numberText(request.goal.x()) + ", " + numberText(request.goal.y()) + ") is outside the map";
  }
  if (candidates->empty()) return "no primitives to plan over";
  return {};
}

PlanAnswer planRequest(const PlanRequest& request, const Gmm& belief, const PlanContext& context) {
  PlanAnswer answer;
  std::vector<Primitive> available = context.primitives;
  for (Primitive& p : viewpointPaths(belief, context.world, context.viewpoints, context.aliasing))
    available.push_back(std::move(p));
  answer.error = checkPlanRequest(request, available, context.planner.samples, context.world, context.limits, &answer.candidates,
                                  context.planner.horizon);
  if (!answer.error.empty()) return answer;
  PlannerOptions options = context.planner;
  if (request.samples > 0) options.samples = request.samples;
  if (request.horizon > 0) options.horizon = request.horizon;
  answer.horizon = options.horizon;
  std::optional<Eigen::VectorXd> goal;
  if (request.has_goal) goal = Eigen::VectorXd(request.goal);
  try {
    const Planner planner(context.motion, context.observations, context.events, StateSpace::se2(), options);
    answer.result = planner.plan(belief, answer.candidates, goal);
    answer.outcome = PlanAnswer::Outcome::kPlanned;
  } catch (const std::exception& e) {
    answer.result = PlanResult();
    answer.outcome = dynamic_cast<const PlanTimeout*>(&e) ? PlanAnswer::Outcome::kTimedOut : PlanAnswer::Outcome::kFailed;
    answer.error = std::string("planning failed: ") + e.what();
  }
  return answer;
}

}  // namespace da_bsp
