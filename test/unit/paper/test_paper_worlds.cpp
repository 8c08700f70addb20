// The paper's worlds behave as the paper needs: four_floors is aliased at the elevator and after
// fwd_1, and fwd_2 tells the floors apart; two_corridors is the counter-example of point hypotheses.
#include <gtest/gtest.h>

#include <cstdio>

#include "da_bsp_planner/core/belief/belief_io.h"
#include "da_bsp_planner/core/inference/association.h"
#include "da_bsp_planner/core/models/se2_motion_model.h"
#include "da_bsp_planner/core/planning/planner.h"
#include "da_bsp_planner/core/world/scene_events.h"
#include "laser_fixtures.h"
#include "test_helpers.h"

namespace da_bsp {
namespace {

// Largest difference between the noise-free scans of the four floors from one pose.
double floorDifference(const LaserModel& model, const Pose2& x) {
  double worst = 0.0;
  const LaserScan first = model.expectedScan(x, 0);
  for (int f = 1; f < 4; ++f) {
    const LaserScan other = model.expectedScan(x, f);
    for (std::size_t k = 0; k < first.ranges.size(); ++k) {
      const bool a = std::isfinite(first.ranges[k]), b = std::isfinite(other.ranges[k]);
      if (a != b)
        worst = std::max(worst, 8.0);
      else if (a)
        worst = std::max(worst, static_cast<double>(std::abs(first.ranges[k] - other.ranges[k])));
    }
  }
  return worst;
}

TEST(PaperWorlds, FourFloorsIsAliasedUntilFwd2) {
  const World w = loadWorld(sourcePath("config/worlds/four_floors.yaml"));
  ASSERT_EQ(w.floors.size(), 4u);
  const LaserModel model(w, Pose2{0.1, 0.0, 0.0}, sickLayout(), simulatedLaserOptions());
  EXPECT_LT(floorDifference(model, Pose2{2.0, 0.0, 0.0}), 1e-6);  // at the elevator
  EXPECT_LT(floorDifference(model, Pose2{4.0, 0.0, 0.0}), 1e-6);  // after fwd_1 (2 m)
  EXPECT_GT(floorDifference(model, Pose2{6.0, 0.0, 0.0}), 1.0);   // after fwd_2 (4 m): the shelves
  EXPECT_LT(floorDifference(model, Pose2{0.0, 0.0, 0.0}), 1e-6);  // after bwd_1, in the hall
}

TEST(PaperWorlds, FourFloorsSplitsAtTheElevatorAndResolvesAfterFwd2) {
  const World w = loadWorld(sourcePath("config/worlds/four_floors.yaml"));
  const LaserModel model(w, Pose2{0.1, 0.0, 0.0}, sickLayout(), simulatedLaserOptions());
  const SceneEvents events(w);
  std::mt19937_64 rng(4);
  Gmm prior;
  for (int f = 0; f < 4; ++f) {
    Component c = makeComponent(0.25, Eigen::Vector3d(2.0, 0.0, 0.0), Eigen::Vector3d(0.04, 0.04, 0.01).asDiagonal(), f);
    prior.components.push_back(c);
  }
  const int truth_floor = 1;
  const UpdateResult at_elevator = update(prior, *model.bind(noisyScan(model, Pose2{2.0, 0.0, 0.0}, truth_floor, 0.01, rng)),
                                          events, StateSpace::se2(), UpdateOptions());
  ASSERT_TRUE(isValidBelief(at_elevator.posterior, 3));
  EXPECT_EQ(at_elevator.posterior.size(), 4u);  // still one mode per floor
  EXPECT_LT(heaviest(at_elevator.posterior).weight, 0.4);
  Gmm moved = at_elevator.posterior;
  for (Component& c : moved.components) c.mean[0] += 4.0;  // fwd_2, as odometry would say
  const UpdateResult after = update(moved, *model.bind(noisyScan(model, Pose2{6.0, 0.0, 0.0}, truth_floor, 0.01, rng)), events,
                                    StateSpace::se2(), UpdateOptions());
  EXPECT_EQ(heaviest(after.posterior).floor, truth_floor);
  EXPECT_GT(heaviest(after.posterior).weight, 0.9);
}

TEST(PaperWorlds, TwoCorridorsDefeatsPointHypotheses) {
  // p1: corridor 1, tight, 0.7 m from where the scan fits; p2: corridor 2, wide, 1.5 m from the
  // truth. At the means p1 fits better; integrated over each component's uncertainty, p2 does.
  const World w = loadWorld(sourcePath("config/worlds/two_corridors.yaml"));
  const LaserModel model(w, Pose2{0.1, 0.0, 0.0}, sickLayout(), simulatedLaserOptions());
  const SceneEvents events(w);
  std::mt19937_64 rng(6);
  const Pose2 truth{10.0, 8.5, 0.0};
  const auto z = model.bind(noisyScan(model, truth, 0, 0.01, rng));
  Gmm prior;
  prior.components = {
      makeComponent(0.5, Eigen::Vector3d(10.7, 2.5, 0.0), Eigen::Vector3d(0.05 * 0.05, 0.05 * 0.05, 0.01 * 0.01).asDiagonal()),
      makeComponent(0.5, Eigen::Vector3d(11.5, 8.5, 0.0), Eigen::Vector3d(1.0, 0.09, 0.0025).asDiagonal())};
  UpdateOptions da;
  UpdateOptions point;
  point.policy = AssociationPolicy::kPoint;
  auto corridor2 = [](const Gmm& g) {
    double w2 = 0.0;
    for (const Component& c : g.components) w2 += c.mean[1] > 5.5 ? c.weight : 0.0;
    return w2;
  };
  const Gmm da_post = update(prior, *z, events, StateSpace::se2(), da).posterior;
  const Gmm point_post = update(prior, *z, events, StateSpace::se2(), point).posterior;
  EXPECT_GT(corridor2(da_post), 0.8);
  EXPECT_LT(corridor2(point_post), 0.2);
}

}  // namespace
}  // namespace da_bsp

