// Algorithm 1 (DA-BSP): for each candidate primitive, propagate the belief, simulate future
// observations (viewpoint from the propagated mixture, true scene by the event likelihood, noise),
// update with the same `update` that inference runs, and average the cost of the posteriors.
// With horizon H > 1 (non-myopic), a candidate is scored by its best open-loop sequence of H
// primitives: the simulated robot moves on through each, is observed and updated after each (the
// same update), and the sequence's cost is the sum of its steps' costs. Simulated posteriors keep at
// most hypothesis_budget components, and so does the belief planned from (its heaviest ones,
// renormalised; the collision check still covers every mode); the weight the budget drops is
// reported per candidate. Sequences that cannot beat the best found stop being simulated (branch and
// bound on a lower bound of their cost): the same choice as scoring every one.
#pragma once

#include <Eigen/Core>
#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include "da_bsp_planner/core/belief/gmm.h"
#include "da_bsp_planner/core/inference/association.h"
#include "da_bsp_planner/core/models/event_likelihood.h"
#include "da_bsp_planner/core/models/motion_model.h"
#include "da_bsp_planner/core/models/observation_model.h"
#include "da_bsp_planner/core/planning/cost.h"

namespace da_bsp {

struct PlannerOptions {
  int samples = 50;                   // simulated observations per primitive, >= 1
  std::uint64_t seed = 1;             // same seed, same plan
  int threads = 1;                    // primitives (and the first-scored one's samples) in parallel, >= 1
  double truth_gate_squared = 11.34;  // squared Mahalanobis radius within which a component holds the true pose
  double lost_eta = 0.01;             // eta_da below this counts as the true mode lost (truth_lost)
  int max_draws = 20;                 // draws of a simulated true pose until one is admissible (then the last)
  bool keep_samples = false;          // keep every sample's posterior in the result
  double plan_timeout = 0.0;          // [s] plan() throws PlanTimeout when it runs longer (0: no limit)
  int horizon = 1;                    // primitives per scored sequence (1: myopic), >= 1
  int hypothesis_budget = 0;          // components kept of the belief and per simulated posterior (0: update.max_components)
  int max_sequences = 4096;           // candidates^horizon above this is refused
  // Stop scoring a candidate (horizon 1) or a sequence once a lower bound on its expected cost (the
  // samples simulated at their cost, the others at the exact control and the least ambiguity their
  // association space allows, no goal or uncertainty cost) cannot beat the best found so far. The
  // same choice, with fewer simulated updates; the other candidates' J may then be lower bounds
  // (PrimitiveScore::bounded).
  bool branch_and_bound = true;
  // A candidate is not chosen when, driven from the means of the components, it leaves the free space
  // (ObservationModel::admissible) in the heaviest one or in more weight than this.
  double max_collision_risk = 0.1;
  UpdateOptions update;
  CostOptions cost;

  void validate() const;
};

// One simulated observation and what the update made of it.
struct SampleOutcome {
  Eigen::VectorXd true_pose;
  int true_floor = 0;   // the floor of the component the true pose was drawn from
  int true_scene = -1;  // -1: no scene observable from the true pose
  Gmm posterior;
  CostTerms cost;
  double log_evidence = 0.0;
  std::size_t modes = 0;
  double eta_da = 0.0;  // posterior weight of the component that holds the true pose (0 if none)
};

struct PrimitiveScore {
  Primitive primitive;
  double J = 0.0;                       // expected cost: mean of the samples' costs
  CostTerms mean_terms;                 // each term averaged over the samples
  double kl_u = 0.0;                    // E[KL_u of the posterior's own weights] (0 for one component)
  double modes = 0.0;                   // E[number of posterior components]
  double eta_da = 0.0;                  // E[eta_da]
  double truth_lost = 0.0;              // P(eta_da < lost_eta): the true mode pruned or negligible (the catastrophic case)
  std::vector<Primitive> continuation;  // horizon > 1: the best sequence's primitives after this one
  double pruned_mass = 0.0;             // E[weight the simulated updates dropped (budget and pruning), summed over the steps]
  // Bound on how much that pruning could have moved J: 2 x pruned_mass x the largest step cost seen,
  // exact for the terms linear in the belief (control, goal), an estimate for the others.
  double pruning_bound = 0.0;
  double collision_risk = 0.0;  // weight of the components in which the primitive leaves the free space
  bool blocked = false;         // it does so in the heaviest one or in more than max_collision_risk: not chosen
  // Branch and bound stopped scoring it (horizon 1) or some of its sequences once they could not beat
  // the best: J is a lower bound of its expected cost, the other figures are of the best sequence it
  // did score (or of its first step; horizon 1: of the samples it scored, zeros for none). Never the
  // chosen candidate.
  bool bounded = false;
  Gmm propagated;                      // b[X_{k+1}^-]
  std::vector<SampleOutcome> samples;  // only with keep_samples
};

struct PlanResult {
  std::vector<PrimitiveScore> scores;  // in the order of the candidates
  int best = -1;                       // index of the least J among the candidates not blocked
  std::size_t updates = 0;             // simulated observations and updates run
};

// A plan that ran past PlannerOptions::plan_timeout.
struct PlanTimeout : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Planner {
 public:
  // The models are borrowed and must outlive the planner; they are used from several threads.
  Planner(const MotionModel& motion, const ObservationModel& observations, const EventLikelihood& events, StateSpace space,
          PlannerOptions options);

