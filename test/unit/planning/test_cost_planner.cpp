#include <gtest/gtest.h>

#include <cstdio>

#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "da_bsp_planner/core/belief/belief_io.h"
#include "da_bsp_planner/core/laser/global_search.h"
#include "da_bsp_planner/core/models/se2_motion_model.h"
#include "da_bsp_planner/core/planning/cost.h"
#include "da_bsp_planner/core/planning/planner.h"
#include "da_bsp_planner/core/planning/viewpoints.h"
#include "da_bsp_planner/core/world/scene_events.h"
#include "da_bsp_planner/paper/abstract_example.h"
#include "laser_fixtures.h"
#include "test_helpers.h"

namespace da_bsp {
namespace {

const StateSpace kPlane = StateSpace::euclidean(2);

TEST(Cost, TermsOfASingleCertainMode) {
  Gmm g;
  g.components = {makeComponent(1.0, Eigen::Vector2d(1, 1), Eigen::Matrix2d::Identity() * 0.5)};
  CostOptions o;
  const CostTerms t = evaluateCost(g, 3, 2.0, Eigen::Vector2d(4, 5), kPlane, o);
  EXPECT_NEAR(t.kl_association, std::log(3.0), 1e-12);  // certain among 3 possible associations
  EXPECT_NEAR(t.ambiguity, 1.0 / (std::log(3.0) + o.ambiguity_epsilon), 1e-12);
  EXPECT_NEAR(t.goal, 5.0, 1e-12);
  EXPECT_NEAR(t.uncertainty, 1.0, 1e-12);
  EXPECT_NEAR(t.total,
              o.control_weight * 2.0 + o.goal_weight * 5.0 + o.uncertainty_weight * 1.0 + o.ambiguity_weight * t.ambiguity,
              1e-12);
}

TEST(Cost, AmbiguityGrowsAsWeightsSpread) {
  Gmm certain, split;
  certain.components = {makeComponent(1.0, Eigen::Vector2d(0, 0), Eigen::Matrix2d::Identity())};
  split.components = {makeComponent(0.5, Eigen::Vector2d(0, 0), Eigen::Matrix2d::Identity()),
                      makeComponent(0.5, Eigen::Vector2d(2, 0), Eigen::Matrix2d::Identity())};
  const CostOptions o;
  EXPECT_GT(evaluateCost(split, 3, 0, std::nullopt, kPlane, o).ambiguity,
            evaluateCost(certain, 3, 0, std::nullopt, kPlane, o).ambiguity);
}

// The mode entropy does not depend on the size of the association space, where 1 / (KL_A + eps)
// moves by 0.05 between one mode and an even pair at 56 associations (four_floors, two components).
TEST(Cost, ModeEntropyChargesAnEvenPairLog2WhateverTheScenes) {
  Gmm certain, pair, one_mode_split;
  certain.components = {makeComponent(1.0, Eigen::Vector2d(0, 0), Eigen::Matrix2d::Identity())};
  pair.components = {makeComponent(0.5, Eigen::Vector2d(0, 0), Eigen::Matrix2d::Identity()),
                     makeComponent(0.5, Eigen::Vector2d(5, 0), Eigen::Matrix2d::Identity())};
  one_mode_split.components = {makeComponent(0.5, Eigen::Vector2d(0, 0), Eigen::Matrix2d::Identity()),
                               makeComponent(0.5, Eigen::Vector2d(0.3, 0), Eigen::Matrix2d::Identity())};
  CostOptions o;
  o.ambiguity_cost = AmbiguityCost::kModeEntropy;
  for (const std::size_t support : {2u, 56u, 1000u}) {
    EXPECT_NEAR(evaluateCost(certain, support, 0, std::nullopt, kPlane, o).ambiguity, 0.0, 1e-12);
    EXPECT_NEAR(evaluateCost(pair, support, 0, std::nullopt, kPlane, o).ambiguity, std::log(2.0), 1e-12);
    EXPECT_NEAR(evaluateCost(one_mode_split, support, 0, std::nullopt, kPlane, o).ambiguity, 0.0, 1e-12);
  }
  const CostOptions paper;
  EXPECT_LT(evaluateCost(pair, 56, 0, std::nullopt, kPlane, paper).ambiguity -
                evaluateCost(certain, 56, 0, std::nullopt, kPlane, paper).ambiguity,
            0.06);
  EXPECT_THROW(parseAmbiguityCost("entropy"), std::invalid_argument);
}

TEST(Cost, CovarianceVariants) {
  Gmm g;
  g.components = {makeComponent(0.7, Eigen::Vector2d(0, 0), Eigen::Matrix2d::Identity() * 0.1),
                  makeComponent(0.3, Eigen::Vector2d(2, 0), Eigen::Matrix2d::Identity() * 0.4)};
  EXPECT_NEAR(covarianceTrace(g, CovarianceCost::kWorstCase, kPlane), 0.8, 1e-12);
  EXPECT_NEAR(covarianceTrace(g, CovarianceCost::kMaxWeight, kPlane), 0.2, 1e-12);
  // collapsed: within-component 0.7*0.2 + 0.3*0.8, plus the spread of the means along x: 0.21 * 4
  EXPECT_NEAR(covarianceTrace(g, CovarianceCost::kCollapsed, kPlane), 0.14 + 0.24 + 0.84, 1e-12);
}

class PlannerTest : public ::testing::Test {
 protected:
  AbstractExampleOptions o;
  AbstractWorld w = makeAbstractWorld(Aliasing::kA1A3, o);

