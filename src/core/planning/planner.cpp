#include "da_bsp_planner/core/planning/planner.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <mutex>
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
  requireAtMost("plan_timeout", plan_timeout, 86400.0, "a day; the deadline is counted in nanoseconds");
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

Eigen::VectorXd Planner::drawTruth(const Gmm& propagated, std::mt19937_64& rng, int* floor) const {
  // The robot is not inside a wall: the belief restricted to the free space, by rejection.
  Eigen::VectorXd x;
  int component = 0;
  for (int draw = 0; draw < options_.max_draws; ++draw) {
    x = sampleFrom(propagated, space_, rng, &component);
    *floor = propagated.components[component].floor;
    if (observations_.admissible(x, *floor)) break;
  }
  return x;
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

struct Planner::Rollout {
  Gmm belief;  // after the step's update
  Eigen::VectorXd truth;
  int floor = 0;
  CostTerms terms;        // summed over the steps so far
  double pruned = 0.0;    // weight the updates dropped, summed over the steps
  double max_cost = 0.0;  // of one step
  double eta_da = 0.0;    // of the last step
};

// The samples' figures, averaged (max_cost: the largest of one step).
struct Planner::Stats {
  CostTerms terms;
  double kl_u = 0.0, modes = 0.0, eta_da = 0.0, truth_lost = 0.0, pruned = 0.0, max_cost = 0.0;
};

// The best sequence found below a prefix, and the least bound of those not scored to the end.
struct Planner::Branch {
  double J = std::numeric_limits<double>::infinity();
  std::vector<std::size_t> sequence;  // after the first primitive, indices into the candidates
  Stats stats;                        // of that sequence
  double least_bound = std::numeric_limits<double>::infinity();
  std::vector<std::size_t> bound_sequence;
};

// The least J found among the candidates that may be chosen (not blocked), shared by the workers.
class Planner::Incumbent {
 public:
  double get() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return J_;
  }
  void offer(double J) {
    std::lock_guard<std::mutex> lock(mutex_);
    J_ = std::min(J_, J);
  }

 private:
  mutable std::mutex mutex_;
  double J_ = std::numeric_limits<double>::infinity();
};

// One branch of the sequence search: what every step shares, the prefix being extended, the best
// below it, and the simulated updates it ran.
struct Planner::Descent {
  const std::vector<Primitive>& candidates;
  const std::vector<std::size_t>& order;  // the candidates, cheapest first step first
  const std::optional<Eigen::VectorXd>& goal;
  std::chrono::steady_clock::time_point deadline;
  const Incumbent& incumbent;
  std::vector<std::size_t> prefix;
  Branch branch;
  std::size_t updates = 0;
};

namespace {

void add(CostTerms& a, const CostTerms& b) {
  a.control += b.control;
  a.goal += b.goal;
  a.uncertainty += b.uncertainty;
  a.ambiguity += b.ambiguity;
  a.kl_association += b.kl_association;
  a.total += b.total;
}

// Common random numbers: step h of sample s draws from the same generator in every candidate and
// every sequence (horizon 1 is step 0 of each), so J differences are not sampling noise.
std::mt19937_64 stepRng(std::uint64_t seed, int s, int h) {
  std::seed_seq seq{seed, static_cast<std::uint64_t>(s), static_cast<std::uint64_t>(h)};
  return std::mt19937_64(seq);
}

}  // namespace

void Planner::checkDeadline(std::chrono::steady_clock::time_point deadline, const Primitive& p, int h, std::size_t s) const {
  if (std::chrono::steady_clock::now() <= deadline) return;
  throw PlanTimeout("planning ran past its time budget of " + std::to_string(options_.plan_timeout) + " s (" + p.name +
                    (h > 0 ? " at step " + std::to_string(h + 1) : std::string()) + ", sample " + std::to_string(s) + " of " +
                    std::to_string(options_.samples) + ")");
}

