// Whole-run evaluation on a real log (make realdata): the log's scans and odometry go through the
// BeliefTracker and the TrackReporter exactly as the node runs them (a global localization before the
// first scan, then every scan), and every belief the node would publish is scored against a
// reference track. Single-update calibration cannot see what this measures: consecutive scans share
// the same map error, so a belief can drift scan after scan from the truth to a look-alike place.
//
// Per belief message (one per scan once there is a belief):
// - confidently wrong: a mode (pose_report.h's, its weight a share of the whole belief) above
//   `confident` more than `wrong_distance` from the reference;
// - the truth's weight (the components within wrong_distance of the reference) and the heaviest
//   other mode's;
// - the reported pose's error (absolute pose error, translation; evo_ape on the TUM files agrees).
// A hijack: a `localized` report more than wrong_distance from the reference after a `localized`
// report that held it (the robot's own odometry cannot judge that over a long ambiguous stretch). A global localization every
// `global_every` seconds of the log (a fresh tracker per scan) is right (localized within wrong_distance), confidently wrong (a
// mode above `confident` beyond it) or ambiguous (neither).
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "da_bsp_planner/core/belief/pose_report.h"
#include "da_bsp_planner/core/inference/belief_tracker.h"
#include "da_bsp_planner/core/laser/laser_model.h"
#include "da_bsp_planner/core/sim/map_mismatch.h"
#include "da_bsp_planner/core/world/world.h"
#include "da_bsp_planner/paper/carmen_log.h"