  PlanResult plan(PlannerOptions p, const std::optional<Eigen::VectorXd>& goal = std::nullopt) const {
    return Planner(*w.motion, *w.model, *w.events, kPlane, p).plan(w.prior, w.primitives, goal);
  }
};

TEST_F(PlannerTest, DeterministicForASeedAndAcrossThreads) {
  PlannerOptions p;
  p.samples = 100;
  const PlanResult a = plan(p);
  const PlanResult b = plan(p);
  p.threads = 2;
  const PlanResult c = plan(p);
  for (std::size_t k = 0; k < a.scores.size(); ++k) {
    EXPECT_EQ(a.scores[k].J, b.scores[k].J);
    EXPECT_EQ(a.scores[k].J, c.scores[k].J);
  }
  p.seed = 99;
  EXPECT_NE(plan(p).scores[0].J, a.scores[0].J);
}

TEST_F(PlannerTest, ChoosesTheDisambiguatingAction) {
  PlannerOptions p;
  p.samples = 200;
  const PlanResult r = plan(p);
  ASSERT_EQ(r.scores.size(), 2u);
  EXPECT_EQ(r.scores[r.best].primitive.name, "u2");
  EXPECT_GT(r.scores[0].mean_terms.ambiguity, r.scores[1].mean_terms.ambiguity);
  EXPECT_GT(r.scores[1].eta_da, 0.95);
}

TEST_F(PlannerTest, GoalTermFavoursTheActionTowardsTheGoal) {
  PlannerOptions p;
  p.samples = 50;
  p.cost.goal_weight = 10.0;
  const PlanResult r = plan(p, Eigen::Vector2d(0.0, 2.0));  // where u1 (up) leads
  EXPECT_LT(r.scores[0].mean_terms.goal, r.scores[1].mean_terms.goal);
  EXPECT_EQ(r.best, 0);
}

// Non-myopic: with horizon 2 a candidate is scored by its best sequence of two primitives, observed
// after each; its cost covers both steps, and the sequence it names is the cheapest of them.
TEST_F(PlannerTest, HorizonTwoScoresTheBestTwoStepSequence) {
  PlannerOptions p;
  p.samples = 100;
  p.horizon = 2;
  const PlanResult r = plan(p);
  ASSERT_EQ(r.scores.size(), 2u);
  for (const PrimitiveScore& s : r.scores) {
    ASSERT_EQ(s.continuation.size(), 1u) << s.primitive.name;
    // c_u is summed over the steps: the first primitive's and its continuation's (a bounded
    // candidate's figures may be of its first step alone).
    if (!s.bounded) {
      EXPECT_NEAR(s.mean_terms.control, s.primitive.controlCost() + s.continuation[0].controlCost(), 1e-9);
    }
    // No worse than repeating the first primitive, a sequence it could have picked (the same
    // random numbers score it in both plans: common random numbers per sample and step).
    const PlanResult repeat = Planner(*w.motion, *w.model, *w.events, kPlane, p).plan(w.prior, {s.primitive});
    ASSERT_EQ(repeat.scores[0].continuation.size(), 1u);
    EXPECT_EQ(repeat.scores[0].continuation[0].name, s.primitive.name);
    EXPECT_LE(s.J, repeat.scores[0].J + 1e-12) << s.primitive.name;
  }
  // The sequence it picks localises: after both steps the true mode holds most of the weight.
  EXPECT_GT(r.scores[r.best].eta_da, 0.9);
  // Horizon 1 is the myopic plan: no continuation.
  p.horizon = 1;
  EXPECT_TRUE(plan(p).scores[0].continuation.empty());
}

// The hypothesis budget caps the simulated posteriors and says how much weight that dropped.
TEST_F(PlannerTest, TheHypothesisBudgetReportsTheWeightItDrops) {
  PlannerOptions p;
  p.samples = 100;
  const PlanResult full = plan(p);
  p.hypothesis_budget = 1;
  const PlanResult capped = plan(p);
  // Where the posterior keeps several modes, one kept drops the others' weight.
  int aliased = 0;
  for (std::size_t k = 0; k < full.scores.size(); ++k) {
    std::printf("[plan] %s: E[modes] %.2f, pruned %.4f; budget 1: pruned %.4f, bound %.4f\n",
                full.scores[k].primitive.name.c_str(), full.scores[k].modes, full.scores[k].pruned_mass,
                capped.scores[k].pruned_mass, capped.scores[k].pruning_bound);
    EXPECT_LT(full.scores[k].pruned_mass, 0.01);
    if (full.scores[k].modes < 1.05) continue;  // every sample ends with one mode: nothing to drop
    ++aliased;
    EXPECT_GT(capped.scores[k].pruned_mass, 0.01);
    EXPECT_GT(capped.scores[k].pruning_bound, capped.scores[k].pruned_mass);
  }
  EXPECT_GT(aliased, 0);
  for (const PrimitiveScore& s : capped.scores) EXPECT_LE(s.modes, 1.0 + 1e-9);
  // Too many sequences are refused, naming the cap.
  p.horizon = 13;  // 2^13 > max_sequences
  try {
    plan(p);
    ADD_FAILURE() << "a horizon of 13 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_sequences"), std::string::npos) << e.what();
  }
}

