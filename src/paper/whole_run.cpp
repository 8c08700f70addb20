#include "da_bsp_planner/paper/whole_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "da_bsp_planner/core/inference/track_report.h"
#include "da_bsp_planner/core/sim/diff_drive_sim.h"
#include "da_bsp_planner/paper/calibration_trials.h"
#include "da_bsp_planner/paper/scan_map_builder.h"

namespace da_bsp {

std::optional<Pose2> ReferenceTrack::at(double time, double max_gap) const {
  if (t.empty()) return std::nullopt;
  const auto it = std::lower_bound(t.begin(), t.end(), time);
  if (it == t.end()) {
    if (time - t.back() > max_gap) return std::nullopt;
    return pose.back();
  }
  const std::size_t k = static_cast<std::size_t>(it - t.begin());
  if (k == 0) {
    if (t.front() - time > max_gap) return std::nullopt;
    return pose.front();
  }
  const double dt = t[k] - t[k - 1];
  if (dt > 2.0 * max_gap) return std::nullopt;
  const double f = dt > 0.0 ? (time - t[k - 1]) / dt : 0.0;
  const Pose2& a = pose[k - 1];
  const Pose2& b = pose[k];
  return Pose2{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), wrapAngle(a.yaw + f * wrapAngle(b.yaw - a.yaw))};
}

ReferenceTrack readReferenceCsv(const std::string& path, double time_offset) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the reference track");
  ReferenceTrack track;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (number == 1) {  // the header names the columns
      track.has_yaw = line.find("yaw") != std::string::npos;
      continue;
    }
    if (line.empty()) continue;
    std::stringstream row(line);
    std::vector<double> v;
    for (std::string cell; std::getline(row, cell, ',');) {
      try {
        v.push_back(std::stod(cell));
      } catch (const std::exception&) {
        throw std::runtime_error(path + ":" + std::to_string(number) + ": not a number: '" + cell + "'");
      }
    }
    if (v.size() < 3 || (track.has_yaw && v.size() < 4))
      throw std::runtime_error(path + ":" + std::to_string(number) + ": expected t_s, x_m, y_m" +
                               (track.has_yaw ? ", yaw_rad" : ""));
    for (double x : v)
      if (!std::isfinite(x)) throw std::runtime_error(path + ":" + std::to_string(number) + ": a value is not finite");
    const double t = v[0] + time_offset;
    if (!track.t.empty() && !(t > track.t.back()))
      throw std::runtime_error(path + ":" + std::to_string(number) + ": times must increase");
    track.t.push_back(t);
    track.pose.push_back(Pose2{v[1], v[2], track.has_yaw ? v[3] : 0.0});
  }
  if (track.t.empty()) throw std::runtime_error(path + ": no rows");
  return track;
}

ReferenceTrack matchedTrack(const LaserModel& model, const std::vector<CarmenScan>& log, const Pose2& start) {
  ReferenceTrack track;
  track.has_yaw = true;
  Pose2 at = start;
  const Floor& floor = model.world().floors.front();
  for (std::size_t k = 0; k < log.size(); ++k) {
    if (k > 0) at = compose(at, between(log[k - 1].odometry, log[k].odometry));
    const auto z = model.bind(log[k].scan);
    Gaussian prior{at.vector(), Eigen::Vector3d(0.05 * 0.05, 0.05 * 0.05, 0.03 * 0.03).asDiagonal()};
    const ScanMatch m = model.matcher().match(z->beams(), *floor.field, prior, at);
    if (m.status == SolveStatus::kConverged || m.status == SolveStatus::kNotConverged || m.status == SolveStatus::kDegenerate)
      at = Pose2::fromVector(m.posterior.mean);
    track.t.push_back(log[k].timestamp);
    track.pose.push_back(at);
  }
  return track;
}

CarmenBuilding splitCarmenLog(const std::vector<CarmenScan>& log, const std::string& name, double map_share, double fov,
                              double range_max) {
  if (!(map_share > 0.0 && map_share < 1.0)) throw std::invalid_argument("splitCarmenLog: map_share must be in (0, 1)");
  const std::size_t split = static_cast<std::size_t>(map_share * log.size());
  if (split < 10 || log.size() - split < 10) throw std::invalid_argument("splitCarmenLog: " + name + " has too few scans");
  CarmenBuilding b;
  std::vector<PosedScan> mapped;
  for (std::size_t k = 0; k < split; ++k) mapped.push_back({log[k].pose, log[k].scan});
  ScanMapOptions mo;
  mo.max_range = 20.0;
  addFloor(b.world, name, 0.0, buildScanMap(mapped, mo), 2.0);
  partitionScenes(b.world, 4.0);
  b.reference.has_yaw = true;
  Pose2 odom;
  for (std::size_t k = split; k < log.size(); ++k) {
    CarmenScan s = log[k];
    // The log's odometry restarts at the corrected pose after every scan: only increments are raw.
    if (k > split) odom = compose(odom, between(log[k - 1].pose, log[k].odometry));
    s.odometry = odom;
    s.timestamp = static_cast<double>(k - split);
    s.scan = cropScan(s.scan, fov, range_max);
    b.reference.t.push_back(s.timestamp);
    b.reference.pose.push_back(s.pose);
    b.run.push_back(std::move(s));
  }
  return b;
}

