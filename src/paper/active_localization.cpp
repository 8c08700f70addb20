#include "da_bsp_planner/paper/active_localization.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <random>
#include <stdexcept>

#include "da_bsp_planner/core/models/se2_motion_model.h"
#include "da_bsp_planner/paper/evaluation.h"

namespace da_bsp {

std::string toString(ActivePolicy p) {
  switch (p) {
    case ActivePolicy::kDaBspH2:
      return "da_h2";
    case ActivePolicy::kDaBsp:
      return "da";
    case ActivePolicy::kRandom:
      return "random";
    case ActivePolicy::kMl:
      return "ml";
    case ActivePolicy::kPoint:
      return "point";
  }
  return "?";
}

ActivePolicy parseActivePolicy(const std::string& name) {
  for (ActivePolicy p :
       {ActivePolicy::kDaBspH2, ActivePolicy::kDaBsp, ActivePolicy::kRandom, ActivePolicy::kMl, ActivePolicy::kPoint})
    if (toString(p) == name) return p;
  throw std::invalid_argument("unknown policy '" + name + "' (da_h2, da, random, ml, point)");
}

namespace {

AssociationPolicy associationOf(ActivePolicy p) {
  if (p == ActivePolicy::kMl) return AssociationPolicy::kMl;
  if (p == ActivePolicy::kPoint) return AssociationPolicy::kPoint;
  return AssociationPolicy::kDa;
}

// A random primitive among those free in the heaviest mode (all of them if none is).
const Primitive& randomFree(const Gmm& belief, const std::vector<Primitive>& candidates, const MotionModel& motion,
                            const ObservationModel& observations, std::mt19937_64& rng) {
  std::vector<const Primitive*> free;
  for (const Primitive& p : candidates) {
    bool in_heaviest = false;
    collisionRisk(belief, p, motion, observations, &in_heaviest);
    if (!in_heaviest) free.push_back(&p);
  }
  if (free.empty())
    for (const Primitive& p : candidates) free.push_back(&p);
  return *free[std::uniform_int_distribution<std::size_t>(0, free.size() - 1)(rng)];
}

}  // namespace

ActiveRun activeLocalizationRun(const LaserModel& model, const SceneEvents& events, const std::vector<Primitive>& primitives,
                                ActivePolicy policy, const Pose2& start, int floor, const ActiveLocOptions& o,
                                std::uint64_t seed) {
  const World& world = model.world();
  const Floor& f = world.floors.at(floor);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  BeliefTrackerOptions to = o.tracker;
  to.update.policy = associationOf(policy);
  const Se2MotionModel motion{Se2MotionOptions()};
  BeliefTracker tracker(events, motion, to);
  PlannerOptions po = o.planner;
  po.update = to.update;  // inference and planning run the same update
  if (policy == ActivePolicy::kDaBspH2) {
    po.horizon = o.horizon;
    po.hypothesis_budget = o.hypothesis_budget;
  }

  ActiveRun run;
  run.start = start;
  run.floor = floor;
  Pose2 truth = start, odom;
  auto scan = [&] {
    LaserScan s = model.expectedScan(truth, floor);
    for (float& r : s.ranges)
      if (std::isfinite(r)) r = static_cast<float>(std::max(s.range_min, r + model.options().range_noise * unit(rng)));
    run.trajectory.push_back(truth);
    TrackStep t = tracker.onScan(model, s, odom);
    if (o.verbose && t.updated) {
      std::fprintf(
          stderr, "    scan at (%.2f, %.2f, %.2f): explained %.2f, pruned %.2g, unrepresented %.3g, %zu hypotheses%s%s%s",
          truth.x, truth.y, truth.yaw, t.explained, t.pruned_mass, t.unrepresented, t.hypotheses,
          t.recovered ? ", recovered" : "", t.rejected ? ", rejected" : "", t.message.empty() ? "" : (", " + t.message).c_str());
      for (const Component& c : tracker.belief().components)
        if (c.weight > 1e-3) std::fprintf(stderr, " %.3f@(%.2f, %.2f, %.2f)", c.weight, c.mean[0], c.mean[1], c.mean[2]);
      std::fprintf(stderr, "\n");
    }
    return t;
  };
  auto clear = [&](const Pose2& p) {
    const Eigen::Vector2d q(p.x, p.y);
    return f.map->isFree(q) && f.field->at(q) >= o.robot_radius;
  };
  // Drives one primitive: in pieces of at most 5 cm (or 0.05 rad), a scan every scan_spacing; a wall stops it.
  auto drive = [&](const Primitive& a) {
    double since_scan = 0.0;
    for (const Eigen::VectorXd& s : a.steps) {
      const double len = std::hypot(s[0], s[1]);
      const int n = std::max(1, static_cast<int>(std::ceil(std::max(len, std::abs(s[2])) / 0.05)));
      const Pose2 piece{s[0] / n, s[1] / n, s[2] / n};
      for (int i = 0; i < n; ++i) {
        const Pose2 next = compose(truth, piece);
        if (!clear(next)) {
          scan();
          return;
        }
        truth = next;
        const double e = o.odom_noise;
        odom =
            compose(odom, Pose2{piece.x * (1 + e * unit(rng)), piece.y * (1 + e * unit(rng)), piece.yaw * (1 + e * unit(rng))});
        run.path_length += len / n;
        run.time += len / n / o.linear_speed + std::abs(piece.yaw) / o.angular_speed;
        since_scan += len / n + std::abs(piece.yaw);
        if (since_scan >= o.scan_spacing) {
          scan();
          since_scan = 0.0;
        }
      }
    }
    scan();
  };

  tracker.requestGlobalLocalization();
  const TrackStep first = scan();
  run.hypotheses = first.hypotheses;
  run.global_dropped_mass = first.global_dropped_mass;
  if (o.verbose) std::fprintf(stderr, "  start: %s (dropped mass %.3g)\n", first.message.c_str(), first.global_dropped_mass);
  for (; run.steps < o.max_steps; ++run.steps) {
    if (!tracker.hasBelief()) {  // nothing found: look again from where the next primitive leads
      tracker.requestGlobalLocalization();
      drive(randomFree(Gmm(), primitives, motion, model, rng));
      continue;
    }
    const Gmm& belief = tracker.belief();
    if (isLocalized(belief, tracker.unrepresented())) break;
    std::vector<Primitive> candidates = primitives;
    if (policy == ActivePolicy::kDaBspH2)
      for (Primitive& p : viewpointPaths(belief, world, o.viewpoints)) candidates.push_back(std::move(p));
    const Primitive* chosen = nullptr;
    PlanResult plan;
    if (policy == ActivePolicy::kRandom) {
      chosen = &randomFree(belief, candidates, motion, model, rng);
    } else {
      po.seed = seed * 1000 + static_cast<std::uint64_t>(run.steps);
      const std::clock_t cpu = std::clock();
      const auto wall = std::chrono::steady_clock::now();
      try {
        plan = Planner(motion, model, events, StateSpace::se2(), po).plan(belief, candidates);
        chosen = &plan.scores[plan.best].primitive;
      } catch (const std::runtime_error&) {  // every candidate blocked: the robot is stuck on a wall
        chosen = &randomFree(belief, candidates, motion, model, rng);
      }
      run.plan_cpu.push_back(static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC);
      run.time += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
    }
    run.primitives.push_back(chosen->name);
    if (o.verbose) {
      std::fprintf(stderr, "  step %d: truth (%.2f, %.2f, %.2f) floor %d; %zu components:", run.steps, truth.x, truth.y,
                   truth.yaw, floor, belief.size());
      std::vector<Component> sorted = belief.components;
      std::sort(sorted.begin(), sorted.end(), [](const Component& a, const Component& b) { return a.weight > b.weight; });
      for (std::size_t k = 0; k < std::min<std::size_t>(4, sorted.size()); ++k)
        std::fprintf(stderr, " %.3f@(%.2f, %.2f, %.2f)f%d", sorted[k].weight, sorted[k].mean[0], sorted[k].mean[1],
                     sorted[k].mean[2], sorted[k].floor);
      std::fprintf(stderr, " -> %s\n", chosen->name.c_str());
    }
    drive(*chosen);
  }
  if (o.verbose && tracker.hasBelief()) {
    std::fprintf(stderr, "  end: truth (%.2f, %.2f, %.2f);", truth.x, truth.y, truth.yaw);
    for (const Component& c : tracker.belief().components)
      std::fprintf(stderr, " %.3f@(%.2f, %.2f, %.2f)f%d sd %.2f", c.weight, c.mean[0], c.mean[1], c.mean[2], c.floor,
                   std::sqrt(std::max(c.cov(0, 0), c.cov(1, 1))));
    std::fprintf(stderr, "\n");
  }
  if (tracker.hasBelief()) {
    const Ending e = grade(tracker.belief(), truth, floor, tracker.unrepresented());
    run.localized = isLocalized(tracker.belief(), tracker.unrepresented());
    run.success = e.success;
    run.confident_wrong = e.confident_wrong;
  }
  return run;
}

}  // namespace da_bsp