namespace da_bsp {

// A reference track: the robot's pose in the map at log times, interpolated between its rows.
struct ReferenceTrack {
  std::vector<double> t;  // [s], increasing
  std::vector<Pose2> pose;
  bool has_yaw = false;
  // The pose at time `time`, or nothing outside the track (more than max_gap from a row).
  std::optional<Pose2> at(double time, double max_gap = 0.5) const;
};

// A CSV with a header and the columns t_s, x_m, y_m[, yaw_rad]; `time_offset` is added to each t.
// Throws std::runtime_error naming the file and line.
ReferenceTrack readReferenceCsv(const std::string& path, double time_offset = 0.0);
// Where the map has no reference track: every scan matched against the map from the last matched pose
// moved by the odometry since, from `start` (a single hypothesis: no association, no weights, so it
// says nothing the mixture decides). Laser poses, as the log's odometry.
ReferenceTrack matchedTrack(const LaserModel& model, const std::vector<CarmenScan>& log, const Pose2& start);

// A CARMEN log (corrected poses, raw odometry increments) as a building with a map made at another
// time than the run: the map from the scans of the first `map_share` of the log at their corrected
// poses (a mapper's output), the run the rest of the log, its odometry chained from the raw
// increments, its reference the corrected poses (the laser's), one scan per second of log time (some
// logs' own stamps are unusable: orebro's are all 0), each scan cropped to `fov` and `range_max`.
struct CarmenBuilding {
  World world;
  std::vector<CarmenScan> run;
  ReferenceTrack reference;
};
CarmenBuilding splitCarmenLog(const std::vector<CarmenScan>& log, const std::string& name, double map_share = 0.5,
                              double fov = M_PI, double range_max = 8.0);

// A whole run in the package's simulator, in a world that is not its map (core/sim/map_mismatch.h):
// the robot drives at `speed`, turning away from what is ahead, a scan every scan_period; the log's
// odometry is the simulator's (drift and noise), its reference the true base pose.
struct SimulatedRunOptions {
  int scans = 600;
  double scan_period = 0.2;  // [s]
  double speed = 0.5;        // [m/s]
  std::uint64_t seed = 1;
  MapMismatchOptions mismatch;
};
struct SimulatedRun {
  std::vector<CarmenScan> log;  // base poses: the model's mount is base_to_laser
  ReferenceTrack reference;
  Pose2 base_to_laser{0.1, 0.0, 0.0};
  LaserScan layout;  // 181 beams over 180 degrees to 8 m, as the real logs' SICK
  std::size_t added = 0, removed = 0;
};
SimulatedRun simulateRun(const World& map, const SimulatedRunOptions& options);

// The share of the scan's returns within 0.2 m of an obstacle of the map's first floor, the laser at
// `laser`: whether the map holds the place the scan was taken at.
double scanFit(const LaserModel& model, const LaserScan& scan, const Pose2& laser);

struct WholeRunOptions {
  double wrong_distance = 2.0;  // [m] a mode farther than this from the reference is another place
  double confident = 0.9;       // a mode weight above this is a confident claim
  double settle = 5.0;          // [s] after the first belief, the figures "after settle" start
  double global_every = 10.0;   // [s] of log time between two global localizations; 0: none
  // Where the reference has a yaw: a message whose scan fits the map at the reference worse than
  // this (the share of returns within 0.2 m of an obstacle) is off the map, and scored apart.
  double min_truth_fit = 0.5;
};

struct RunSample {
  double t = 0.0;  // [s] log time
  bool updated = false, recovered = false, lost = false;
  LocalizationState state = LocalizationState::kUninitialized;
  Pose2 reported;  // the reported mode carried by the odometry to this scan
  double reported_weight = 0.0;
  double error = 0.0;         // [m] of `reported` from the reference
  double truth_weight = 0.0;  // of the components within wrong_distance of the reference (off the map too)
  double other_weight = 0.0;  // of the heaviest mode beyond it (off the map too)
  bool confident_wrong = false;
  bool truth_pruned = false;  // scored, no weight within wrong_distance, and the previous message held it
  bool hijack = false;
  std::size_t components = 0;
  double unrepresented = 0.0;
  double repeated_share = 0.0;    // of the update's returns, seen before (belief_tracker.h)
  bool scored = false;            // the reference has a pose at t and the map holds it
  bool off_map = false;           // the reference has a pose at t, but the scan does not fit the map there
  double truth_fit = 0.0;         // of the scan at the reference (NaN without the reference's yaw)
  double reported_fit = 0.0;      // of the scan at the reported pose
  double nearest = std::nan("");  // [m] from the reference to the nearest component (NaN without a reference)
  Pose2 truth;
};

struct GlobalTrial {
  double t = 0.0;
  double weight = 0.0;      // of the reported mode
  double error = 0.0;       // [m] of the reported mode
  bool truth_held = false;  // a component within wrong_distance of the reference
  double seconds = 0.0;     // [s] of wall time the global localization took (the scan's step)
  enum Outcome { kRight, kConfidentWrong, kAmbiguous } outcome = kAmbiguous;
};

struct WholeRunSummary {
  std::size_t messages = 0, messages_after_settle = 0;
  std::size_t confident_wrong = 0, confident_wrong_after_settle = 0;
  // Scored messages (the map holds the place) with no weight within wrong_distance of the reference;
  // of them, those whose previous message (on the map or off it) held the truth: the update pruned it
  // on a scan the map holds. The rest were dropped off the map and not yet found again.
  std::size_t truth_dropped = 0, truth_dropped_after_settle = 0;
  std::size_t truth_pruned = 0, truth_pruned_after_settle = 0;
  std::size_t hijacks = 0, recoveries = 0, updates = 0;
  std::size_t mount_suspect = 0;  // belief messages while the tracker suspected the laser's mount
  double seconds_localized = 0.0, seconds_ambiguous = 0.0, seconds_lost = 0.0;
  double ape_rmse = 0.0, ape_median = 0.0, ape_max = 0.0;  // [m] of the reported pose, every message
  double ape_rmse_localized = 0.0;                         // [m] over the messages that say `localized`
  std::size_t global_right = 0, global_confident_wrong = 0, global_ambiguous = 0;
  std::size_t global_truth_held = 0;                     // of the global localizations, the truth among the hypotheses
  double global_p50_s = 0.0, global_p90_s = 0.0;         // [s] of wall time per global localization
  std::size_t off_map = 0, confident_wrong_off_map = 0;  // messages off the map (min_truth_fit), above 0.9 there
  std::size_t global_off_map = 0;
  double cpu_s = 0.0;  // of the tracked run (the process's, the search threads too)
  std::size_t scans = 0;
  double step_p50_ms = 0.0, step_p99_ms = 0.0, step_max_ms = 0.0;  // wall time of a scan's step (onScan)
};

struct WholeRun {
  std::vector<RunSample> samples;
  std::vector<GlobalTrial> global;
  WholeRunSummary summary;
};

// `base_to_laser`: the reference is the base's track when it is not the laser's (the log's poses are
// the laser's); scans without a reference pose are run but not scored.
WholeRun runWholeLog(const LaserModel& model, const SceneEvents& events, const Se2MotionModel& motion,
                     const BeliefTrackerOptions& tracker, const PoseReportOptions& report, const std::vector<CarmenScan>& log,
                     const ReferenceTrack& reference, const Pose2& base_to_laser,
                     const WholeRunOptions& options = WholeRunOptions());

// The global search as users run it, timed: `count` scans spread evenly over the log where the map
// holds the reference (WholeRunOptions::min_truth_fit), each localised by the search the tracker runs
// (GlobalSearcher with `options`) once per thread count in `threads`.
struct GlobalBench {
  std::vector<int> threads;
  std::vector<std::vector<double>> seconds;  // per thread count, per scan [s] of wall time
  std::size_t scans = 0;
  std::size_t truth_held = 0;                          // scans whose hypotheses hold the reference (the first thread count's)
  std::size_t incomplete = 0;                          // searches out of their node budget (the first thread count's)
  double lattice_seconds = 0.0, refine_seconds = 0.0;  // summed over the first thread count's searches
  std::size_t returns = 0;                             // summed returns of the scans within the laser's range
};
GlobalBench benchGlobalLocalization(const LaserModel& model, const SceneEvents& events, const GlobalSearchOptions& options,
                                    const std::vector<CarmenScan>& log, const ReferenceTrack& reference,
                                    const Pose2& base_to_laser, std::size_t count, const std::vector<int>& threads,
                                    const WholeRunOptions& run_options = WholeRunOptions());

}  // namespace da_bsp
