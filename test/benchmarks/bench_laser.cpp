// Laser benchmarks on the real Willow Garage map at 0.05 m (make bench). They measure; nothing here
// passes or fails on time. Single thread.
#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <memory>
#include <random>

#include "da_bsp_planner/core/belief/belief_io.h"
#include "da_bsp_planner/core/inference/association.h"
#include "da_bsp_planner/core/inference/belief_tracker.h"
#include "da_bsp_planner/core/laser/global_search.h"
#include "da_bsp_planner/core/models/se2_motion_model.h"
#include "da_bsp_planner/core/planning/planner.h"
#include "da_bsp_planner/core/planning/viewpoints.h"
#include "da_bsp_planner/core/world/scene_events.h"
#include "da_bsp_planner/paper/calibration_trials.h"

namespace da_bsp {
namespace {

std::string worldPath() {
  return std::string(DA_BSP_SOURCE_DIR) + "/config/worlds/willow_005.yaml";
}

struct Fixture {
  World world = loadWorld(worldPath());
  LaserModel sick;    // 181 beams over 180 degrees, 8 m, every beam used
  LaserModel global;  // 360 beams over 360 degrees, 10 m
  SceneEvents events{world};
  std::vector<Pose2> poses;

  static LaserModelOptions allBeams() {
    LaserModelOptions o;
    o.beams.max_beams = 181;
    o.beams.sigma_hit = 0.06;
    return o;
  }