Planner::Stats Planner::summarize(const std::vector<Rollout>& rollouts) const {
  Stats st;
  if (rollouts.empty()) return st;  // a candidate bounded before its first sample
  const double n = static_cast<double>(rollouts.size());
  for (const Rollout& r : rollouts) {
    add(st.terms, r.terms);
    st.kl_u += klFromUniform(r.belief) / n;
    st.modes += static_cast<double>(r.belief.size()) / n;
    st.eta_da += r.eta_da / n;
    if (r.eta_da < options_.lost_eta) st.truth_lost += 1.0 / n;
    st.pruned += r.pruned / n;
    st.max_cost = std::max(st.max_cost, r.max_cost);
  }
  for (double* t :
       {&st.terms.control, &st.terms.goal, &st.terms.uncertainty, &st.terms.ambiguity, &st.terms.kl_association, &st.terms.total})
    *t /= n;
  return st;
}

void Planner::setStats(const Stats& st, double prior_dropped, PrimitiveScore* e) {
  // Algorithm 1 line 22 adds w_s * c per sample. Our z are drawn from P(z | H, u) itself, so the
  // Monte Carlo estimate of eq:cost_function is the plain mean; weighting by w_s again would count
  // p(z) twice.
  e->mean_terms = st.terms;
  e->kl_u = st.kl_u;
  e->modes = st.modes;
  e->eta_da = st.eta_da;
  e->truth_lost = st.truth_lost;
  e->pruned_mass = st.pruned + prior_dropped;
  e->pruning_bound = 2.0 * e->pruned_mass * st.max_cost;
}

PrimitiveScore Planner::score(const Gmm& belief, const Primitive& primitive, const std::optional<Eigen::VectorXd>& goal) const {
  return scoreUntil(belief, primitive, goal, std::chrono::steady_clock::time_point::max());
}

PrimitiveScore Planner::scoreUntil(const Gmm& belief, const Primitive& primitive, const std::optional<Eigen::VectorXd>& goal,
                                   std::chrono::steady_clock::time_point deadline, double prior_dropped) const {
  checkGmm(belief, space_.dim());
  PrimitiveScore eval;
  eval.primitive = primitive;
  std::vector<Rollout> rollouts;
  firstStep(belief, primitive, goal, deadline, &eval.propagated, &rollouts, options_.keep_samples ? &eval.samples : nullptr);
  setStats(summarize(rollouts), prior_dropped, &eval);
  eval.J = eval.mean_terms.total;
  return eval;
}

double Planner::stepBound(const Primitive& p, std::size_t components) const {
  // The goal and uncertainty terms are >= 0. KL_A is at most the log of the association space's size,
  // |A| x the components updated (or the components kept, if more), so c_w is at least its inverse.
  const CostOptions& c = options_.cost;
  double ambiguity = 0.0;
  if (c.ambiguity_cost == AmbiguityCost::kKlInverse) {
    const double space = std::max(static_cast<double>(events_.numScenes()) * static_cast<double>(components),
                                  static_cast<double>(simulated_update_.max_components));
    ambiguity = 1.0 / (std::log(std::max(space, 1.0)) + c.ambiguity_epsilon);
  }
  return c.control_weight * p.controlCost() + c.ambiguity_weight * ambiguity;
}

double Planner::laterStepBound(const std::vector<Primitive>& candidates) const {
  double least = std::numeric_limits<double>::infinity();
  for (const Primitive& p : candidates)
    least = std::min(least, stepBound(p, static_cast<std::size_t>(simulated_update_.max_components)));
  return least;
}

