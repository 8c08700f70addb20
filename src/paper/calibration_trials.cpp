#include "da_bsp_planner/paper/calibration_trials.h"

#include "da_bsp_planner/paper/whole_run.h"

#include <chrono>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "da_bsp_planner/core/belief/pose_report.h"
#include "da_bsp_planner/paper/whole_run.h"

namespace da_bsp {

namespace {

void listIfConfidentWrong(const char* kind, const World& world, const Gmm& belief, const TrialCase& c) {
  if (belief.empty()) return;
  const Component& h = heaviestMode(belief);
  if (modeWeight(belief, h) <= TruthBounds().confident || modeHoldsTruth(belief, h, c.truth, c.floor)) return;
  std::fprintf(stderr,
               "confident wrong (%s): truth %s (%.2f, %.2f, %.2f); claimed %s (%.2f, %.2f, %.2f) at %.3f, %zu components\n", kind,
               world.floors[c.floor].name.c_str(), c.truth.x, c.truth.y, c.truth.yaw, world.floors[h.floor].name.c_str(),
               h.mean[0], h.mean[1], h.mean[2], modeWeight(belief, h), belief.size());
}

}  // namespace

Pose2 sampleFreePose(const World& world, int floor, std::mt19937_64& rng, double clearance) {
  const Floor& f = world.floors.at(floor);
  std::uniform_real_distribution<double> ux(f.map->minCorner().x(), f.map->maxCorner().x());
  std::uniform_real_distribution<double> uy(f.map->minCorner().y(), f.map->maxCorner().y());
  std::uniform_real_distribution<double> uyaw(-M_PI, M_PI);
  for (int tries = 0; tries < 100000; ++tries) {
    const Eigen::Vector2d p(ux(rng), uy(rng));
    if (f.map->isFree(p) && f.field->at(p) >= clearance) return {p.x(), p.y(), uyaw(rng)};
  }
  throw std::runtime_error("no free pose found on floor " + f.name);
}

std::vector<TrialCase> evenlyAtMost(const std::vector<TrialCase>& cases, std::size_t n) {
  if (cases.size() <= n) return cases;
  std::vector<TrialCase> out;
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k) out.push_back(cases[k * cases.size() / n]);
  return out;
}

void runTrials(const LaserModel& model, const SceneEvents& events, const std::vector<TrialCase>& cases, const TrialOptions& o,
               TrialRecorders& out) {
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> n01;
  const int floors = static_cast<int>(model.world().floors.size());
  const GlobalSearcher searcher(model, events, o.global);
  std::size_t done = 0;
  for (const TrialCase& c : cases) {
    if (o.progress) o.progress(done++, cases.size());
    if (o.global_localization) {
      const auto start = std::chrono::steady_clock::now();
      const GlobalHypotheses g = searcher.search(c.scan);
      out.global_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      out.global_incomplete += !g.complete;
      const Gmm& found = g.belief;
      if (o.list_confident_wrong) listIfConfidentWrong("global", model.world(), found, c);
      if (o.global_dump && !found.empty()) {
        const Component& mode = heaviestMode(found);
        const double fit = scanFit(model, c.scan, compose(Pose2::fromVector(mode.mean), model.baseToLaser()));
        for (const Component& comp : found.components)
          *o.global_dump << done << ',' << comp.weight << ',' << comp.mean[0] << ',' << comp.mean[1] << ',' << comp.mean[2] << ','
                         << comp.floor << ',' << holdsTruth(comp, c.truth, c.floor, TruthBounds()) << ',' << fit << ','
                         << g.complete << ',' << g.dropped_mass << '\n';
      }
      out.global.add(found, c.truth, c.floor, g.dropped_mass);  // the tracker keeps it unrepresented
    }
    if (!o.da_update) continue;
    Gmm prior;
    const Eigen::Vector3d mean(c.truth.x + o.prior_sigma_xy * n01(rng), c.truth.y + o.prior_sigma_xy * n01(rng),
                               wrapAngle(c.truth.yaw + o.prior_sigma_yaw * n01(rng)));
    for (int f = 0; f < floors; ++f) {
      Component comp;
      comp.weight = 1.0 / floors;
      comp.mean = mean;
      comp.cov = Eigen::Vector3d(o.prior_sigma_xy * o.prior_sigma_xy, o.prior_sigma_xy * o.prior_sigma_xy,
                                 o.prior_sigma_yaw * o.prior_sigma_yaw)
                     .asDiagonal();
      comp.floor = f;
      prior.components.push_back(comp);
    }
    const UpdateResult r = update(prior, *model.bind(c.scan), events, StateSpace::se2(), o.update);
    if (o.list_confident_wrong && r.informative) listIfConfidentWrong("update", model.world(), r.posterior, c);
    out.update.add(r.informative ? r.posterior : Gmm(), c.truth, c.floor);
  }
  if (o.progress) o.progress(cases.size(), cases.size());
}

