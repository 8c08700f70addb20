// The scenario files: each evaluated situation written once (world, start belief, true starts).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "da_bsp_planner/core/laser/laser_model.h"
#include "da_bsp_planner/core/sim/scenario.h"
#include "laser_fixtures.h"

namespace da_bsp {
namespace {

TEST(Scenario, EveryShippedScenarioLoadsWithItsTrueStartsOnFreeCells) {
  for (const char* name : {"four_floors", "two_corridors", "two_rooms"}) {
    SCOPED_TRACE(name);
    const Scenario s = loadScenario(sourcePath(std::string("config/scenarios/") + name + ".yaml"));
    const World w = loadWorld(s.world);
    const LaserModel model(w, Pose2{0.1, 0.0, 0.0}, sickLayout(), simulatedLaserOptions());
    const Gmm belief = s.belief(static_cast<int>(w.floors.size()));
    EXPECT_FALSE(belief.empty());
    ASSERT_FALSE(s.true_starts.empty());
    for (const TrueStart& t : s.true_starts) {
      EXPECT_LT(t.floor, static_cast<int>(w.floors.size())) << t.name;
      EXPECT_TRUE(model.admissible(t.pose.vector(), t.floor)) << t.name << " is not on a free cell";
      EXPECT_EQ(&s.start(t.name), &t);
    }
  }
  // The two offices' starts: the paper's aliased pair, 7 m apart, facing the door.
  const Scenario rooms = loadScenario(sourcePath("config/scenarios/two_rooms.yaml"));
  EXPECT_NEAR(rooms.start("office_b").pose.x - rooms.start("office_a").pose.x, 7.0, 1e-9);
}

TEST(Scenario, BadFilesNameTheField) {
  const std::string path = ::testing::TempDir() + "/scenario_bad.yaml";
  auto message = [&](const std::string& text) {
    std::ofstream(path) << text;
    try {
      loadScenario(path);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(message("true_starts: [{name: a, x: 0, y: 0, yaw: 0}]\n").find("world"), std::string::npos);
  EXPECT_NE(message("world: w.yaml\n").find("true_starts"), std::string::npos);
  EXPECT_NE(message("world: w.yaml\ntrue_starts: [{name: a, x: abc, y: 0, yaw: 0}]\n").find("true_starts[0]"), std::string::npos);
  EXPECT_NE(message("world: w.yaml\ntrue_starts: [{name: a, x: .nan, y: 0, yaw: 0}]\n").find("finite"), std::string::npos);
  EXPECT_NE(
      message("world: w.yaml\ntrue_starts: [{name: a, x: 0, y: 0, yaw: 0}, {name: a, x: 1, y: 0, yaw: 0}]\n").find("second"),
      std::string::npos);
  std::ofstream(path) << "world: w.yaml\ntrue_starts: [{name: a, x: 0, y: 0, yaw: 0}]\n";
  const Scenario s = loadScenario(path);
  EXPECT_EQ(s.world, ::testing::TempDir() + "/w.yaml");  // relative to the scenario file
  EXPECT_THROW(s.start("b"), std::invalid_argument);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace da_bsp