// Branch and bound changes how much is simulated, not what is chosen: at the four_floors elevator, as
// a robot that wakes up there plans (its first scan's global hypotheses, the configured primitives and
// the paths from the map, horizon 2 and the myopic plan), the choice and its J are those of the
// exhaustive search, every bounded J is at most the exhaustive one, and fewer updates run (horizon 2:
// far fewer). With either ambiguity cost.
TEST(PlannerBranchAndBound, TheSameChoiceWithFewerUpdates) {
  const World w = loadWorld(sourcePath("config/worlds/four_floors.yaml"));
  const LaserModel model(w, Pose2{0.1, 0.0, 0.0}, sickLayout(), simulatedLaserOptions());
  const SceneEvents events(w);
  const Se2MotionModel motion{Se2MotionOptions()};
  const Gmm belief = globalHypotheses(model, events, model.expectedScan(Pose2{2.0, 0.5, 0.3}, 1), GlobalSearchOptions()).belief;
  std::vector<Primitive> candidates = loadPrimitives(sourcePath("config/primitives.yaml"));
  for (Primitive& p : viewpointPaths(belief, w, ViewpointOptions())) candidates.push_back(std::move(p));
  for (const auto& [horizon, cost] : {std::pair{2, AmbiguityCost::kKlInverse}, std::pair{2, AmbiguityCost::kModeEntropy},
                                      std::pair{1, AmbiguityCost::kKlInverse}, std::pair{1, AmbiguityCost::kModeEntropy}}) {
    PlannerOptions o;
    o.samples = 6;
    o.horizon = horizon;
    o.hypothesis_budget = 8;
    o.cost.ambiguity_weight = 10.0;
    o.cost.ambiguity_cost = cost;
    o.branch_and_bound = false;
    const PlanResult all = Planner(motion, model, events, StateSpace::se2(), o).plan(belief, candidates);
    o.branch_and_bound = true;
    const PlanResult bnb = Planner(motion, model, events, StateSpace::se2(), o).plan(belief, candidates);
    std::printf("[bnb] horizon %d, %s: %zu updates against %zu; best %s\n", horizon, toString(cost), bnb.updates, all.updates,
                candidates[all.best].name.c_str());
    ASSERT_EQ(bnb.best, all.best) << toString(cost);
    EXPECT_FALSE(bnb.scores[bnb.best].bounded);
    EXPECT_NEAR(bnb.scores[bnb.best].J, all.scores[all.best].J, 1e-12);
    int bounded = 0;
    for (std::size_t a = 0; a < candidates.size(); ++a) {
      const PrimitiveScore &b = bnb.scores[a], &e = all.scores[a];
      EXPECT_FALSE(e.bounded);
      std::printf("[bnb]   %-10s J %.4f%s, exhaustive %.4f\n", candidates[a].name.c_str(), b.J, b.bounded ? " (bound)" : "", e.J);
      if (b.bounded) {
        ++bounded;
        EXPECT_LE(b.J, e.J + 1e-12) << candidates[a].name << ": a bound above the cost";
      } else {
        EXPECT_NEAR(b.J, e.J, 1e-12) << candidates[a].name;
      }
    }
    EXPECT_GT(bounded, 0) << toString(cost);
    o.threads = 2;  // the node's: the candidates after the first in parallel
    const PlanResult parallel = Planner(motion, model, events, StateSpace::se2(), o).plan(belief, candidates);
    EXPECT_EQ(parallel.best, all.best) << toString(cost);
    EXPECT_NEAR(parallel.scores[parallel.best].J, all.scores[all.best].J, 1e-12);
    // Horizon 2's first steps are every candidate's; horizon 1 has nothing else.
    EXPECT_LT(bnb.updates, horizon > 1 ? all.updates / 2 : all.updates) << toString(cost);
  }
}