std::vector<TrialCase> simulatedCases(const LaserModel& model, int count, double range_noise, double clearance,
                                      std::uint64_t seed) {
  const World& world = model.world();
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> pick_floor(0, static_cast<int>(world.floors.size()) - 1);
  std::normal_distribution<double> noise(0.0, range_noise);
  std::vector<TrialCase> cases;
  for (int k = 0; k < count; ++k) {
    TrialCase c;
    c.floor = pick_floor(rng);
    c.truth = sampleFreePose(world, c.floor, rng, clearance);
    c.scan = model.expectedScan(c.truth, c.floor);
    for (float& r : c.scan.ranges)
      if (std::isfinite(r)) r = static_cast<float>(std::max(c.scan.range_min, r + noise(rng)));
    cases.push_back(std::move(c));
  }
  return cases;
}

KidnapOutcome kidnapRecovery(const LaserModel& model, const SceneEvents& events, int floor, double distance, int before,
                             int max_scans, std::uint64_t seed) {
  const World& world = model.world();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, model.options().range_noise);
  std::uniform_real_distribution<double> turn(-1.5, 1.5);
  const Se2MotionModel motion{Se2MotionOptions()};
  BeliefTracker tracker(events, motion, BeliefTrackerOptions());
  Pose2 truth = sampleFreePose(world, floor, rng, 0.8), odom;
  Gmm start;
  Component c;
  c.mean = truth.vector();
  c.cov = Eigen::Vector3d(0.01, 0.01, 0.0025).asDiagonal();
  c.floor = floor;
  start.components = {c};
  tracker.setBelief(start);
  auto clear = [&](const Pose2& p) {
    const Eigen::Vector2d q(p.x, p.y);
    return world.floors[floor].map->isFree(q) && world.floors[floor].field->at(q) > 0.4;
  };
  auto scanAt = [&](const Pose2& x) {
    LaserScan s = model.expectedScan(x, floor);
    for (float& r : s.ranges)
      if (std::isfinite(r)) r = static_cast<float>(std::max(s.range_min, r + noise(rng)));
    return s;
  };
  auto step = [&] {
    Pose2 inc{0.25, 0.0, 0.0};
    for (int tries = 0; tries < 50 && !clear(compose(truth, inc)); ++tries) inc = {0.0, 0.0, turn(rng)};
    truth = compose(truth, inc);
    odom = compose(odom, inc);
    return tracker.onScan(model, scanAt(truth), odom);
  };
  for (int k = 0; k < before; ++k) step();
  Pose2 to = sampleFreePose(world, floor, rng, 0.8);
  for (int tries = 0; tries < 1000 && std::hypot(to.x - truth.x, to.y - truth.y) < distance; ++tries)
    to = sampleFreePose(world, floor, rng, 0.8);
  truth = to;
  KidnapOutcome out;
  for (int k = 0; k < max_scans; ++k) {
    const TrackStep s = step();
    out.lost_scans += tracker.lost();
    out.recoveries += s.recovered;
    out.mount_suspect_scans += s.mount_suspect;
    if (holdsTruth(heaviest(tracker.belief()), truth, floor, {0.5, 0.5, 0.9, 0.0})) {
      out.scans_to_recover = k + 1;
      break;
    }
  }
  return out;
}

}  // namespace da_bsp
