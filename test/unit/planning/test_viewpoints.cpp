// Candidate actions from the map (core/planning/viewpoints.h): paths that leave a room, keep clear of
// walls in the mode they were drawn for, and that the planner scores and checks in the other modes.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "da_bsp_planner/core/belief/belief_io.h"
#include "da_bsp_planner/core/models/se2_motion_model.h"
#include "da_bsp_planner/core/planning/planner.h"
#include "da_bsp_planner/core/planning/viewpoints.h"
#include "da_bsp_planner/core/world/scene_events.h"
#include "da_bsp_planner/paper/calibration_trials.h"
#include "laser_fixtures.h"
#include "test_helpers.h"

namespace da_bsp {
namespace {

Gmm oneMode(double x, double y, double yaw, int floor = 0) {
  Gmm g;
  g.components = {makeComponent(1.0, Eigen::Vector3d(x, y, yaw), Eigen::Vector3d(0.01, 0.01, 0.003).asDiagonal(), floor)};
  return g;
}

// Drives `p` from `start` (turn, then straight, as an executive does) and returns the poses every 5 cm.
std::vector<Pose2> drive(const Pose2& start, const Primitive& p) {
  std::vector<Pose2> out{start};
  Pose2 x = start;
  for (const Eigen::VectorXd& s : p.steps) {
    const double len = std::hypot(s[0], s[1]);
    const int n = std::max(1, static_cast<int>(std::ceil(len / 0.05)));
    const Pose2 inc = Pose2::fromVector(Eigen::Vector3d(s[0] / n, s[1] / n, 0.0));
    x = compose(x, Pose2{0.0, 0.0, s[2]});
    for (int i = 0; i < n; ++i) out.push_back(x = compose(x, inc));
  }
  return out;
}

double pathLength(const Primitive& p) {
  double l = 0.0;
  for (const Eigen::VectorXd& s : p.steps) l += std::hypot(s[0], s[1]);
  return l;
}

// Every pose farther than 0.4 m from the start keeps the clearance (the start itself may be closer).
void expectClear(const World& w, int floor, const Pose2& start, const Primitive& p, double clearance) {
  const Floor& f = w.floors[floor];
  for (const Pose2& x : drive(start, p)) {
    if (std::hypot(x.x - start.x, x.y - start.y) < 0.4) continue;
    const Eigen::Vector2d q(x.x, x.y);
    ASSERT_TRUE(f.map->isFree(q)) << p.name << " leaves the free space at (" << x.x << ", " << x.y << ")";
    ASSERT_GE(f.field->at(q), clearance - 0.05) << p.name << " grazes a wall at (" << x.x << ", " << x.y << ")";
  }
}

// In an office of two_rooms, facing its door: the fixed primitives stay in or at the door; a path
// from the map leaves through the door into the corridor, and the paths spread over the free space.
TEST(Viewpoints, LeaveTheOfficeThroughTheDoor) {
  const World w = loadWorld(sourcePath("config/worlds/two_rooms.yaml"));
  const Pose2 start{2.5, 5.5, -M_PI / 2};
  ViewpointOptions o;
  o.viewpoints = 4;
  const std::vector<Primitive> paths = viewpointPaths(oneMode(start.x, start.y, start.yaw), w, o);
  ASSERT_EQ(paths.size(), 4u);
  bool corridor = false;
  std::vector<Pose2> ends;
  for (const Primitive& p : paths) {
    const Pose2 end = drive(start, p).back();
    std::printf("[viewpoints] %s: %zu steps, %.2f m, ends at (%.2f, %.2f)\n", p.name.c_str(), p.steps.size(), pathLength(p),
                end.x, end.y);
    expectClear(w, 0, start, p, o.viewpoint_clearance);
    EXPECT_LE(pathLength(p), o.viewpoint_max_length + 1e-9) << p.name;
    EXPECT_GE(std::hypot(end.x - start.x, end.y - start.y), 0.5 * o.viewpoint_min_length) << p.name;
    corridor = corridor || end.y < 3.0;
    for (const Pose2& e : ends) EXPECT_GT(std::hypot(end.x - e.x, end.y - e.y), 0.5) << p.name << " ends next to another";
    ends.push_back(end);
  }
  EXPECT_TRUE(corridor) << "no path leaves the office";
}

// With the aliasing map, a viewpoint many places look like is passed over for one as far that fewer
// do: here the corridor is marked as 8 look-alikes, the office as 1, and no path ends in the corridor
// (without the map, the farthest, first path does).
TEST(Viewpoints, TheAliasingMapSteersAwayFromLookAlikes) {
  const World w = loadWorld(sourcePath("config/worlds/two_rooms.yaml"));
  const Gmm start = oneMode(2.5, 5.5, -M_PI / 2);
  AliasingLayer layer;
  layer.cell = 0.5;
  layer.origin = Eigen::Vector2d(0.0, 0.0);
  layer.width = 30;
  layer.height = 20;
  layer.places.assign(static_cast<std::size_t>(layer.width * layer.height), 1);
  for (int j = 0; j < 6; ++j)  // y < 3 m: the corridor
    for (int i = 0; i < layer.width; ++i) layer.places[static_cast<std::size_t>(j * layer.width + i)] = 8;
  const ViewpointOptions o;
  auto endsInCorridor = [&](const std::vector<Primitive>& paths) {
    int n = 0;
    for (const Primitive& p : paths) n += drive(Pose2{2.5, 5.5, -M_PI / 2}, p).back().y < 3.0;
    return n;
  };
  EXPECT_GE(endsInCorridor(viewpointPaths(start, w, o)), 1);
  EXPECT_EQ(endsInCorridor(viewpointPaths(start, w, o, {layer})), 0);
}

TEST(Viewpoints, NoneFromAWallOrWhenOff) {
  const World w = loadWorld(sourcePath("config/worlds/two_rooms.yaml"));
  ViewpointOptions o;
  EXPECT_TRUE(viewpointPaths(oneMode(-5.0, -5.0, 0.0), w, o).empty()) << "off the map";
  EXPECT_TRUE(viewpointPaths(Gmm(), w, o).empty());
  o.viewpoints = 0;
  EXPECT_TRUE(viewpointPaths(oneMode(2.5, 5.5, 0.0), w, o).empty());
  o.viewpoints = 3;
  o.viewpoint_lattice = 0.0;
  try {
    viewpointPaths(oneMode(2.5, 5.5, 0.0), w, o);
    ADD_FAILURE() << "a lattice of 0 m was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("viewpoint_lattice"), std::string::npos) << e.what();
  }
}

// fuzz_parameters' fourth finding: viewpoint_max_length 4e5 m made a lattice of 8000003^2 nodes (an
// int overflow, and memory no robot has). The lattice stops at the map's edge, and a length beyond
// any building is refused by name.
TEST(Viewpoints, ALatticeNoLargerThanTheMap) {
  const World w = loadWorld(sourcePath("config/worlds/two_rooms.yaml"));
  ViewpointOptions o;
  o.viewpoint_max_length = 1000.0;  // longer than two_rooms, within the bound
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Primitive> paths = viewpointPaths(oneMode(2.5, 5.5, -M_PI / 2), w, o);
  EXPECT_EQ(paths.size(), 3u);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  o.viewpoint_max_length = 4e5;
  try {
    o.validate();
    ADD_FAILURE() << "a path of 4e5 m was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("viewpoint_max_length"), std::string::npos) << e.what();
  }
}

// Two modes, one office apart: the path drawn for the heaviest is free there; the planner drives it
// from the other mode's mean too. From a mode placed where the path runs into a wall, it reports the
// risk and does not choose it.
TEST(Viewpoints, ThePlannerChecksAPathInEveryMode) {
  const World w = loadWorld(sourcePath("config/worlds/two_rooms.yaml"));
  const LaserModel model(w, Pose2{0.1, 0.0, 0.0}, sickLayout(), simulatedLaserOptions());
  const SceneEvents events(w);
  const Se2MotionModel motion{Se2MotionOptions()};
  Gmm belief = oneMode(2.5, 5.5, -M_PI / 2);
  const std::vector<Primitive> paths = viewpointPaths(belief, w, ViewpointOptions());
  ASSERT_FALSE(paths.empty());
  // The other office: the same room, so every path is free there too.
  belief.components.push_back(belief.components[0]);
  belief.components[0].weight = belief.components[1].weight = 0.5;
  belief.components[0].weight = 0.6;
  belief.components[1].weight = 0.4;
  belief.components[1].mean[0] += 7.0;
  PlannerOptions po;
  po.samples = 5;
  const Planner planner(motion, model, events, StateSpace::se2(), po);
  for (const PrimitiveScore& s : planner.plan(belief, paths).scores)
    EXPECT_NEAR(s.collision_risk, 0.0, 1e-12) << s.primitive.name;
  // The second mode turned round: the paths run into its back wall. With the fixed primitives too (a
  // turn on the spot is free in both), the plan passes over the blocked paths.
  belief.components[1].mean[2] = M_PI / 2;
  std::vector<Primitive> candidates = loadPrimitives(sourcePath("config/primitives.yaml"));
  candidates.insert(candidates.end(), paths.begin(), paths.end());
  const PlanResult r = planner.plan(belief, candidates);
  int hit = 0;
  for (const PrimitiveScore& s : r.scores) {
    const Pose2 end = drive(Pose2::fromVector(belief.components[1].mean), s.primitive).back();
    std::printf("[viewpoints] %s from the turned mode ends at (%.2f, %.2f): collision risk %.2f%s\n", s.primitive.name.c_str(),
                end.x, end.y, s.collision_risk, s.blocked ? " (blocked)" : "");
    if (s.primitive.name.rfind("view_", 0) != 0) continue;
    EXPECT_TRUE(s.collision_risk == 0.0 || (std::abs(s.collision_risk - 0.4) < 1e-12 && s.blocked)) << s.primitive.name;
    hit += s.blocked;
  }
  EXPECT_GE(hit, 1) << "no path hits the office wall from the turned mode";
  EXPECT_FALSE(r.scores[r.best].blocked);
}

// On the real Willow Garage map: from free poses drawn at random, the paths are as long as asked and
// keep clear of the walls.
TEST(Viewpoints, RealWillowMap) {
  SKIP_WITHOUT_SHARED_DATA();
  const World w = loadWorld(sourcePath("config/worlds/willow.yaml"));
  std::mt19937_64 rng(7);
  const ViewpointOptions o;
  int full = 0;
  const int trials = 20;
  for (int t = 0; t < trials; ++t) {
    const Pose2 start = sampleFreePose(w, 0, rng, 0.5);
    const std::vector<Primitive> paths = viewpointPaths(oneMode(start.x, start.y, start.yaw), w, o);
    full += paths.size() == static_cast<std::size_t>(o.viewpoints);
    for (const Primitive& p : paths) {
      expectClear(w, 0, start, p, o.viewpoint_clearance);
      EXPECT_GE(pathLength(p), o.viewpoint_min_length - 1e-9) << p.name;
    }
  }
  std::printf("[viewpoints] willow: %d of %d free poses have %d paths\n", full, trials, o.viewpoints);
  EXPECT_GE(full, trials * 3 / 4);
}

}  // namespace
}  // namespace da_bsp
