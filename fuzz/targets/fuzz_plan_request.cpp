// A plan request as text ("samples N", "goal X Y [FRAME]", "p NAME" lines), through planRequest
// as the node runs it (checks, viewpoint paths, a plan under a time budget): refused with a reason,
// or a finite best J, or out of time; never another failure.
#include "fuzz_common.h"

#include <sstream>

#include "da_bsp_planner/core/planning/plan_request.h"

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
  ViewpointOptions viewpoints;
  viewpoints.viewpoints = 1;
  PlannerOptions o;
  o.samples = 4;
  o.plan_timeout = 2.0;
  static const std::vector<AliasingLayer> no_aliasing;
  const PlanContext context{m.world, m.motion, m.laser, m.events, primitives, no_aliasing, viewpoints, o, limits};
  const PlanAnswer a = planRequest(request, da_bsp_fuzz::startBelief(), context);
  using Outcome = PlanAnswer::Outcome;
  if (a.outcome == Outcome::kFailed) std::abort();
  if (a.outcome == Outcome::kPlanned && (a.result.best < 0 || !std::isfinite(a.result.scores[a.result.best].J))) std::abort();
  if (a.outcome != Outcome::kPlanned && a.error.empty()) std::abort();
  return 0;
}
