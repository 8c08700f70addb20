#include "da_bsp_planner/core/laser/aliasing_map.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "da_bsp_planner/core/common/validation.h"

namespace da_bsp {

void AliasingMapOptions::validate() const {
  requirePositive("cell", cell);
  requireAtLeast("headings", headings, 1);
  requireOpenUnit("min_relative", min_relative);
  requireNonNegative("clearance", clearance);
}

int AliasingLayer::atPoint(const Eigen::Vector2d& p) const {
  const int i = static_cast<int>(std::floor((p.x() - origin.x()) / cell));
  const int j = static_cast<int>(std::floor((p.y() - origin.y()) / cell));
  return (i >= 0 && j >= 0 && i < width && j < height) ? at(i, j) : 0;
}

std::vector<AliasingLayer> aliasingMap(const GlobalSearcher& searcher, const AliasingMapOptions& options,
                                       const std::function<void(int, int)>& progress) {
  options.validate();
  const LaserModel& model = searcher.model();
  const World& world = model.world();
  std::vector<AliasingLayer> layers;
  struct Sample {
    int layer, i, j;
    Eigen::Vector2d p;
  };
  std::vector<Sample> samples;
  for (std::size_t f = 0; f < world.floors.size(); ++f) {
    const Floor& floor = world.floors[f];
    AliasingLayer layer;
    layer.floor = static_cast<int>(f);
    layer.cell = options.cell;
    layer.origin = floor.map->minCorner();
    const Eigen::Vector2d size = floor.map->maxCorner() - floor.map->minCorner();
    layer.width = std::max(1, static_cast<int>(std::ceil(size.x() / options.cell)));
    layer.height = std::max(1, static_cast<int>(std::ceil(size.y() / options.cell)));
    layer.places.assign(static_cast<std::size_t>(layer.width) * layer.height, 0);
    for (int j = 0; j < layer.height; ++j)
      for (int i = 0; i < layer.width; ++i) {
        const Eigen::Vector2d p = layer.origin + options.cell * Eigen::Vector2d(i + 0.5, j + 0.5);
        const Eigen::Vector2i c = floor.map->cellOf(p);
        if (floor.map->contains(c.x(), c.y()) && floor.map->at(c.x(), c.y()) == Cell::kFree &&
            floor.field->atCell(c.x(), c.y()) >= options.clearance)
          samples.push_back({static_cast<int>(layers.size()), i, j, p});
      }
    layers.push_back(std::move(layer));
  }
  int done = 0;
  for (const Sample& s : samples) {
    AliasingLayer& layer = layers[s.layer];
    int most = 1;
    for (int h = 0; h < options.headings; ++h) {
      const Pose2 pose{s.p.x(), s.p.y(), wrapAngle(2.0 * M_PI * h / options.headings)};
      const GlobalHypotheses g = searcher.search(model.expectedScan(pose, layer.floor));
      if (g.belief.empty()) continue;  // a scan with too few returns to localise: no evidence either way
      double heaviest = 0.0;
      for (const Component& c : g.belief.components) heaviest = std::max(heaviest, c.weight);
      const auto n = std::count_if(g.belief.components.begin(), g.belief.components.end(),
                                   [&](const Component& c) { return c.weight >= options.min_relative * heaviest; });
      most = std::max(most, static_cast<int>(n));
    }
    layer.places[static_cast<std::size_t>(s.j) * layer.width + s.i] = most;
    if (progress) progress(++done, static_cast<int>(samples.size()));
  }
  return layers;
}

void saveAliasingLayer(const AliasingLayer& layer, const std::string& floor_name, const std::string& prefix) {
  const std::string pgm = prefix + "_" + floor_name + ".pgm", yaml = prefix + "_" + floor_name + ".yaml";
  std::ofstream img(pgm, std::ios::binary);
  if (!img) throw std::runtime_error("cannot write " + pgm);
  img << "P5\n" << layer.width << " " << layer.height << "\n255\n";
  for (int j = layer.height - 1; j >= 0; --j)  // the image's first row is the map's top
    for (int i = 0; i < layer.width; ++i) {
      const int n = layer.at(i, j);
      img.put(static_cast<char>(n <= 0 ? 0 : 255 - 30 * (std::min(n, 8) - 1)));
    }
  std::ofstream y(yaml);
  if (!y) throw std::runtime_error("cannot write " + yaml);
  const std::size_t slash = pgm.find_last_of('/');
  y << "# The aliasing map of floor " << floor_name << ": look-alike places per cell (aliasing_map).\n"
    << "image: " << (slash == std::string::npos ? pgm : pgm.substr(slash + 1)) << "\n"
    << "resolution: " << layer.cell << "\norigin: [" << layer.origin.x() << ", " << layer.origin.y() << ", 0.0]\n"
    << "negate: 0\noccupied_thresh: 0.99\nfree_thresh: 0.01\nmode: scale\n";
}

AliasingLayer loadAliasingLayer(const std::string& yaml_path, int floor) {
  auto fail = [&](const std::string& why) { return std::runtime_error(yaml_path + ": " + why); };
  AliasingLayer layer;
  layer.floor = floor;
  std::string image;
  try {
    const YAML::Node y = YAML::LoadFile(yaml_path);
    image = y["image"].as<std::string>();
    layer.cell = y["resolution"].as<double>();
    layer.origin = Eigen::Vector2d(y["origin"][0].as<double>(), y["origin"][1].as<double>());
  } catch (const YAML::Exception& e) {
    throw fail(std::string("not an aliasing map (image, resolution, origin): ") + e.what());
  }
  if (!(layer.cell > 0.0) || !layer.origin.allFinite()) throw fail("resolution must be positive and origin finite");
  const std::size_t slash = yaml_path.find_last_of('/');
  if (!image.empty() && image[0] != '/' && slash != std::string::npos) image = yaml_path.substr(0, slash + 1) + image;
  std::ifstream in(image, std::ios::binary);
  std::string magic;
  int max = 0;
  if (!(in >> magic >> layer.width >> layer.height >> max) || magic != "P5" || max != 255 || layer.width <= 0 ||
      layer.height <= 0 || layer.width > 100000 || layer.height > 100000)
    throw fail(image + " is not an 8-bit binary PGM");
  in.get();
  std::vector<unsigned char> grey(static_cast<std::size_t>(layer.width) * layer.height);
  if (!in.read(reinterpret_cast<char*>(grey.data()), static_cast<std::streamsize>(grey.size())))
    throw fail(image + " is truncated");
  layer.places.assign(grey.size(), 0);
  for (int j = 0; j < layer.height; ++j)
    for (int i = 0; i < layer.width; ++i) {
      const int v = grey[static_cast<std::size_t>(layer.height - 1 - j) * layer.width + i];
      layer.places[static_cast<std::size_t>(j) * layer.width + i] = v == 0 ? 0 : 1 + (255 - v + 15) / 30;
    }
  return layer;
}

std::string defaultAliasingPrefix(const std::string& world_yaml) {
  const std::size_t dot = world_yaml.rfind(".yaml");
  return (dot == std::string::npos ? world_yaml : world_yaml.substr(0, dot)) + "_aliasing";
}

std::vector<FoundLayer> findAliasingLayers(const std::string& prefix, const std::vector<std::string>& floor_names,
                                           const std::string& world_yaml, std::vector<std::string>* stale) {
  namespace fs = std::filesystem;
  std::vector<FoundLayer> out;
  std::error_code ec;
  const bool dated = !world_yaml.empty() && fs::exists(world_yaml, ec);
  for (std::size_t f = 0; f < floor_names.size(); ++f) {
    const std::string path = prefix + "_" + floor_names[f] + ".yaml";
    if (!fs::exists(path, ec)) continue;
    if (dated && fs::last_write_time(path, ec) < fs::last_write_time(world_yaml, ec)) {
      if (stale) stale->push_back(path);
      continue;
    }
    out.push_back({loadAliasingLayer(path, static_cast<int>(f)), path});
  }
  return out;
}

}  // namespace da_bsp
