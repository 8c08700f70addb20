// One plan_action request through the core: its checks (limits, names, goal), its candidates (the
// configured primitives and the viewpoint paths this belief's heaviest mode can drive, viewpoints.h)
// and the plan. ROS-free, so that the unit tests and the fuzz target run what the node runs; the node
// only converts the service's request and answer.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "da_bsp_planner/core/belief/gmm.h"
#include "da_bsp_planner/core/laser/aliasing_map.h"
#include "da_bsp_planner/core/models/primitive.h"
#include "da_bsp_planner/core/planning/planner.h"
#include "da_bsp_planner/core/planning/viewpoints.h"
#include "da_bsp_planner/core/world/world.h"

namespace da_bsp {

struct PlanRequestLimits {
  int max_samples = 500;          // per primitive
  int max_plan_primitives = 64;   // names in one request
  long max_plan_updates = 20000;  // simulated updates in one request: samples x (C + C^2 + ... + C^horizon)
  int max_horizon = 4;
};
struct PlanRequest {
  std::vector<std::string> primitives;  // empty: every configured one
  int samples = 0;                      // 0: the configured number
  int horizon = 0;                      // 0: the configured one
  bool has_goal = false;
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();  // [m]
  std::string goal_frame;                          // empty: the world's frame
};
// A plan request against the configured primitives and the world; `configured_samples` is what
// samples = 0 means. On success `candidates` holds the primitives to plan over.
std::string checkPlanRequest(const PlanRequest& request, const std::vector<Primitive>& primitives, int configured_samples,
                             const World& world, const PlanRequestLimits& limits, std::vector<Primitive>* candidates,
                             int configured_horizon = 1);

// What a plan runs against: the node's models, primitives and options (borrowed).
struct PlanContext {
  const World& world;
  const MotionModel& motion;
  const ObservationModel& observations;
  const EventLikelihood& events;
  const std::vector<Primitive>& primitives;    // the configured ones
  const std::vector<AliasingLayer>& aliasing;  // for the viewpoint paths; may be empty
  const ViewpointOptions& viewpoints;
  const PlannerOptions& planner;  // samples and horizon: what 0 in a request means
  const PlanRequestLimits& limits;
};

struct PlanAnswer {
  enum class Outcome { kPlanned, kRefused, kTimedOut, kFailed };
  Outcome outcome = Outcome::kRefused;  // refused: a request the checks turned down
  std::string error;                    // why not, when not planned
  PlanResult result;
  std::vector<Primitive> candidates;  // what was planned over, in the order of result.scores
  int horizon = 0;
};

// Checks `request`, plans over its candidates from `belief`, never throws for a bad request or a
// failed plan (the reason is in the answer).
PlanAnswer planRequest(const PlanRequest& request, const Gmm& belief, const PlanContext& context);

}  // namespace da_bsp
