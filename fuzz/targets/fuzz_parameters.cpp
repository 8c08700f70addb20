// Parameters as a launch file or `rosparam set` gives them (issue "Nothing crashes, round 2"): every
// parameter of config/da_bsp_planner.yaml, AMCL's start pose and initial_components, each set to an
// extreme, wrong-typed or raw value, read by the node's own loaders (DaBspPlannerOptions::fromParams
// on a MapParams, loadInitialBelief). A refusal must be a std::exception (the node's main prints it
// and stops); what is accepted builds the core as the node does, tracks three scans and plans once.
#include <limits>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "fuzz_common.h"

#include "da_bsp_planner/core/inference/input_checks.h"
#include "da_bsp_planner/core/planning/plan_request.h"
#include "da_bsp_planner/core/planning/planner.h"
#include "da_bsp_planner/core/planning/viewpoints.h"
#include "da_bsp_planner/ros/node_options.h"

namespace {

// The names to fuzz: every key of the shipped config, and the node's start parameters.
const std::vector<std::string>& names() {
  static const std::vector<std::string> n = [] {
    std::vector<std::string> out;
    for (const auto& kv : YAML::LoadFile(da_bsp_fuzz::sourcePath("config/da_bsp_planner.yaml")))
      out.push_back(kv.first.as<std::string>());
    for (const char* extra : {"world", "primitives", "scenario", "map_topic", "initial_components", "initial_pose_x",
                              "initial_pose_y", "initial_pose_a", "initial_cov_xx", "initial_cov_yy", "initial_cov_aa"})
      out.push_back(extra);
    return out;
  }();
  return n;
}

XmlRpc::XmlRpcValue value(da_bsp_fuzz::Reader& in) {
  static const double kNumbers[] = {0.0, -0.0, 1.0,  -1.0,  0.5,    2.5,          1e-300,  1e-12,
                                    1e6, -1e6, 1e10, 1e300, -1e300, 4294967295.0, 86400.1, 3e9};
  static const int kIntegers[] = {
      0, 1, -1, 2, 1000, 100000, 1 << 20, std::numeric_limits<int>::max(), std::numeric_limits<int>::min()};
  static const char* kStrings[] = {"", "abc", "1e300", "nan", "-1", "da", "ml", "map", "base_link", "odom"};
  const std::uint8_t kind = in.next<std::uint8_t>();
  const std::uint8_t pick = in.next<std::uint8_t>();
  const double raw = in.next<double>();
  switch (kind % 8) {
    case 0:
      return XmlRpc::XmlRpcValue(kNumbers[pick % (sizeof(kNumbers) / sizeof(kNumbers[0]))]);
    case 1:
      return XmlRpc::XmlRpcValue(raw);  // NaN, inf and every other double
    case 2:
      return XmlRpc::XmlRpcValue(kIntegers[pick % (sizeof(kIntegers) / sizeof(kIntegers[0]))]);
    case 3:
      return XmlRpc::XmlRpcValue(static_cast<bool>(pick & 1));
    case 4:
      return XmlRpc::XmlRpcValue(std::string(kStrings[pick % (sizeof(kStrings) / sizeof(kStrings[0]))]));
    case 5: {  // a list of numbers (initial_components wants maps)
      XmlRpc::XmlRpcValue list;
      list.setSize(1 + pick % 3);
      for (int i = 0; i < list.size(); ++i) list[i] = raw;
      return list;
    }
    case 6: {  // one initial component with a fuzzed field
      static const char* kFields[] = {"x", "y", "yaw", "floor", "sigma_xy", "sigma_yaw", "weight"};
      XmlRpc::XmlRpcValue list;
      list.setSize(1);
      list[0]["x"] = 3.0;
      list[0]["y"] = 1.8;
      list[0][kFields[pick % 7]] = kNumbers[(pick >> 3) % (sizeof(kNumbers) / sizeof(kNumbers[0]))];
      return list;
    }
    default: {
      XmlRpc::XmlRpcValue map;
      map["x"] = raw;
      return map;
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace da_bsp;
  static const std::string kWorld = da_bsp_fuzz::sourcePath("config/worlds/two_rooms.yaml");
  static const std::string kPrimitives = da_bsp_fuzz::sourcePath("config/primitives.yaml");
  da_bsp_fuzz::Models& m = da_bsp_fuzz::models();  // two_rooms, loaded once
  static const std::vector<Primitive> primitives = loadPrimitives(kPrimitives);
  da_bsp_fuzz::Reader in{data, size};
  XmlRpc::XmlRpcValue params;
  params["world"] = kWorld;
  params["primitives"] = kPrimitives;
  if (in.next<std::uint8_t>() & 1) {  // a start belief (else a global search at the first scan: ~1 s under the sanitizers)
    XmlRpc::XmlRpcValue start;
    start.setSize(1);
    start[0]["x"] = 3.0;
    start[0]["y"] = 1.8;
    params["initial_components"] = start;
  }
  for (int k = 0; k < 6 && in.left() > 0; ++k) {
    const std::string& name = names()[in.next<std::uint8_t>() % names().size()];
    params[name] = value(in);
  }
  const da_bsp_ros::MapParams source(params);
  da_bsp_ros::DaBspPlannerOptions o;
  Gmm start;
  try {
    o = da_bsp_ros::DaBspPlannerOptions::fromParams(source);
    if (o.world != kWorld || !o.map_topic.empty()) return 0;  // another file or a map topic: not built here
    start = da_bsp_ros::loadInitialBelief(source, o, static_cast<int>(m.world.floors.size()));
  } catch (const std::exception&) {
    return 0;  // refused: the node's main prints why and stops
  }
  if (o.initialpose_floor >= static_cast<int>(m.world.floors.size())) return 0;  // the node refuses it at start-up
  // As the node builds its core: the events and motion from the options, the laser model at the
  // first scan (two_rooms' simulated 181-beam laser), the tracker, the start belief.
  const SceneEvents events(m.world, o.events);
  const Se2MotionModel motion(o.motion);
  const LaserModel laser(m.world, Pose2{0.1, 0.0, 0.0}, makeScanLayout(181, -M_PI / 2, M_PI / 2, 0.05, 8.0), o.laser);
  // A tenth of the node budget for the global search, as the scan target: under the sanitizers a
  // full one takes a minute, and beside other work past the 120 s alarm.
  BeliefTrackerOptions tracker_options = o.tracker;
  tracker_options.global.max_search_nodes /= 10;
  BeliefTracker tracker(events, motion, tracker_options);
  if (start.empty())
    tracker.requestGlobalLocalization();
  else
    tracker.setBelief(start);
  Pose2 truth{3.0, 1.8, 0.0};
  for (int k = 0; k < 3; ++k) {
    tracker.onScan(laser, laser.expectedScan(truth, 0), Pose2{truth.x - 3.0, 0.0, 0.0});
    da_bsp_fuzz::requireValid(tracker.belief());
    truth.x += 0.3;
  }
  if (!tracker.hasBelief()) return 0;
  // One plan_action with the defaults of the request, as onPlan runs it.
  std::vector<Primitive> available = primitives;
  for (Primitive& p : viewpointPaths(tracker.belief(), m.world, o.viewpoints, {})) available.push_back(std::move(p));
  PlanRequest request;
  std::vector<Primitive> candidates;
  if (!checkPlanRequest(request, available, o.planner.samples, m.world, o.plan_limits, &candidates, o.planner.horizon).empty())
    return 0;
  try {
    const Planner planner(motion, laser, events, StateSpace::se2(), o.planner);
    planner.plan(tracker.belief(), candidates, std::nullopt);
  } catch (const std::exception&) {
    // onPlan answers success = false with the reason
  }
  return 0;
}