Planner::Extension Planner::firstStep(const Gmm& planned, const Primitive& first, const std::optional<Eigen::VectorXd>& goal,
                                      std::chrono::steady_clock::time_point deadline, Gmm* propagated, std::vector<Rollout>* out,
                                      std::vector<SampleOutcome>* kept, double threshold, bool parallel) const {
  *propagated = propagate(planned, motion_, first);
  normalize(*propagated);
  const double n = options_.samples;
  // The bound: the samples simulated at their cost, the others at this step's bound.
  const double pending = stepBound(first, planned.size());
  double sum = n * pending;
  out->assign(options_.samples, Rollout());
  const auto simulate = [&](std::size_t s) {
    checkDeadline(deadline, first, 0, s);
    std::mt19937_64 rng = stepRng(options_.seed, static_cast<int>(s), 0);
    Rollout& r = (*out)[s];
    r.truth = drawTruth(*propagated, rng, &r.floor);
    return observe(*propagated, r.truth, r.floor, first.controlCost(), goal, rng, &r.pruned);
  };
  const auto take = [&](std::size_t s, SampleOutcome o) {  // in the order of the samples, so the sum is too
    Rollout& r = (*out)[s];
    r.terms = o.cost;
    r.max_cost = o.cost.total;
    r.eta_da = o.eta_da;
    if (kept) kept->push_back(o);
    r.belief = std::move(o.posterior);
    sum += r.terms.total - pending;
  };
  const std::size_t samples = static_cast<std::size_t>(options_.samples);
  if (parallel && options_.threads > 1 && threshold == std::numeric_limits<double>::infinity() && std::isfinite(pending)) {
    // Nothing can cut the samples short: each draws from its own generator, so they run on the
    // workers and come out as they would one after another.
    std::vector<SampleOutcome> outcomes(samples);
    forEach(samples, [&](std::size_t s) { outcomes[s] = simulate(s); });
    for (std::size_t s = 0; s < samples; ++s) take(s, std::move(outcomes[s]));
    return {true, sum / n};
  }
  for (std::size_t s = 0; s < samples; ++s) {
    if (sum / n >= threshold) {
      out->resize(s);
      return {false, sum / n};
    }
    take(s, simulate(s));
  }
  return {true, sum / n};
}

Planner::Extension Planner::extend(const std::vector<Rollout>& prev, const Primitive& p, int h, Descent& d, double threshold,
                                   double rest, std::vector<Rollout>* next) const {
  const double n = static_cast<double>(prev.size());
  // The bound of the sequence: the samples moved at their cost, the others at their cost so far plus
  // this step's bound, and `rest` for the steps after.
  std::vector<double> pending(prev.size());
  double sum = 0.0;
  for (std::size_t s = 0; s < prev.size(); ++s) sum += pending[s] = prev[s].terms.total + stepBound(p, prev[s].belief.size());
  next->resize(prev.size());
  for (std::size_t s = 0; s < prev.size(); ++s) {
    if (sum / n + rest >= threshold) return {false, sum / n + rest};
    checkDeadline(d.deadline, p, h, s);
    std::mt19937_64 rng = stepRng(options_.seed, static_cast<int>(s), h);
    const Rollout& from = prev[s];
    Rollout& r = (*next)[s];
    r.floor = from.floor;
    for (int draw = 0; draw < options_.max_draws; ++draw) {
      r.truth = moveTruth(motion_, from.truth, p, space_, rng);
      if (observations_.admissible(r.truth, r.floor)) break;
    }
    Gmm propagated = propagate(from.belief, motion_, p);
    normalize(propagated);
    double pruned = 0.0;
    SampleOutcome o = observe(propagated, r.truth, r.floor, p.controlCost(), d.goal, rng, &pruned);
    ++d.updates;
    r.terms = from.terms;
    add(r.terms, o.cost);
    r.pruned = from.pruned + pruned;
    r.max_cost = std::max(from.max_cost, o.cost.total);
    r.eta_da = o.eta_da;
    r.belief = std::move(o.posterior);
    sum += r.terms.total - pending[s];
  }
  return {true, sum / n + rest};
}

