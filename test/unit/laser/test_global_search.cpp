#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "da_bsp_planner/core/laser/global_search.h"
#include "da_bsp_planner/paper/calibration.h"
#include "laser_fixtures.h"

namespace da_bsp {
namespace {

bool holds(const Gmm& g, const Pose2& truth, int floor, double tol_xy, double tol_yaw) {
  for (const Component& c : g.components)
    if (c.floor == floor && std::hypot(c.mean[0] - truth.x, c.mean[1] - truth.y) < tol_xy &&
        std::abs(wrapAngle(c.mean[2] - truth.yaw)) < tol_yaw)
      return true;
  return false;
}

TEST(GlobalSearch, FindsTheTruePoseOnWillow) {
  SKIP_WITHOUT_SHARED_DATA();
  // 360-degree scans ray-cast at random free poses: the truth is among the K = 8 hypotheses (within
  // 0.3 m and 0.1 rad) in at least 80% of the trials.
  const World w = loadWorld(sourcePath("config/worlds/willow.yaml"));
  const LaserModel model(w, Pose2{}, makeScanLayout(360, -M_PI, M_PI - M_PI / 180, 0.05, 10.0), simulatedLaserOptions());
  std::mt19937_64 rng(21);
  int found = 0;
  const int trials = 20;
  for (int k = 0; k < trials; ++k) {
    const Pose2 truth = sampleFreePose(w, 0, rng, 0.5);
    const Gmm g = globalHypotheses(model, SceneEvents(w), noisyScan(model, truth, 0, 0.01, rng), GlobalSearchOptions()).belief;
    ASSERT_FALSE(g.empty());
    found += holds(g, truth, 0, 0.3, 0.1);
  }
  std::printf("[global] willow: true pose among the %d hypotheses in %d of %d trials\n", GlobalSearchOptions().global_hypotheses,
              found, trials);
  EXPECT_GE(found, trials * 8 / 10) << found << " of " << trials;
}

TEST(GlobalSearch, TwoIdenticalOfficesBothComeBack) {
  const World w = loadWorld(sourcePath("config/worlds/two_rooms.yaml"));
  const LaserModel model(w, Pose2{}, sickLayout(), simulatedLaserOptions());
  std::mt19937_64 rng(5);
  const Pose2 truth{3.0, 5.5, 1.2};  // inside office A, facing the back wall
  const Gmm g = globalHypotheses(model, SceneEvents(w), noisyScan(model, truth, 0, 0.01, rng), GlobalSearchOptions()).belief;
  const Pose2 twin{truth.x + 7.0, truth.y, truth.yaw};  // the same spot in office B
  ASSERT_TRUE(holds(g, truth, 0, 0.2, 0.05));
  ASSERT_TRUE(holds(g, twin, 0, 0.2, 0.05));
  double wa = 0, wb = 0;
  for (const Component& c : g.components) {
    if (std::hypot(c.mean[0] - truth.x, c.mean[1] - truth.y) < 0.2) wa = c.weight;
    if (std::hypot(c.mean[0] - twin.x, c.mean[1] - twin.y) < 0.2) wb = c.weight;
  }
  EXPECT_GT(wa, 0.2);
  EXPECT_GT(wb, 0.2);
}

// The truth is among the hypotheses (within 1 m and 0.5 rad, on its floor) at >= 99% of random free
// poses in every shipped world (SICK-like scans, 1 cm noise).
class EveryWorld : public ::testing::TestWithParam<std::pair<const char*, int>> {};

TEST_P(EveryWorld, TheTruthIsAmongTheHypotheses) {
  const auto [name, trials] = GetParam();
  if (std::string(name).rfind("willow", 0) == 0 || std::string(name).rfind("mac", 0) == 0) SKIP_WITHOUT_SHARED_DATA();
  const World w = loadWorld(sourcePath(std::string("config/worlds/") + name + ".yaml"));
  const LaserModel model(w, Pose2{0.1, 0.0, 0.0}, sickLayout(), simulatedLaserOptions());
  const SceneEvents events(w);
  const GlobalSearcher searcher(model, events, GlobalSearchOptions());
  std::mt19937_64 rng(31);
  std::uniform_int_distribution<int> floor(0, static_cast<int>(w.floors.size()) - 1);
  int found = 0, incomplete = 0, blind = 0, confident_wrong = 0;
  for (int k = 0; k < trials; ++k) {
    const int f = floor(rng);
    const Pose2 truth = sampleFreePose(w, f, rng, 0.3);
    const LaserScan scan = noisyScan(model, truth, f, 0.01, rng);
    if (static_cast<int>(model.bind(scan)->beams().points.size()) < model.matcher().options().min_returns) {
      ++blind;  // nothing within the laser's range (the free space around a building): no information
      --k;
      continue;
    }
    const GlobalHypotheses g = searcher.search(scan);
    incomplete += !g.complete;
    found += weightOnTruth(g.belief, truth, f) > 0.0;
    // The weight the node would report for the heaviest hypothesis, on a place that is not the truth's.
    double heaviest = 0.0;
    for (const Component& c : g.belief.components) heaviest = std::max(heaviest, c.weight * (1.0 - g.dropped_mass));
    const bool wrong = heaviest > 0.9 && weightOnTruth(g.belief, truth, f) < 0.1;
    confident_wrong += wrong;
    if (getenv("DA_BSP_DEBUG") && (wrong || !(weightOnTruth(g.belief, truth, f) > 0.0))) {
      std::printf("missed: floor %d (%.2f, %.2f, %.2f): %zu hypotheses, %zu within the ratio, %.3f dropped, complete %d\n", f,
                  truth.x, truth.y, truth.yaw, g.belief.size(), g.within_ratio, g.dropped_mass, g.complete);
      const auto z = model.bind(scan);
      std::printf("  truth ll %.1f\n", z->logLikelihood(truth.vector(), events.sceneAt(f, Eigen::Vector2d(truth.x, truth.y))));
      for (const Component& c : g.belief.components)
        std::printf("  hyp f%d (%.2f, %.2f, %.2f) w %.3f sig %.3f %.3f %.3f ll %.1f\n", c.floor, c.mean[0], c.mean[1], c.mean[2],
                    c.weight, std::sqrt(c.cov(0, 0)), std::sqrt(c.cov(1, 1)), std::sqrt(c.cov(2, 2)),
                    z->logLikelihood(c.mean, c.scene));
    }
  }
  std::printf(
      "[global] %s: the truth among the hypotheses at %d of %d random poses, %d confidently wrong (%d searches "
      "incomplete; %d poses redrawn, their scan too empty to localise)\n",
      name, found, trials, confident_wrong, incomplete, blind);
  EXPECT_GE(found, static_cast<int>(std::ceil(0.99 * trials)));
  // A place missed is honest only when the weight says so: never > 0.9 on a wrong place (four_floors
  // put 1.00 on floor 0 with the truth at the same pose on identical floor 2 before the refine
  // seeded the other floors).
  EXPECT_EQ(confident_wrong, 0);
}

INSTANTIATE_TEST_SUITE_P(Worlds, EveryWorld,
                         ::testing::Values(std::make_pair("four_floors", 200), std::make_pair("two_rooms", 200),
                                           std::make_pair("two_corridors", 200), std::make_pair("willow", 100),
                                           std::make_pair("willow_005", 100), std::make_pair("mac_1st_floor", 200)),
                         [](const auto& info) { return std::string(info.param.first); });

// The same scan gives the same hypotheses every time: a rostest on a bag, or two runs of an
// evaluation, must not depend on how the threads were scheduled. In mac_1st_floor's labs the node
// budget ends the search, where a bar and a budget shared by the threads made the weights move by
// 0.02 and the hypotheses change from run to run (active_loc mac_1st_floor run 9).
TEST(GlobalSearch, TheSameScanGivesTheSameHypothesesEveryTime) {
  SKIP_WITHOUT_SHARED_DATA();
  const World w = loadWorld(sourcePath("config/worlds/mac_1st_floor.yaml"));
  const LaserModel model(w, Pose2{0.1, 0.0, 0.0}, sickLayout(), simulatedLaserOptions());
  const SceneEvents events(w);
  GlobalSearchOptions o;
  ASSERT_GE(o.threads, 2);
  const GlobalSearcher searcher(model, events, o);
  const LaserScan scan = model.expectedScan(Pose2{24.93, -26.81, 1.01}, 0);
  const GlobalHypotheses first = searcher.search(scan);
  std::printf("[global] mac_1st_floor lab: %zu hypotheses, %ld nodes, complete %d\n", first.belief.size(), first.nodes,
              first.complete);
  EXPECT_FALSE(first.complete) << "the budget should end this search (else the threads cannot disagree)";
  int differ = 0;
  for (int k = 0; k < 6; ++k) {
    const GlobalHypotheses again = searcher.search(scan);
    bool same = again.nodes == first.nodes && again.belief.size() == first.belief.size();
    for (std::size_t c = 0; same && c < first.belief.size(); ++c)
      same = again.belief.components[c].weight == first.belief.components[c].weight &&
             again.belief.components[c].mean == first.belief.components[c].mean;
    differ += !same;
  }
  EXPECT_EQ(differ, 0) << "of 6 searches of the same scan";
}

TEST(GlobalSearch, EveryFloorsCopyOfAnAliasedPoseComesBackWithWeightsWithinAFactorTwo) {
  const World w = loadWorld(sourcePath("config/worlds/four_floors.yaml"));
  const LaserModel model(w, Pose2{0.1, 0.0, 0.0}, sickLayout(), simulatedLaserOptions());
  std::mt19937_64 rng(7);
  for (const Pose2& truth : {Pose2{3.0, 0.0, 0.0}, Pose2{2.0, 0.5, 0.3}}) {
    const Gmm g = globalHypotheses(model, SceneEvents(w), noisyScan(model, truth, 1, 0.01, rng), GlobalSearchOptions()).belief;
    std::vector<double> on_floor(4, 0.0);
    for (int f = 0; f < 4; ++f) on_floor[f] = weightOnTruth(g, truth, f);
    const double lo = *std::min_element(on_floor.begin(), on_floor.end());
    const double hi = *std::max_element(on_floor.begin(), on_floor.end());
    std::printf("[global] four_floors at (%.1f, %.1f, %.1f): weights per floor %.3f %.3f %.3f %.3f\n", truth.x, truth.y,
                truth.yaw, on_floor[0], on_floor[1], on_floor[2], on_floor[3]);
    ASSERT_GT(lo, 0.0) << "a floor's copy is missing";
    EXPECT_LE(hi / lo, 2.0);
  }
}

// two_corridors' corridors are the same (corridor 2 is corridor 1 moved 6 m): global localization
// must weigh a spot in one and its copy in the other alike, within the factor the search's own
// path allows (a lattice leaf kept in one copy, the matcher's optimum in the other: 2.05 at worst in
// 100). A free-space check taken at sigma points of each place's spread gave 4752 once.
TEST(GlobalSearch, TheSameSpotInTwoIdenticalCorridorsComesBackAlike) {
  const World w = loadWorld(sourcePath("config/worlds/two_corridors.yaml"));
  const LaserModel model(w, Pose2{0.1, 0.0, 0.0}, sickLayout(), simulatedLaserOptions());
  std::mt19937_64 rng(13);
  int apart = 0, trials = 0;
  double worst = 0.0;
  for (; trials < 100; ++trials) {
    const Pose2 truth = freePoseIn(w, 1.5, 24.5, 7.2, 9.8, rng);  // in corridor 2
    const Gmm g = globalHypotheses(model, SceneEvents(w), noisyScan(model, truth, 0, 0.01, rng), GlobalSearchOptions()).belief;
    const double here = weightOnTruth(g, truth, 0), there = weightOnTruth(g, Pose2{truth.x, truth.y - 6.0, truth.yaw}, 0);
    ASSERT_GT(here * there, 0.0) << "a corridor's copy is missing at " << truth.x << ", " << truth.y;
    const double d = std::abs(std::log(here / there));
    if (getenv("DA_BSP_DEBUG") && d > std::log(2.5)) {
      std::printf("apart at %.3f %.3f %.3f: %.4g / %.4g\n", truth.x, truth.y, truth.yaw, here, there);
      for (const Component& c : g.components)
        std::printf("  %.4f @ %.3f %.3f %.3f sd %.3f %.3f %.3f\n", c.weight, c.mean[0], c.mean[1], c.mean[2],
                    std::sqrt(c.cov(0, 0)), std::sqrt(c.cov(1, 1)), std::sqrt(c.cov(2, 2)));
    }
    worst = std::max(worst, d);
    apart += d > std::log(2.5);
  }
  std::printf("[global] two_corridors: %d of %d searches weigh a spot and its copy > 2.5x apart (worst %.2fx)\n", apart, trials,
              std::exp(worst));
  EXPECT_EQ(apart, 0);
}

}  // namespace
}  // namespace da_bsp
