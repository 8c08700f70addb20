// The aliasing map: look-alike places per cell, through the global search.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include <cstdio>
#include <fstream>

#include "da_bsp_planner/core/laser/aliasing_map.h"
#include "laser_fixtures.h"

namespace da_bsp {
namespace {

// A shipped world with the simulator's laser and its global search.
struct Searched {
  World world;
  LaserModel model;
  SceneEvents events;
  GlobalSearcher searcher;
  explicit Searched(const std::string& name)
      : world(loadWorld(sourcePath("config/worlds/" + name + ".yaml"))),
        model(world, Pose2{0.1, 0.0, 0.0}, sickLayout(), simulatedLaserOptions()),
        events(world),
        searcher(model, events, GlobalSearchOptions()) {}
};

TEST(AliasingMap, TheIdenticalOfficesHaveTwoPlacesTheCorridorEndsOne) {
  const Searched s("two_rooms");
  const GlobalSearcher& searcher = s.searcher;
  AliasingMapOptions o;
  o.cell = 0.5;
  int calls = 0;
  const std::vector<AliasingLayer> layers = aliasingMap(searcher, o, [&](int, int) { ++calls; });
  ASSERT_EQ(layers.size(), 1u);
  const AliasingLayer& l = layers[0];
  EXPECT_GT(calls, 0);
  // The two offices are the same room 7 m apart: at the middle of each, its copy looks the same.
  EXPECT_GE(l.atPoint(Eigen::Vector2d(2.5, 5.5)), 2);
  EXPECT_GE(l.atPoint(Eigen::Vector2d(9.5, 5.5)), 2);
  int sampled = 0, unique = 0;
  for (int n : l.places) {
    sampled += n > 0;
    unique += n == 1;
  }
  std::printf("[aliasing] two_rooms at 0.5 m: %d cells sampled, %d with one place\n", sampled, unique);
  EXPECT_GT(unique, 0);                                // the corridor is not symmetric end to end
  EXPECT_EQ(l.atPoint(Eigen::Vector2d(6.0, 5.5)), 0);  // in the wall between the offices: not sampled

  const std::string prefix = ::testing::TempDir() + "/two_rooms_aliasing";
  saveAliasingLayer(l, "ground", prefix);
  std::ifstream pgm(prefix + "_ground.pgm", std::ios::binary);
  std::string magic;
  int width = 0, height = 0, max = 0;
  pgm >> magic >> width >> height >> max;
  EXPECT_EQ(magic, "P5");
  EXPECT_EQ(width, l.width);
  EXPECT_EQ(height, l.height);
  std::ifstream yaml(prefix + "_ground.yaml");
  std::string text((std::istreambuf_iterator<char>(yaml)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("image: two_rooms_aliasing_ground.pgm"), std::string::npos);
  EXPECT_NE(text.find("resolution: 0.5"), std::string::npos);
  // What the node publishes is what the tool wrote.
  const AliasingLayer back = loadAliasingLayer(prefix + "_ground.yaml", 0);
  EXPECT_EQ(back.width, l.width);
  EXPECT_EQ(back.height, l.height);
  EXPECT_NEAR(back.origin.x(), l.origin.x(), 1e-9);
  EXPECT_EQ(back.places, l.places);
  EXPECT_THROW(loadAliasingLayer(prefix + "_missing.yaml", 0), std::runtime_error);

  // The cache next to a world file: found while newer than the world, stale (left out, named) once the
  // world file changes after it.
  const std::string world_yaml = ::testing::TempDir() + "/two_rooms.yaml";
  EXPECT_EQ(defaultAliasingPrefix(world_yaml), prefix);
  std::ofstream(world_yaml) << "# a world\n";
  namespace fs = std::filesystem;
  fs::last_write_time(world_yaml, fs::last_write_time(prefix + "_ground.yaml") - std::chrono::hours(1));
  std::vector<std::string> stale;
  const std::vector<FoundLayer> found = findAliasingLayers(prefix, {"ground", "roof"}, world_yaml, &stale);
  ASSERT_EQ(found.size(), 1u);  // no layer for "roof"
  EXPECT_EQ(found[0].layer.places, l.places);
  EXPECT_TRUE(stale.empty());
  fs::last_write_time(world_yaml, fs::last_write_time(prefix + "_ground.yaml") + std::chrono::hours(1));
  EXPECT_TRUE(findAliasingLayers(prefix, {"ground"}, world_yaml, &stale).empty());
  ASSERT_EQ(stale.size(), 1u);
  EXPECT_EQ(stale[0], prefix + "_ground.yaml");
  std::remove(world_yaml.c_str());
  std::remove((prefix + "_ground.pgm").c_str());
  std::remove((prefix + "_ground.yaml").c_str());
}

TEST(AliasingMap, FourIdenticalFloorsAtTheElevator) {
  const Searched s("four_floors");
  AliasingMapOptions o;
  o.cell = 2.0;
  o.headings = 1;
  const std::vector<AliasingLayer> layers = aliasingMap(s.searcher, o);
  ASSERT_EQ(layers.size(), 4u);
  for (const AliasingLayer& l : layers) EXPECT_GE(l.atPoint(Eigen::Vector2d(2.0, 0.0)), 4) << "floor " << l.floor;
}

TEST(AliasingMap, BadOptionsAreRefusedNamingThem) {
  AliasingMapOptions o;
  o.cell = 0.0;
  try {
    o.validate();
    FAIL() << "accepted cell 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cell"), std::string::npos);
  }
}

}  // namespace
}  // namespace da_bsp