void Planner::descend(const std::vector<Rollout>& prev, int h, Descent& d) const {
  const int H = options_.horizon;
  const double rest = (H - 1 - h) * laterStepBound(d.candidates);
  std::vector<Rollout> next;
  Branch& b = d.branch;
  for (std::size_t a : d.order) {
    const double threshold =
        options_.branch_and_bound ? std::min(d.incumbent.get(), b.J) : std::numeric_limits<double>::infinity();
    d.prefix.push_back(a);
    const Extension step = extend(prev, d.candidates[a], h, d, threshold, rest, &next);
    if (!step.complete) {
      if (step.bound < b.least_bound) {
        b.least_bound = step.bound;
        b.bound_sequence = d.prefix;
      }
    } else if (h + 1 < H) {
      descend(next, h + 1, d);
    } else if (step.bound < b.J) {
      b.J = step.bound;
      b.sequence = d.prefix;
      b.stats = summarize(next);
    }
    d.prefix.pop_back();
  }
}

PlanResult Planner::planSequences(const Gmm& planned, const std::vector<Primitive>& candidates, const std::vector<bool>& blocked,
                                  const std::optional<Eigen::VectorXd>& goal, std::chrono::steady_clock::time_point deadline,
                                  double prior_dropped) const {
  const std::size_t C = candidates.size();
  const double n = options_.samples;
  PlanResult result;
  result.scores.resize(C);
  // Every candidate's first step, then the continuations, the candidates cheapest after their first
  // step first (at every step too), so that a low incumbent bounds the rest early.
  std::vector<std::vector<Rollout>> first(C);
  std::vector<double> first_cost(C, 0.0);
  forEach(C, [&](std::size_t a) {
    firstStep(planned, candidates[a], goal, deadline, &result.scores[a].propagated, &first[a]);
    for (const Rollout& r : first[a]) first_cost[a] += r.terms.total / n;
  });
  result.updates = C * static_cast<std::size_t>(options_.samples);
  std::vector<std::size_t> order(C);
  for (std::size_t a = 0; a < C; ++a) order[a] = a;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return first_cost[x] < first_cost[y]; });
  Incumbent incumbent;
  std::vector<Branch> branches(C);
  std::vector<std::size_t> updates(C, 0);
  forEach(C, [&](std::size_t k) {
    const std::size_t a = order[k];
    Descent d{candidates, order, goal, deadline, incumbent, {}, Branch(), 0};
    descend(first[a], 1, d);
    branches[a] = std::move(d.branch);
    updates[a] = d.updates;
    if (!blocked[a] && std::isfinite(branches[a].J)) incumbent.offer(branches[a].J);
  });
  for (std::size_t a = 0; a < C; ++a) {
    result.updates += updates[a];
    PrimitiveScore& e = result.scores[a];
    const Branch& b = branches[a];
    e.primitive = candidates[a];
    e.bounded = b.least_bound < b.J;
    e.J = std::min(b.J, b.least_bound);
    const bool scored = std::isfinite(b.J);
    // What the figures are of: the best sequence scored, or (none scored to the end) the first step.
    setStats(scored ? b.stats : summarize(first[a]), prior_dropped, &e);
    for (std::size_t c : scored ? b.sequence : b.bound_sequence) e.continuation.push_back(candidates[c]);
  }
  return result;
}

