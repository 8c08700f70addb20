// active_loc: active global localization, closed loop in the simulator (paper/active_localization.h),
// from random free start poses with no belief, per world and policy. Writes one CSV row per run and,
// with --trajectories, the true poses of every run; scripts/plot_active_localization makes the report.
//   active_loc --world W [--policies da_h2,da,random,ml,point] [--starts N] [--max-steps K] [--samples M]
//              [--range R] [--seed S] [--root REPO] [--only RUN --verbose 1] --csv FILE [--trajectories FILE]
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "da_bsp_planner/core/belief/belief_io.h"
#include "da_bsp_planner/paper/active_localization.h"
#include "da_bsp_planner/paper/calibration_trials.h"

namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string t; std::getline(in, t, ',');)
    if (!t.empty()) out.push_back(t);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace da_bsp;
  std::string world_name, root = ".", csv_path, traj_path, policies_arg = "da_h2,da,random,ml,point";
  int starts = 50, max_steps = 12, samples = 10;
  int only = -1;  // run only this start (with --verbose 1: each step printed)
  bool verbose = false;
  double range = 8.0;                         // [m] the simulated laser's (181 beams over 180 degrees, as the Olin bag's SICK)
  std::string covariance_cost = "worst";      // the node's (config/da_bsp_planner.yaml)
  std::string ambiguity_cost = "kl_inverse";  // the node's
  std::uint64_t seed = 1;
  for (int a = 1; a + 1 < argc; a += 2) {
    const std::string k = argv[a], v = argv[a + 1];
    if (k == "--world")
      world_name = v;
    else if (k == "--policies")
      policies_arg = v;
    else if (k == "--starts")
      starts = std::stoi(v);
    else if (k == "--max-steps")
      max_steps = std::stoi(v);
    else if (k == "--samples")
      samples = std::stoi(v);
    else if (k == "--seed")
      seed = std::stoull(v);
    else if (k == "--range")
      range = std::stod(v);
    else if (k == "--covariance-cost")
      covariance_cost = v;
    else if (k == "--ambiguity-cost")
      ambiguity_cost = v;
    else if (k == "--only")
      only = std::stoi(v);
    else if (k == "--verbose")
      verbose = v == "1";
    else if (k == "--root")
      root = v;
    else if (k == "--csv")
      csv_path = v;
    else if (k == "--trajectories")
      traj_path = v;
    else {
      std::cerr << "unknown option " << k << "\n";
      return 2;
    }
  }
  if (world_name.empty() || csv_path.empty()) {
    std::cerr << "usage: active_loc --world W [--policies da_h2,da,random,ml,point] [--starts N] [--max-steps K]\n"
                 "                  [--samples M] [--range R] [--seed S] [--root REPO] [--only RUN --verbose 1] --csv FILE\n"
                 "                  [--covariance-cost worst|max_weight|collapsed] [--ambiguity-cost kl_inverse|mode_entropy]\n"
                 "                  [--trajectories FILE]\n";
    return 2;
  }
  try {
    std::vector<ActivePolicy> policies;
    for (const std::string& p : split(policies_arg)) policies.push_back(parseActivePolicy(p));
    const World world = loadWorld(root + "/config/worlds/" + world_name + ".yaml");
    LaserModelOptions laserOptions = simulatedLaserOptions();
    laserOptions.beams.laser_range_max = range;
    const LaserModel model(world, Pose2{0.1, 0.0, 0.0}, makeScanLayout(181, -M_PI / 2, M_PI / 2, 0.05, range), laserOptions);
    const SceneEvents events(world);
    const std::vector<Primitive> primitives = loadPrimitives(root + "/config/primitives.yaml");
    ActiveLocOptions o;
    o.tracker = simulatedTrackerOptions();  // the exact-map simulator, as its laser options
    o.max_steps = max_steps;
    o.verbose = verbose;
    o.planner.samples = samples;
    o.planner.cost.ambiguity_weight = 10.0;  // the node's (config/da_bsp_planner.yaml)
    o.planner.cost.covariance_cost = parseCovarianceCost(covariance_cost);
    o.planner.cost.ambiguity_cost = parseAmbiguityCost(ambiguity_cost);
    // The same start poses for every policy: drawn uniformly over the floors' free space, redrawn where
    // the laser sees too little to localise (mac_1st_floor's map has free space farther than 8 m from
    // any wall around the building), by the scan matcher's own bar, as test_global_search does.
    std::mt19937_64 rng(seed);
    std::vector<std::pair<Pose2, int>> poses;
    int redrawn = 0;
    for (int s = 0; s < starts; ++s) {
      const int floor = std::uniform_int_distribution<int>(0, static_cast<int>(world.floors.size()) - 1)(rng);
      Pose2 p = sampleFreePose(world, floor, rng, 0.5);
      for (int tries = 0; tries < 1000 && static_cast<int>(model.bind(model.expectedScan(p, floor))->beams().points.size()) <
                                              model.matcher().options().min_returns;
           ++tries, ++redrawn)
        p = sampleFreePose(world, floor, rng, 0.5);
      poses.push_back({p, floor});
    }
    std::fprintf(stderr, "[active_loc] %s: %d start poses, %d redrawn (their scan too empty to localise)\n", world_name.c_str(),
                 starts, redrawn);
    // A laser other than the 8 m one is part of the row's name: willow@3m.
    char label[64];
    std::snprintf(label, sizeof(label), "%s@%gm", world_name.c_str(), range);
    const std::string name = range == 8.0 ? world_name : std::string(label);
    std::ofstream csv(csv_path);
    csv << "world,policy,run,x,y,yaw,floor,hypotheses,dropped_mass,localized,success,confident_wrong,steps,path_length,time,"
           "plan_cpu_mean,plan_cpu_max,plan_cpu_steps,primitives\n";
    std::ofstream traj;
    if (!traj_path.empty()) {
      traj.open(traj_path);
      traj << "world,policy,run,k,x,y,yaw\n";
    }
    for (ActivePolicy policy : policies)
      for (int r = 0; r < starts; ++r) {
        if (only >= 0 && r != only) continue;
        const auto [start, floor] = poses[r];
        const ActiveRun run = activeLocalizationRun(model, events, primitives, policy, start, floor, o, seed * 7919 + r);
        double cpu_sum = 0.0, cpu_max = 0.0;
        for (double c : run.plan_cpu) {
          cpu_sum += c;
          cpu_max = std::max(cpu_max, c);
        }
        std::string prims, cpus;
        for (double c : run.plan_cpu) {
          char b[32];
          std::snprintf(b, sizeof(b), "%s%.4f", cpus.empty() ? "" : " ", c);
          cpus += b;
        }
        for (const std::string& p : run.primitives) prims += (prims.empty() ? "" : " ") + p;
        char line[4096];
        std::snprintf(line, sizeof(line), "%s,%s,%d,%.3f,%.3f,%.3f,%d,%zu,%.3g,%d,%d,%d,%d,%.3f,%.2f,%.4f,%.4f,%s,%s\n",
                      name.c_str(), toString(policy).c_str(), r, start.x, start.y, start.yaw, floor, run.hypotheses,
                      run.global_dropped_mass, run.localized, run.success, run.confident_wrong, run.steps, run.path_length,
                      run.time, run.plan_cpu.empty() ? 0.0 : cpu_sum / run.plan_cpu.size(), cpu_max, cpus.c_str(), prims.c_str());
        csv << line << std::flush;
        for (std::size_t k = 0; traj.is_open() && k < run.trajectory.size(); ++k)
          traj << name << "," << toString(policy) << "," << r << "," << k << "," << run.trajectory[k].x << ","
               << run.trajectory[k].y << "," << run.trajectory[k].yaw << "\n";
        std::fprintf(stderr, "[active_loc] %s %s run %d: %s in %d steps, %.1f m\n", name.c_str(), toString(policy).c_str(), r,
                     run.success           ? "localized"
                     : run.confident_wrong ? "CONFIDENTLY WRONG"
                                           : "not localized",
                     run.steps, run.path_length);
      }
  } catch (const std::exception& e) {
    std::cerr << "active_loc: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
