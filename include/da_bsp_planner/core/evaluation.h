// The paper's evaluation, offline over the core (Tables 2 and 3, and closed-loop trials): for each
// association policy and primitive, in inference (one real update after executing the primitive) and
// in planning (Algorithm 1's expectation), over seeds: KL_u, worst-case covariance, modes and eta_da,
// as a mean with its 95% confidence interval.
#pragma once

#include <string>
#include <vector>

#include "da_bsp_planner/core/laser_model.h"
#include "da_bsp_planner/core/planner.h"
#include "da_bsp_planner/core/scene_events.h"
#include "da_bsp_planner/core/se2_motion_model.h"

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
  Pose2 truth;     // the true start pose
  int true_floor = 0;
};

struct EvalRow {
  std::string policy, mode, primitive;  // mode: "plan" or "infer"
  Metric kl_u, worst_cov, modes, eta_da;
};

// Rows for every policy x primitive x mode, over `seeds` seeds (planning with `samples` observations).
std::vector<EvalRow> evaluatePolicies(const EvalScenario& scenario, const std::vector<Action>& primitives,
                                      const std::vector<AssociationPolicy>& policies, const Se2MotionModel& motion,
                                      int seeds, int samples, const CostOptions& cost);

struct TrialOutcome {
  bool success = false;          // the true floor found with weight > 0.9, within 0.5 m
  bool confident_wrong = false;  // weight > 0.9 on a wrong mode (another floor or > 1 m off)
  int steps = 0;
  double distance = 0.0;         // [m] travelled
  std::vector<std::vector<double>> weights;  // per step, the weight on the true floor's modes (for plots)
};

// plan -> execute (the truth moves by the primitive exactly) -> infer, from the scenario's start with
// the true floor given per trial, until the heaviest weight passes 0.9 or max_steps.
TrialOutcome closedLoopTrial(const EvalScenario& scenario, const std::vector<Action>& primitives, AssociationPolicy policy,
                             const Se2MotionModel& motion, int max_steps, int samples, const CostOptions& cost,
                             std::uint64_t seed);

}  // namespace da_bsp
