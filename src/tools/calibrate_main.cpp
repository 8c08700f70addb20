// calibrate: how honest the belief's weights are, on data where the truth is known. Per data set it
// draws global localizations and DA updates through the runtime's code (calibration_trials.h) and
// reports, per tempering (--effective-beams sets the DA update's and the global search's alike; by
// default each data set's configured pair: da_bsp_planner.yaml's effective_beams and global_effective_beams
// for the real data, simulated_laser.yaml's for the simulator), the top-label ECE, the Brier score, the confident-wrong
// count and the reliability diagram's bins (CSV, drawn by scripts/plot_calibration).
//   calibrate [--data sim,intel,olin,intel-split,csail,freiburg-101,orebro,seattle] [--olin-log F] [--trials N]
//   [--effective-beams 0,8,...] [--global-effective-beams N] [--unmapped-hit-share U] [--max-search-nodes N] [--global-dump
//   PREFIX]
//             [--see-through-tolerance M] [--root REPO] [--shared DIR]
//             [--json FILE] [--bins-csv FILE] [--sweep-csv FILE] [--seed S] [--crop FOV_DEG,RANGE_M] [--list-confident-wrong]
// Data sets: sim, the shipped worlds (four_floors, two_rooms, two_corridors, willow) with ray-cast
// 181-beam scans and 1 cm noise; intel, the Intel Research Lab log (corrected poses as the truth),
// each scan localised in a map built from the other half of the log; olin, the real robot bag on the
// Olin College floor (converted by scripts/bag_to_carmen), its truth the run as the BeliefTracker
// tracks it from the global localization of its first scan, kept where the scan fits the map; the
// buildings (intel-split, csail, freiburg-101, orebro, seattle), each CARMEN log's later half in a map
// of its first half (runBuilding).
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <future>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "da_bsp_planner/core/inference/belief_tracker.h"
#include "da_bsp_planner/core/world/world.h"
#include "da_bsp_planner/paper/calibration_trials.h"
#include "da_bsp_planner/paper/carmen_log.h"
#include "da_bsp_planner/paper/scan_map_builder.h"
#include "da_bsp_planner/paper/whole_run.h"

namespace {

using namespace da_bsp;

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

const LaserScan kSick = makeScanLayout(181, -M_PI / 2, M_PI / 2, 0.05, 8.0);

struct Result {
  Result(std::string d, double eb, double geb) : data(std::move(d)), effective_beams(eb), global_effective_beams(geb) {}
  std::string data;
  double effective_beams;         // the DA update's
  double global_effective_beams;  // the global search's
  double unmapped_hit_share = 0.0;
  CalibrationRecorder global_claims, update_claims;
  // The pooled summary is one reliability diagram over both kinds of claim: the weights a user is
  // shown either way, with its floor drawn over all of them together.
  CalibrationSummary global, update, pooled;
  std::size_t incomplete = 0;
  double search_s = 0.0;  // mean time of a global search
};

// Progress of a long run, every 10% of a data set's cases (the data sets run in parallel).
std::function<void(std::size_t, std::size_t)> progressOf(const std::string& label) {
  const auto start = std::chrono::steady_clock::now();
  auto last = std::make_shared<std::size_t>(static_cast<std::size_t>(-1));
  return [label, start, last](std::size_t done, std::size_t total) {
    const std::size_t tenth = total ? 10 * done / total : 10;
    if (tenth == *last) return;
    *last = tenth;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "calibrate: %s %zu of %zu cases (%.0f s)\n", label.c_str(), done, total, s);
  };
}

void summarize(Result& r) {
  r.global = r.global_claims.summary();
  r.update = r.update_claims.summary();
  CalibrationRecorder both = r.global_claims;
  both.merge(r.update_claims);
  r.pooled = both.summary();
}

void finish(Result& r, const TrialRecorders& rec) {
  r.global_claims = rec.global;
  r.update_claims = rec.update;
  summarize(r);
  r.incomplete = rec.global_incomplete;
  r.search_s = r.global.trials ? rec.global_seconds / r.global.trials : 0.0;
}

