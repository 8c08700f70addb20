// The shipped configs document the code's defaults: every value of config/aliased_world_sim.yaml and
// config/da_bsp_planner.yaml that maps to a core Options field equals that field's default, except the
// overrides the file marks. So the defaults live in one place, and the docs cannot drift from it.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "da_bsp_planner/core/belief/pose_report.h"
#include "da_bsp_planner/core/inference/belief_tracker.h"
#include "da_bsp_planner/core/inference/input_checks.h"
#include "da_bsp_planner/core/laser/global_search.h"
#include "da_bsp_planner/core/laser/laser_model.h"
#include "da_bsp_planner/core/models/se2_motion_model.h"
#include "da_bsp_planner/core/planning/plan_request.h"
#include "da_bsp_planner/core/planning/planner.h"
#include "da_bsp_planner/core/planning/viewpoints.h"
#include "da_bsp_planner/core/sim/diff_drive_sim.h"
#include "da_bsp_planner/core/sim/map_mismatch.h"
#include "da_bsp_planner/paper/evaluation.h"
#include "laser_fixtures.h"

namespace da_bsp {
namespace {

void expectDefaults(const std::string& file, const std::map<std::string, double>& defaults,
                    const std::set<std::string>& overrides, int least_checked = 6) {
  const YAML::Node doc = YAML::LoadFile(sourcePath(file));
  int checked = 0;
  for (const auto& [name, value] : defaults) {
    ASSERT_TRUE(doc[name]) << file << " does not document " << name;
    if (overrides.count(name)) continue;
    EXPECT_DOUBLE_EQ(doc[name].as<double>(), value) << file << ": " << name;
    ++checked;
  }
  EXPECT_GE(checked, least_checked);
}

// The bounds every evaluation grades a run's end by: the C++ ones and the scripts' (grading.py) are
// this file's.
TEST(ConfigDefaults, GradingYamlHoldsTheEvaluationsBounds) {
  const GradingBounds g;
  expectDefaults("config/grading.yaml", {{"found_distance", g.found_distance}, {"wrong_distance", g.wrong_distance}}, {}, 2);
}

TEST(ConfigDefaults, SimYamlHoldsTheSimulatorDefaults) {
  const DiffDriveSimOptions o;
  const MapMismatchOptions mm;
  expectDefaults("config/aliased_world_sim.yaml",
                 {{"max_linear_speed", o.max_linear_speed},
                  {"max_angular_speed", o.max_angular_speed},
                  {"max_linear_accel", o.max_linear_accel},
                  {"max_angular_accel", o.max_angular_accel},
                  {"robot_radius", o.robot_radius},
                  {"command_timeout", o.command_timeout},
                  {"odom_alpha_rot_rot", o.odom_alpha_rot_rot},
                  {"odom_alpha_rot_trans", o.odom_alpha_rot_trans},
                  {"odom_alpha_trans_trans", o.odom_alpha_trans_trans},
                  {"odom_alpha_trans_rot", o.odom_alpha_trans_rot},
                  {"odom_scale_error", o.odom_scale_error},
                  {"odom_yaw_bias", o.odom_yaw_bias},
                  {"range_noise", o.range_noise},
                  {"seed", static_cast<double>(o.seed)},
                  {"mismatch_added_per_100m2", mm.added_per_100m2},
                  {"mismatch_removed_per_100m2", mm.removed_per_100m2},
                  {"mismatch_object_size", mm.object_size},
                  {"mismatch_seed", static_cast<double>(mm.seed)}},
                 {});
}

TEST(ConfigDefaults, PlannerYamlHoldsTheCoreDefaultsButTheMarkedOverrides) {
  const LaserModelOptions l;
  const UpdateOptions u;
  const PlannerOptions p;
  const Se2MotionOptions m;
  const GlobalSearchOptions g;
  const SceneEventsOptions e;
  const BeliefTrackerOptions t;
  const PoseReportOptions r;
  const PlanRequestLimits pl;
  const ViewpointOptions v;
  expectDefaults("config/da_bsp_planner.yaml",
                 {{"sigma_hit", l.beams.sigma_hit},
                  {"z_hit", l.beams.z_hit},
                  {"z_rand", l.beams.z_rand},
                  {"z_max", l.beams.z_max},
                  {"laser_range_max", l.beams.laser_range_max},
                  {"max_beams", static_cast<double>(l.beams.max_beams)},
                  {"see_through_margin", l.beams.see_through_margin},
                  {"see_through_tolerance", l.beams.see_through_tolerance},
                  {"effective_beams", l.beams.effective_beams},
                  {"global_effective_beams", l.global_effective_beams},
                  {"unmapped_hit_share", l.beams.unmapped_hit_share},
                  {"unknown_prior", e.unknown_prior},
                  {"occupied_prior", e.occupied_prior},
                  {"match_basin", l.match_basin},
                  {"search_step", l.search_step},
                  {"robust_scale", l.matcher.robust_scale},
                  {"max_iterations", l.matcher.max_iterations},
                  {"degenerate_sigma", l.matcher.degenerate_sigma},
                  {"min_clearance", l.min_clearance},
                  {"candidate_sigma", u.candidate_sigma},
                  {"prune_relative", u.prune_relative},
                  {"merge_gate_squared", u.merge_gate_squared},
                  {"max_components", u.max_components},
                  {"samples", p.samples},
                  {"seed", static_cast<double>(p.seed)},
                  {"threads", p.threads},
                  {"control_weight", p.cost.control_weight},
                  {"goal_weight", p.cost.goal_weight},
                  {"uncertainty_weight", p.cost.uncertainty_weight},
                  {"ambiguity_weight", p.cost.ambiguity_weight},
                  {"ambiguity_epsilon", p.cost.ambiguity_epsilon},
                  {"odom_alpha_rot_rot", m.odom_alpha_rot_rot},
                  {"odom_alpha_rot_trans", m.odom_alpha_rot_trans},
                  {"odom_alpha_trans_trans", m.odom_alpha_trans_trans},
                  {"odom_alpha_trans_rot", m.odom_alpha_trans_rot},
                  {"global_hypotheses", g.global_hypotheses},
                  {"global_evidence_ratio", g.global_evidence_ratio},
                  {"update_min_d", t.update_min_d},
                  {"update_min_a", t.update_min_a},
                  {"fit_distance", t.fit_distance},
                  {"explained_smoothing", t.explained_smoothing},
                  {"lost_explained", t.lost_explained},
                  {"explained_slow_smoothing", t.explained_slow_smoothing},
                  {"explained_drop", t.explained_drop},
                  {"recovery_share", t.recovery_share},
                  {"max_unrepresented", t.max_unrepresented},
                  {"recovery_cooldown", t.recovery_cooldown},
                  {"mount_alarm_recoveries", t.mount_alarm_recoveries},
                  {"mount_alarm_window", t.mount_alarm_window},
                  {"view_cell", t.view_cell},
                  {"view_memory", t.view_memory},
                  {"mode_switch_margin", r.mode_switch_margin},
                  {"localized_weight", r.localized_weight},
                  {"localized_sigma_xy", r.localized_sigma_xy},
                  {"max_samples", pl.max_samples},
                  {"max_plan_primitives", pl.max_plan_primitives},
                  {"max_plan_updates", static_cast<double>(pl.max_plan_updates)},
                  {"viewpoints", v.viewpoints},
                  {"viewpoint_max_length", v.viewpoint_max_length},
                  {"viewpoint_min_length", v.viewpoint_min_length},
                  {"viewpoint_lattice", v.viewpoint_lattice},
                  {"viewpoint_clearance", v.viewpoint_clearance}},
                 {"samples", "threads", "ambiguity_weight"});  // marked "(code default: ...)" in the file
}

TEST(ConfigDefaults, SimulatedLaserYamlHoldsSimulatedLaserOptions) {
  const YAML::Node doc = YAML::LoadFile(sourcePath("config/simulated_laser.yaml"));
  ASSERT_TRUE(doc["effective_beams"]);
  EXPECT_DOUBLE_EQ(doc["effective_beams"].as<double>(), simulatedLaserOptions().beams.effective_beams);
  ASSERT_TRUE(doc["global_effective_beams"]);
  EXPECT_DOUBLE_EQ(doc["global_effective_beams"].as<double>(), simulatedLaserOptions().global_effective_beams);
  ASSERT_TRUE(doc["view_cell"]);
  EXPECT_DOUBLE_EQ(doc["view_cell"].as<double>(), simulatedTrackerOptions().view_cell);
  ASSERT_TRUE(doc["see_through_tolerance"]);
  EXPECT_DOUBLE_EQ(doc["see_through_tolerance"].as<double>(), simulatedLaserOptions().beams.see_through_tolerance);
  ASSERT_TRUE(doc["unmapped_hit_share"]);
  EXPECT_DOUBLE_EQ(doc["unmapped_hit_share"].as<double>(), simulatedLaserOptions().beams.unmapped_hit_share);
}

// docs/ros_api.md's parameter tables list every parameter of config/da_bsp_planner.yaml and config/aliased_world_sim.yaml
// with the file's value: a row names parameters (`a`, `b`) and gives their defaults in order ("0.2 m,
// 0.2 rad"); a value's first word is compared with the file's, as a number when it is one.
// The tables of the section whose heading starts with `section`.
std::map<std::string, std::string> documentedDefaults(const std::string& section) {
  std::ifstream in(sourcePath("docs/ros_api.md"));
  std::map<std::string, std::string> out;
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) inside = line.rfind(section, 0) == 0;
    if (!inside || line.rfind("| `", 0) != 0) continue;
    const std::size_t bar = line.find(" | ", 2), bar2 = bar == std::string::npos ? bar : line.find(" | ", bar + 3);
    if (bar2 == std::string::npos) continue;
    const std::string names = line.substr(2, bar - 2), values = line.substr(bar + 3, bar2 - bar - 3);
    std::vector<std::string> ns, vs;
    for (std::size_t p = names.find('`'); p != std::string::npos;) {
      const std::size_t q = names.find('`', p + 1);
      if (q == std::string::npos) break;
      ns.push_back(names.substr(p + 1, q - p - 1));
      p = names.find('`', q + 1);
    }
    std::stringstream v(values);
    for (std::string item; std::getline(v, item, ',');) {
      std::stringstream w(item);
      std::string first;
      w >> first;
      vs.push_back(first);
    }
    if (ns.size() != vs.size()) continue;  // "(launch file)" and the like
    for (std::size_t k = 0; k < ns.size(); ++k) out[ns[k]] = vs[k];
  }
  return out;
}

