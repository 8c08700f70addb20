// realdata: a real robot log tracked from a global localization, as the node tracks it, every belief
// message scored against a reference track (paper/whole_run.h). Run by make realdata
// (scripts/dev/run_realdata.sh) on the Wean Hall and Olin bags, converted by scripts/bag_to_carmen.
//   realdata --name NAME (--log LOG --world WORLD.yaml (--reference CSV [--time-offset S] | --start X,Y,YAW|global)
//                         | --carmen CARMEN.log.gz | --sim WORLD.yaml [--mismatch ADDED,REMOVED] [--scans N]) [--seed S]
//            [--json FILE] [--samples-csv FILE] [--tum-est FILE] [--tum-ref FILE] [--global-every S]
//            [--effective-beams N] [--view-cell M] [--view-memory N] [--confirm-weight W] [--look-alike-window N]
//            [--look-alike-margin S] [--look-alike-floor R] [--reverse-scans 1] [--mount-error DX,DY] [--global-bench N]
//            [--max-search-nodes N] [--odometry-from A.log.gz,B.log.gz] [--odom-alpha-rot-rot A] [--odom-alpha-rot-trans A]
//            [--odom-alpha-trans-trans A] [--odom-alpha-trans-rot A] [--max-unrepresented U] [--recovery-share S]
//            [--lost-explained E] [--recovery-cooldown N]
// --reference: t_s, x_m, y_m[, yaw_rad] of the base in the map (--time-offset added to t_s to give the
// log's stamps); --start: no reference exists, the laser's track matched scan by scan from this pose
// (`global`: the mode of the first scan's global localization, which must weigh above 0.9) is the
// reference. The log's header gives the laser's mount (base->laser). --carmen: a CARMEN log with
// corrected poses, its first half the map, its second half the run (paper/whole_run.h, splitCarmenLog).
// A CARMEN log without raw odometry (orebro's: paper/carmen_odometry.h) is refused unless
// --odometry-from A.log.gz,B.log.gz names logs with raw odometry, whose errors its run borrows
// (drawn with --seed).
// --sim: the package's simulator driving in the world with --mismatch objects added and removed per
// 100 m² of free space (core/sim/map_mismatch.h), tracked on the world's own map (simulateRun).
// --global-bench N: N scans of the run (where the map holds the reference) globally localised at 1 and 2
// threads, timed (make bench's global_hypotheses_<name>_* keys), instead of the run.
// --reverse-scans 1: every scan's ranges reversed, as an upside-down laser gives them to a node told
// it is upright (the mount alarm's control, belief_tracker.h). --mount-error DX,DY: the laser model
// declares the laser DX, DY [m] (base frame) from where it is, as a wrong tf does (the other control).
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "da_bsp_planner/core/inference/track_report.h"
#include "da_bsp_planner/core/world/world.h"
#include "da_bsp_planner/paper/carmen_log.h"
#include "da_bsp_planner/paper/carmen_odometry.h"
#include "da_bsp_planner/paper/whole_run.h"

namespace {

// The process's peak resident memory so far [MB] (the map, the grids, the log, the tracker).
double peakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // kB on Linux
}

using namespace da_bsp;

Pose2 parsePose(const std::string& s, const std::string& flag) {
  Pose2 p;
  char c1 = 0, c2 = 0;
  std::stringstream in(s);
  if (!(in >> p.x >> c1 >> p.y >> c2 >> p.yaw) || c1 != ',' || c2 != ',')
    throw std::invalid_argument(flag + " takes X,Y,YAW (got '" + s + "')");
  return p;
}

const char* stateName(LocalizationState s) {
  return toString(s);
}

void writeTum(const std::string& path, const WholeRun& run, bool reference) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out.setf(std::ios::fixed);
  out.precision(6);
  for (const RunSample& r : run.samples) {
    if (!r.scored) continue;
    const Pose2& p = reference ? r.truth : r.reported;
    out << r.t << ' ' << p.x << ' ' << p.y << " 0 0 0 " << std::sin(p.yaw / 2) << ' ' << std::cos(p.yaw / 2) << '\n';
  }
}