PlanResult Planner::planMyopic(const Gmm& planned, const std::vector<Primitive>& candidates, const std::vector<bool>& blocked,
                               const std::optional<Eigen::VectorXd>& goal, std::chrono::steady_clock::time_point deadline,
                               double prior_dropped) const {
  const std::size_t C = candidates.size();
  PlanResult result;
  result.scores.resize(C);
  // The candidates that may be chosen first, each group of the least bound first, so that a low
  // incumbent comes early (the cheapest control is often the best where ambiguity dominates).
  std::vector<double> least(C);
  for (std::size_t a = 0; a < C; ++a) least[a] = stepBound(candidates[a], planned.size());
  std::vector<std::size_t> order(C);
  for (std::size_t a = 0; a < C; ++a) order[a] = a;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    const bool bx = blocked[x], by = blocked[y];
    return bx != by ? by : least[x] < least[y];
  });
  Incumbent incumbent;
  std::vector<std::size_t> updates(C, 0);
  // With the bound, the first candidate alone (it sets the incumbent every other is measured
  // against: scored beside it, the second would run without one), its samples over the workers; then
  // the rest in parallel.
  const std::size_t alone = options_.branch_and_bound ? 1 : 0;
  const auto score = [&](std::size_t k) {
    const std::size_t a = order[k];
    PrimitiveScore& e = result.scores[a];
    e.primitive = candidates[a];
    const double threshold = options_.branch_and_bound ? incumbent.get() : std::numeric_limits<double>::infinity();
    std::vector<Rollout> rollouts;
    const Extension step = firstStep(planned, candidates[a], goal, deadline, &e.propagated, &rollouts,
                                     options_.keep_samples ? &e.samples : nullptr, threshold, k < alone);
    updates[a] = rollouts.size();
    setStats(summarize(rollouts), prior_dropped, &e);
    e.bounded = !step.complete;
    e.J = step.complete ? e.mean_terms.total : step.bound;
    if (step.complete && !blocked[a]) incumbent.offer(e.J);
  };
  if (alone > 0) score(0);
  forEach(C - alone, [&](std::size_t k) { score(alone + k); });
  for (std::size_t u : updates) result.updates += u;
  return result;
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
  // The collision check first, on every mode: the plan needs a candidate that may be chosen, and only
  // such a candidate bounds the others.
  Gmm normalized = belief;
  normalize(normalized);
  std::vector<double> risk(candidates.size());
  std::vector<bool> blocked(candidates.size());
  for (std::size_t a = 0; a < candidates.size(); ++a) {
    bool in_heaviest = false;
    risk[a] = collisionRisk(normalized, candidates[a], motion_, observations_, &in_heaviest);
    blocked[a] = in_heaviest || risk[a] > options_.max_collision_risk;
  }
  if (std::all_of(blocked.begin(), blocked.end(), [](bool b) { return b; }))
    throw std::runtime_error("every candidate primitive leaves the free space in the heaviest mode or in more than " +
                             std::to_string(options_.max_collision_risk) + " of the weight");
  // The budget holds for the belief planned from too: its heaviest components, renormalised.
  Gmm planned = belief;
  double dropped = 0.0;
  if (options_.hypothesis_budget > 0 && planned.size() > static_cast<std::size_t>(options_.hypothesis_budget)) {
    normalize(planned);
    dropped = capComponents(planned, static_cast<std::size_t>(options_.hypothesis_budget));
  }
  const auto deadline = options_.plan_timeout > 0.0
                            ? std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                                     std::chrono::duration<double>(options_.plan_timeout))
                            : std::chrono::steady_clock::time_point::max();
  PlanResult result;
  if (options_.horizon == 1) {
    result = planMyopic(planned, candidates, blocked, goal, deadline, dropped);
  } else {
    result = planSequences(planned, candidates, blocked, goal, deadline, dropped);
  }
  for (std::size_t a = 0; a < candidates.size(); ++a) {
    PrimitiveScore& e = result.scores[a];
    if (!std::isfinite(e.J)) throw std::runtime_error("the expected cost of " + e.primitive.name + " is not finite");
    e.collision_risk = risk[a];
    e.blocked = blocked[a];
    // A bounded candidate's J is a lower bound no less than the best's: it is never the best.
    if (!e.blocked && !e.bounded && (result.best < 0 || e.J < result.scores[result.best].J)) result.best = static_cast<int>(a);
  }
  return result;
}

void Planner::forEach(std::size_t count, const std::function<void(std::size_t)>& job) const {
  const std::size_t workers = std::min<std::size_t>(options_.threads, count);
  if (workers <= 1) {
    for (std::size_t k = 0; k < count; ++k) job(k);
    return;
  }
  // Jobs taken in order by whichever worker is free.
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> pool;
  std::vector<std::exception_ptr> errors(workers);
  for (std::size_t w = 0; w < workers; ++w) {
    pool.emplace_back([&, w] {
      try {
        for (std::size_t k = next++; k < count; k = next++) job(k);
      } catch (...) {
        errors[w] = std::current_exception();
        next = count;
      }
    });
  }
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace da_bsp
