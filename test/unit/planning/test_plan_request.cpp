// One plan_action request as the node runs it (core/planning/plan_request.h): the map's viewpoint
// paths join the configured primitives, a bad request is refused with its reason, and a plan past its
// time budget says so instead of throwing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "da_bsp_planner/core/laser/laser_model.h"
#include "da_bsp_planner/core/models/se2_motion_model.h"
#include "da_bsp_planner/core/planning/plan_request.h"
#include "da_bsp_planner/core/world/scene_events.h"
#include "laser_fixtures.h"
#include "test_helpers.h"

namespace da_bsp {
namespace {

struct Fixture : TwoRoomsModels {
  std::vector<AliasingLayer> aliasing;
  ViewpointOptions viewpoints;
  PlannerOptions planner;
  PlanRequestLimits limits;
  Gmm belief;  // in an office of two_rooms, facing its door

  Fixture() {
    planner.samples = 4;
    belief.components = {
        makeComponent(1.0, Eigen::Vector3d(2.5, 5.5, -M_PI / 2), Eigen::Vector3d(0.01, 0.01, 0.003).asDiagonal(), 0)};
  }
  PlanContext context() const { return {world, motion, laser, events, primitives, aliasing, viewpoints, planner, limits}; }
};

TEST(PlanRequest, TheMapsViewpointPathsAreCandidatesBesideTheConfiguredPrimitives) {
  const Fixture f;
  const PlanAnswer a = planRequest(PlanRequest(), f.belief, f.context());
  ASSERT_EQ(a.outcome, PlanAnswer::Outcome::kPlanned) << a.error;
  EXPECT_EQ(a.result.scores.size(), a.candidates.size());
  EXPECT_EQ(a.candidates.size(), f.primitives.size() + static_cast<std::size_t>(f.viewpoints.viewpoints));
  const auto named = [&](const std::string& n) {
    return std::any_of(a.candidates.begin(), a.candidates.end(), [&](const Primitive& p) { return p.name == n; });
  };
  EXPECT_TRUE(named("view_1"));
  EXPECT_TRUE(named(f.primitives.front().name));
  EXPECT_TRUE(std::isfinite(a.result.scores[a.result.best].J));
  EXPECT_EQ(a.horizon, f.planner.horizon);
  // A viewpoint path can be asked for by name, as a configured primitive.
  PlanRequest one;
  one.primitives = {"view_1"};
  one.horizon = 2;
  const PlanAnswer b = planRequest(one, f.belief, f.context());
  ASSERT_EQ(b.outcome, PlanAnswer::Outcome::kPlanned) << b.error;
  EXPECT_EQ(b.candidates.size(), 1u);
  EXPECT_EQ(b.horizon, 2);
}

TEST(PlanRequest, ABadRequestIsRefusedWithItsReasonAndALatePlanSaysSo) {
  Fixture f;
  PlanRequest unknown;
  unknown.primitives = {"jump"};
  const PlanAnswer a = planRequest(unknown, f.belief, f.context());
  EXPECT_EQ(a.outcome, PlanAnswer::Outcome::kRefused);
  EXPECT_NE(a.error.find("unknown primitive 'jump'"), std::string::npos) << a.error;
  f.planner.plan_timeout = 1e-9;
  const PlanAnswer late = planRequest(PlanRequest(), f.belief, f.context());
  EXPECT_EQ(late.outcome, PlanAnswer::Outcome::kTimedOut);
  EXPECT_NE(late.error.find("time budget"), std::string::npos) << late.error;
  EXPECT_TRUE(late.result.scores.empty());
}

}  // namespace
}  // namespace da_bsp
