// The paper's evaluation claims that hold in our worlds (docs/evaluation.md has the full tables).
#include <gtest/gtest.h>

#include "da_bsp_planner/core/belief_io.h"
#include "da_bsp_planner/core/evaluation.h"
#include "laser_fixtures.h"

namespace da_bsp {
namespace {

class Evaluation : public ::testing::Test {
 protected:
  World four = loadWorld(sourcePath("config/worlds/four_floors.yaml"));
  LaserModel four_model{four, Pose2{0.1, 0.0, 0.0}, sickLayout(), LaserModelOptions()};
  SceneEvents four_events{four};
  World two = loadWorld(sourcePath("config/worlds/two_corridors.yaml"));
  LaserModel two_model{two, Pose2{0.1, 0.0, 0.0}, sickLayout(), LaserModelOptions()};
  SceneEvents two_events{two};
  Se2MotionModel motion{Se2MotionOptions()};
  std::vector<Action> prims = [this] {
    auto p = loadPrimitives(sourcePath("config/primitives.yaml"));
    p.resize(3);
    return p;
  }();
  CostOptions cost = [] {
    CostOptions c;
    c.ambiguity_weight = 10.0;
    return c;
  }();

  EvalScenario fourFloors(int true_floor) {
    return {&four_model, &four_events, loadBelief(sourcePath("config/four_floors_start.yaml"), 4), Pose2{2.0, 0.0, 0.0},
            true_floor};
  }

  static const EvalRow& row(const std::vector<EvalRow>& rows, const std::string& policy, const std::string& mode,
                            const std::string& primitive) {
    for (const EvalRow& r : rows)
      if (r.policy == policy && r.mode == mode && r.primitive == primitive) return r;
    throw std::runtime_error("no row");
  }
};

TEST_F(Evaluation, Fwd2DisambiguatesInPlanningAndInference) {
  const auto rows = evaluatePolicies(fourFloors(1), prims, {AssociationPolicy::kDa}, motion, 4, 8, cost);
  EXPECT_GT(row(rows, "da", "plan", "fwd_2").eta_da.mean, 0.9);
  EXPECT_GT(row(rows, "da", "infer", "fwd_2").eta_da.mean, 0.95);
  EXPECT_LT(row(rows, "da", "plan", "fwd_1").eta_da.mean, 0.5);
  EXPECT_LT(row(rows, "da", "infer", "bwd_1").eta_da.mean, 0.5);
}

TEST_F(Evaluation, DaBeatsPointInPlanning) {
  const auto rows =
      evaluatePolicies(fourFloors(1), {prims[1]}, {AssociationPolicy::kDa, AssociationPolicy::kPoint}, motion, 4, 8, cost);
  EXPECT_GT(row(rows, "da", "plan", "fwd_2").eta_da.mean, row(rows, "point", "plan", "fwd_2").eta_da.mean + 0.3);
}

TEST_F(Evaluation, PointFailsTheCounterExampleDaDoesNot) {
  const EvalScenario sc{&two_model, &two_events, loadBelief(sourcePath("config/two_corridors_start.yaml"), 1),
                        Pose2{10.0, 8.5, 0.0}, 0};
  const Action stay{"stay", {Eigen::Vector3d::Zero()}};
  const auto rows = evaluatePolicies(sc, {stay}, {AssociationPolicy::kDa, AssociationPolicy::kPoint}, motion, 4, 8, cost);
  EXPECT_GT(row(rows, "da", "infer", "stay").eta_da.mean, 0.8);
  EXPECT_LT(row(rows, "point", "infer", "stay").eta_da.mean, 0.2);
}

TEST_F(Evaluation, DaClosedLoopFindsEveryFloorWithoutConfidentWrongBeliefs) {
  for (int floor = 0; floor < 4; ++floor) {
    const TrialOutcome o = closedLoopTrial(fourFloors(floor), prims, AssociationPolicy::kDa, motion, 4, 8, cost, floor + 1);
    EXPECT_TRUE(o.success) << "floor " << floor;
    EXPECT_FALSE(o.confident_wrong) << "floor " << floor;
    EXPECT_LE(o.steps, 2);
  }
}

}  // namespace
}  // namespace da_bsp
