// Core benchmarks (make bench). They measure; nothing here passes or fails on time.
#include <benchmark/benchmark.h>

#include "da_bsp_planner/paper/abstract_example.h"
#include "da_bsp_planner/paper/range_bearing_model.h"

namespace da_bsp {
namespace {

// One DA update of the abstract example under full aliasing (3 hypotheses).
void BM_AbstractUpdate(benchmark::State& state) {
  const AbstractWorld w = makeAbstractWorld(Aliasing::kAll, AbstractExampleOptions());
  const Gmm propagated = propagate(w.prior, *w.motion, w.primitives[0]);
  const auto z = w.model->bind(w.model->predict(Eigen::Vector2d(0.1, 2.0), 1));
  const UpdateOptions o;
  for (auto _ : state) benchmark::DoNotOptimize(update(propagated, *z, *w.events, StateSpace::euclidean(2), o));
}
BENCHMARK(BM_AbstractUpdate)->Unit(benchmark::kMicrosecond);

// Algorithm 1 over both primitives with 1000 observations each (the Table 1 setting).
void BM_AbstractPlan(benchmark::State& state) {
  const AbstractWorld w = makeAbstractWorld(Aliasing::kAll, AbstractExampleOptions());
  PlannerOptions p;
  p.samples = 1000;
  const Planner planner(*w.motion, *w.model, *w.events, StateSpace::euclidean(2), p);
  for (auto _ : state) benchmark::DoNotOptimize(planner.plan(w.prior, w.primitives));
}
BENCHMARK(BM_AbstractPlan)->Unit(benchmark::kMillisecond);

// One Ceres MAP + Laplace covariance of the nonlinear range-bearing model.
void BM_RangeBearingSolve(benchmark::State& state) {
  RangeBearingSpec spec;
  spec.landmarks = {Eigen::Vector2d(4.0, 2.0)};
  const RangeBearingModel model(spec);
  const auto lik = model.bind(model.predict(Eigen::Vector3d(0.2, -0.1, 0.25), 0));
  const Gaussian prior{Eigen::Vector3d(0.0, 0.0, 0.3), Eigen::Vector3d(0.09, 0.09, 0.04).asDiagonal()};
  for (auto _ : state) benchmark::DoNotOptimize(lik->solve(prior, 0));
}
BENCHMARK(BM_RangeBearingSolve)->Unit(benchmark::kMicrosecond);

// A DA update of an 8-component SE(2) belief over 4 aliased landmarks (32 Ceres solves).
void BM_RangeBearingUpdate8(benchmark::State& state) {
  RangeBearingSpec spec;
  spec.landmarks = {{4, 1}, {4, -1}, {-4, 1}, {-4, -1}};
  const RangeBearingModel model(spec);
  const UniformEvents events(4);
  Gmm prior;
  for (int k = 0; k < 8; ++k) {
    Component c;
    c.weight = 1.0;
    c.mean = Eigen::Vector3d(0.2 * k, 0.1 * k, 0.05 * k);
    c.cov = Eigen::Vector3d(0.3, 0.3, 0.02).asDiagonal();
    prior.components.push_back(c);
  }
  const auto z = model.bind(model.predict(Eigen::Vector3d(0.5, 0.2, 0.1), 0));
  const UpdateOptions o;
  for (auto _ : state) benchmark::DoNotOptimize(update(prior, *z, events, StateSpace::se2(), o));
}
BENCHMARK(BM_RangeBearingUpdate8)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace da_bsp

BENCHMARK_MAIN();