  // Throws std::invalid_argument for an invalid belief or an empty candidate list, PlanTimeout past
  // the time budget, std::runtime_error when a candidate's expected cost is not finite or every
  // candidate is blocked.
  PlanResult plan(const Gmm& belief, const std::vector<Primitive>& candidates,
                  const std::optional<Eigen::VectorXd>& goal = std::nullopt) const;
  PrimitiveScore score(const Gmm& belief, const Primitive& primitive,
                       const std::optional<Eigen::VectorXd>& goal = std::nullopt) const;

  const PlannerOptions& options() const { return options_; }

 private:
  // prior_dropped: the weight the hypothesis budget took from the belief before planning (reported
  // with the simulated updates' pruning).
  PrimitiveScore scoreUntil(const Gmm& belief, const Primitive& primitive, const std::optional<Eigen::VectorXd>& goal,
                            std::chrono::steady_clock::time_point deadline, double prior_dropped = 0.0) const;
  // One simulated robot's state after a prefix of a sequence, the samples' figures averaged, the best
  // sequences found below a prefix, the state of one branch's search (planner.cpp).
  struct Rollout;
  struct Stats;
  struct Branch;
  struct Descent;
  class Incumbent;
  struct Extension {
    bool complete = false;  // every sample stepped; false: stopped once `bound` reached the threshold
    double bound = 0.0;     // on the expected cost of the sequences through this step
  };
  // Step 0 of every sample (horizon 1 is this alone) into `out`, until the bound on the mean cost
  // reaches `threshold` (horizon 1's branch and bound; infinity: every sample); each sample's outcome
  // into `kept` when given; `parallel`: the samples over the workers, when nothing can cut them short
  // (the candidate scored alone, that sets the first incumbent).
  Extension firstStep(const Gmm& planned, const Primitive& first, const std::optional<Eigen::VectorXd>& goal,
                      std::chrono::steady_clock::time_point deadline, Gmm* propagated, std::vector<Rollout>* out,
                      std::vector<SampleOutcome>* kept = nullptr, double threshold = std::numeric_limits<double>::infinity(),
                      bool parallel = false) const;
  // Step h, primitive `p`, from every sample of `prev` into `next`, until the bound reaches `threshold`.
  Extension extend(const std::vector<Rollout>& prev, const Primitive& p, int h, Descent& d, double threshold, double rest,
                   std::vector<Rollout>* next) const;
  void descend(const std::vector<Rollout>& prev, int h, Descent& d) const;
  Stats summarize(const std::vector<Rollout>& rollouts) const;
  static void setStats(const Stats& stats, double prior_dropped, PrimitiveScore* e);
  // Throws PlanTimeout past `deadline`, naming the primitive, step and sample.
  void checkDeadline(std::chrono::steady_clock::time_point deadline, const Primitive& p, int h, std::size_t s) const;
  // Lower bounds on a step's cost: from a belief of `components`, and a later step's (any belief
  // within the budget, the cheapest candidate).
  double stepBound(const Primitive& p, std::size_t components) const;
  double laterStepBound(const std::vector<Primitive>& candidates) const;
  // Horizon 1: each candidate's samples, the candidates of the least bound first, each stopped once
  // its bound reaches the best candidate's J so far.
  PlanResult planMyopic(const Gmm& planned, const std::vector<Primitive>& candidates, const std::vector<bool>& blocked,
                        const std::optional<Eigen::VectorXd>& goal, std::chrono::steady_clock::time_point deadline,
                        double prior_dropped) const;
  PlanResult planSequences(const Gmm& planned, const std::vector<Primitive>& candidates, const std::vector<bool>& blocked,
                           const std::optional<Eigen::VectorXd>& goal, std::chrono::steady_clock::time_point deadline,
                           double prior_dropped) const;
  // job(0) ... job(count - 1) over options_.threads workers, taken in order; rethrows a job's error.
  void forEach(std::size_t count, const std::function<void(std::size_t)>& job) const;
  // A simulated robot drawn from `propagated` in the free space (the last draw after max_draws).
  Eigen::VectorXd drawTruth(const Gmm& propagated, std::mt19937_64& rng, int* floor) const;
  // One simulated observation from `true_pose` and the update of `propagated` with it (every
  // candidate, every step of a sequence: the same code).
  SampleOutcome observe(const Gmm& propagated, const Eigen::VectorXd& true_pose, int true_floor, double control,
                        const std::optional<Eigen::VectorXd>& goal, std::mt19937_64& rng, double* pruned) const;
  UpdateOptions simulated_update_;  // options_.update with the hypothesis budget

  const MotionModel& motion_;
  const ObservationModel& observations_;
  const EventLikelihood& events_;
  StateSpace space_;
  PlannerOptions options_;
};

// The weight of the components in which `p`, driven from their mean (without noise), leaves the free
// space (ObservationModel::admissible, checked every 0.1 m); *in_heaviest says whether the heaviest
// one is among them. The planner's check; policies that do not plan (a random walk) use it too.
double collisionRisk(const Gmm& belief, const Primitive& p, const MotionModel& motion, const ObservationModel& observations,
                     bool* in_heaviest);

// Draws x ~ gmm (component by weight, then the Gaussian); returns the component index too.
Eigen::VectorXd sampleFrom(const Gmm& gmm, const StateSpace& space, std::mt19937_64& rng, int* component = nullptr);
// The weight of the component holding x on `floor` (within gate2, the densest such), or 0. A
// component at the same place on another floor does not hold it.
double weightHolding(const Gmm& gmm, const Eigen::VectorXd& x, int floor, const StateSpace& space, double gate2);

}  // namespace da_bsp
