// The trials the calibrate tool and its test draw: at each pose where the truth is known, one global
// localization and one DA update, both through the runtime's own code (globalHypotheses, update), each
// recorded against the truth. The DA update starts, as a robot that wakes up on an unknown floor,
// from one component per floor at a pose drawn around the truth (prior_sigma_xy, prior_sigma_yaw).
#pragma once

#include <cstdint>
#include <functional>
#include <ostream>
#include <random>
#include <vector>

#include "da_bsp_planner/core/inference/association.h"
#include "da_bsp_planner/core/inference/belief_tracker.h"
#include "da_bsp_planner/core/laser/global_search.h"
#include "da_bsp_planner/core/laser/laser_model.h"
#include "da_bsp_planner/core/world/scene_events.h"
#include "da_bsp_planner/paper/calibration.h"

namespace da_bsp {

struct TrialCase {
  Pose2 truth;  // the base's pose
  int floor = 0;
  LaserScan scan;
};

struct TrialOptions {
  GlobalSearchOptions global;
  UpdateOptions update;
  double prior_sigma_xy = 1.0;   // [m] of the DA update's prior components
  double prior_sigma_yaw = 0.3;  // [rad]
  std::uint64_t seed = 1;
  bool global_localization = true;
  bool da_update = true;
  bool list_confident_wrong = false;                       // print each confident-wrong trial (truth, claim) to stderr
  std::function<void(std::size_t, std::size_t)> progress;  // (cases done, total) before each case and at the end
  // Each global localization's components as CSV rows (trial, weight, x, y, yaw, floor, holds the
  // truth, the scan's fit at the heaviest mode, complete, the mass the cap dropped), for analyses of the weights offline.
  std::ostream* global_dump = nullptr;
};

struct TrialRecorders {
  CalibrationRecorder global;
  CalibrationRecorder update;
  std::size_t global_incomplete = 0;  // searches that ran out of their node budget
  double global_seconds = 0.0;        // time in the global searches
};

// At most `n` of `cases`, spread evenly over them, each once: a global localization of one scan is
// deterministic, so a repeated case adds a trial and no information, and its ECE's floor would
// count it as new evidence.
std::vector<TrialCase> evenlyAtMost(const std::vector<TrialCase>& cases, std::size_t n);

// Runs every case; adds to the recorders.
void runTrials(const LaserModel& model, const SceneEvents& events, const std::vector<TrialCase>& cases,
               const TrialOptions& options, TrialRecorders& out);

// A pose drawn uniformly over the floor's bounding box until it falls on a free cell at least
// `clearance` from the nearest obstacle. Throws std::runtime_error when none is found.
Pose2 sampleFreePose(const World& world, int floor, std::mt19937_64& rng, double clearance = 0.4);

// `count` cases at free poses (`clearance` from obstacles) drawn uniformly over the world's floors,
// each with a ray-cast scan with Gaussian range noise.
std::vector<TrialCase> simulatedCases(const LaserModel& model, int count, double range_noise, double clearance,
                                      std::uint64_t seed);

// A kidnapping in a simulated world: the robot drives (0.25 m a scan, turning away from walls, exact
// odometry in its own frame) with a tight belief at its pose for `before` scans, is carried to a free
// pose at least `distance` away that its odometry does not see, and drives on. Counts the scans until
// the heaviest mode holds the truth within 0.5 m and 0.5 rad (-1: not within `max_scans`).
struct KidnapOutcome {
  int scans_to_recover = -1;
  int lost_scans = 0;           // scans on which the tracker said lost
  int recoveries = 0;           // global hypotheses added
  int mount_suspect_scans = 0;  // scans after which the tracker suspected the laser's mount
};
KidnapOutcome kidnapRecovery(const LaserModel& model, const SceneEvents& events, int floor, double distance, int before,
                             int max_scans, std::uint64_t seed);

}  // namespace da_bsp