namespace da_bsp {
namespace {

TEST(PaperWorlds, FourFloorsPlannerChoosesFwd2) {
  // Algorithm 1 on the laser model, from the elevator with one component per floor: the primitive that
  // disambiguates the floors wins, with eta_da = 1.
  const World w = loadWorld(sourcePath("config/worlds/four_floors.yaml"));
  const LaserModel model(w, Pose2{0.1, 0.0, 0.0}, sickLayout(), simulatedLaserOptions());
  const SceneEvents events(w);
  const Se2MotionModel motion{Se2MotionOptions()};
  const std::vector<Primitive> primitives = loadPrimitives(sourcePath("config/primitives.yaml"));
  const Gmm prior = loadBelief(sourcePath("config/scenarios/four_floors.yaml"), 4);
  PlannerOptions o;
  o.samples = 12;
  o.threads = 2;
  o.cost.ambiguity_weight = 10.0;
  const Planner planner(motion, model, events, StateSpace::se2(), o);
  const PlanResult r = planner.plan(prior, primitives);
  for (const PrimitiveScore& e : r.scores)
    std::printf("[plan] %-10s J %.3f  c_u %.2f  tr %.4f  c_w %.3f  modes %.2f  eta_da %.2f\n", e.primitive.name.c_str(), e.J,
                e.mean_terms.control, e.mean_terms.uncertainty, e.mean_terms.ambiguity, e.modes, e.eta_da);
  ASSERT_GE(r.best, 0);
  EXPECT_EQ(r.scores[r.best].primitive.name, "fwd_2");
  EXPECT_GT(r.scores[r.best].eta_da, 0.9);
  for (const PrimitiveScore& e : r.scores)
    if (e.primitive.name == "fwd_1" || e.primitive.name == "bwd_1") {
      EXPECT_GT(e.modes, 3.0) << e.primitive.name;  // still one mode per floor
    }
}

// A component 3.5 m wide spans walls and the space outside the building; the robot cannot be there,
// so planning draws its simulated poses from the free space only.
TEST(PaperWorlds, PlanningSimulatesTheRobotOnlyInFreeSpace) {
  const World w = loadWorld(sourcePath("config/worlds/two_rooms.yaml"));
  const LaserModel model(w, Pose2{0.1, 0.0, 0.0}, sickLayout(), simulatedLaserOptions());
  EXPECT_TRUE(model.admissible(Eigen::Vector3d(2.5, 5.5, 0.0), 0));    // the middle of office_a
  EXPECT_FALSE(model.admissible(Eigen::Vector3d(6.0, 5.5, 0.0), 0));   // in office_a's right wall
  EXPECT_FALSE(model.admissible(Eigen::Vector3d(6.05, 5.5, 0.0), 0));  // touching it
  EXPECT_FALSE(model.admissible(Eigen::Vector3d(0.2, 5.5, 0.0), 0));   // outside the building
  EXPECT_FALSE(model.admissible(Eigen::Vector3d(-5.0, 5.5, 0.0), 0));  // off the map
  const SceneEvents events(w);
  const Se2MotionModel motion{Se2MotionOptions()};
  PlannerOptions o;
  o.samples = 40;
  o.keep_samples = true;
  const Planner planner(motion, model, events, StateSpace::se2(), o);
  const Gmm prior = loadBelief(sourcePath("config/scenarios/two_rooms.yaml"), 1);
  const PrimitiveScore e = planner.score(prior, Primitive{"stay", {Eigen::Vector3d::Zero()}});
  ASSERT_EQ(e.samples.size(), 40u);
  for (const SampleOutcome& s : e.samples) EXPECT_TRUE(model.admissible(s.true_pose, 0)) << s.true_pose.transpose();
}

}  // namespace
}  // namespace da_bsp