// four_floors with the simulated SICK, its scenario's 4-component belief and the shipped primitives.
struct FourFloors {
  World w = loadWorld(sourcePath("config/worlds/four_floors.yaml"));
  LaserModel model{w, Pose2{0.1, 0.0, 0.0}, sickLayout(), simulatedLaserOptions()};
  SceneEvents events{w};
  Se2MotionModel motion{Se2MotionOptions()};
  Gmm prior = loadBelief(sourcePath("config/scenarios/four_floors.yaml"), 4);
  std::vector<Primitive> candidates = loadPrimitives(sourcePath("config/primitives.yaml"));

  PlanResult plan(const PlannerOptions& o, const std::optional<Eigen::VectorXd>& goal = std::nullopt) const {
    return Planner(motion, model, events, StateSpace::se2(), o).plan(prior, candidates, goal);
  }
};

// The candidate scored alone sets the first incumbent, with no bound to cut its samples short, so with
// the node's two threads its samples run on both: its J, and every J scored in full, to the bit as one
// thread sums them, and its samples in their order (four_floors, where each sample's cost differs).
TEST(PlannerBranchAndBound, TheFirstCandidatesSamplesOnTheWorkersSumAsOneThreadDoes) {
  const FourFloors f;
  const std::vector<Primitive>& candidates = f.candidates;
  PlannerOptions o;
  o.samples = 10;
  o.cost.ambiguity_weight = 10.0;
  o.keep_samples = true;
  const PlanResult one = f.plan(o);
  o.threads = 2;
  const PlanResult two = f.plan(o);
  ASSERT_EQ(two.best, one.best);
  int complete = 0;
  for (std::size_t a = 0; a < candidates.size(); ++a) {
    if (one.scores[a].bounded || two.scores[a].bounded) continue;  // a bound depends on when the incumbent came
    ++complete;
    EXPECT_EQ(two.scores[a].J, one.scores[a].J) << candidates[a].name;
    EXPECT_EQ(two.scores[a].mean_terms.ambiguity, one.scores[a].mean_terms.ambiguity) << candidates[a].name;
    ASSERT_EQ(two.scores[a].samples.size(), one.scores[a].samples.size()) << candidates[a].name;
    for (std::size_t k = 0; k < one.scores[a].samples.size(); ++k)
      EXPECT_EQ(two.scores[a].samples[k].cost.total, one.scores[a].samples[k].cost.total)
          << candidates[a].name << " sample " << k;
  }
  EXPECT_GE(complete, 1);
}

// A primitive that drives into a wall in every mode is never chosen, though its J is the least: at the
// four_floors elevator, with a goal behind the corridor's wall where "left_3" leads.
TEST(PlannerCollisions, APrimitiveIntoAWallIsNotChosen) {
  FourFloors f;
  f.candidates.push_back({"left_3", {Eigen::Vector3d(0.0, 0.0, M_PI / 2), Eigen::Vector3d(3.0, 0.0, 0.0)}});
  PlannerOptions o;
  o.samples = 10;
  o.cost.goal_weight = 100.0;
  const PlanResult r = f.plan(o, Eigen::VectorXd(Eigen::Vector2d(2.0, 3.0)));
  const PrimitiveScore& left = r.scores.back();
  for (const PrimitiveScore& s : r.scores)
    std::printf("[plan] %s: J %.2f, collision risk %.2f%s\n", s.primitive.name.c_str(), s.J, s.collision_risk,
                s.blocked ? " (blocked)" : "");
  for (const PrimitiveScore& s : r.scores) {
    if (&s == &left) continue;
    EXPECT_LT(left.J, s.J) << "left_3 should win on J alone, against " << s.primitive.name;
  }
  EXPECT_NEAR(left.collision_risk, 1.0, 1e-9);
  EXPECT_TRUE(left.blocked);
  ASSERT_GE(r.best, 0);
  EXPECT_NE(r.scores[r.best].primitive.name, "left_3");
  EXPECT_FALSE(r.scores[r.best].blocked);
  // Every candidate blocked: the plan fails, saying why.
  f.candidates = {f.candidates.back()};
  EXPECT_THROW(f.plan(o), std::runtime_error);
}

TEST_F(PlannerTest, RejectsAnEmptyCandidateList) {
  const Planner planner(*w.motion, *w.model, *w.events, kPlane, PlannerOptions());
  EXPECT_THROW(planner.plan(w.prior, {}), std::invalid_argument);
  Gmm bad = w.prior;
  bad.components[0].cov(1, 1) = -1.0;
  EXPECT_THROW(planner.plan(bad, w.primitives), std::invalid_argument);
}

}  // namespace
}  // namespace da_bsp
