// The paper's evaluation, offline over the core (Tables 2 and 3, and closed-loop trials): for each
// association policy and primitive, in inference (one real update after executing the primitive) and
// in planning (Algorithm 1's expectation), over seeds: KL_u, worst-case covariance, modes and eta_da,
// as a mean with its 95% confidence interval.
#pragma once

#include <string>
#include <vector>

#include "da_bsp_planner/core/laser/laser_model.h"
#include "da_bsp_planner/core/models/se2_motion_model.h"
#include "da_bsp_planner/core/planning/planner.h"
#include "da_bsp_planner/core/world/scene_events.h"

namespace da_bsp {

struct Metric {
  double mean = 0.0;
  double ci95 = 0.0;  // half-width, 1.96 standard errors
};
Metric summarize(const std::vector<double>& values);

struct EvalScenario {
  const LaserModel* model;
  const SceneEvents* events;
  Gmm prior;
  Pose2 truth;  // the true start pose
  int true_floor = 0;
};

struct EvalRow {
  std::string policy, mode, primitive;  // mode: "plan" or "infer"
  Metric kl_u, worst_cov, modes, eta_da;
  Metric truth_lost;  // the fraction of seeds (in planning, of simulated observations) with eta_da < 0.01
};

// Rows for every policy x primitive x mode, over `seeds` seeds (planning with `samples` observations).
std::vector<EvalRow> evaluatePolicies(const EvalScenario& scenario, const std::vector<Primitive>& primitives,
                                      const std::vector<AssociationPolicy>& policies, const Se2MotionModel& motion, int seeds,
                                      int samples, const CostOptions& cost);

// Localised, by the node's rule (PoseReporter): the reported mode above localized_weight (0.9), the
// mixture's spread about it under localized_sigma_xy (0.5 m). The executive stops on it too.
// `unrepresented`: the weight of the places the mixture does not hold (BeliefTracker::unrepresented).
bool isLocalized(const Gmm& belief, double unrepresented = 0.0);
// How a run ended, by the bounds of src/da_bsp_planner/grading.py (which grades the live runs):
// success, localised within 0.5 m of the truth on its floor; confident-wrong, localised on another
// floor or more than 1 m off.
// config/grading.yaml holds the same (test_config checks it), for the scripts' grading.
struct GradingBounds {
  double found_distance = 0.5;  // [m] localised within this of the truth, on its floor: found
  double wrong_distance = 1.0;  // [m] localised farther than this, or on another floor: confidently wrong
};

struct Ending {
  bool success = false;
  bool confident_wrong = false;
};
Ending grade(const Gmm& belief, const Pose2& truth, int true_floor, double unrepresented = 0.0);

struct TrialOutcome {
  // Localised: the heaviest mode has weight > 0.9 and position sigma < 0.5 m.
  bool success = false;          // localised on the true floor, within 0.5 m of the truth
  bool confident_wrong = false;  // localised on a wrong mode (another floor or > 1 m off)
  int steps = 0;
  double distance = 0.0;  // [m] travelled
  // Per step (0: after the scan at the start), for plots: the weight of the modes holding the true
  // pose, the belief, the true pose and the primitive executed.
  std::vector<double> true_weight;
  std::vector<Gmm> beliefs;
  std::vector<Pose2> truths;
  std::vector<std::string> primitives;
};

// scan at the start, then plan -> execute (the truth moves by the primitive exactly) -> infer, until the
// belief is localised or max_steps.
TrialOutcome closedLoopTrial(const EvalScenario& scenario, const std::vector<Primitive>& primitives, AssociationPolicy policy,
                             const Se2MotionModel& motion, int max_steps, int samples, const CostOptions& cost,
                             std::uint64_t seed);

}  // namespace da_bsp
