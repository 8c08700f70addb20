// Loading floors: map_server YAML + PGM (trinary and scale modes, negate, thresholds, origin), and
// OctoMap .bt / .ot files sliced at a height. Writing: PGM + YAML (for generated worlds) and an
// extruded multi-floor OctoMap from 2D floors. Every error names the file and the field.
#pragma once

#include <string>
#include <vector>

#include "da_bsp_planner/core/world/occupancy_map.h"

namespace da_bsp {

// map_server's map YAML (image, resolution, origin, negate, occupied_thresh, free_thresh, mode).
OccupancyMap loadMapServerMap(const std::string& yaml_path);

// The cells of an OctoMap at height z [m] (within one voxel): occupied, free, or unknown where the
// tree has no node. Slices the bounding box of the tree's known space.
OccupancyMap sliceOctoMap(const std::string& path, double z);

struct ExtrudedFloor {
  const OccupancyMap* map;
  double elevation;  // [m] of the floor
};
// Writes an OctoMap, binary (.bt) or full (.ot): each floor's occupied cells as walls from its
// elevation up to elevation + wall_height, its free cells as free space over the same band.
void writeExtrudedOctoMap(const std::vector<ExtrudedFloor>& floors, double wall_height, const std::string& path);

// Writes map_server PGM + YAML (trinary; 0 occupied, 254 free, 205 unknown).
void writeMapServerMap(const OccupancyMap& map, const std::string& yaml_path);

}  // namespace da_bsp