void expectDocumented(const std::string& file, const std::map<std::string, std::string>& documented) {
  const YAML::Node doc = YAML::LoadFile(sourcePath(file));
  int checked = 0;
  for (const auto& kv : doc) {
    const std::string name = kv.first.as<std::string>();
    if (!kv.second.IsScalar()) continue;  // lists (initial_components) are described in prose
    const auto it = documented.find(name);
    if (it == documented.end()) {
      ADD_FAILURE() << "docs/ros_api.md does not list " << name << " of " << file << " with its default";
      continue;
    }
    const std::string value = kv.second.Scalar();
    char* end = nullptr;
    const double number = std::strtod(value.c_str(), &end);
    if (end != value.c_str() && *end == '\0') {
      EXPECT_DOUBLE_EQ(std::strtod(it->second.c_str(), nullptr), number)
          << name << ": docs/ros_api.md says " << it->second << ", " << file << " " << value;
    } else {
      EXPECT_EQ(it->second, value) << name;
    }
    ++checked;
  }
  EXPECT_GT(checked, 10) << file;
}

TEST(ConfigDefaults, TheRosApiPageListsEveryParameterWithItsValue) {
  expectDocumented("config/da_bsp_planner.yaml", documentedDefaults("## The node"));
  expectDocumented("config/aliased_world_sim.yaml", documentedDefaults("## The simulator"));
}

}  // namespace
}  // namespace da_bsp
