// A building: floors, each an occupancy map at an elevation with its likelihood field and ray caster,
// and the scene space {A_i}, named regions of the floors. Loaded from a world YAML (config/worlds):
//
//   frame: map
//   laser_height: 0.3            # [m] above each floor, where OctoMaps are sliced
//   scene_size: 4.0              # [m] side of the automatic places, for floors without scenes
//   max_distance: 2.0            # [m] cap of the likelihood field
//   floors:
//     - {name: f1, elevation: 0.0, map: maps/f1.yaml}        # map_server YAML, relative to this file
//     - {name: f2, elevation: 3.0, octomap: maps/b.bt}       # or an OctoMap, sliced per floor
//   scenes:                                                  # optional
//     - {name: lobby, floor: f1, polygon: [[0, 0], [4, 0], [4, 4], [0, 4]]}
//
// A map_server YAML (image, resolution, origin, ...) is a world too: one floor named after the file,
// in frame `map`, with the defaults above, so the map an AMCL setup serves can be given as is.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "da_bsp_planner/core/common/polygon.h"
#include "da_bsp_planner/core/world/distance_field.h"
#include "da_bsp_planner/core/world/occupancy_map.h"
#include "da_bsp_planner/core/world/raycaster.h"

namespace da_bsp {

struct Floor {
  std::string name;
  double elevation = 0.0;  // [m]
  std::unique_ptr<OccupancyMap> map;
  std::unique_ptr<DistanceField> field;
  std::unique_ptr<Raycaster> raycaster;
};

struct Scene {
  std::string name;
  int floor = 0;
  Polygon region;
};

struct World {
  std::string frame = "map";
  double laser_height = 0.3;
  std::vector<Floor> floors;
  std::vector<Scene> scenes;

  int floorIndex(const std::string& name) const;  // -1 if none
};

struct WorldOptions {
  double scene_size = 4.0;    // [m]
  double max_distance = 2.0;  // [m]
};

// Adds a floor (builds its field and ray caster).
void addFloor(World& world, std::string name, double elevation, OccupancyMap map, double max_distance);
// Splits each floor that has no scene into square places of `size` holding free space.
void partitionScenes(World& world, double size);

// Throws std::runtime_error naming the file and the field: a missing map, a scene on an unknown floor,
// a self-intersecting polygon, a resolution <= 0, ...
World loadWorld(const std::string& yaml_path);

}  // namespace da_bsp
