#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "da_bsp_planner/core/world/map_io.h"
#include "laser_fixtures.h"

namespace da_bsp {
namespace {

std::string tempDir() {
  char tmpl[] = "/tmp/da_bsp_map_XXXXXX";
  const char* d = mkdtemp(tmpl);
  if (!d) throw std::runtime_error("mkdtemp failed");
  return d;
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

// A 4 x 1 PGM with the pixel values 0, 100, 205, 254.
void writeStripPgm(const std::string& path) {
  std::ofstream f(path, std::ios::binary);
  f << "P5\n# a comment\n4 1\n255\n";
  for (unsigned char v : {0, 100, 205, 254}) f.put(static_cast<char>(v));
}

std::string mapYaml(const std::string& extra, double resolution = 0.1) {
  return "image: strip.pgm\nresolution: " + std::to_string(resolution) +
         "\norigin: [1.0, 2.0, 0.0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n" + extra;
}

TEST(MapIo, TrinaryThresholdsOriginAndRowOrder) {
  const std::string dir = tempDir();
  writeStripPgm(dir + "/strip.pgm");
  writeFile(dir + "/m.yaml", mapYaml("negate: 0\n"));
  const OccupancyMap m = loadMapServerMap(dir + "/m.yaml");
  ASSERT_EQ(m.width(), 4);
  ASSERT_EQ(m.height(), 1);
  EXPECT_EQ(m.at(0, 0), Cell::kOccupied);  // p = 1 - 0 = 1
  EXPECT_EQ(m.at(1, 0), Cell::kUnknown);   // p = 1 - 100/255 = 0.61, between the thresholds
  EXPECT_EQ(m.at(2, 0), Cell::kUnknown);   // p = 0.196, not below free_thresh
  EXPECT_EQ(m.at(3, 0), Cell::kFree);
  EXPECT_EQ(m.origin(), Eigen::Vector2d(1.0, 2.0));
  EXPECT_TRUE(m.isFree({1.35, 2.05}));
  EXPECT_FALSE(m.isFree({0.9, 2.05}));  // outside
}

// fuzz_parameters' sixth finding: a pose drawn 1e8 m off the map made its cell index 2.6e9, cast to an
// int (undefined behaviour). A point however far is a cell on its side of the map, and not a number is
// a cell outside it.
TEST(OccupancyMap, AFarPointIsACellOnItsSideOfTheMap) {
  const OccupancyMap m(10, 10, 0.05, Eigen::Vector2d(1.0, 2.0), std::vector<Cell>(100, Cell::kFree));
  const Eigen::Vector2i right = m.cellOf(Eigen::Vector2d(1.3e8, 2.225));
  EXPECT_GE(right.x(), m.width());
  EXPECT_EQ(right.y(), 4);
  const Eigen::Vector2i below = m.cellOf(Eigen::Vector2d(1.225, -1e300));
  EXPECT_EQ(below.x(), 4);
  EXPECT_LT(below.y(), 0);
  const Eigen::Vector2i nan = m.cellOf(Eigen::Vector2d(std::nan(""), 2.2));
  EXPECT_FALSE(m.contains(nan.x(), nan.y()));
}

TEST(MapIo, NegateFlipsOccupancy) {
  const std::string dir = tempDir();
  writeStripPgm(dir + "/strip.pgm");
  writeFile(dir + "/m.yaml", mapYaml("negate: 1\nmode: scale\n"));
  const OccupancyMap m = loadMapServerMap(dir + "/m.yaml");
  EXPECT_EQ(m.at(0, 0), Cell::kFree);
  EXPECT_EQ(m.at(3, 0), Cell::kOccupied);
}

TEST(MapIo, BadFilesNameTheFileAndField) {
  const std::string dir = tempDir();
  writeStripPgm(dir + "/strip.pgm");
  auto expectError = [&](const std::string& yaml, const std::string& needle) {
    writeFile(dir + "/bad.yaml", yaml);
    try {
      loadMapServerMap(dir + "/bad.yaml");
      ADD_FAILURE() << "accepted: " << yaml;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
    }
  };
  expectError(mapYaml("", 0.0), "resolution");
  // docs/bad_input.md: map YAML numbers that once crashed start-up (a SIGSEGV) or were taken silently.
  expectError(mapYaml("").replace(mapYaml("").find("[1.0, 2.0, 0.0]"), 15, "[1e300, 0, 0]"), "origin");
  expectError(mapYaml("", 1e-12), "resolution");
  expectError(mapYaml("", -0.1), "resolution");
  expectError(mapYaml("mode: raw\n"), "mode");
  expectError("resolution: 0.1\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.2\n", "image");
  expectError("image: strip.pgm\nresolution: 0.1\norigin: [0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.2\n", "origin");
  expectError(mapYaml("").replace(mapYaml("").find("free_thresh: 0.196"), 18, "free_thresh: 0.9"), "free_thresh");
  writeFile(dir + "/missing.yaml",
            "image: nothere.pgm\nresolution: 0.1\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.2\n");
  try {
    loadMapServerMap(dir + "/missing.yaml");
    ADD_FAILURE() << "accepted a missing image";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nothere.pgm"), std::string::npos) << e.what();
  }
}

TEST(MapIo, WriteReadRoundTrip) {
  const OccupancyMap original = loadMapServerMap(sourcePath("config/worlds/maps/two_rooms.yaml"));
  const std::string dir = tempDir();
  writeMapServerMap(original, dir + "/copy.yaml");
  const OccupancyMap copy = loadMapServerMap(dir + "/copy.yaml");
  ASSERT_EQ(copy.width(), original.width());
  ASSERT_EQ(copy.height(), original.height());
  for (int cy = 0; cy < copy.height(); cy += 7)
    for (int cx = 0; cx < copy.width(); cx += 7) ASSERT_EQ(copy.at(cx, cy), original.at(cx, cy));
}

TEST(MapIo, ExtrudedOctoMapSlicesBackIntoEachFloor) {
  const OccupancyMap ground = loadMapServerMap(sourcePath("config/worlds/maps/two_rooms.yaml"));
  std::vector<Cell> cells(static_cast<std::size_t>(ground.width()) * ground.height());
  for (int cy = 0; cy < ground.height(); ++cy)
    for (int cx = 0; cx < ground.width(); ++cx)  // the upper floor: the ground floor mirrored left-right
      cells[static_cast<std::size_t>(cy) * ground.width() + cx] = ground.at(ground.width() - 1 - cx, cy);
  const OccupancyMap upper(ground.width(), ground.height(), ground.resolution(), ground.origin(), cells);
  const std::string path = tempDir() + "/two.bt";
  writeExtrudedOctoMap({{&ground, 0.0}, {&upper, 3.0}}, 2.0, path);
  for (const auto& [map, z] : {std::pair<const OccupancyMap*, double>{&ground, 0.3}, {&upper, 3.3}}) {
    const OccupancyMap slice = sliceOctoMap(path, z);
    int agree = 0, total = 0;
    for (int cy = 0; cy < map->height(); cy += 3)
      for (int cx = 0; cx < map->width(); cx += 3) {
        const Eigen::Vector2d p = map->centerOf(cx, cy);
        const Eigen::Vector2i c = slice.cellOf(p);
        if (!slice.contains(c.x(), c.y())) continue;
        ++total;
        agree += slice.at(c.x(), c.y()) == map->at(cx, cy);
      }
    EXPECT_GT(total, 1000);
    EXPECT_GT(static_cast<double>(agree) / total, 0.99) << "slice at " << z;
  }
  EXPECT_THROW(sliceOctoMap(path, 40.0), std::runtime_error);
  // The full format (.ot) slices the same.
  const std::string ot = tempDir() + "/two.ot";
  writeExtrudedOctoMap({{&ground, 0.0}, {&upper, 3.0}}, 2.0, ot);
  const OccupancyMap from_bt = sliceOctoMap(path, 3.3), from_ot = sliceOctoMap(ot, 3.3);
  ASSERT_EQ(from_ot.width(), from_bt.width());
  ASSERT_EQ(from_ot.height(), from_bt.height());
  for (int cy = 0; cy < from_ot.height(); cy += 5)
    for (int cx = 0; cx < from_ot.width(); cx += 5) ASSERT_EQ(from_ot.at(cx, cy), from_bt.at(cx, cy));
}

}  // namespace
}  // namespace da_bsp
