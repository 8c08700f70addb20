// The paper's evaluation claims that hold in our worlds (docs/evaluation.md has the full tables).
#include <gtest/gtest.h>

#include "da_bsp_planner/core/sim/scenario.h"
#include "da_bsp_planner/paper/evaluation.h"
#include "laser_fixtures.h"

namespace da_bsp {
namespace {

class Evaluation : public ::testing::Test {
 protected:
  World four = loadWorld(loadScenario(sourcePath("config/scenarios/four_floors.yaml")).world);
  LaserModel four_model{four, Pose2{0.1, 0.0, 0.0}, sickLayout(), simulatedLaserOptions()};
  SceneEvents four_events{four};
  World two = loadWorld(loadScenario(sourcePath("config/scenarios/two_corridors.yaml")).world);
  LaserModel two_model{two, Pose2{0.1, 0.0, 0.0}, sickLayout(), simulatedLaserOptions()};
  SceneEvents two_events{two};
  World rooms = loadWorld(loadScenario(sourcePath("config/scenarios/two_rooms.yaml")).world);
  LaserModel rooms_model{rooms, Pose2{0.1, 0.0, 0.0}, sickLayout(), simulatedLaserOptions()};
  SceneEvents rooms_events{rooms};
  Se2MotionModel motion{Se2MotionOptions()};
  std::vector<Primitive> prims = [this] {
    auto p = loadPrimitives(sourcePath("config/primitives.yaml"));
    p.resize(3);
    return p;
  }();
  CostOptions cost = [] {
    CostOptions c;
    c.ambiguity_weight = 10.0;
    return c;
  }();

  // The scenario's start belief, the robot at its true start `start`.
  static EvalScenario from(const std::string& name, const std::string& start, const LaserModel& model,
                           const SceneEvents& events) {
    const Scenario s = loadScenario(sourcePath("config/scenarios/" + name + ".yaml"));
    const TrueStart& t = s.start(start);
    return {&model, &events, s.belief(static_cast<int>(model.world().floors.size())), t.pose, t.floor};
  }
  EvalScenario fourFloors(int true_floor) {
    return from("four_floors", "floor" + std::to_string(true_floor + 1), four_model, four_events);
  }
  // One component spanning both offices; the robot in the middle of office_a (the less likely by the
  // prior) or office_b, facing the door.
  EvalScenario twoRooms(bool in_office_a) {
    return from("two_rooms", in_office_a ? "office_a" : "office_b", rooms_model, rooms_events);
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
}  // that the planner chooses it: PaperWorlds.FourFloorsPlannerChoosesFwd2

TEST_F(Evaluation, DaBeatsPointInPlanning) {
  const auto rows =
      evaluatePolicies(fourFloors(1), {prims[1]}, {AssociationPolicy::kDa, AssociationPolicy::kPoint}, motion, 4, 8, cost);
  EXPECT_GT(row(rows, "da", "plan", "fwd_2").eta_da.mean, row(rows, "point", "plan", "fwd_2").eta_da.mean + 0.3);
}

TEST_F(Evaluation, PointFailsTheCounterExampleDaDoesNot) {
  const EvalScenario sc = from("two_corridors", "corridor2", two_model, two_events);
  const Primitive stay{"stay", {Eigen::Vector3d::Zero()}};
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

// The paper's catastrophic case. A component spanning two identical offices meets a scan that fits
// both: da splits it by the prior (0.35 / 0.65), ml keeps the likelier office only. In office_a that
// throws the truth away, with weight 1 on the wrong office.
TEST_F(Evaluation, AScanFittingTwoOfficesSplitsUnderDaAndLosesTheTruthUnderMl) {
  const Primitive stay{"stay", {Eigen::Vector3d::Zero()}};
  const auto rows =
      evaluatePolicies(twoRooms(true), {stay}, {AssociationPolicy::kDa, AssociationPolicy::kMl}, motion, 3, 4, cost);
  const EvalRow& da = row(rows, "da", "infer", "stay");
  EXPECT_NEAR(da.modes.mean, 2.0, 1e-9);
  EXPECT_NEAR(da.eta_da.mean, 0.35, 0.1);  // the prior's odds of x = 2.5 against 9.5
  EXPECT_EQ(da.truth_lost.mean, 0.0);
  const EvalRow& ml = row(rows, "ml", "infer", "stay");
  EXPECT_NEAR(ml.modes.mean, 1.0, 1e-9);
  EXPECT_EQ(ml.truth_lost.mean, 1.0);
}

// In planning too: over observations simulated from the spanning component, ml expects to drop the
// truth's office far more often than da.
TEST_F(Evaluation, InPlanningMlLosesTheTruthFarMoreOftenThanDa) {
  const Primitive stay{"stay", {Eigen::Vector3d::Zero()}};
  const auto rows =
      evaluatePolicies(twoRooms(true), {stay}, {AssociationPolicy::kDa, AssociationPolicy::kMl}, motion, 4, 10, cost);
  const double da = row(rows, "da", "plan", "stay").truth_lost.mean, ml = row(rows, "ml", "plan", "stay").truth_lost.mean;
  EXPECT_LT(da, 0.1);
  EXPECT_GT(ml, da + 0.08);
}

TEST_F(Evaluation, ClosedLoopInTwoRoomsDaDisambiguatesMlAndPointAreConfidentlyWrong) {
  for (bool in_a : {true, false}) {
    const TrialOutcome o = closedLoopTrial(twoRooms(in_a), prims, AssociationPolicy::kDa, motion, 4, 8, cost, 1);
    EXPECT_TRUE(o.success) << (in_a ? "office_a" : "office_b");
    EXPECT_FALSE(o.confident_wrong);
    EXPECT_EQ(o.steps, 1);  // out of the door, where the corridor tells the offices apart
  }
  const TrialOutcome ml = closedLoopTrial(twoRooms(true), prims, AssociationPolicy::kMl, motion, 4, 8, cost, 1);
  EXPECT_TRUE(ml.confident_wrong);
  EXPECT_EQ(ml.steps, 0);  // certain after the first scan, it has nothing to plan for
  const TrialOutcome point = closedLoopTrial(twoRooms(true), prims, AssociationPolicy::kPoint, motion, 4, 8, cost, 1);
  EXPECT_TRUE(point.confident_wrong);
}

}  // namespace
}  // namespace da_bsp
