#include "da_bsp_planner/paper/abstract_example.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "da_bsp_planner/core/common/validation.h"

namespace da_bsp {

std::vector<Aliasing> allAliasings() {
  return {Aliasing::kNone, Aliasing::kAll, Aliasing::kA1A2, Aliasing::kA1A3};
}

std::string toString(Aliasing a) {
  switch (a) {
    case Aliasing::kNone:
      return "none";
    case Aliasing::kAll:
      return "{A1,A2,A3}";
    case Aliasing::kA1A2:
      return "{A1,A2}";
    case Aliasing::kA1A3:
      return "{A1,A3}";
  }
  return "?";
}

void AbstractExampleOptions::validate() const {
  requirePositive("prior_sigma", prior_sigma);
  requirePositive("process_sigma", process_sigma);
  requirePositive("measurement_sigma", measurement_sigma);
  requirePositive("step", step);
  requirePositive("object_spacing", object_spacing);
  requirePositive("distinct_shift", distinct_shift);
  requireAtLeast("samples", samples, 1);
  cost.validate();
}

AbstractWorld makeAbstractWorld(Aliasing aliasing, const AbstractExampleOptions& o) {
  o.validate();
  AbstractWorld w;
  const double d = o.object_spacing;
  w.objects = {{-d, 0.0}, {0.0, 0.0}, {d, 0.0}};
  // Alias group per object: objects of one group share their shift s_i.
  std::vector<int> group;
  switch (aliasing) {
    case Aliasing::kNone:
      group = {0, 1, 2};
      break;
    case Aliasing::kAll:
      group = {0, 0, 0};
      break;
    case Aliasing::kA1A2:
      group = {0, 0, 1};
      break;
    case Aliasing::kA1A3:
      group = {0, 1, 0};
      break;
  }
  LinearGaussianSpec spec;
  spec.H = Eigen::Matrix2d::Identity();
  spec.R = Eigen::Matrix2d::Identity() * o.measurement_sigma * o.measurement_sigma;
  for (int i = 0; i < 3; ++i) {
    w.shifts.emplace_back(0.0, group[i] * o.distinct_shift);
    spec.offsets.push_back(w.shifts[i] - w.objects[i]);  // h_i(x) = x - x_i + s_i
  }
  const double inf = std::numeric_limits<double>::infinity();
  w.events = std::make_unique<StripeEvents>(0, std::vector<Stripe>{{-inf, -0.5 * d}, {-0.5 * d, 0.5 * d}, {0.5 * d, inf}});
  w.model = std::make_unique<LinearGaussianModel>(spec);
  w.motion = std::make_unique<LinearMotionModel>(Eigen::Matrix2d::Identity() * o.process_sigma * o.process_sigma);
  Component c;
  c.weight = 1.0;
  c.mean = Eigen::Vector2d::Zero();
  c.cov = Eigen::Matrix2d::Identity() * o.prior_sigma * o.prior_sigma;
  w.prior.components = {c};
  w.primitives = {{"u1", {Eigen::Vector2d(0.0, o.step)}}, {"u2", {Eigen::Vector2d(o.step, 0.0)}}};
  return w;
}

namespace {

PlanResult planWith(const AbstractWorld& w, const AbstractExampleOptions& o, AssociationPolicy policy) {
  PlannerOptions p;
  p.samples = o.samples;
  p.seed = o.seed;
  p.keep_samples = true;
  p.branch_and_bound = false;  // Table 1 is of every candidate's J and samples, as the paper's
  p.cost = o.cost;
  p.update.policy = policy;
  const Planner planner(*w.motion, *w.model, *w.events, StateSpace::euclidean(2), p);
  return planner.plan(w.prior, w.primitives);
}

double rmsError(const std::vector<SampleOutcome>& samples, const StateSpace& space) {
  double sum = 0.0;
  for (const SampleOutcome& s : samples) sum += (collapse(s.posterior, space).mean - s.true_pose).squaredNorm();
  return std::sqrt(sum / static_cast<double>(samples.size()));
}

}  // namespace

std::vector<TableRow> runAbstractExample(const AbstractExampleOptions& o) {
  const StateSpace space = StateSpace::euclidean(2);
  std::vector<TableRow> rows;
  for (Aliasing aliasing : allAliasings()) {
    const AbstractWorld w = makeAbstractWorld(aliasing, o);
    // Same seed, so both policies see the very same true poses and observations.
    const PlanResult da = planWith(w, o, AssociationPolicy::kDa);
    const PlanResult ml = planWith(w, o, AssociationPolicy::kMl);
    for (std::size_t a = 0; a < w.primitives.size(); ++a) {
      const PrimitiveScore& e = da.scores[a];
      TableRow row;
      row.aliasing = aliasing;
      row.primitive = e.primitive.name;
      int multi = 0;
      for (const SampleOutcome& s : e.samples) {
        row.worst += worstCovariance(s.posterior).cov.trace() / o.samples;
        row.max_weight += heaviest(s.posterior).cov.trace() / o.samples;
        if (s.posterior.size() > 1) {
          row.kl_u += klFromUniform(s.posterior);
          ++multi;
        }
      }
      row.kl_applicable = multi > 0;
      if (multi > 0) row.kl_u /= multi;
      row.modes = e.modes;
      row.eps_da = rmsError(e.samples, space);
      row.eps_bsp = rmsError(ml.scores[a].samples, space);
      row.J = e.J;
      row.chosen = static_cast<int>(a) == da.best;
      rows.push_back(row);
    }
  }
  return rows;
}

std::vector<FigurePanel> abstractFigure(const AbstractExampleOptions& o, const Eigen::Vector2d& offset) {
  const StateSpace space = StateSpace::euclidean(2);
  std::vector<FigurePanel> panels;
  for (Aliasing aliasing : allAliasings()) {
    const AbstractWorld w = makeAbstractWorld(aliasing, o);
    FigurePanel p;
    p.aliasing = aliasing;
    const Gmm propagated = propagate(w.prior, *w.motion, w.primitives[0]);
    p.propagated = propagated.components[0].gaussian();
    p.true_pose = p.propagated.mean + offset;
    std::mt19937_64 rng(o.seed);
    p.true_scene = w.events->sampleScene(p.true_pose, 0, rng);
    const auto z = w.model->simulate(p.true_pose, p.true_scene, rng);
    UpdateOptions u;
    p.posterior = update(propagated, *z, *w.events, space, u).posterior;
    panels.push_back(p);
  }
  return panels;
}

}  // namespace da_bsp
