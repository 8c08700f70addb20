#include <gtest/gtest.h>

#include <dirent.h>

#include <fstream>

#include "da_bsp_planner/core/world/map_io.h"
#include "da_bsp_planner/core/world/scene_events.h"
#include "laser_fixtures.h"

namespace da_bsp {
namespace {

std::string tempDir() {
  char tmpl[] = "/tmp/da_bsp_world_XXXXXX";
  return mkdtemp(tmpl);
}

TEST(World, EveryShippedWorldLoads) {
  DIR* dir = opendir(sourcePath("config/worlds").c_str());
  ASSERT_NE(dir, nullptr);
  int loaded = 0;
  while (dirent* e = readdir(dir)) {
    const std::string name = e->d_name;
    if (name.size() < 6 || name.compare(name.size() - 5, 5, ".yaml") != 0) continue;
    SCOPED_TRACE(name);
    const std::string path = sourcePath("config/worlds/" + name);
    std::ifstream text(path);
    const std::string body((std::istreambuf_iterator<char>(text)), std::istreambuf_iterator<char>());
    if (body.find("${DA_BSP_SHARED_DATA}") != std::string::npos && !sharedDataPresent()) {
      if (sharedDataRequired()) ADD_FAILURE() << "CI=true and no shared data at " << sharedDir() << " for " << name;
      std::printf("[world] %s skipped: no shared data at %s\n", name.c_str(), sharedDir().c_str());
      continue;
    }
    if (sharedDataPresent()) setenv("DA_BSP_SHARED_DATA", sharedDir().c_str(), 0);
    const World w = loadWorld(path);
    EXPECT_FALSE(w.floors.empty());
    EXPECT_FALSE(w.scenes.empty());
    ++loaded;
  }
  closedir(dir);
  EXPECT_GE(loaded, 2);
}

TEST(World, AMapServerYamlIsAOneFloorWorld) {
  const World direct = loadWorld(sourcePath("config/worlds/maps/two_rooms.yaml"));
  const World shipped = loadWorld(sourcePath("config/worlds/two_rooms.yaml"));
  ASSERT_EQ(direct.floors.size(), 1u);
  EXPECT_EQ(direct.floors[0].name, "two_rooms");
  EXPECT_EQ(direct.frame, "map");
  EXPECT_EQ(direct.floors[0].map->width(), shipped.floors[0].map->width());
  EXPECT_EQ(direct.floors[0].map->height(), shipped.floors[0].map->height());
  EXPECT_GT(direct.scenes.size(), 1u);  // partitioned automatically
  EXPECT_TRUE(direct.floors[0].map->isFree(Eigen::Vector2d(2.5, 5.5)));
}

TEST(World, TwoRoomsScenesAndEvents) {
  const World w = loadWorld(sourcePath("config/worlds/two_rooms.yaml"));
  ASSERT_EQ(w.floors.size(), 1u);
  ASSERT_EQ(w.scenes.size(), 4u);
  EXPECT_EQ(w.scenes[0].name, "office_a");
  const SceneEvents events(w);
  EXPECT_EQ(events.probability(0, Eigen::Vector3d(2.5, 5.0, 0.0)), 1.0);
  EXPECT_EQ(events.probability(1, Eigen::Vector3d(2.5, 5.0, 0.0)), 0.0);
  // In the wall: unlikely, not impossible (a map drawn from laser data may be a cell off).
  EXPECT_EQ(events.probability(0, Eigen::Vector3d(1.0, 5.0, 0.0)), SceneEventsOptions().occupied_prior);
  EXPECT_EQ(events.probability(0, Eigen::Vector3d(-50.0, 5.0, 0.0)), 0.0);  // off the map
  Component c;
  c.mean = Eigen::Vector3d(7.0, 5.0, 0.0);
  c.cov = Eigen::Vector3d(4.0, 0.1, 0.1).asDiagonal();
  const auto candidates = events.candidateScenes(c, 3.0);
  EXPECT_NE(std::find(candidates.begin(), candidates.end(), 0), candidates.end());
  EXPECT_NE(std::find(candidates.begin(), candidates.end(), 1), candidates.end());
  // A component on a border shares its event probability between the scenes.
  const Gaussian straddle{Eigen::Vector3d(6.0, 5.0, 0.0), Eigen::Vector3d(0.04, 0.04, 0.01).asDiagonal()};
  EXPECT_GT(events.expectedProbability(0, straddle), 0.1);
  EXPECT_GT(events.expectedProbability(3, straddle), 0.1);
}

TEST(World, WillowIsPartitionedAutomatically) {
  SKIP_WITHOUT_SHARED_DATA();
  const World w = loadWorld(sourcePath("config/worlds/willow.yaml"));
  ASSERT_EQ(w.floors.size(), 1u);
  EXPECT_EQ(w.floors[0].map->width(), 584);
  EXPECT_EQ(w.floors[0].map->height(), 526);
  EXPECT_GT(w.scenes.size(), 50u);
  for (const Scene& s : w.scenes) EXPECT_NEAR(s.region.area(), 16.0, 1e-9);
}

TEST(World, MultiFloorOctoMapWorld) {
  const std::string dir = tempDir();
  const OccupancyMap ground = loadMapServerMap(sourcePath("config/worlds/maps/two_rooms.yaml"));
  writeExtrudedOctoMap({{&ground, 0.0}, {&ground, 3.0}}, 2.0, dir + "/b.bt");
  std::ofstream(dir + "/w.yaml") << "laser_height: 0.3\nfloors:\n"
                                    "  - {name: f1, elevation: 0.0, octomap: b.bt}\n"
                                    "  - {name: f2, elevation: 3.0, octomap: b.bt}\n";
  const World w = loadWorld(dir + "/w.yaml");
  ASSERT_EQ(w.floors.size(), 2u);
  EXPECT_TRUE(w.floors[1].map->isFree({2.5, 5.0}));
  int per_floor[2] = {0, 0};
  for (const Scene& s : w.scenes) ++per_floor[s.floor];
  EXPECT_GT(per_floor[0], 0);
  EXPECT_EQ(per_floor[0], per_floor[1]);
}

void expectWorldError(const std::string& yaml, const std::string& needle) {
  const std::string dir = tempDir();
  std::ofstream(dir + "/bad_world.yaml") << yaml;
  try {
    loadWorld(dir + "/bad_world.yaml");
    ADD_FAILURE() << "accepted:\n" << yaml;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad_world.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(World, BadWorldFilesNameTheFileAndField) {
  const std::string map = sourcePath("config/worlds/maps/two_rooms.yaml");
  expectWorldError("floors:\n  - {name: f1, map: /nonexistent/map.yaml}\n", "floors[0]");
  expectWorldError("floors: []\n", "floors");
  expectWorldError("floors:\n  - {name: f1}\n", "floors[0]");
  expectWorldError("floors:\n  - {name: f1, map: " + map + "}\nscenes:\n  - {name: s, floor: f9, polygon: [[0,0],[1,0],[1,1]]}\n",
                   "scenes[0].floor");
  expectWorldError(
      "floors:\n  - {name: f1, map: " + map + "}\nscenes:\n  - {name: s, floor: f1, polygon: [[0,0],[2,2],[2,0],[0,2]]}\n",
      "self-intersecting");
  expectWorldError("floors:\n  - {name: f1, map: " + map + "}\nscene_size: 0\n", "scene_size");
  // A string where a number goes is refused, not read as the default.
  expectWorldError("laser_height: abc\nfloors:\n  - {name: f1, map: " + map + "}\n", "laser_height");
  const std::string dir = tempDir();
  std::ofstream(dir + "/zero.yaml") << "image: " << sourcePath("config/worlds/maps/two_rooms.pgm")
                                    << "\nresolution: 0\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.2\n";
  expectWorldError("floors:\n  - {name: f1, map: " + dir + "/zero.yaml}\n", "resolution");
}

}  // namespace
}  // namespace da_bsp

#include "da_bsp_planner/core/belief/belief_io.h"

namespace da_bsp {
namespace {

TEST(BeliefIo, ShippedStartBeliefsLoadAndBadOnesNameTheField) {
  const Gmm four = loadBelief(sourcePath("config/scenarios/four_floors.yaml"), 4);
  ASSERT_EQ(four.size(), 4u);
  EXPECT_NEAR(four.components[2].weight, 0.25, 1e-12);
  EXPECT_EQ(four.components[2].floor, 2);
  EXPECT_NEAR(four.components[0].cov(0, 0), 0.01, 1e-12);
  EXPECT_EQ(loadBelief(sourcePath("config/mac_first_floor_start.yaml"), 1).size(), 1u);
  EXPECT_TRUE(loadBelief(sourcePath("config/no_initial_belief.yaml"), 1).empty());
  const Gmm rooms = loadBelief(sourcePath("config/scenarios/two_rooms.yaml"), 1);  // sigma_x, sigma_y per axis
  ASSERT_EQ(rooms.size(), 1u);
  EXPECT_NEAR(rooms.components[0].cov(0, 0), 3.5 * 3.5, 1e-12);
  EXPECT_NEAR(rooms.components[0].cov(1, 1), 0.3 * 0.3, 1e-12);
  const std::string dir = tempDir();
  auto expectError = [&](const std::string& yaml, const std::string& needle) {
    std::ofstream(dir + "/b.yaml") << yaml;
    try {
      loadBelief(dir + "/b.yaml", 2);
      ADD_FAILURE() << "accepted " << yaml;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expectError("initial_components:\n  - {y: 1.0}\n", "initial_components[0] needs x and y");
  expectError("initial_components:\n  - {x: 0, y: 0, floor: 1.7}\n", "initial_components[0].floor must be an integer");
  expectError("initial_components:\n  - {x: 0, y: 0, floor: 5}\n", ".floor 5");
  expectError("initial_components:\n  - {x: 0, y: 0, sigma_xy: -1}\n", "sigma_xy");
  expectError("initial_components:\n  - {x: 0, y: 0, sigma_yaw: 1e-300}\n", "sigma_yaw");  // its variance is 0
  expectError("initial_components:\n  - {x: 0, y: 0, weight: 0}\n", "weight");
  expectError("initial_components:\n  - {x: 0, y: 0, sigma_x: 0}\n", "sigma_x");
  expectError("initial_components: 3\n", "must be a list");
}

}  // namespace
}  // namespace da_bsp