// The shipped worlds, `trials` cases in all.
bool g_list = false;                             // --list-confident-wrong
double g_fov = 0.0, g_range = 0.0;               // --crop FOV_DEG,RANGE: real scans as a narrower, shorter laser sees them
double g_see_through_tolerance = std::nan("");   // --see-through-tolerance M (NaN: the configured)
double g_global_effective_beams = std::nan("");  // --global-effective-beams N (NaN: as --effective-beams, or the configured)
double g_unmapped_hit_share = std::nan("");      // --unmapped-hit-share U (NaN: the configured)
void applyOverrides(LaserModelOptions& o) {
  if (!std::isnan(g_unmapped_hit_share)) o.beams.unmapped_hit_share = g_unmapped_hit_share;
  if (!std::isnan(g_see_through_tolerance)) o.beams.see_through_tolerance = g_see_through_tolerance;
  if (!std::isnan(g_global_effective_beams)) o.global_effective_beams = g_global_effective_beams;
}

long g_max_search_nodes = 0;  // --max-search-nodes N (0: the configured)
// False for a sweep's later values when --global-effective-beams fixes the global search's tempering:
// its trials would repeat the first value's (per data set, hence per thread).
thread_local bool g_global_trials = true;
std::string g_dump_prefix;  // --global-dump PREFIX
std::mutex g_dumps_mutex;
std::vector<std::unique_ptr<std::ofstream>> g_dumps;

// One data set's trials: seeded, with its progress line, the search budget as asked.
TrialOptions trialOptions(std::uint64_t seed, const std::string& label) {
  TrialOptions to;
  to.seed = seed;
  to.list_confident_wrong = g_list;
  to.progress = progressOf(label);
  to.global_localization = g_global_trials;
  if (g_max_search_nodes > 0) to.global.max_search_nodes = g_max_search_nodes;
  if (!g_dump_prefix.empty() && g_global_trials) {  // --global-dump PREFIX: PREFIX_<label>.csv
    std::string name = label;
    for (char& ch : name)
      if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-') ch = '_';
    std::lock_guard<std::mutex> lock(g_dumps_mutex);
    g_dumps.push_back(std::make_unique<std::ofstream>(g_dump_prefix + "_" + name + ".csv"));
    *g_dumps.back() << "trial,weight,x,y,yaw,floor,holds_truth,fit,complete,dropped_mass\n";
    to.global_dump = g_dumps.back().get();
  }
  return to;
}

LaserScan crop(const LaserScan& s) {
  return g_fov > 0.0 ? cropScan(s, g_fov, g_range) : s;
}

Result runSim(const std::string& root, int trials, double effective_beams, std::uint64_t seed) {
  LaserModelOptions configured = simulatedLaserOptions();
  if (!std::isnan(effective_beams)) configured.beams.effective_beams = configured.global_effective_beams = effective_beams;
  applyOverrides(configured);
  Result r("sim", configured.beams.effective_beams, configured.global_effective_beams);
  r.unmapped_hit_share = configured.beams.unmapped_hit_share;
  TrialRecorders rec;
  const std::vector<std::string> worlds = {"four_floors", "two_rooms", "two_corridors", "willow"};
  for (std::size_t w = 0; w < worlds.size(); ++w) {
    const World world = loadWorld(root + "/config/worlds/" + worlds[w] + ".yaml");
    const LaserModel model(world, Pose2{0.1, 0.0, 0.0}, kSick, configured);
    const SceneEvents events(world);
    const int n = trials / static_cast<int>(worlds.size()) + (static_cast<int>(w) < trials % static_cast<int>(worlds.size()));
    const TrialOptions to = trialOptions(seed + w, "sim " + worlds[w]);
    runTrials(model, events, simulatedCases(model, n, 0.01, 0.3, seed + 100 + w), to, rec);
  }
  finish(r, rec);
  return r;
}

