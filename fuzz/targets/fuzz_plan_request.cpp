// A plan request as text ("samples N", "goal X Y [FRAME]", "p NAME" lines), through
// checkPlanRequest and, when accepted, a plan under a time budget: it answers with a finite best J
// or fails with a reason.
#include "fuzz_common.h"

#include <sstream>

#include "da_bsp_planner/core/inference/input_checks.h"
#include "da_bsp_planner/core/planning/planner.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace da_bsp;
  da_bsp_fuzz::Models& m = da_bsp_fuzz::models();
  static const std::vector<Primitive> primitives = loadPrimitives(da_bsp_fuzz::sourcePath("config/primitives.yaml"));
  std::istringstream text(std::string(reinterpret_cast<const char*>(data), size));
  PlanRequest request;
  std::string line;
  while (std::getline(text, line)) {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "samples") words >> request.samples;
    if (key == "goal") {
      request.has_goal = true;
      words >> request.goal.x() >> request.goal.y() >> request.goal_frame;
    }
    if (key == "p") {
      std::string name;
      words >> name;
      request.primitives.push_back(name);
    }
  }
  PlanRequestLimits limits;
  limits.max_samples = 8;  // small, so that an accepted request plans in milliseconds
  limits.max_plan_updates = 40;
  std::vector<Primitive> candidates;
  if (!checkPlanRequest(request, primitives, 4, m.world, limits, &candidates).empty()) return 0;
  PlannerOptions o;
  o.samples = request.samples > 0 ? request.samples : 4;
  o.plan_timeout = 2.0;
  const Planner planner(m.motion, m.laser, m.events, StateSpace::se2(), o);
  std::optional<Eigen::VectorXd> goal;
  if (request.has_goal) goal = Eigen::VectorXd(request.goal);
  try {
    const PlanResult r = planner.plan(da_bsp_fuzz::startBelief(), candidates, goal);
    if (r.best < 0 || !std::isfinite(r.scores[r.best].J)) std::abort();
  } catch (const PlanTimeout&) {
  }
  return 0;
}