SimulatedRun simulateRun(const World& map, const SimulatedRunOptions& o) {
  SimulatedRun out;
  out.layout = makeScanLayout(181, -M_PI / 2, M_PI / 2, 0.05, 8.0);
  std::mt19937_64 rng(o.seed);
  const Pose2 start = sampleFreePose(map, 0, rng, 0.8);
  MapMismatchOptions mo = o.mismatch;
  mo.seed = o.seed + 1000;
  const MapMismatch truth_world = mismatchWorld(map, mo, 0, Eigen::Vector2d(start.x, start.y));
  out.added = truth_world.added;
  out.removed = truth_world.removed;
  DiffDriveSimOptions so;
  so.seed = o.seed;
  DiffDriveSim sim(truth_world.world, out.layout, out.base_to_laser, so, start, 0);
  const DistanceField& field = *truth_world.world.floors.front().field;
  std::uniform_real_distribution<double> wander(-0.3, 0.3);
  const int steps_per_scan = std::max(1, static_cast<int>(std::lround(o.scan_period / 0.05)));
  double now = 0.0, turn = 0.0;
  out.reference.has_yaw = true;
  for (int k = 0; k < o.scans; ++k) {
    for (int i = 0; i < steps_per_scan; ++i) {
      const Pose2 ahead = compose(sim.truth(), Pose2{1.0, 0.0, 0.0});
      const bool blocked = field.distance(ahead.x, ahead.y) < 0.5 || sim.bumped();
      if (blocked && turn == 0.0) turn = wander(rng) < 0.0 ? -1.2 : 1.2;
      if (!blocked) turn = 0.0;
      sim.command(blocked ? 0.05 : o.speed, blocked ? turn : wander(rng), now);
      sim.step(0.05, now);
      now += 0.05;
    }
    CarmenScan s;
    s.timestamp = now;
    s.scan = sim.scan();
    s.pose = sim.truth();
    s.odometry = sim.odometry();
    out.reference.t.push_back(now);
    out.reference.pose.push_back(sim.truth());
    out.log.push_back(std::move(s));
  }
  return out;
}

