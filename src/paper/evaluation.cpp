#include "da_bsp_planner/paper/evaluation.h"

#include "da_bsp_planner/core/belief/pose_report.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace da_bsp {

Metric summarize(const std::vector<double>& v) {
  Metric m;
  if (v.empty()) return m;
  m.mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  if (v.size() > 1) {
    double ss = 0.0;
    for (double x : v) ss += (x - m.mean) * (x - m.mean);
    m.ci95 = 1.96 * std::sqrt(ss / (v.size() - 1) / v.size());
  }
  return m;
}

namespace {

// The planner's own definitions of "holds the true pose" and "lost", so that plan and infer agree.
const double kTruthGate2 = PlannerOptions().truth_gate_squared;
const double kLost = PlannerOptions().lost_eta;

Pose2 execute(const Pose2& start, const Primitive& a) {
  Pose2 p = start;
  for (const Eigen::VectorXd& s : a.steps) p = compose(p, Pose2::fromVector(s));
  return p;
}

UpdateResult inferAfter(const EvalScenario& sc, const Gmm& belief, const Pose2& truth, const Primitive& a,
                        AssociationPolicy policy, const Se2MotionModel& motion, std::mt19937_64& rng, Pose2* moved) {
  *moved = execute(truth, a);
  const Gmm propagated = propagate(belief, motion, a);
  LaserScan scan = sc.model->expectedScan(*moved, sc.true_floor);
  std::normal_distribution<double> noise(0.0, sc.model->options().range_noise);
  for (float& r : scan.ranges)
    if (std::isfinite(r)) r = static_cast<float>(r + noise(rng));
  UpdateOptions o;
  o.policy = policy;
  return update(propagated, *sc.model->bind(scan), *sc.events, StateSpace::se2(), o);
}

}  // namespace

bool isLocalized(const Gmm& belief, double unrepresented) {
  PoseReporter reporter;
  PoseReport r = reporter.report(belief, std::nullopt, heaviest(belief).floor);
  r.weight *= 1.0 - unrepresented;
  return reporter.state(r, false) == LocalizationState::kLocalized;
}

Ending grade(const Gmm& belief, const Pose2& truth, int true_floor, double unrepresented) {
  const GradingBounds b;
  const Component& h = heaviest(belief);
  const double off = std::hypot(h.mean[0] - truth.x, h.mean[1] - truth.y);
  const bool localized = isLocalized(belief, unrepresented);
  return {localized && h.floor == true_floor && off < b.found_distance,
          localized && (h.floor != true_floor || off > b.wrong_distance)};
}

std::vector<EvalRow> evaluatePolicies(const EvalScenario& sc, const std::vector<Primitive>& primitives,
                                      const std::vector<AssociationPolicy>& policies, const Se2MotionModel& motion, int seeds,
                                      int samples, const CostOptions& cost) {
  std::vector<EvalRow> rows;
  for (AssociationPolicy policy : policies)
    for (const Primitive& a : primitives) {
      std::vector<double> kl[2], cov[2], modes[2], eta[2], lost[2];  // [0] plan, [1] infer
      for (int s = 0; s < seeds; ++s) {
        PlannerOptions po;
        po.samples = samples;
        po.seed = static_cast<std::uint64_t>(s + 1);
        po.update.policy = policy;
        po.cost = cost;
        const Planner planner(motion, *sc.model, *sc.events, StateSpace::se2(), po);
        const PrimitiveScore e = planner.score(sc.prior, a);
        kl[0].push_back(e.kl_u);
        cov[0].push_back(e.mean_terms.uncertainty);
        modes[0].push_back(e.modes);
        eta[0].push_back(e.eta_da);
        lost[0].push_back(e.truth_lost);
        std::mt19937_64 rng(static_cast<std::uint64_t>(1000 + s));
        Pose2 moved;
        const UpdateResult r = inferAfter(sc, sc.prior, sc.truth, a, policy, motion, rng, &moved);
        kl[1].push_back(klFromUniform(r.posterior));
        cov[1].push_back(worstCovariance(r.posterior).cov.trace());
        modes[1].push_back(static_cast<double>(r.posterior.size()));
        eta[1].push_back(weightHolding(r.posterior, moved.vector(), sc.true_floor, StateSpace::se2(), kTruthGate2));
        lost[1].push_back(eta[1].back() < kLost ? 1.0 : 0.0);
      }
      for (int m = 0; m < 2; ++m)
        rows.push_back({toString(policy), m == 0 ? "plan" : "infer", a.name, summarize(kl[m]), summarize(cov[m]),
                        summarize(modes[m]), summarize(eta[m]), summarize(lost[m])});
    }
  return rows;
}

TrialOutcome closedLoopTrial(const EvalScenario& sc, const std::vector<Primitive>& primitives, AssociationPolicy policy,
                             const Se2MotionModel& motion, int max_steps, int samples, const CostOptions& cost,
                             std::uint64_t seed) {
  TrialOutcome out;
  Gmm belief = sc.prior;
  Pose2 truth = sc.truth;
  std::mt19937_64 rng(seed);
  auto record = [&](const std::string& primitive) {
    out.true_weight.push_back(weightHolding(belief, truth.vector(), sc.true_floor, StateSpace::se2(), kTruthGate2));
    out.beliefs.push_back(belief);
    out.truths.push_back(truth);
    out.primitives.push_back(primitive);
  };
  // The robot scans before it plans, as the node does: the first update is at the start pose.
  Pose2 moved;
  belief = inferAfter(sc, belief, truth, Primitive{"stay", {Eigen::Vector3d::Zero()}}, policy, motion, rng, &moved).posterior;
  record("scan at start");
  for (int step = 0; step < max_steps && !isLocalized(belief); ++step) {
    PlannerOptions po;
    po.samples = samples;
    po.seed = seed * 100 + static_cast<std::uint64_t>(step);
    po.update.policy = policy;
    po.cost = cost;
    const Planner planner(motion, *sc.model, *sc.events, StateSpace::se2(), po);
    const PlanResult plan = planner.plan(belief, primitives);
    const Primitive& a = plan.scores[plan.best].primitive;
    for (const Eigen::VectorXd& s : a.steps) out.distance += std::hypot(s[0], s[1]);
    belief = inferAfter(sc, belief, truth, a, policy, motion, rng, &moved).posterior;
    truth = moved;
    ++out.steps;
    record(a.name);
  }
  const Ending e = grade(belief, truth, sc.true_floor);
  out.success = e.success;
  out.confident_wrong = e.confident_wrong;
  return out;
}

}  // namespace da_bsp