// Each half of the Intel log localised in a map built from the other half.
Result runIntel(const std::string& shared, int trials, double effective_beams, std::uint64_t seed) {
  LaserModelOptions lo;
  if (!std::isnan(effective_beams)) lo.beams.effective_beams = lo.global_effective_beams = effective_beams;
  applyOverrides(lo);
  Result r("intel", lo.beams.effective_beams, lo.global_effective_beams);
  r.unmapped_hit_share = lo.beams.unmapped_hit_share;
  const std::vector<CarmenScan> log = readCarmenLog(shared + "/recordings/intel-corrected.log.gz");
  TrialRecorders rec;
  for (int half = 0; half < 2; ++half) {
    std::vector<PosedScan> mapped;
    std::vector<TrialCase> cases;
    for (std::size_t k = 0; k < log.size(); ++k) {
      if (static_cast<int>(k % 2) != half)
        mapped.push_back({log[k].pose, log[k].scan});
      else
        cases.push_back({log[k].pose, 0, crop(log[k].scan)});
    }
    cases = evenlyAtMost(cases, static_cast<std::size_t>(trials / 2 + (half < trials % 2)));
    World world;
    ScanMapOptions mo;
    mo.max_range = 20.0;
    addFloor(world, "intel", 0.0, buildScanMap(mapped, mo), 2.0);
    partitionScenes(world, 4.0);
    lo.beams.laser_range_max = g_fov > 0.0 ? g_range : 50.0;  // the log's laser
    const LaserModel model(world, Pose2{}, crop(log.front().scan), lo);
    const SceneEvents events(world);
    const TrialOptions to = trialOptions(seed + half, "intel half " + std::to_string(half + 1));
    runTrials(model, events, cases, to, rec);
  }
  finish(r, rec);
  return r;
}

// A CARMEN building (intel, csail, freiburg-101, orebro, seattle): the map from the log's first half,
// the cases the second half's scans that the map holds (paper/whole_run.h, splitCarmenLog; never
// interleaved scans of one pass, whose map would have seen the test scan's own returns a second before).
Result runBuilding(const std::string& shared, const std::string& name, int trials, double effective_beams, std::uint64_t seed) {
  LaserModelOptions lo;
  if (!std::isnan(effective_beams)) lo.beams.effective_beams = lo.global_effective_beams = effective_beams;
  applyOverrides(lo);
  Result r(name, lo.beams.effective_beams, lo.global_effective_beams);
  r.unmapped_hit_share = lo.beams.unmapped_hit_share;
  const CarmenBuilding b = splitCarmenLog(readCarmenLog(shared + "/recordings/" + name + "-corrected.log.gz"), name, 0.5,
                                          g_fov > 0.0 ? g_fov : M_PI, g_fov > 0.0 ? g_range : 8.0);
  lo.beams.laser_range_max = g_fov > 0.0 ? g_range : 8.0;
  const LaserModel model(b.world, Pose2{}, b.run.front().scan, lo);
  const SceneEvents events(b.world);
  std::vector<TrialCase> held;
  for (const CarmenScan& s : b.run)
    if (scanFit(model, s.scan, s.pose) >= 0.5) held.push_back({s.pose, 0, s.scan});
  const std::vector<TrialCase> cases = evenlyAtMost(held, static_cast<std::size_t>(trials));
  std::fprintf(stderr, "%s: %zu of %zu scans of the second half held by the map of the first; %zu trials\n", name.c_str(),
               held.size(), b.run.size(), cases.size());
  TrialRecorders rec;
  const TrialOptions to = trialOptions(seed, name);
  runTrials(model, events, cases, to, rec);
  finish(r, rec);
  return r;
}