// The tracker's options a sweep sets, each a flag named after the node's parameter (view_cell:
// --view-cell); the rest of BeliefTrackerOptions keeps the node's defaults.
const std::pair<const char*, double BeliefTrackerOptions::*> kTrackerNumbers[] = {
    {"--confirm-weight", &BeliefTrackerOptions::confirm_weight},
    {"--view-cell", &BeliefTrackerOptions::view_cell},
    {"--look-alike-margin", &BeliefTrackerOptions::look_alike_margin},
    {"--look-alike-floor", &BeliefTrackerOptions::look_alike_floor},
    {"--max-unrepresented", &BeliefTrackerOptions::max_unrepresented},
    {"--recovery-share", &BeliefTrackerOptions::recovery_share},
    {"--lost-explained", &BeliefTrackerOptions::lost_explained},
};
// The motion model's odometry noise, named after the node's parameters (odom_alpha_rot_trans:
// --odom-alpha-rot-trans): a robot's odometry is as good as its own, not as the node's defaults.
const std::pair<const char*, double Se2MotionOptions::*> kMotionNumbers[] = {
    {"--odom-alpha-rot-rot", &Se2MotionOptions::odom_alpha_rot_rot},
    {"--odom-alpha-rot-trans", &Se2MotionOptions::odom_alpha_rot_trans},
    {"--odom-alpha-trans-trans", &Se2MotionOptions::odom_alpha_trans_trans},
    {"--odom-alpha-trans-rot", &Se2MotionOptions::odom_alpha_trans_rot},
};
const std::pair<const char*, int BeliefTrackerOptions::*> kTrackerCounts[] = {
    {"--view-memory", &BeliefTrackerOptions::view_memory},
    {"--look-alike-window", &BeliefTrackerOptions::look_alike_window},
    {"--recovery-cooldown", &BeliefTrackerOptions::recovery_cooldown},
};

// `v`, all of it, as a finite number (integer: whole and within 1e9); throws naming `flag` otherwise.
double flagValue(const std::string& flag, const std::string& v, bool integer) {
  std::size_t used = 0;
  double x = std::nan("");
  try {
    x = std::stod(v, &used);
  } catch (const std::exception&) {
  }
  if (used != v.size() || !std::isfinite(x) || (integer && (x != std::floor(x) || std::abs(x) > 1e9)))
    throw std::invalid_argument(flag + " takes " + (integer ? "an integer" : "a number") + " (got '" + v + "')");
  return x;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))];
}

// --global-bench: make bench's keys, global_hypotheses_<name>_{p50,p90}_s at 2 threads (the node's)
// and _1thread_{p50,p90}_s, with what was searched.
void reportGlobalBench(const std::string& name, const GlobalBench& b, const std::string& json_path) {
  const std::string key = "global_hypotheses_" + name;
  std::ostringstream json;
  json << "{";
  const char* sep = "";
  for (std::size_t t = 0; t < b.threads.size(); ++t) {
    const std::string k = key + (b.threads[t] == 2 ? std::string() : "_" + std::to_string(b.threads[t]) + "thread");
    const double p50 = percentile(b.seconds[t], 0.5), p90 = percentile(b.seconds[t], 0.9);
    std::printf("realdata %s: global localization on %d thread(s), %zu scans: p50 %.3f s, p90 %.3f s\n", name.c_str(),
                b.threads[t], b.seconds[t].size(), p50, p90);
    json << sep << "\n  \"" << k << "_p50_s\": " << p50 << ",\n  \"" << k << "_p90_s\": " << p90;
    sep = ",";
  }
  const double searched = b.lattice_seconds + b.refine_seconds;
  const double lattice_share = searched > 0.0 ? b.lattice_seconds / searched : 0.0;
  const double returns = b.scans ? static_cast<double>(b.returns) / b.scans : 0.0;
  std::printf(
      "realdata %s: truth among the hypotheses in %zu of %zu, %zu out of their node budget, %.0f%% of the time in the "
      "lattice's branch and bound (the rest refining and weighing), %.0f returns per scan\n",
      name.c_str(), b.truth_held, b.scans, b.incomplete, 100.0 * lattice_share, returns);
  json << sep << "\n  \"" << key << "_scans\": " << b.scans << ",\n  \"" << key << "_truth_held\": " << b.truth_held << ",\n  \""
       << key << "_incomplete\": " << b.incomplete << ",\n  \"" << key << "_lattice_share\": " << lattice_share << ",\n  \""
       << key << "_returns\": " << returns << "\n}\n";
  if (!json_path.empty()) std::ofstream(json_path) << json.str();
}

}  // namespace

