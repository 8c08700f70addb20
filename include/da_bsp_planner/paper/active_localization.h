// Active global localization, closed loop in the simulator: the robot wakes up
// at a random free pose with no belief, localizes globally from its first scan, then, until the
// belief is localised (isLocalized) or a budget of steps: a policy picks the next primitive, the robot
// drives it (a scan every scan_spacing of travel, odometry with noise, stopped by walls) and the
// runtime's BeliefTracker infers from every scan, as the node does. Policies, one interface:
//   da_h2   non-myopic DA-BSP (horizon 2, hypothesis budget) over the primitives and the map's paths
//   da      myopic DA-BSP over the configured primitives
//   random  a random primitive among those free in the heaviest mode (the planner's collision check)
//   ml, point  myopic planning and inference with the ml or point association (the paper's baselines)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "da_bsp_planner/core/inference/belief_tracker.h"
#include "da_bsp_planner/core/laser/laser_model.h"
#include "da_bsp_planner/core/planning/planner.h"
#include "da_bsp_planner/core/planning/viewpoints.h"
#include "da_bsp_planner/core/world/scene_events.h"

namespace da_bsp {

enum class ActivePolicy { kDaBspH2, kDaBsp, kRandom, kMl, kPoint };
std::string toString(ActivePolicy p);
ActivePolicy parseActivePolicy(const std::string& name);  // throws std::invalid_argument naming the known ones

struct ActiveLocOptions {
  int max_steps = 12;           // primitives driven per run
  double scan_spacing = 0.25;   // [m] of travel (or radians of turn) between scans
  double odom_noise = 0.02;     // odometry increments are off by this fraction (1 sigma) of their size
  double robot_radius = 0.2;    // [m] the robot stops where the map's obstacles come closer
  double linear_speed = 0.5;    // [m/s] the executive's, for the run's time
  double angular_speed = 0.8;   // [rad/s]
  ViewpointOptions viewpoints;  // da_h2's paths from the map
  PlannerOptions planner;       // samples, seed, cost, ...; horizon and hypothesis_budget for da_h2 below
  int horizon = 2;              // da_h2's
  int hypothesis_budget = 8;    // da_h2's
  BeliefTrackerOptions tracker;
  bool verbose = false;  // print each step (the primitive, the truth, the heaviest modes) to stderr
};

struct ActiveRun {
  Pose2 start;
  int floor = 0;
  bool localized = false;
  bool success = false;           // grade(): localised within 0.5 m of the truth on its floor
  bool confident_wrong = false;   // localised more than 1 m off or on another floor
  int steps = 0;                  // primitives driven
  double path_length = 0.0;       // [m] the robot drove
  double time = 0.0;              // [s] driving at the executive's speeds plus planning
  std::vector<double> plan_cpu;   // [s] of CPU per planning step
  std::vector<Pose2> trajectory;  // the true poses at each scan
  std::vector<std::string> primitives;
  std::size_t hypotheses = 0;        // of the first global localization
  double global_dropped_mass = 0.0;  // the weight its cap dropped
};

// One run from `start` on `floor`. Deterministic for a seed.
ActiveRun activeLocalizationRun(const LaserModel& model, const SceneEvents& events, const std::vector<Primitive>& primitives,
                                ActivePolicy policy, const Pose2& start, int floor, const ActiveLocOptions& options,
                                std::uint64_t seed);

}  // namespace da_bsp