// The Olin bag's scans, at the poses the tracker gives them.
Result runOlin(const std::string& root, const std::string& log_path, int trials, double effective_beams, std::uint64_t seed) {
  Result r("olin", 0.0, 0.0);
  std::ifstream head(log_path);
  std::string hash, key;
  CarmenOptions co;
  if (!(head >> hash >> key >> co.fov) || key != "fov")
    throw std::runtime_error(log_path + ": not a bag_to_carmen log (run scripts/bag_to_carmen)");
  head >> key >> co.range_min >> key >> co.range_max;
  const std::vector<CarmenScan> log = readCarmenLog(log_path, co);
  const World world = loadWorld(root + "/config/worlds/mac_1st_floor.yaml");
  // The truth comes from tracking the whole scans with the configured model, whatever is swept.
  LaserModelOptions lo;
  lo.beams.laser_range_max = co.range_max;
  const LaserModel model(world, Pose2{}, log.front().scan, lo);
  LaserModelOptions trial = lo;
  if (!std::isnan(effective_beams)) trial.beams.effective_beams = trial.global_effective_beams = effective_beams;
  applyOverrides(trial);
  r.effective_beams = trial.beams.effective_beams;
  r.global_effective_beams = trial.global_effective_beams;
  r.unmapped_hit_share = trial.beams.unmapped_hit_share;
  if (g_fov > 0.0) trial.beams.laser_range_max = g_range;
  const LaserModel trial_model(world, Pose2{}, crop(log.front().scan), trial);
  const SceneEvents events(world);
  const Se2MotionModel motion{Se2MotionOptions()};
  // The tracker updates every 0.2 m or 0.2 rad, as the node does. A case is a scan it updated on (its
  // truth the update's pose): between updates the robot stands or creeps and its scans are near-copies
  // of the last (354 scans, 47 updates), which as cases would count one view many times.
  BeliefTracker tracker(events, motion, BeliefTrackerOptions());
  tracker.requestGlobalLocalization();
  std::vector<TrialCase> tracked;
  int recoveries = 0, lost = 0, updates = 0;
  double fit = 0.0, last_fit = 0.0;
  for (const CarmenScan& s : log) {
    const TrackStep step = tracker.onScan(model, s.scan, s.odometry);
    recoveries += step.recovered;
    lost += tracker.lost();
    if (step.updated) {
      ++updates;
      fit += step.scan_fit;
      last_fit = step.scan_fit;
    }
    if (!step.updated || !tracker.hasBelief() || !tracker.odomAtUpdate() || last_fit < 0.7) continue;
    const Pose2 at_update = Pose2::fromVector(heaviest(tracker.belief()).mean);
    tracked.push_back({compose(at_update, between(*tracker.odomAtUpdate(), s.odometry)), 0, crop(s.scan)});
  }
  fit /= std::max(1, updates);
  std::fprintf(stderr,
               "olin: %d updates, scan_fit mean %.3f; %zu of %zu scans kept as cases (updates with scan_fit >= 0.7); "
               "lost on %d scans, %d recoveries\n",
               updates, fit, tracked.size(), log.size(), lost, recoveries);
  const std::vector<TrialCase> cases = evenlyAtMost(tracked, static_cast<std::size_t>(trials));
  TrialRecorders rec;
  const TrialOptions to = trialOptions(seed, "olin");
  runTrials(trial_model, events, cases, to, rec);
  finish(r, rec);
  return r;
}