int main(int argc, char** argv) {
  std::string odometry_from;  // --odometry-from: CARMEN logs whose raw odometry's errors a log without it borrows
  std::string carmen_path, sim_path, log_path, world_path, name, reference_path, json_path, samples_path, tum_est, tum_ref, start;
  double time_offset = 0.0, effective_beams = std::nan(""), unmapped_hit_share = std::nan("");
  bool reverse_scans = false;
  std::string mount_error;       // --mount-error DX,DY
  std::size_t global_bench = 0;  // --global-bench N: time N scans' global localizations instead of the run
  WholeRunOptions wo;
  BeliefTrackerOptions tracker_options;  // the node's defaults
  SimulatedRunOptions sim_options;
  Se2MotionOptions motion_options;  // the node's defaults
  try {
    for (int k = 1; k < argc; ++k) {
      const std::string a = argv[k];
      if (a == "--help" || a == "-h") {
        std::cout << "usage: realdata --name NAME (--log LOG --world WORLD.yaml (--reference CSV [--time-offset S] | "
                     "--start X,Y,YAW|global) | --carmen CARMEN.log.gz | --sim WORLD.yaml [--mismatch A,R] [--scans N] [--seed "
                     "S]) [--json FILE] [--samples-csv FILE] [--tum-est FILE] "
                     "[--tum-ref FILE] "
                     "[--global-every S] [--effective-beams N] [--unmapped-hit-share U] [--view-cell M] [--view-memory N] "
                     "[--confirm-weight W] "
                     "[--look-alike-window N] [--look-alike-margin S] [--look-alike-floor R] [--max-unrepresented U] "
                     "[--recovery-share S] "
                     "[--lost-explained E] [--recovery-cooldown N] [--reverse-scans 1] [--mount-error "
                     "DX,DY] [--global-bench N] [--max-search-nodes N] [--odometry-from A.log.gz,B.log.gz] [--odom-alpha-rot-rot "
                     "A] [--odom-alpha-rot-trans A] "
                     "[--odom-alpha-trans-trans A] [--odom-alpha-trans-rot A]\n";
        return 0;
      }
      if (k + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      const std::string v = argv[++k];
      if (a == "--carmen")
        carmen_path = v;
      else if (a == "--sim")
        sim_path = v;
      else if (a == "--odometry-from")
        odometry_from = v;
      else if (a == "--scans")
        sim_options.scans = std::stoi(v);
      else if (a == "--seed")
        sim_options.seed = std::stoull(v);
      else if (a == "--mismatch") {
        char comma = 0;
        std::stringstream in(v);
        if (!(in >> sim_options.mismatch.added_per_100m2 >> comma >> sim_options.mismatch.removed_per_100m2) || comma != ',')
          throw std::invalid_argument("--mismatch takes ADDED,REMOVED per 100 m2 (got '" + v + "')");
      } else if (a == "--log")
        log_path = v;
      else if (a == "--world")
        world_path = v;
      else if (a == "--name")
        name = v;
      else if (a == "--reference")
        reference_path = v;
      else if (a == "--time-offset")
        time_offset = std::stod(v);
      else if (a == "--start")
        start = v;
      else if (a == "--json")
        json_path = v;
      else if (a == "--samples-csv")
        samples_path = v;
      else if (a == "--tum-est")
        tum_est = v;
      else if (a == "--tum-ref")
        tum_ref = v;
      else if (a == "--global-every")
        wo.global_every = std::stod(v);
      else if (a == "--effective-beams")
        effective_beams = std::stod(v);
      else if (a == "--unmapped-hit-share")
        unmapped_hit_share = flagValue(a, v, false);
      else if (a == "--max-search-nodes")  // the global search's node budget (GlobalSearchOptions)
        tracker_options.global.max_search_nodes = static_cast<long>(flagValue(a, v, true));
      else if (a == "--global-bench")
        global_bench = static_cast<std::size_t>(flagValue(a, v, true));
      else if (a == "--reverse-scans")
        reverse_scans = flagValue(a, v, true) != 0.0;
      else if (a == "--mount-error")
        mount_error = v;
      else if (const auto d = std::find_if(std::begin(kTrackerNumbers), std::end(kTrackerNumbers),
                                           [&a](const auto& f) { return a == f.first; });
               d != std::end(kTrackerNumbers))
        tracker_options.*(d->second) = flagValue(a, v, false);
      else if (const auto m = std::find_if(std::begin(kMotionNumbers), std::end(kMotionNumbers),
                                           [&a](const auto& f) { return a == f.first; });
               m != std::end(kMotionNumbers))
        motion_options.*(m->second) = flagValue(a, v, false);
      else if (const auto i = std::find_if(std::begin(kTrackerCounts), std::end(kTrackerCounts),
                                           [&a](const auto& f) { return a == f.first; });
               i != std::end(kTrackerCounts))
        tracker_options.*(i->second) = static_cast<int>(flagValue(a, v, true));
      else
        throw std::invalid_argument("unknown option " + a);
    }
    const bool carmen = !carmen_path.empty(), simulated = !sim_path.empty();
    if (name.empty() || (carmen || simulated ? !log_path.empty() || !world_path.empty() || (carmen && simulated)
                                             : log_path.empty() || world_path.empty() || reference_path.empty() == start.empty()))
      throw std::invalid_argument(
          "--name and either --carmen, --sim, or --log, --world and one of --reference, --start are required");

    std::vector<CarmenScan> log;
    World world;
    ReferenceTrack reference;
    Pose2 base_to_laser;  // the reference's frame to the laser's
    double range_max = 8.0;
    Pose2 mount;  // the model's base->laser
    LaserScan layout;
    if (simulated) {  // the simulator in a world that is not its map
      world = loadWorld(sim_path);
      SimulatedRun r = simulateRun(world, sim_options);
      std::printf("realdata %s: simulated %zu scans, %zu objects added to the map's world, %zu removed\n", name.c_str(),
                  r.log.size(), r.added, r.removed);
      log = std::move(r.log);
      reference = std::move(r.reference);
      mount = r.base_to_laser;
      layout = r.layout;
    } else if (carmen) {  // the building's map from the log's first half, the run its second half
      std::vector<CarmenScan> whole = readCarmenLog(carmen_path);
      const double still = stillOdometryShare(whole);
      if (still > 0.5) {  // the log's odometry echoes its corrected poses: a run on it stands still
        if (odometry_from.empty())
          throw std::runtime_error(carmen_path + ": " + std::to_string(static_cast<int>(std::lround(100 * still))) +
                                   "% of its moving scans have a zero odometry increment (no raw odometry); give "
                                   "--odometry-from with logs that have it");
        std::vector<OdometryError> errors;
        std::stringstream paths(odometry_from);
        for (std::string path; std::getline(paths, path, ',');) {
          const std::vector<CarmenScan> other = readCarmenLog(path);
          if (stillOdometryShare(other) > 0.5) throw std::runtime_error(path + ": --odometry-from log has no raw odometry");
          const std::vector<OdometryError> e = odometryErrors(other);
          errors.insert(errors.end(), e.begin(), e.end());
        }
        borrowOdometry(whole, errors, sim_options.seed);
        std::printf(
            "realdata %s: no raw odometry (%.0f%% of moving scans still); each increment has the error of one of "
            "%zu increments of %s\n",
            name.c_str(), 100 * still, errors.size(), odometry_from.c_str());
      }
      CarmenBuilding b = splitCarmenLog(whole, name);
      world = std::move(b.world);
      log = std::move(b.run);
      reference = std::move(b.reference);
    } else {
      std::ifstream head(log_path);
      std::string hash, key;
      CarmenOptions co;
      if (!(head >> hash >> key >> co.fov) || key != "fov")
        throw std::runtime_error(log_path + ": not a bag_to_carmen log (run scripts/bag_to_carmen)");
      int beams = 0;
      head >> key >> co.range_min >> key >> co.range_max >> key >> beams >> key;
      if (key == "mount") head >> base_to_laser.x >> base_to_laser.y >> base_to_laser.yaw;
      log = readCarmenLog(log_path, co);
      world = loadWorld(world_path);
      range_max = co.range_max;
    }
    if (log.empty()) throw std::runtime_error(name + ": no scans");
    if (reverse_scans)
      for (CarmenScan& s : log) std::reverse(s.scan.ranges.begin(), s.scan.ranges.end());
    if (!mount_error.empty()) {
      const Pose2 e = parsePose(mount_error + ",0", "--mount-error");
      mount = Pose2{mount.x + e.x, mount.y + e.y, mount.yaw};
    }
    LaserModelOptions lo;  // the node's defaults (config/da_bsp_planner.yaml), with this laser's range
    lo.beams.laser_range_max = range_max;
    if (!std::isnan(effective_beams)) lo.beams.effective_beams = effective_beams;
    if (!std::isnan(unmapped_hit_share)) lo.beams.unmapped_hit_share = unmapped_hit_share;
    const LaserModel model(world, mount, simulated ? layout : log.front().scan, lo);
    const SceneEvents events(world);
    motion_options.validate();
    const Se2MotionModel motion{motion_options};
    if (!reference_path.empty()) {
      reference = readReferenceCsv(reference_path, time_offset);
    } else if (!carmen && !simulated) {
      Pose2 from;
      if (start == "global") {  // the first scan's global localization's mode, when it is sure
        // The search's own weights: the ambiguity floor would hold the look-alikes one scan cannot
        // rule out, and the reference needs the place this scan fits best.
        BeliefTrackerOptions search_only = tracker_options;
        search_only.look_alike_window = 0;
        BeliefTracker first(events, motion, search_only);
        first.requestGlobalLocalization();
        first.onScan(model, log.front().scan, log.front().odometry);
        TrackReporter once;
        if (!first.hasBelief()) throw std::runtime_error("--start global: the first scan's global localization found nothing");
        const TrackReport r = once.report(first);
        if (!(r.pose.weight > 0.9))
          throw std::runtime_error("--start global: the first scan's global localization has no mode above 0.9 (mode at " +
                                   std::to_string(r.pose.mean[0]) + ", " + std::to_string(r.pose.mean[1]) + ", " +
                                   std::to_string(r.pose.mean[2]) + " with weight " + std::to_string(r.pose.weight) +
                                   "); give --start X,Y,YAW");
        from = Pose2::fromVector(r.pose.mean);
        std::printf("realdata %s: reference from the first scan's global localization at (%.3f, %.3f, %.3f)\n", name.c_str(),
                    from.x, from.y, from.yaw);
      } else {
        from = parsePose(start, "--start");
      }
      reference = matchedTrack(model, log, from);
      base_to_laser = Pose2{};  // the matched track is the laser's
    }
    if (global_bench > 0) {
      reportGlobalBench(
          name,
          benchGlobalLocalization(model, events, tracker_options.global, log, reference, base_to_laser, global_bench, {1, 2}, wo),
          json_path);
      return 0;
    }
    const WholeRun run =
        runWholeLog(model, events, motion, tracker_options, PoseReportOptions(), log, reference, base_to_laser, wo);
    const WholeRunSummary& s = run.summary;
    std::printf(
        "realdata %s: %zu belief messages, confidently wrong %zu (%zu of %zu after %.0f s), the truth dropped %zu (%zu after; "
        "pruned on the "
        "map %zu, %zu after), "
        "hijacks %zu, recoveries %zu, mount suspect %zu; "
        "localized %.1f s, ambiguous %.1f s, lost %.1f s; APE rmse %.3f m (localized %.3f m), median %.3f, max %.3f; "
        "global every %.0f s: right %zu, confidently wrong %zu, ambiguous %zu, truth held %zu, %.2f / %.2f s p50 / p90; off the "
        "map %zu messages (%zu above 0.9), %zu "
        "global; tracking CPU %.2f s, a scan's step p50 %.2f ms, p99 %.2f ms\n",
        name.c_str(), s.messages, s.confident_wrong, s.confident_wrong_after_settle, s.messages_after_settle, wo.settle,
        s.truth_dropped, s.truth_dropped_after_settle, s.truth_pruned, s.truth_pruned_after_settle, s.hijacks, s.recoveries,
        s.mount_suspect, s.seconds_localized, s.seconds_ambiguous, s.seconds_lost, s.ape_rmse, s.ape_rmse_localized, s.ape_median,
        s.ape_max, wo.global_every, s.global_right, s.global_confident_wrong, s.global_ambiguous, s.global_truth_held,
        s.global_p50_s, s.global_p90_s, s.off_map, s.confident_wrong_off_map, s.global_off_map, s.cpu_s, s.step_p50_ms,
        s.step_p99_ms);
    if (!samples_path.empty()) {
      std::ofstream out(samples_path);
      out.precision(12);
      out << "t_s,state,x_m,y_m,yaw_rad,weight,error_m,truth_weight,other_weight,confident_wrong,hijack,components,"
             "unrepresented,updated,recovered,repeated_share,scored,truth_fit,reported_fit,nearest_m,truth_pruned\n";
      for (const RunSample& r : run.samples)
        out << r.t << ',' << stateName(r.state) << ',' << r.reported.x << ',' << r.reported.y << ',' << r.reported.yaw << ','
            << r.reported_weight << ',' << r.error << ',' << r.truth_weight << ',' << r.other_weight << ',' << r.confident_wrong
            << ',' << r.hijack << ',' << r.components << ',' << r.unrepresented << ',' << r.updated << ',' << r.recovered << ','
            << r.repeated_share << ',' << r.scored << ',' << r.truth_fit << ',' << r.reported_fit << ',' << r.nearest << ','
            << r.truth_pruned << '\n';
    }
    if (!tum_est.empty()) writeTum(tum_est, run, false);
    if (!tum_ref.empty()) writeTum(tum_ref, run, true);
    if (!json_path.empty()) {
      std::ofstream out(json_path);
      const double share =
          s.messages_after_settle ? static_cast<double>(s.confident_wrong_after_settle) / s.messages_after_settle : 0.0;
      out << "{\"log\": \"" << name << "\", \"messages\": " << s.messages << ", \"confident_wrong\": " << s.confident_wrong
          << ", \"confident_wrong_after_settle\": " << s.confident_wrong_after_settle
          << ", \"messages_after_settle\": " << s.messages_after_settle << ", \"confident_wrong_share\": " << share
          << ", \"truth_dropped\": " << s.truth_dropped << ", \"truth_dropped_after_settle\": " << s.truth_dropped_after_settle
          << ", \"truth_pruned\": " << s.truth_pruned << ", \"truth_pruned_after_settle\": " << s.truth_pruned_after_settle
          << ", \"hijacks\": " << s.hijacks << ", \"recoveries\": " << s.recoveries << ", \"mount_suspect\": " << s.mount_suspect
          << ", \"updates\": " << s.updates << ", \"seconds_localized\": " << s.seconds_localized
          << ", \"seconds_ambiguous\": " << s.seconds_ambiguous << ", \"seconds_lost\": " << s.seconds_lost
          << ", \"ape_rmse_m\": " << s.ape_rmse << ", \"ape_rmse_localized_m\": " << s.ape_rmse_localized
          << ", \"ape_median_m\": " << s.ape_median << ", \"ape_max_m\": " << s.ape_max
          << ", \"global_right\": " << s.global_right << ", \"global_confident_wrong\": " << s.global_confident_wrong
          << ", \"global_ambiguous\": " << s.global_ambiguous << ", \"global_truth_held\": " << s.global_truth_held
          << ", \"global_p50_s\": " << s.global_p50_s << ", \"global_p90_s\": " << s.global_p90_s
          << ", \"tracking_cpu_s\": " << s.cpu_s << ", \"off_map\": " << s.off_map
          << ", \"confident_wrong_off_map\": " << s.confident_wrong_off_map << ", \"global_off_map\": " << s.global_off_map
          << ", \"scans\": " << s.scans << ", \"step_p50_ms\": " << s.step_p50_ms << ", \"step_p99_ms\": " << s.step_p99_ms
          << ", \"step_max_ms\": " << s.step_max_ms << ", \"peak_rss_mb\": " << peakRssMb() << "}\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "realdata: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
