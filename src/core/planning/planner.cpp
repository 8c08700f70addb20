#include "da_bsp_planner/core/planning/planner.h"

#include <Eigen/Cholesky>
#include <cmath>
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
}

PrimitiveScore Planner::score(const Gmm& belief, const Primitive& primitive, const std::optional<Eigen::VectorXd>& goal) const {
  return scoreUntil(belief, primitive, goal, std::chrono::steady_clock::time_point::max());
}

PrimitiveScore Planner::scoreUntil(const Gmm& belief, const Primitive& primitive, const std::optional<Eigen::VectorXd>& goal,
                                   std::chrono::steady_clock::time_point deadline) const {
  checkGmm(belief, space_.dim());
  PrimitiveScore eval;
  eval.primitive = primitive;
  eval.propagated = propagate(belief, motion_, primitive);
  normalize(eval.propagated);
  const double control = primitive.controlCost();
  const double n = options_.samples;
  for (int s = 0; s < options_.samples; ++s) {
    if (std::chrono::steady_clock::now() > deadline)
      throw PlanTimeout("planning ran past its time budget of " + std::to_string(options_.plan_timeout) + " s (" +
                        primitive.name + ", sample " + std::to_string(s) + " of " + std::to_string(options_.samples) + ")");
    // One generator per sample index, independent of the primitive: every candidate is scored on the
    // same random numbers (common random numbers), so J differences are not sampling noise.
    std::seed_seq seq{static_cast<std::uint64_t>(options_.seed), static_cast<std::uint64_t>(s)};
    std::mt19937_64 rng(seq);
    SampleOutcome out;
    int component = 0;
    // The robot is not inside a wall: the belief restricted to the free space, by rejection.
    for (int draw = 0; draw < options_.max_draws; ++draw) {
      out.true_pose = sampleFrom(eval.propagated, space_, rng, &component);
      out.true_floor = eval.propagated.components[component].floor;
      if (observations_.admissible(out.true_pose, out.true_floor)) break;
    }
    out.true_scene = events_.sampleScene(out.true_pose, out.true_floor, rng);
    if (out.true_scene >= 0) {
      const auto z = observations_.simulate(out.true_pose, out.true_scene, rng);
      UpdateResult r = update(eval.propagated, *z, events_, space_, options_.update);
      out.posterior = std::move(r.posterior);
      out.log_evidence = r.log_evidence;
      out.cost = evaluateCost(out.posterior, r.support, control, goal, space_, options_.cost);
    } else {
      // Nothing observable from there: the posterior is the propagated belief.
      out.posterior = eval.propagated;
      out.cost = evaluateCost(out.posterior, events_.numScenes() * eval.propagated.size(), control, goal, space_, options_.cost);
    }
    out.modes = out.posterior.size();
    out.eta_da = weightHolding(out.posterior, out.true_pose, out.true_floor, space_, options_.truth_gate_squared);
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
    if (options_.keep_samples) eval.samples.push_back(std::move(out));
  }
  return eval;
}

PlanResult Planner::plan(const Gmm& belief, const std::vector<Primitive>& candidates,
                         const std::optional<Eigen::VectorXd>& goal) const {
  if (candidates.empty()) throw std::invalid_argument("no candidate primitives to plan over");
  checkGmm(belief, space_.dim());
  PlanResult result;
  result.scores.resize(candidates.size());
  const auto deadline = options_.plan_timeout > 0.0
                            ? std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                                     std::chrono::duration<double>(options_.plan_timeout))
                            : std::chrono::steady_clock::time_point::max();
  const std::size_t workers = std::min<std::size_t>(options_.threads, candidates.size());
  if (workers <= 1) {
    for (std::size_t a = 0; a < candidates.size(); ++a) result.scores[a] = scoreUntil(belief, candidates[a], goal, deadline);
  } else {
    std::vector<std::thread> pool;
    std::vector<std::exception_ptr> errors(workers);
    for (std::size_t w = 0; w < workers; ++w) {
      pool.emplace_back([&, w] {
        try {
          for (std::size_t a = w; a < candidates.size(); a += workers)
            result.scores[a] = scoreUntil(belief, candidates[a], goal, deadline);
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
  for (std::size_t a = 0; a < result.scores.size(); ++a)
    if (result.best < 0 || result.scores[a].J < result.scores[result.best].J) result.best = static_cast<int>(a);
  return result;
}

}  // namespace da_bsp
