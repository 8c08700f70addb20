// The simulator's world that is not its map (core/sim/map_mismatch.h): objects added in free space and
// mapped obstacles removed at their rates, none added at the start, the same world for the same seed,
// and a scan from the same pose that differs from the map's.
#include <gtest/gtest.h>

#include "da_bsp_planner/core/sim/map_mismatch.h"
#include "laser_fixtures.h"

namespace da_bsp {
namespace {

std::size_t differing(const World& a, const World& b, Cell from, Cell to) {
  std::size_t n = 0;
  for (std::size_t f = 0; f < a.floors.size(); ++f) {
    const OccupancyMap &m = *a.floors[f].map, &t = *b.floors[f].map;
    for (int y = 0; y < m.height(); ++y)
      for (int x = 0; x < m.width(); ++x) n += m.at(x, y) == from && t.at(x, y) == to;
  }
  return n;
}

TEST(MapMismatch, AddsAndRemovesAtItsRatesAndKeepsTheStartClear) {
  const World map = loadWorld(sourcePath("config/worlds/two_rooms.yaml"));
  const MapMismatch none = mismatchWorld(map, MapMismatchOptions());
  EXPECT_EQ(differing(map, none.world, Cell::kFree, Cell::kOccupied) + differing(map, none.world, Cell::kOccupied, Cell::kFree),
            0u);
  EXPECT_EQ(none.world.scenes.size(), map.scenes.size());

  MapMismatchOptions o;
  o.removed_per_100m2 = 20.0;
  o.seed = 4;
  o.added_per_100m2 = 100.0;  // dense enough that one would land at the start (seen failing without the check)
  const Eigen::Vector2d start(3.0, 5.5);
  const MapMismatch changed = mismatchWorld(map, o, 0, start);
  EXPECT_GT(changed.added, 0u);
  EXPECT_GT(changed.removed, 0u);
  EXPECT_GT(differing(map, changed.world, Cell::kFree, Cell::kOccupied), 0u);
  EXPECT_GT(differing(map, changed.world, Cell::kOccupied, Cell::kFree), 0u);
  EXPECT_GT(changed.world.floors[0].field->distance(start.x(), start.y()), 0.5);  // nothing added at the start
  const MapMismatch again = mismatchWorld(map, o, 0, start);
  EXPECT_EQ(differing(changed.world, again.world, Cell::kFree, Cell::kOccupied), 0u);  // deterministic
  EXPECT_EQ(again.added, changed.added);

  // The robot's laser sees the true world: a scan from one pose differs from the map's.
  const LaserModel on_map(map, Pose2{0.1, 0.0, 0.0}, sickLayout(), simulatedLaserOptions());
  const LaserModel on_truth(changed.world, Pose2{0.1, 0.0, 0.0}, sickLayout(), simulatedLaserOptions());
  const LaserScan a = on_map.expectedScan(Pose2{start.x(), start.y(), 1.2}, 0);
  const LaserScan b = on_truth.expectedScan(Pose2{start.x(), start.y(), 1.2}, 0);
  std::size_t different = 0;
  for (std::size_t k = 0; k < a.ranges.size(); ++k) different += std::abs(a.ranges[k] - b.ranges[k]) > 0.1;
  EXPECT_GT(different, 0u);
}

TEST(MapMismatch, BadRatesAreRefusedNamingTheField) {
  const World map = loadWorld(sourcePath("config/worlds/two_rooms.yaml"));
  MapMismatchOptions o;
  o.added_per_100m2 = -1.0;
  try {
    mismatchWorld(map, o);
    FAIL() << "a negative rate was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mismatch_added_per_100m2"), std::string::npos) << e.what();
  }
  o.added_per_100m2 = 1.0;
  o.object_size = 0.0;
  EXPECT_THROW(mismatchWorld(map, o), std::invalid_argument);
}

}  // namespace
}  // namespace da_bsp
