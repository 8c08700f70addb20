// A world that is not its map: what a real building does to a map made at another time. A copy of the
// map's world with unmapped objects added in its free space (furniture brought in, a closed door, a
// standing person: boxes of object_size), and mapped obstacles removed (furniture taken away, an open
// door: the occupied cells of a box of object_size around a random occupied cell made free), each at
// its rate per 100 m² of the floor's free space, deterministic for a seed. The simulator ray-casts and
// collides with the copy while the node localises on the map, so calibration, the rostests and the
// closed loop see the mismatch every real map has (docs/realdata.md measures its effect).
#pragma once

#include <cstdint>

#include "da_bsp_planner/core/world/world.h"

namespace da_bsp {

struct MapMismatchOptions {
  double added_per_100m2 = 0.0;    // unmapped objects per 100 m² of free space, >= 0
  double removed_per_100m2 = 0.0;  // mapped obstacles removed per 100 m² of free space, >= 0
  double object_size = 0.5;        // [m] side of an added object and of a removed patch, > 0
  double keep_clear = 0.6;         // [m] added objects keep this far from `keep_clear_of` (the start)
  std::uint64_t seed = 1;

  bool any() const { return added_per_100m2 > 0.0 || removed_per_100m2 > 0.0; }
  void validate() const;  // throws std::invalid_argument naming the field
};

struct MapMismatch {
  World world;  // the true world
  std::size_t added = 0, removed = 0;
};

// The map's world with the changes; scenes as the map's. `keep_clear_of` (floor, x, y): no object is
// added there (the robot's start).
MapMismatch mismatchWorld(const World& map, const MapMismatchOptions& options, int keep_clear_floor = -1,
                          const Eigen::Vector2d& keep_clear_of = Eigen::Vector2d::Zero());

}  // namespace da_bsp
