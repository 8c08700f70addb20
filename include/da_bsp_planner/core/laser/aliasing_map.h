// The aliasing map of a building: at each cell of a coarse grid over every floor's free space, how
// many distinct places give a scan the calibrated evidence cannot tell apart from the scan seen
// there. Each sample is a noise-free scan ray-cast at the cell's centre for a few headings, put
// through the same global search as global_localization; the places that search keeps at a weight of
// at least `min_relative` of the heaviest are the cell's look-alikes (the most over the headings).
// It shows a deployer where the robot will need data association, before it drives there.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "da_bsp_planner/core/laser/global_search.h"

namespace da_bsp {

struct AliasingMapOptions {
  double cell = 1.0;          // [m] grid of the samples
  int headings = 4;           // per cell, evenly from 0
  double min_relative = 0.1;  // a place counts when its weight is at least this fraction of the heaviest
  double clearance = 0.3;     // [m] cells whose centre is closer to an obstacle are not sampled

  void validate() const;
};

struct AliasingLayer {
  int floor = 0;
  double cell = 1.0;       // [m]
  Eigen::Vector2d origin;  // of cell (0, 0)'s corner, in the world frame
  int width = 0, height = 0;
  std::vector<int> places;  // row-major; 0: not sampled (occupied, unknown or too close to a wall)
  int at(int i, int j) const { return places[static_cast<std::size_t>(j) * width + i]; }
  int atPoint(const Eigen::Vector2d& p) const;  // 0 outside the layer
};

// One layer per floor. `progress(done, total)` is called after each sampled cell (may be empty).
std::vector<AliasingLayer> aliasingMap(const GlobalSearcher& searcher, const AliasingMapOptions& options,
                                       const std::function<void(int, int)>& progress = {});

// map_server's format, one cell per pixel: PREFIX_<floor name>.pgm (white: one place, a darker grey
// per look-alike, 255 - 30 (places - 1) down to 45 for 8 or more; black: not sampled) and
// PREFIX_<floor name>.yaml (mode scale: RViz shows it as a map, one place free, more places darker).
void saveAliasingLayer(const AliasingLayer& layer, const std::string& floor_name, const std::string& prefix);
// Where the aliasing_map tool caches a world's layers by default: the world file without .yaml, plus
// "_aliasing" (PREFIX_<floor name>.yaml next to the world file).
std::string defaultAliasingPrefix(const std::string& world_yaml);
// The layers PREFIX_<floor name>.yaml found for `floor_names` (index = floor), each with the path it
// came from. A layer older than `world_yaml` (when given) is stale: the world changed after it was
// computed; it is left out and its path added to *stale.
struct FoundLayer {
  AliasingLayer layer;
  std::string path;
};
std::vector<FoundLayer> findAliasingLayers(const std::string& prefix, const std::vector<std::string>& floor_names,
                                           const std::string& world_yaml, std::vector<std::string>* stale);

// The layer saveAliasingLayer wrote to `yaml_path` (its floor index `floor`); throws std::runtime_error
// naming the file for a missing or malformed one.
AliasingLayer loadAliasingLayer(const std::string& yaml_path, int floor);

}  // namespace da_bsp