void print(const Result& r, const char* kind, const CalibrationSummary& s) {
  std::printf(
      "%-6s %-7s n_eff %5.1f  trials %4zu  right %4zu  truth missing %4zu  confident wrong %3zu  ECE %.3f (floor %.3f, "
      "p95 %.3f)  Brier %.3f  weight on truth %.3f",
      r.data.c_str(), kind, std::string(kind) == "global" ? r.global_effective_beams : r.effective_beams, s.trials, s.right,
      s.truth_missing, s.confident_wrong, s.ece, s.ece_floor, s.ece_floor_p95, s.brier, s.mean_weight_on_truth);
  if (std::string(kind) == "global") std::printf("  incomplete %zu  %.3f s/search", r.incomplete, r.search_s);
  std::printf("\n");
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = "sim,intel,olin", root = ".", shared, json_path, bins_path, sweep_path, sweep,
              olin_log = "build/calib/olin.log";
  int trials = 500;
  std::uint64_t seed = 1;
  for (int a = 1; a < argc; ++a) {
    const std::string k = argv[a];
    if (k == "--list-confident-wrong") {
      g_list = true;
      continue;
    }
    if (k == "--help" || k == "-h" || a + 1 >= argc) {
      std::cerr << "usage: calibrate [--data sim,intel,olin,intel-split,csail,freiburg-101,orebro,seattle] [--olin-log FILE] "
                   "[--trials N] [--effective-beams 0,8,...] [--root REPO]\n"
                   "                 [--global-effective-beams N] [--unmapped-hit-share U] [--see-through-tolerance M] "
                   "[--max-search-nodes N] "
                   "[--global-dump PREFIX]\n"
                   "                 [--shared DIR] [--json FILE] [--bins-csv FILE] [--sweep-csv FILE] [--seed S]\n"
                   "                 [--crop FOV_DEG,RANGE_M] [--list-confident-wrong]\n";
      return k == "--help" || k == "-h" ? 0 : 2;
    }
    const std::string v = argv[++a];
    if (k == "--data")
      data = v;
    else if (k == "--trials")
      trials = std::stoi(v);
    else if (k == "--effective-beams")
      sweep = v;
    else if (k == "--root")
      root = v;
    else if (k == "--shared")
      shared = v;
    else if (k == "--json")
      json_path = v;
    else if (k == "--bins-csv")
      bins_path = v;
    else if (k == "--sweep-csv")
      sweep_path = v;
    else if (k == "--seed")
      seed = std::stoull(v);
    else if (k == "--olin-log")
      olin_log = v;
    else if (k == "--see-through-tolerance")
      g_see_through_tolerance = std::stod(v);
    else if (k == "--unmapped-hit-share")
      g_unmapped_hit_share = std::stod(v);
    else if (k == "--global-effective-beams")
      g_global_effective_beams = std::stod(v);
    else if (k == "--max-search-nodes")
      g_max_search_nodes = std::stol(v);
    else if (k == "--global-dump")
      g_dump_prefix = v;
    else if (k == "--crop") {
      const auto parts = split(v);
      if (parts.size() != 2) {
        std::cerr << "calibrate: --crop takes FOV_DEG,RANGE_M\n";
        return 2;
      }
      g_fov = std::stod(parts[0]) * M_PI / 180.0;
      g_range = std::stod(parts[1]);
    } else {
      std::cerr << "calibrate: unknown option " << k << "\n";
      return 2;
    }
  }
  if (shared.empty()) shared = std::getenv("DA_BSP_SHARED_DATA") ? std::getenv("DA_BSP_SHARED_DATA") : root + "/../shared/data";
  std::vector<double> beams;
  for (const std::string& b : split(sweep)) beams.push_back(std::stod(b));
  if (beams.empty()) beams.push_back(std::nan(""));  // each data set's configured tempering

  // The data sets run side by side (one per core); each sweeps the temperings in turn.
  std::vector<std::future<std::vector<Result>>> jobs;
  for (const std::string& d : split(data)) {
    const bool building = d == "csail" || d == "freiburg-101" || d == "orebro" || d == "seattle" || d == "intel-split";
    if (d != "sim" && d != "intel" && d != "olin" && !building) {
      std::cerr << "calibrate: unknown data set '" << d
                << "' (sim, intel, olin; the buildings intel-split, csail, freiburg-101, orebro, seattle)\n";
      return 2;
    }
    jobs.push_back(std::async(std::launch::async, [=] {
      std::vector<Result> out;
      for (double b : beams) {
        g_global_trials = out.empty() || std::isnan(g_global_effective_beams);
        out.push_back(building       ? runBuilding(shared, d == "intel-split" ? "intel" : d, trials, b, seed)
                      : d == "sim"   ? runSim(root, trials, b, seed)
                      : d == "intel" ? runIntel(shared, trials, b, seed)
                                     : runOlin(root, olin_log, trials, b, seed));
        if (d == "intel-split") out.back().data = d;
        if (!g_global_trials) {
          out.back().global_claims = out.front().global_claims;
          summarize(out.back());
          out.back().incomplete = out.front().incomplete;
          out.back().search_s = out.front().search_s;
        }
        print(out.back(), "global", out.back().global);
        print(out.back(), "update", out.back().update);
        print(out.back(), "pooled", out.back().pooled);
      }
      return out;
    }));
  }
  std::vector<Result> results;
  try {
    for (auto& j : jobs)
      for (Result& r : j.get()) results.push_back(std::move(r));
  } catch (const std::exception& e) {
    std::cerr << "calibrate: " << e.what() << "\n";
    return 1;
  }
  if (!sweep_path.empty()) {  // one row per data set, kind and tempering (scripts/dev/lobo.py reads it)
    std::ofstream out(sweep_path);
    out << "data,kind,effective_beams,unmapped_hit_share,trials,right,confident_wrong,ece,brier,ece_floor,ece_floor_p95\n";
    for (const Result& r : results)
      for (const auto& [kind, s] :
           {std::pair<const char*, const CalibrationSummary*>{"global", &r.global}, {"update", &r.update}, {"pooled", &r.pooled}})
        out << r.data << "," << kind << "," << (std::string(kind) == "global" ? r.global_effective_beams : r.effective_beams)
            << "," << r.unmapped_hit_share << "," << s->trials << "," << s->right << "," << s->confident_wrong << "," << s->ece
            << "," << s->brier << "," << s->ece_floor << "," << s->ece_floor_p95 << "\n";
  }
  if (!bins_path.empty()) {
    std::ofstream out(bins_path);
    out << "data,kind,effective_beams,lo,hi,count,mean_confidence,frequency\n";
    for (const Result& r : results)
      for (const auto& [kind, s] :
           {std::pair<const char*, const CalibrationSummary*>{"global", &r.global}, {"update", &r.update}})
        for (const ReliabilityBin& b : s->bins)
          out << r.data << "," << kind << "," << (std::string(kind) == "global" ? r.global_effective_beams : r.effective_beams)
              << "," << b.lo << "," << b.hi << "," << b.count << "," << b.mean_confidence << "," << b.frequency << "\n";
  }
  if (!json_path.empty()) {
    // Flat keys for make bench, at the first tempering given (the configured one by default).
    std::ofstream out(json_path);
    out << "{";
    bool first = true;
    std::map<std::string, bool> seen;
    for (const Result& r : results) {
      if (seen[r.data]) continue;
      seen[r.data] = true;
      auto key = [&](const std::string& k, double v) {
        out << (first ? "" : ",") << "\n  \"" << k << "\": " << v;
        first = false;
      };
      key("calibration_ece_" + r.data, r.pooled.ece);
      key("calibration_ece_gl_" + r.data, r.global.ece);
      key("calibration_ece_update_" + r.data, r.update.ece);
      key("calibration_ece_floor_" + r.data, r.pooled.ece_floor);
      key("calibration_ece_floor_p95_" + r.data, r.pooled.ece_floor_p95);
      key("calibration_brier_" + r.data, r.pooled.brier);
      key("confident_wrong_gl_" + r.data, static_cast<double>(r.global.confident_wrong));
      key("confident_wrong_update_" + r.data, static_cast<double>(r.update.confident_wrong));
      key("calibration_trials_gl_" + r.data, static_cast<double>(r.global.trials));
    }
    std::size_t confident_wrong_gl = 0;
    for (const auto& [d, done] : seen) {
      (void)done;
      for (const Result& r : results)
        if (r.data == d) {
          confident_wrong_gl += r.global.confident_wrong;
          break;
        }
    }
    out << (first ? "" : ",") << "\n  \"confident_wrong_gl\": " << confident_wrong_gl;
    out << "\n}\n";
  }
  return 0;
}