namespace {

// The base's pose from the laser's.
Pose2 baseOf(const Pose2& laser, const Pose2& base_to_laser) {
  return compose(laser, inverse(base_to_laser));
}

double distance(const Pose2& a, const Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

}  // namespace

double scanFit(const LaserModel& model, const LaserScan& scan, const Pose2& laser) {
  const auto z = model.bind(scan);
  const BeamSet& beams = z->beams();
  if (beams.points.empty()) return 0.0;
  const DistanceField& field = *model.world().floors.front().field;
  std::size_t near = 0;
  for (const Eigen::Vector2d& p : beams.points) {
    const Pose2 end = compose(laser, Pose2{p.x(), p.y(), 0.0});
    near += field.bilinear(end.x, end.y) <= 0.2;
  }
  return static_cast<double>(near) / beams.points.size();
}

namespace {

// Whether the map holds the place of the scan: where the reference has a yaw, the scan fits the map
// at the reference (a map from part of a log misses what the robot sees elsewhere); else assumed.
bool onMap(const LaserModel& model, const ReferenceTrack& reference, const LaserScan& scan, const Pose2& truth,
           const Pose2& base_to_laser, double min_fit, double* fit) {
  *fit = std::nan("");
  if (!reference.has_yaw) return true;
  *fit = scanFit(model, scan, compose(truth, base_to_laser));
  return *fit >= min_fit;
}

}  // namespace

WholeRun runWholeLog(const LaserModel& model, const SceneEvents& events, const Se2MotionModel& motion,
                     const BeliefTrackerOptions& tracker_options, const PoseReportOptions& report_options,
                     const std::vector<CarmenScan>& log, const ReferenceTrack& reference, const Pose2& base_to_laser,
                     const WholeRunOptions& o) {
  WholeRun run;
  WholeRunSummary& s = run.summary;
  BeliefTracker tracker(events, motion, tracker_options);
  TrackReporter reporter(report_options);
  tracker.requestGlobalLocalization();
  std::optional<bool> last_localized_right;  // whether the last `localized` report held the truth
  std::optional<double> first_belief;
  bool truth_held = true;  // the last message with a reference had weight within wrong_distance of it
  const std::clock_t cpu_start = std::clock();
  std::vector<double> step_ms;
  step_ms.reserve(log.size());
  for (const CarmenScan& scan : log) {
    const auto step_start = std::chrono::steady_clock::now();
    const TrackStep step = tracker.onScan(model, scan.scan, scan.odometry);
    step_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - step_start).count());
    if (step.global) reporter.reset();
    if (!tracker.hasBelief() || !tracker.odomAtUpdate()) continue;
    const TrackReport report = reporter.report(tracker);
    const Pose2 moved = between(*tracker.odomAtUpdate(), scan.odometry);  // since the update
    RunSample r;
    r.t = scan.timestamp;
    r.updated = step.updated;
    r.recovered = step.recovered;
    r.lost = tracker.lost();
    r.state = report.state;
    r.reported = baseOf(compose(Pose2::fromVector(report.pose.mean), moved), base_to_laser);
    r.reported_fit = scanFit(model, scan.scan, compose(r.reported, base_to_laser));
    r.reported_weight = report.pose.weight;
    r.components = tracker.belief().size();
    r.unrepresented = tracker.unrepresented();
    r.repeated_share = step.repeated_share;
    s.updates += step.updated && !step.global;
    s.recoveries += step.recovered;
    s.mount_suspect += step.mount_suspect;
    const std::optional<Pose2> truth = reference.at(scan.timestamp);
    if (!first_belief) first_belief = scan.timestamp;
    if (truth) {  // where the truth is in the mixture, on the map or off it
      r.nearest = std::numeric_limits<double>::infinity();
      const double held = 1.0 - tracker.unrepresented();
      for (const Component& c : tracker.belief().components) {
        const Pose2 at = baseOf(compose(Pose2::fromVector(c.mean), moved), base_to_laser);
        r.nearest = std::min(r.nearest, distance(at, *truth));
        if (distance(at, *truth) <= o.wrong_distance)
          r.truth_weight += c.weight * held;
        else
          r.other_weight = std::max(r.other_weight, modeWeight(tracker.belief(), c, report_options) * held);
      }
    }
    const bool held_before = truth_held;
    if (truth) truth_held = r.truth_weight > 0.0;
    if (truth && !onMap(model, reference, scan.scan, *truth, base_to_laser, o.min_truth_fit, &r.truth_fit)) {
      ++s.off_map;  // scored apart: no update can be right where the map does not hold the place
      r.off_map = true;
    } else if (truth) {
      r.scored = true;
      r.truth = *truth;
      r.error = distance(r.reported, *truth);
      r.confident_wrong = r.other_weight > o.confident;
      if (r.state == LocalizationState::kLocalized) {
        // A hijack: localized somewhere else after being localized at the truth.
        const bool right = r.error <= o.wrong_distance;
        r.hijack = !right && last_localized_right && *last_localized_right;
        last_localized_right = right;
      }
      const bool dropped = !truth_held;
      r.truth_pruned = dropped && held_before;
      ++s.messages;
      s.confident_wrong += r.confident_wrong;
      s.truth_dropped += dropped;
      s.truth_pruned += r.truth_pruned;
      if (scan.timestamp >= *first_belief + o.settle) {
        ++s.messages_after_settle;
        s.confident_wrong_after_settle += r.confident_wrong;
        s.truth_dropped_after_settle += dropped;
        s.truth_pruned_after_settle += r.truth_pruned;
      }
    }
    s.hijacks += r.hijack;
    if (r.off_map) s.confident_wrong_off_map += r.reported_weight > o.confident;  // right or wrong, off the map
    run.samples.push_back(r);
  }
  s.cpu_s = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  s.scans = step_ms.size();
  if (!step_ms.empty()) {
    std::sort(step_ms.begin(), step_ms.end());
    s.step_p50_ms = step_ms[step_ms.size() / 2];
    s.step_p99_ms = step_ms[std::min(step_ms.size() - 1, step_ms.size() * 99 / 100)];
    s.step_max_ms = step_ms.back();
  }

  // Time in each state: each message's state until the next one.
  std::vector<double> errors, localized_sq;
  double sq = 0.0;
  for (std::size_t k = 0; k < run.samples.size(); ++k) {
    const RunSample& r = run.samples[k];
    const double dt = k + 1 < run.samples.size() ? run.samples[k + 1].t - r.t : 0.0;
    (r.state == LocalizationState::kLocalized ? s.seconds_localized
     : r.state == LocalizationState::kLost    ? s.seconds_lost
                                              : s.seconds_ambiguous) += dt;
    if (!r.scored) continue;
    errors.push_back(r.error);
    sq += r.error * r.error;
    if (r.state == LocalizationState::kLocalized) localized_sq.push_back(r.error * r.error);
  }
  if (!errors.empty()) {
    s.ape_rmse = std::sqrt(sq / errors.size());
    s.ape_max = *std::max_element(errors.begin(), errors.end());
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
    s.ape_median = errors[errors.size() / 2];
  }
  if (!localized_sq.empty()) {
    double sum = 0.0;
    for (double e : localized_sq) sum += e;
    s.ape_rmse_localized = std::sqrt(sum / localized_sq.size());
  }

  // A global localization every global_every seconds of the log, each from a fresh tracker.
  if (o.global_every > 0.0 && !log.empty()) {
    double next = log.front().timestamp;
    for (const CarmenScan& scan : log) {
      if (scan.timestamp < next) continue;
      next = scan.timestamp + o.global_every;
      const std::optional<Pose2> truth = reference.at(scan.timestamp);
      double fit = 0.0;
      if (!truth) continue;
      if (!onMap(model, reference, scan.scan, *truth, base_to_laser, o.min_truth_fit, &fit)) {
        ++s.global_off_map;
        continue;
      }
      BeliefTracker fresh(events, motion, tracker_options);
      fresh.requestGlobalLocalization();
      const auto start = std::chrono::steady_clock::now();
      fresh.onScan(model, scan.scan, scan.odometry);
      GlobalTrial g;
      g.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      g.t = scan.timestamp;
      if (fresh.hasBelief()) {
        TrackReporter once(report_options);
        const TrackReport rep = once.report(fresh);
        g.weight = rep.pose.weight;
        g.error = distance(baseOf(Pose2::fromVector(rep.pose.mean), base_to_laser), *truth);
        for (const Component& c : fresh.belief().components)
          g.truth_held = g.truth_held || distance(baseOf(Pose2::fromVector(c.mean), base_to_laser), *truth) <= o.wrong_distance;
        if (rep.state == LocalizationState::kLocalized && g.error <= o.wrong_distance)
          g.outcome = GlobalTrial::kRight;
        else if (g.weight > o.confident && g.error > o.wrong_distance)
          g.outcome = GlobalTrial::kConfidentWrong;
      }
      (g.outcome == GlobalTrial::kRight            ? s.global_right
       : g.outcome == GlobalTrial::kConfidentWrong ? s.global_confident_wrong
                                                   : s.global_ambiguous) += 1;
      s.global_truth_held += g.truth_held;
      run.global.push_back(g);
    }
    std::vector<double> seconds;
    for (const GlobalTrial& g : run.global) seconds.push_back(g.seconds);
    std::sort(seconds.begin(), seconds.end());
    if (!seconds.empty()) {
      s.global_p50_s = seconds[seconds.size() / 2];
      s.global_p90_s = seconds[std::min(seconds.size() - 1, seconds.size() * 9 / 10)];
    }
  }
  return run;
}

