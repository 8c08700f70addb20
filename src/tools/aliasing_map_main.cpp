// aliasing_map: where a building looks the same. For a world file it writes, per floor, a map of how
// many distinct places the calibrated evidence cannot tell apart from the scan at each cell
// (core/laser/aliasing_map.h), in map_server's format, so RViz shows it as a map:
//   aliasing_map --world W.yaml [--out PREFIX] [--cell 1.0] [--headings 4] [--min-relative 0.1]
//                [--beams 181] [--fov 180] [--range 8] [--simulated-laser]
// PREFIX defaults to the world file without .yaml plus "_aliasing". The laser is a SICK-like
// 180-degree scanner with the node's default evidence (config/da_bsp_planner.yaml); --simulated-laser
// takes the simulator's untempered one instead.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "da_bsp_planner/core/laser/aliasing_map.h"
#include "da_bsp_planner/core/world/world.h"

using namespace da_bsp;

int main(int argc, char** argv) {
  std::string world_path, prefix;
  AliasingMapOptions o;
  int beams = 181;
  double fov = 180.0, range = 8.0;
  bool simulated = false;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&]() -> std::string {
      if (k + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++k];
    };
    try {
      if (a == "--world")
        world_path = value();
      else if (a == "--out")
        prefix = value();
      else if (a == "--cell")
        o.cell = std::stod(value());
      else if (a == "--headings")
        o.headings = std::stoi(value());
      else if (a == "--min-relative")
        o.min_relative = std::stod(value());
      else if (a == "--beams")
        beams = std::stoi(value());
      else if (a == "--fov")
        fov = std::stod(value());
      else if (a == "--range")
        range = std::stod(value());
      else if (a == "--simulated-laser")
        simulated = true;
      else
        throw std::invalid_argument("unknown argument " + a);
    } catch (const std::exception& e) {
      std::cerr << "aliasing_map: " << e.what()
                << "\nusage: aliasing_map --world W.yaml [--out PREFIX] [--cell M] [--headings N]\n"
                << "                    [--min-relative R] [--beams N] [--fov DEG] [--range M] [--simulated-laser]\n";
      return 2;
    }
  }
  if (world_path.empty()) {
    std::cerr << "aliasing_map: --world is required\n";
    return 2;
  }
  if (prefix.empty()) prefix = defaultAliasingPrefix(world_path);
  try {
    const World world = loadWorld(world_path);
    const double half = 0.5 * fov * M_PI / 180.0;
    const LaserModel model(world, Pose2{0.1, 0.0, 0.0}, makeScanLayout(beams, -half, half, 0.05, range),
                           simulated ? simulatedLaserOptions() : LaserModelOptions());
    const SceneEvents events(world);
    const GlobalSearcher searcher(model, events, GlobalSearchOptions());
    const auto start = std::chrono::steady_clock::now();
    int last = -1;
    const auto layers = aliasingMap(searcher, o, [&](int done, int total) {
      const int percent = 100 * done / total;
      if (percent / 10 != last / 10) {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::printf("aliasing_map: %d of %d cells (%.0f s)\n", done, total, s);
        std::fflush(stdout);
        last = percent;
      }
    });
    for (const AliasingLayer& layer : layers) {
      saveAliasingLayer(layer, world.floors[layer.floor].name, prefix);
      int sampled = 0, aliased = 0;
      for (int n : layer.places) {
        sampled += n > 0;
        aliased += n > 1;
      }
      std::printf("aliasing_map: %s: %d of %d sampled cells have look-alikes -> %s_%s.yaml\n",
                  world.floors[layer.floor].name.c_str(), aliased, sampled, prefix.c_str(),
                  world.floors[layer.floor].name.c_str());
    }
  } catch (const std::exception& e) {
    std::cerr << "aliasing_map: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