  Fixture()
      : sick(world, Pose2{0.1, 0.0, 0.0}, makeScanLayout(181, -M_PI / 2, M_PI / 2, 0.05, 8.0), allBeams()),
        global(world, Pose2{}, makeScanLayout(360, -M_PI, M_PI - M_PI / 180, 0.05, 10.0), simulatedLaserOptions()) {
    std::mt19937_64 rng(1);
    const Floor& f = world.floors[0];
    std::uniform_real_distribution<double> ux(f.map->minCorner().x(), f.map->maxCorner().x());
    std::uniform_real_distribution<double> uy(f.map->minCorner().y(), f.map->maxCorner().y());
    std::uniform_real_distribution<double> uyaw(-M_PI, M_PI);
    while (poses.size() < 64) {
      const Eigen::Vector2d p(ux(rng), uy(rng));
      if (f.map->isFree(p) && f.field->at(p) > 0.5) poses.push_back({p.x(), p.y(), uyaw(rng)});
    }
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

// n equal components at the fixture's poses from `first` on, position sigma `sigma`, yaw sigma 0.1.
Gmm priorAtPoses(const Fixture& f, int n, double sigma, int first = 0) {
  Gmm prior;
  for (int k = 0; k < n; ++k) {
    Component c;
    c.weight = 1.0 / n;
    c.mean = f.poses[(first + k) % f.poses.size()].vector();
    c.cov = Eigen::Vector3d(sigma * sigma, sigma * sigma, 0.01).asDiagonal();
    prior.components.push_back(c);
  }
  return prior;
}

void BM_LikelihoodScan181(benchmark::State& state) {
  Fixture& f = fixture();
  const auto z = f.sick.bind(f.sick.expectedScan(f.poses[0], 0));
  const Eigen::Vector3d x = f.poses[0].vector() + Eigen::Vector3d(0.05, -0.03, 0.01);
  for (auto _ : state) benchmark::DoNotOptimize(z->logLikelihood(x, 0));
}
BENCHMARK(BM_LikelihoodScan181)->Unit(benchmark::kMicrosecond);

void BM_Raycast(benchmark::State& state) {
  Fixture& f = fixture();
  const LaserScan layout = makeScanLayout(181, -M_PI / 2, M_PI / 2, 0.05, 8.0);
  std::size_t k = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(f.world.floors[0].raycaster->castScan(f.poses[k++ % f.poses.size()], Pose2{}, layout));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * 181);
}
BENCHMARK(BM_Raycast)->Unit(benchmark::kMicrosecond);

// A bound scan (beam extraction) is part of every update below: each iteration binds afresh.
void BM_ScanMatch181(benchmark::State& state) {
  Fixture& f = fixture();
  const Pose2 truth = f.poses[1];
  const auto z = f.sick.bind(f.sick.expectedScan(truth, 0));
  const Pose2 start{truth.x + 0.1, truth.y - 0.08, truth.yaw + 0.03};
  const Gaussian prior{start.vector(), Eigen::Vector3d(0.04, 0.04, 0.01).asDiagonal()};
  for (auto _ : state) benchmark::DoNotOptimize(f.sick.matcher().match(z->beams(), *f.world.floors[0].field, prior, start));
}
BENCHMARK(BM_ScanMatch181)->Unit(benchmark::kMillisecond);

// The DA update of one component inside one place: what data association costs without aliasing.
void BM_DaUpdate1cNoAlias(benchmark::State& state) {
  Fixture& f = fixture();
  const Pose2 truth = f.poses[1];
  const LaserScan scan = f.sick.expectedScan(truth, 0);
  Gmm prior;
  Component c;
  c.mean = Eigen::Vector3d(truth.x + 0.1, truth.y - 0.08, truth.yaw + 0.03);
  c.cov = Eigen::Vector3d(0.01, 0.01, 0.0025).asDiagonal();
  prior.components = {c};
  const UpdateOptions o;
  std::size_t hypotheses = 0;
  for (auto _ : state) hypotheses = update(prior, *f.sick.bind(scan), f.events, StateSpace::se2(), o).hypotheses;
  state.counters["hypotheses"] = static_cast<double>(hypotheses);
}
BENCHMARK(BM_DaUpdate1cNoAlias)->Unit(benchmark::kMillisecond);

// An 8-component belief (8 places of the building) on a 181-beam scan.
void BM_DaUpdate8c181(benchmark::State& state) {
  Fixture& f = fixture();
  const LaserScan scan = f.sick.expectedScan(f.poses[2], 0);
  const Gmm prior = priorAtPoses(f, 8, 0.2, 2);
  const UpdateOptions o;
  std::size_t hypotheses = 0;
  for (auto _ : state) hypotheses = update(prior, *f.sick.bind(scan), f.events, StateSpace::se2(), o).hypotheses;
  state.counters["hypotheses"] = static_cast<double>(hypotheses);
}
BENCHMARK(BM_DaUpdate8c181)->Unit(benchmark::kMillisecond);

void BM_GlobalHypothesesWillow005(benchmark::State& state) {
  Fixture& f = fixture();
  const LaserScan scan = f.global.expectedScan(f.poses[3], 0);
  const GlobalSearcher searcher(f.global, f.events, GlobalSearchOptions());  // built once, as the node does
  GlobalHypotheses g;
  for (auto _ : state) benchmark::DoNotOptimize(g = searcher.search(scan));
  state.counters["nodes"] = static_cast<double>(g.nodes);
  state.counters["hypotheses"] = static_cast<double>(g.belief.size());
}
BENCHMARK(BM_GlobalHypothesesWillow005)->Unit(benchmark::kMillisecond)->Iterations(5);

// The same on one thread (the default is GlobalSearchOptions::threads, 2).
void BM_GlobalHypothesesWillow005OneThread(benchmark::State& state) {
  Fixture& f = fixture();
  const LaserScan scan = f.global.expectedScan(f.poses[3], 0);
  GlobalSearchOptions options;
  options.threads = 1;
  const GlobalSearcher searcher(f.global, f.events, options);
  GlobalHypotheses g;
  for (auto _ : state) benchmark::DoNotOptimize(g = searcher.search(scan));
  state.counters["nodes"] = static_cast<double>(g.nodes);
}
BENCHMARK(BM_GlobalHypothesesWillow005OneThread)->Unit(benchmark::kMillisecond)->Iterations(5);

// Building the search's grids (once per world and laser).
void BM_GlobalSearchGridsWillow005(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) GlobalSearcher searcher(f.global, f.events, GlobalSearchOptions());
}
BENCHMARK(BM_GlobalSearchGridsWillow005)->Unit(benchmark::kMillisecond)->Iterations(3);

// Scans from a kidnapping (>= 10 m away, willow) to the heaviest mode within 0.5 m of the truth,
// averaged over 20 kidnappings: a count, not a time (kidnap_recovery_scans).
void BM_KidnapRecovery(benchmark::State& state) {
  static const World world = loadWorld(std::string(DA_BSP_SOURCE_DIR) + "/config/worlds/willow.yaml");
  static const LaserModel model(world, Pose2{0.1, 0.0, 0.0}, makeScanLayout(181, -M_PI / 2, M_PI / 2, 0.05, 8.0),
                                simulatedLaserOptions());
  static const SceneEvents events(world);
  double scans = 0.0;
  int failed = 0;
  for (auto _ : state) {
    scans = 0.0;
    failed = 0;
    for (int k = 0; k < 20; ++k) {
      const KidnapOutcome o = kidnapRecovery(model, events, 0, 10.0, 10, 40, 500 + k);
      if (o.scans_to_recover < 0) ++failed;
      scans += o.scans_to_recover < 0 ? 40 : o.scans_to_recover;
    }
  }
  state.counters["scans"] = scans / 20.0;
  state.counters["failed"] = failed;
}
BENCHMARK(BM_KidnapRecovery)->Unit(benchmark::kMillisecond)->Iterations(1);

// Algorithm 1 on four_floors from the elevator (config/scenarios/four_floors.yaml: 4 components), over
// the first `primitives` of config/primitives.yaml, with config/da_bsp_planner.yaml's ambiguity weight;
// `bound` false: every sample of every candidate (the scaling's worst case).
void planFourFloors(benchmark::State& state, std::size_t primitives, int samples, int threads, int horizon = 1,
                    bool bound = true) {
  static const World world = loadWorld(std::string(DA_BSP_SOURCE_DIR) + "/config/worlds/four_floors.yaml");
  static const LaserModel model(world, Pose2{0.1, 0.0, 0.0}, makeScanLayout(181, -M_PI / 2, M_PI / 2, 0.05, 8.0),
                                simulatedLaserOptions());
  static const SceneEvents events(world);
  static const Gmm prior = loadBelief(std::string(DA_BSP_SOURCE_DIR) + "/config/scenarios/four_floors.yaml", 4);
  const Se2MotionModel motion{Se2MotionOptions()};
  std::vector<Primitive> candidates = loadPrimitives(std::string(DA_BSP_SOURCE_DIR) + "/config/primitives.yaml");
  candidates.resize(primitives);
  PlannerOptions o;
  o.samples = samples;
  o.threads = threads;
  o.horizon = horizon;
  if (horizon > 1) o.hypothesis_budget = 8;
  o.cost.ambiguity_weight = 10.0;
  o.branch_and_bound = bound;
  const Planner planner(motion, model, events, StateSpace::se2(), o);
  for (auto _ : state) benchmark::DoNotOptimize(planner.plan(prior, candidates));
}

// Non-myopic, horizon 2: the 5 configured primitives (25 sequences) x 10 observations, 4 components at
// the elevator, a hypothesis budget of 8, one thread (plan_h2_5cand_4c_10obs_1thread_ms).
void BM_PlanH2(benchmark::State& state) {
  planFourFloors(state, 5, 10, 1, 2);
}
BENCHMARK(BM_PlanH2)->Unit(benchmark::kMillisecond)->UseRealTime();

// What a robot that wakes up at the four_floors elevator plans with: the global hypotheses of its first
// scan at (2.0, 0.5, 0.3) (8 components, two per floor), the 5 configured primitives and the 3 paths
// from the map (8 candidates, 64 sequences), horizon 2, 10 observations, budget 8, one thread
// (plan_h2_8cand_8c_p50_ms); range(0) = 0: without branch and bound, every sequence simulated
// (plan_h2_8cand_8c_exhaustive_p50_ms).
void BM_PlanH2Map8c(benchmark::State& state) {
  static const World world = loadWorld(std::string(DA_BSP_SOURCE_DIR) + "/config/worlds/four_floors.yaml");
  static const LaserModel model(world, Pose2{0.1, 0.0, 0.0}, makeScanLayout(181, -M_PI / 2, M_PI / 2, 0.05, 8.0),
                                simulatedLaserOptions());
  static const SceneEvents events(world);
  const Gmm belief = globalHypotheses(model, events, model.expectedScan(Pose2{2.0, 0.5, 0.3}, 1), GlobalSearchOptions()).belief;
  std::vector<Primitive> candidates = loadPrimitives(std::string(DA_BSP_SOURCE_DIR) + "/config/primitives.yaml");
  for (Primitive& p : viewpointPaths(belief, world, ViewpointOptions())) candidates.push_back(std::move(p));
  PlannerOptions o;
  o.samples = 10;
  o.horizon = 2;
  o.hypothesis_budget = 8;
  o.cost.ambiguity_weight = 10.0;
  o.branch_and_bound = state.range(0) != 0;
  const Se2MotionModel motion{Se2MotionOptions()};
  const Planner planner(motion, model, events, StateSpace::se2(), o);
  std::size_t updates = 0;
  for (auto _ : state) updates = planner.plan(belief, candidates).updates;
  state.counters["updates"] = static_cast<double>(updates);
  state.counters["components"] = static_cast<double>(belief.size());
  state.counters["candidates"] = static_cast<double>(candidates.size());
}
BENCHMARK(BM_PlanH2Map8c)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

// The myopic plan (horizon 1, the configured primitives, 10 observations each, one thread) right
// after a global localization on the real Olin map (mac_1st_floor), from the belief
// `make active-localization` planned its slowest step from: 32 hypotheses at (24.93, -26.81, 1.01)
// (plan_myopic_mac_32c_ms; range(0) 0: without branch and bound, plan_myopic_mac_32c_exhaustive_ms).
// Needs ../shared/data (DA_BSP_SHARED_DATA).
void BM_PlanMyopicMac32c(benchmark::State& state) {
  static const World world = loadWorld(std::string(DA_BSP_SOURCE_DIR) + "/config/worlds/mac_1st_floor.yaml");
  static const LaserModel model(world, Pose2{0.1, 0.0, 0.0}, makeScanLayout(181, -M_PI / 2, M_PI / 2, 0.05, 8.0),
                                simulatedLaserOptions());
  static const SceneEvents events(world);
  static const Gmm belief =
      globalHypotheses(model, events, model.expectedScan(Pose2{24.925, -26.807, 1.011}, 0), simulatedTrackerOptions().global)
          .belief;
  const std::vector<Primitive> candidates = loadPrimitives(std::string(DA_BSP_SOURCE_DIR) + "/config/primitives.yaml");
  PlannerOptions o;
  o.samples = 10;
  o.cost.ambiguity_weight = 10.0;
  o.update = simulatedTrackerOptions().update;
  o.branch_and_bound = state.range(0) != 0;
  o.threads = static_cast<int>(state.range(1));
  const Se2MotionModel motion{Se2MotionOptions()};
  const Planner planner(motion, model, events, StateSpace::se2(), o);
  std::string best;
  std::size_t updates = 0;
  for (auto _ : state) {
    const PlanResult r = planner.plan(belief, candidates);
    best = r.scores[r.best].primitive.name;
    updates = r.updates;
  }
  state.counters["components"] = static_cast<double>(belief.size());
  state.counters["updates"] = static_cast<double>(updates);
  state.SetLabel("best " + best);
}
// range(0): branch and bound; range(1): threads (2: config/da_bsp_planner.yaml's).
BENCHMARK(BM_PlanMyopicMac32c)->Args({1, 1})->Args({0, 1})->Args({1, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

// 3 primitives (fwd_1, fwd_2, bwd_1) x 50 observations on range(0) threads (config/da_bsp_planner.yaml: 2).
void BM_Plan3x50x4c(benchmark::State& state) {
  planFourFloors(state, 3, 50, static_cast<int>(state.range(0)));
}
BENCHMARK(BM_Plan3x50x4c)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Scaling of the update with the number of components (range(0)) on willow-0.05, each at one of the
// fixture's free poses, and the scan from the first. range(1) = 0: tight components (sigma 0.1 m),
// inside one place each, no aliasing; 1: wide ones (sigma 1.5 m) that meet several places each, so
// every component solves several hypotheses, searches included. range(2): the policy (0 da, 1 ml).
void BM_UpdateScaling(benchmark::State& state) {
  Fixture& f = fixture();
  const int n = static_cast<int>(state.range(0));
  const bool wide = state.range(1) != 0;
  const double sigma = wide ? 1.5 : 0.1;
  const LaserScan scan = f.sick.expectedScan(f.poses[0], 0);
  const Gmm prior = priorAtPoses(f, n, sigma);
  UpdateOptions o;
  o.policy = state.range(2) == 0 ? AssociationPolicy::kDa : AssociationPolicy::kMl;
  std::size_t hypotheses = 0;
  for (auto _ : state) hypotheses = update(prior, *f.sick.bind(scan), f.events, StateSpace::se2(), o).hypotheses;
  state.counters["hypotheses"] = static_cast<double>(hypotheses);
}
BENCHMARK(BM_UpdateScaling)
    ->ArgsProduct({{1, 2, 4, 8, 16, 32}, {0, 1}, {0}})
    ->ArgsProduct({{8}, {0}, {1}})
    ->Unit(benchmark::kMillisecond);

// DA against ml without aliasing, interleaved in one loop (da, ml, da, ml, ...) so that the VM's
// drift hits both alike: 8 tight components, one place each. The counter `ratio` is da's time over
// ml's (da_over_ml_cost_ratio_no_alias).
void BM_DaOverMlInterleaved(benchmark::State& state) {
  Fixture& f = fixture();
  const LaserScan scan = f.sick.expectedScan(f.poses[0], 0);
  const Gmm prior = priorAtPoses(f, 8, 0.1);
  UpdateOptions da, ml;
  ml.policy = AssociationPolicy::kMl;
  double da_s = 0.0, ml_s = 0.0;
  using Clock = std::chrono::steady_clock;
  for (auto _ : state) {
    for (int k = 0; k < 10; ++k) {
      const auto t0 = Clock::now();
      benchmark::DoNotOptimize(update(prior, *f.sick.bind(scan), f.events, StateSpace::se2(), da));
      const auto t1 = Clock::now();
      benchmark::DoNotOptimize(update(prior, *f.sick.bind(scan), f.events, StateSpace::se2(), ml));
      const auto t2 = Clock::now();
      da_s += std::chrono::duration<double>(t1 - t0).count();
      ml_s += std::chrono::duration<double>(t2 - t1).count();
    }
  }
  state.counters["ratio"] = da_s / ml_s;
}
BENCHMARK(BM_DaOverMlInterleaved)->Unit(benchmark::kMillisecond)->Iterations(5);

// Scaling of the update with the number of scenes: willow-0.05 partitioned into places of
// range(0) / 2 metres (8 m: few scenes, 2 m: many), 8 components, wide (range(1) = 1: sigma 1 m,
// each meets several scenes) or tight (0: sigma 0.1 m, no aliasing).
void BM_UpdateScenes(benchmark::State& state) {
  Fixture& f = fixture();
  static std::map<int, std::unique_ptr<World>> worlds;
  const int half_metres = static_cast<int>(state.range(0));
  auto& w = worlds[half_metres];
  if (!w) {
    w = std::make_unique<World>(loadWorld(worldPath()));
    w->scenes.clear();
    partitionScenes(*w, 0.5 * half_metres);
  }
  const SceneEvents events(*w);
  const LaserModel model(*w, Pose2{0.1, 0.0, 0.0}, makeScanLayout(181, -M_PI / 2, M_PI / 2, 0.05, 8.0), Fixture::allBeams());
  const LaserScan scan = model.expectedScan(f.poses[0], 0);
  Gmm prior;
  for (int k = 0; k < 8; ++k) {
    Component c;
    c.weight = 1.0 / 8;
    c.mean = f.poses[k].vector();
    const double sigma = state.range(1) != 0 ? 1.0 : 0.1;
    c.cov = Eigen::Vector3d(sigma * sigma, sigma * sigma, 0.01).asDiagonal();
    prior.components.push_back(c);
  }
  std::size_t hypotheses = 0;
  for (auto _ : state) hypotheses = update(prior, *model.bind(scan), events, StateSpace::se2(), UpdateOptions()).hypotheses;
  state.counters["hypotheses"] = static_cast<double>(hypotheses);
  state.counters["scenes"] = static_cast<double>(w->scenes.size());
}
BENCHMARK(BM_UpdateScenes)->ArgsProduct({{16, 8, 4}, {1, 0}})->Unit(benchmark::kMillisecond);

// Scaling of planning with the number of primitives (range(0)) and of observations (range(1)), one
// thread, every sample of every candidate.
void BM_PlanScaling(benchmark::State& state) {
  planFourFloors(state, static_cast<std::size_t>(state.range(0)), static_cast<int>(state.range(1)), 1, 1, false);
}
BENCHMARK(BM_PlanScaling)->ArgsProduct({{1, 3, 5}, {10, 50}})->ArgsProduct({{3}, {25, 100}})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace da_bsp

BENCHMARK_MAIN();
