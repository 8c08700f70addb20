// make_octomap: extrudes map_server floors into one multi-floor binary OctoMap (.bt), so that worlds
// can be given as 3D maps (as from octomap_server) as well as 2D ones.
//   make_octomap --floor ELEVATION:MAP.yaml [--floor ...] [--wall-height M] --out FILE.bt
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "da_bsp_planner/core/world/map_io.h"

int main(int argc, char** argv) {
  std::vector<std::pair<double, std::string>> floors;
  double wall_height = 2.0;
  std::string out;
  try {
    for (int a = 1; a < argc; ++a) {
      const std::string arg = argv[a];
      if (a + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
      const std::string value = argv[++a];
      if (arg == "--floor") {
        const auto colon = value.find(':');
        if (colon == std::string::npos) throw std::invalid_argument("--floor takes ELEVATION:MAP.yaml");
        floors.emplace_back(std::stod(value.substr(0, colon)), value.substr(colon + 1));
      } else if (arg == "--wall-height") {
        wall_height = std::stod(value);
      } else if (arg == "--out") {
        out = value;
      } else {
        throw std::invalid_argument("unknown argument " + arg);
      }
    }
    if (floors.empty() || out.empty()) throw std::invalid_argument("needs at least one --floor and --out");
    std::vector<da_bsp::OccupancyMap> maps;
    for (const auto& f : floors) maps.push_back(da_bsp::loadMapServerMap(f.second));
    std::vector<da_bsp::ExtrudedFloor> extruded;
    for (std::size_t k = 0; k < maps.size(); ++k) extruded.push_back({&maps[k], floors[k].first});
    da_bsp::writeExtrudedOctoMap(extruded, wall_height, out);
    std::cout << "wrote " << out << " (" << floors.size() << " floors)\n";
  } catch (const std::exception& e) {
    std::cerr << "make_octomap: " << e.what()
              << "\nusage: make_octomap --floor ELEVATION:MAP.yaml [--floor ...] [--wall-height M] --out FILE.bt\n";
    return 2;
  }
  return 0;
}