GlobalBench benchGlobalLocalization(const LaserModel& model, const SceneEvents& events, const GlobalSearchOptions& options,
                                    const std::vector<CarmenScan>& log, const ReferenceTrack& reference,
                                    const Pose2& base_to_laser, std::size_t count, const std::vector<int>& threads,
                                    const WholeRunOptions& o) {
  std::vector<std::pair<const CarmenScan*, Pose2>> held;  // the scans the map holds, with their truth
  for (const CarmenScan& scan : log) {
    const std::optional<Pose2> truth = reference.at(scan.timestamp);
    double fit = 0.0;
    if (truth && onMap(model, reference, scan.scan, *truth, base_to_laser, o.min_truth_fit, &fit))
      held.push_back({&scan, *truth});
  }
  GlobalBench out;
  out.threads = threads;
  out.seconds.resize(threads.size());
  const std::size_t n = std::min(count, held.size());
  for (std::size_t t = 0; t < threads.size(); ++t) {
    GlobalSearchOptions go = options;
    go.threads = threads[t];
    const GlobalSearcher searcher(model, events, go);
    for (std::size_t k = 0; k < n; ++k) {
      const auto& [scan, truth] = held[k * held.size() / n];
      const auto start = std::chrono::steady_clock::now();
      const GlobalHypotheses g = searcher.search(scan->scan);
      out.seconds[t].push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      if (t != 0) continue;
      ++out.scans;
      out.incomplete += !g.complete;
      out.lattice_seconds += g.lattice_seconds;
      out.refine_seconds += g.refine_seconds;
      for (float r : scan->scan.ranges) out.returns += std::isfinite(r) && r > scan->scan.range_min && r < scan->scan.range_max;
      bool held_truth = false;
      for (const Component& c : g.belief.components)
        held_truth = held_truth || distance(baseOf(Pose2::fromVector(c.mean), base_to_laser), truth) <= o.wrong_distance;
      out.truth_held += held_truth;
    }
  }
  return out;
}

}  // namespace da_bsp
