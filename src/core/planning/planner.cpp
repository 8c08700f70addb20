#include "da_bsp_planner/core/planning/planner.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <thread>

#include "da_bsp_planner/core/common/validation.h"

namespace da_bsp {

void PlannerOptions::validate() const {
  requireAtLeast("samples", samples, 1);
  requireAtLeast("threads", threads, 1);
  requirePositive("truth_gate_squared", truth_gate_squared);
  if (!(lost_eta >= 0.0 && lost_eta < 1.0)) throw std::invalid_argument("lost_eta must be in [0, 1)");
  requireAtLeast("max_draws", max_draws, 1);
  requireNonNegative("plan_timeout", plan_timeout);
  requireAtLeast("horizon", horizon, 1);
  requireAtLeast("hypothesis_budget", hypothesis_budget, 0);
  requireAtLeast("max_sequences", max_sequences, 1);
  if (!(max_collision_risk >= 0.0 && max_collision_risk <= 1.0))
    throw std::invalid_argument("max_collision_risk must be in [0, 1]");
  update.validate();
  cost.validate();
}

Eigen::VectorXd sampleFrom(const Gmm& gmm, const StateSpace& space, std::mt19937_64& rng, int* component) {
  double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
  std::size_t j = 0;
  for (; j + 1 < gmm.size(); ++j) {
    u -= gmm.components[j].weight;
    if (u < 0.0) break;
  }
  const Component& c = gmm.components[j];
  const Eigen::MatrixXd L = c.cov.llt().matrixL();
  std::normal_distribution<double> n01;
  Eigen::VectorXd e(c.mean.size());
  for (Eigen::Index k = 0; k < e.size(); ++k) e[k] = n01(rng);
  if (component) *component = static_cast<int>(j);
  return space.normalized(c.mean + L * e);
}

double weightHolding(const Gmm& gmm, const Eigen::VectorXd& x, int floor, const StateSpace& space, double gate2) {
  double best_density = -std::numeric_limits<double>::infinity();
  double weight = 0.0;
  for (const Component& c : gmm.components) {
    if (c.floor != floor || mahalanobis2(c.gaussian(), x, space) > gate2) continue;
    const double d = logDensity(c.gaussian(), x, space);
    if (d > best_density) {
      best_density = d;
      weight = c.weight;
    }
  }
  return weight;
}

Planner::Planner(const MotionModel& motion, const ObservationModel& observations, const EventLikelihood& events, StateSpace space,
                 PlannerOptions options)
    : motion_(motion), observations_(observations), events_(events), space_(std::move(space)), options_(options) {
  options_.validate();
  simulated_update_ = options_.update;
  if (options_.hypothesis_budget > 0) simulated_update_.max_components = options_.hypothesis_budget;
}

SampleOutcome Planner::observe(const Gmm& propagated, const Eigen::VectorXd& true_pose, int true_floor, double control,
                               const std::optional<Eigen::VectorXd>& goal, std::mt19937_64& rng, double* pruned) const {
  SampleOutcome out;
  out.true_pose = true_pose;
  out.true_floor = true_floor;
  out.true_scene = events_.sampleScene(out.true_pose, out.true_floor, rng);
  *pruned = 0.0;
  if (out.true_scene >= 0) {
    const auto z = observations_.simulate(out.true_pose, out.true_scene, rng);
    UpdateResult r = update(propagated, *z, events_, space_, simulated_update_);
    out.posterior = std::move(r.posterior);
    out.log_evidence = r.log_evidence;
    *pruned = r.pruned_mass;
    out.cost = evaluateCost(out.posterior, r.support, control, goal, space_, options_.cost);
  } else {
    // Nothing observable from there: the posterior is the propagated belief.
    out.posterior = propagated;
    out.cost = evaluateCost(out.posterior, events_.numScenes() * propagated.size(), control, goal, space_, options_.cost);
  }
  out.modes = out.posterior.size();
  out.eta_da = weightHolding(out.posterior, out.true_pose, out.true_floor, space_, options_.truth_gate_squared);
  return out;
}

double collisionRisk(const Gmm& belief, const Primitive& p, const MotionModel& motion, const ObservationModel& observations,
                     bool* in_heaviest) {
  constexpr double kSpacing = 0.1;  // [m] between the checked poses along a step
  std::size_t heavy = 0;
  for (std::size_t k = 1; k < belief.size(); ++k)
    if (belief.components[k].weight > belief.components[heavy].weight) heavy = k;
  double risk = 0.0;
  *in_heaviest = false;
  for (std::size_t k = 0; k < belief.size(); ++k) {
    const Component& c = belief.components[k];
    // A mean already outside the free space (next to a wall) says nothing about the motion.
    if (!observations.admissible(c.mean, c.floor)) continue;
    Gaussian g;
    g.mean = c.mean;
    g.cov = Eigen::MatrixXd::Zero(c.mean.size(), c.mean.size());
    bool hit = false;
    for (std::size_t s = 0; s < p.steps.size() && !hit; ++s) {
      const Eigen::VectorXd from = g.mean;
      g = motion.propagate(g, p.steps[s]);
      const int n = std::max(1, static_cast<int>(std::ceil((g.mean.head(2) - from.head(2)).norm() / kSpacing)));
      for (int i = 1; i <= n && !hit; ++i)
        hit = !observations.admissible(from + (g.mean - from) * (static_cast<double>(i) / n), c.floor);
    }
    if (!hit) continue;
    risk += c.weight;
    if (k == heavy) *in_heaviest = true;
  }
  return risk;
}

PrimitiveScore Planner::score(const Gmm& belief, const Primitive& primitive, const std::optional<Eigen::VectorXd>& goal) const {
  return scoreUntil(belief, primitive, goal, std::chrono::steady_clock::time_point::max());
}

PrimitiveScore Planner::scoreUntil(const Gmm& belief, const Primitive& primitive, const std::optional<Eigen::VectorXd>& goal,
                                   std::chrono::steady_clock::time_point deadline, double prior_dropped) const {
  checkGmm(belief, space_.dim());
  PrimitiveScore eval;
  eval.primitive = primitive;
  eval.propagated = propagate(belief, motion_, primitive);
  normalize(eval.propagated);
  const double control = primitive.controlCost();
  const double n = options_.samples;
  double max_cost = 0.0;
  for (int s = 0; s < options_.samples; ++s) {
    if (std::chrono::steady_clock::now() > deadline)
      throw PlanTimeout("planning ran past its time budget of " + std::to_string(options_.plan_timeout) + " s (" +
                        primitive.name + ", sample " + std::to_string(s) + " of " + std::to_string(options_.samples) + ")");
    // One generator per sample index, independent of the primitive: every candidate is scored on the
    // same random numbers (common random numbers), so J differences are not sampling noise.
    std::seed_seq seq{static_cast<std::uint64_t>(options_.seed), static_cast<std::uint64_t>(s)};
    std::mt19937_64 rng(seq);
    Eigen::VectorXd true_pose;
    int component = 0, true_floor = 0;
    // The robot is not inside a wall: the belief restricted to the free space, by rejection.
    for (int draw = 0; draw < options_.max_draws; ++draw) {
      true_pose = sampleFrom(eval.propagated, space_, rng, &component);
      true_floor = eval.propagated.components[component].floor;
      if (observations_.admissible(true_pose, true_floor)) break;
    }
    double pruned = 0.0;
    SampleOutcome out = observe(eval.propagated, true_pose, true_floor, control, goal, rng, &pruned);
    eval.pruned_mass += pruned / n;
    // Algorithm 1 line 22 adds w_s * c per sample. Our z are drawn from P(z | H, u) itself, so the
    // Monte Carlo estimate of eq:cost_function is the plain mean; weighting by w_s again would count
    // p(z) twice.
    eval.J += out.cost.total / n;
    eval.mean_terms.control += out.cost.control / n;
    eval.mean_terms.goal += out.cost.goal / n;
    eval.mean_terms.uncertainty += out.cost.uncertainty / n;
    eval.mean_terms.ambiguity += out.cost.ambiguity / n;
    eval.mean_terms.kl_association += out.cost.kl_association / n;
    eval.mean_terms.total += out.cost.total / n;
    eval.kl_u += klFromUniform(out.posterior) / n;
    eval.modes += static_cast<double>(out.modes) / n;
    eval.eta_da += out.eta_da / n;
    if (out.eta_da < options_.lost_eta) eval.truth_lost += 1.0 / n;
    max_cost = std::max(max_cost, out.cost.total);
    if (options_.keep_samples) eval.samples.push_back(std::move(out));
  }
  eval.pruned_mass += prior_dropped;
  eval.pruning_bound = 2.0 * eval.pruned_mass * max_cost;
  return eval;
}

namespace {

// Where the robot ends after `p` from `x` with the motion model's noise (one draw).
Eigen::VectorXd moveTruth(const MotionModel& motion, const Eigen::VectorXd& x, const Primitive& p, const StateSpace& space,
                          std::mt19937_64& rng) {
  Gaussian g;
  g.mean = x;
  g.cov = Eigen::MatrixXd::Zero(x.size(), x.size());
  for (const Eigen::VectorXd& step : p.steps) g = motion.propagate(g, step);
  Gmm point;
  Component c;
  c.weight = 1.0;
  c.mean = g.mean;
  c.cov = g.cov + 1e-12 * Eigen::MatrixXd::Identity(x.size(), x.size());  // noise-free models too
  point.components.push_back(c);
  return sampleFrom(point, space, rng);
}

}  // namespace

PrimitiveScore Planner::scoreSequences(const Gmm& belief, const Primitive& first, const std::vector<Primitive>& candidates,
                                       const std::optional<Eigen::VectorXd>& goal, std::chrono::steady_clock::time_point deadline,
                                       double prior_dropped) const {
  checkGmm(belief, space_.dim());
  const int H = options_.horizon;
  const std::size_t C = candidates.size();
  std::size_t leaves = 1;  // continuations of `first`: C^(H-1), indexed in base C, step 2 the most significant
  for (int h = 1; h < H; ++h) leaves *= C;
  const double n = options_.samples;
  struct Sum {
    CostTerms terms;
    double J = 0.0, kl_u = 0.0, modes = 0.0, eta_da = 0.0, truth_lost = 0.0, pruned = 0.0, max_cost = 0.0;
  };
  std::vector<Sum> sums(leaves);
  const Gmm propagated_first = [&] {
    Gmm g = propagate(belief, motion_, first);
    normalize(g);
    return g;
  }();
  // One step of a sequence on one sample: the belief after it, where the simulated robot is, and the
  // cost and pruned weight so far.
  struct State {
    Gmm belief;
    Eigen::VectorXd truth;
    int floor = 0;
    CostTerms terms;
    double pruned = 0.0;
    double max_cost = 0.0;  // of one step
  };
  auto add = [](CostTerms& a, const CostTerms& b) {
    a.control += b.control;
    a.goal += b.goal;
    a.uncertainty += b.uncertainty;
    a.ambiguity += b.ambiguity;
    a.kl_association += b.kl_association;
    a.total += b.total;
  };
  for (int s = 0; s < options_.samples; ++s) {
    if (std::chrono::steady_clock::now() > deadline)
      throw PlanTimeout("planning ran past its time budget of " + std::to_string(options_.plan_timeout) + " s (" + first.name +
                        ", sample " + std::to_string(s) + " of " + std::to_string(options_.samples) + ")");
    // Common random numbers: step h of sample s draws from the same generator in every sequence.
    auto rngOf = [&](int h) {
      std::seed_seq seq{static_cast<std::uint64_t>(options_.seed), static_cast<std::uint64_t>(s), static_cast<std::uint64_t>(h)};
      return std::mt19937_64(seq);
    };
    State start;
    {
      std::mt19937_64 rng = rngOf(0);
      int component = 0;
      for (int draw = 0; draw < options_.max_draws; ++draw) {
        start.truth = sampleFrom(propagated_first, space_, rng, &component);
        start.floor = propagated_first.components[component].floor;
        if (observations_.admissible(start.truth, start.floor)) break;
      }
      double pruned = 0.0;
      SampleOutcome out = observe(propagated_first, start.truth, start.floor, first.controlCost(), goal, rng, &pruned);
      start.belief = std::move(out.posterior);
      start.terms = out.cost;
      start.pruned = pruned;
      start.max_cost = out.cost.total;
    }
    // Depth first over the continuations, each step's outcome shared by the sequences it begins.
    std::vector<State> path(H);
    path[0] = std::move(start);
    std::vector<std::size_t> digit(H, 0);
    std::function<void(int, std::size_t)> descend = [&](int h, std::size_t prefix) {
      for (std::size_t a = 0; a < C; ++a) {
        const Primitive& p = candidates[a];
        std::mt19937_64 rng = rngOf(h);
        State& next = path[h];
        const State& prev = path[h - 1];
        next.floor = prev.floor;
        for (int draw = 0; draw < options_.max_draws; ++draw) {
          next.truth = moveTruth(motion_, prev.truth, p, space_, rng);
          if (observations_.admissible(next.truth, next.floor)) break;
        }
        Gmm propagated = propagate(prev.belief, motion_, p);
        normalize(propagated);
        double pruned = 0.0;
        SampleOutcome out = observe(propagated, next.truth, next.floor, p.controlCost(), goal, rng, &pruned);
        next.terms = prev.terms;
        add(next.terms, out.cost);
        next.pruned = prev.pruned + pruned;
        next.max_cost = std::max(prev.max_cost, out.cost.total);
        const std::size_t index = prefix * C + a;
        if (h + 1 < H) {
          next.belief = std::move(out.posterior);
          descend(h + 1, index);
          continue;
        }
        Sum& sum = sums[index];
        sum.J += next.terms.total / n;
        add(sum.terms, next.terms);
        sum.kl_u += klFromUniform(out.posterior) / n;
        sum.modes += static_cast<double>(out.posterior.size()) / n;
        sum.eta_da += out.eta_da / n;
        if (out.eta_da < options_.lost_eta) sum.truth_lost += 1.0 / n;
        sum.pruned += next.pruned / n;
        sum.max_cost = std::max(sum.max_cost, next.max_cost);
      }
    };
    descend(1, 0);
  }
  std::size_t best = 0;
  for (std::size_t k = 1; k < leaves; ++k)
    if (sums[k].J < sums[best].J) best = k;
  PrimitiveScore eval;
  eval.primitive = first;
  eval.propagated = propagated_first;
  const Sum& b = sums[best];
  eval.J = b.J;
  eval.mean_terms = b.terms;
  for (double* t : {&eval.mean_terms.control, &eval.mean_terms.goal, &eval.mean_terms.uncertainty, &eval.mean_terms.ambiguity,
                    &eval.mean_terms.kl_association, &eval.mean_terms.total})
    *t /= n;
  eval.kl_u = b.kl_u;
  eval.modes = b.modes;
  eval.eta_da = b.eta_da;
  eval.truth_lost = b.truth_lost;
  eval.pruned_mass = b.pruned + prior_dropped;
  eval.pruning_bound = 2.0 * eval.pruned_mass * b.max_cost;
  for (int h = H - 1; h >= 1; --h) {
    std::size_t d = best;
    for (int k = h; k < H - 1; ++k) d /= C;
    eval.continuation.insert(eval.continuation.begin(), candidates[d % C]);
  }
  return eval;
}

PlanResult Planner::plan(const Gmm& belief, const std::vector<Primitive>& candidates,
                         const std::optional<Eigen::VectorXd>& goal) const {
  if (candidates.empty()) throw std::invalid_argument("no candidate primitives to plan over");
  checkGmm(belief, space_.dim());
  double sequences = 1.0;
  for (int h = 0; h < options_.horizon; ++h) sequences *= static_cast<double>(candidates.size());
  if (sequences > options_.max_sequences)
    throw std::invalid_argument("horizon " + std::to_string(options_.horizon) + " over " + std::to_string(candidates.size()) +
                                " primitives makes " + std::to_string(static_cast<long long>(sequences)) +
                                " sequences, more than max_sequences " + std::to_string(options_.max_sequences));
  // The budget holds for the belief planned from too: its heaviest components, renormalised.
  Gmm planned = belief;
  double dropped = 0.0;
  if (options_.hypothesis_budget > 0 && planned.size() > static_cast<std::size_t>(options_.hypothesis_budget)) {
    normalize(planned);
    dropped = capComponents(planned, static_cast<std::size_t>(options_.hypothesis_budget));
  }
  auto scoreOne = [&](const Primitive& first, std::chrono::steady_clock::time_point deadline) {
    return options_.horizon == 1 ? scoreUntil(planned, first, goal, deadline, dropped)
                                 : scoreSequences(planned, first, candidates, goal, deadline, dropped);
  };
  PlanResult result;
  result.scores.resize(candidates.size());
  const auto deadline = options_.plan_timeout > 0.0
                            ? std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                                     std::chrono::duration<double>(options_.plan_timeout))
                            : std::chrono::steady_clock::time_point::max();
  const std::size_t workers = std::min<std::size_t>(options_.threads, candidates.size());
  if (workers <= 1) {
    for (std::size_t a = 0; a < candidates.size(); ++a) result.scores[a] = scoreOne(candidates[a], deadline);
  } else {
    std::vector<std::thread> pool;
    std::vector<std::exception_ptr> errors(workers);
    for (std::size_t w = 0; w < workers; ++w) {
      pool.emplace_back([&, w] {
        try {
          for (std::size_t a = w; a < candidates.size(); a += workers) result.scores[a] = scoreOne(candidates[a], deadline);
        } catch (...) {
          errors[w] = std::current_exception();
        }
      });
    }
    for (auto& t : pool) t.join();
    for (auto& e : errors)
      if (e) std::rethrow_exception(e);
  }
  for (const PrimitiveScore& e : result.scores)
    if (!std::isfinite(e.J)) throw std::runtime_error("the expected cost of " + e.primitive.name + " is not finite");
  Gmm normalized = belief;
  normalize(normalized);
  for (PrimitiveScore& e : result.scores) {
    bool in_heaviest = false;
    e.collision_risk = collisionRisk(normalized, e.primitive, motion_, observations_, &in_heaviest);
    e.blocked = in_heaviest || e.collision_risk > options_.max_collision_risk;
  }
  for (std::size_t a = 0; a < result.scores.size(); ++a)
    if (!result.scores[a].blocked && (result.best < 0 || result.scores[a].J < result.scores[result.best].J))
      result.best = static_cast<int>(a);
  if (result.best < 0)
    throw std::runtime_error("every candidate primitive leaves the free space in the heaviest mode or in more than " +
                             std::to_string(options_.max_collision_risk) + " of the weight");
  return result;
}

}  // namespace da_bsp
