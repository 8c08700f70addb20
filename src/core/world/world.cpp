#include "da_bsp_planner/core/world/world.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "da_bsp_planner/core/world/map_io.h"

namespace da_bsp {
namespace {

[[noreturn]] void fail(const std::string& file, const std::string& field, const std::string& what) {
  throw std::runtime_error(file + ": " + field + ": " + what);
}

// A path in a world file, relative to the world file's real location (through links).
// ${NAME} in a path is the environment variable NAME: world files reach data kept outside the package
// (the shared maps, ${DA_BSP_SHARED_DATA}) wherever the package is built or installed.
std::string expandEnvironment(const std::string& file, const std::string& path) {
  std::string out;
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (path.compare(k, 2, "${") != 0) {
      out += path[k];
      continue;
    }
    const std::size_t end = path.find('}', k);
    if (end == std::string::npos) throw std::runtime_error(file + ": '" + path + "': an unclosed ${");
    const std::string name = path.substr(k + 2, end - k - 2);
    const char* value = std::getenv(name.c_str());
    if (!value || !*value)
      throw std::runtime_error(file + ": '" + path + "' needs the environment variable " + name +
                               (name == "DA_BSP_SHARED_DATA"
                                    ? " (the folder with maps/ and recordings/, ../shared/data beside the repository; "
                                      "the workspace's setup.bash sets it)"
                                    : ""));
    out += value;
    k = end;
  }
  return out;
}

std::string resolve(const std::string& file, const std::string& given) {
  const std::string relative = expandEnvironment(file, given);
  if (!relative.empty() && relative[0] == '/') return relative;
  char* real = ::realpath(file.c_str(), nullptr);
  const std::string path = real ? std::string(real) : file;
  std::free(real);
  const auto slash = path.find_last_of('/');
  return (slash == std::string::npos ? std::string(".") : path.substr(0, slash)) + "/" + relative;
}

template <typename T>
T get(const YAML::Node& node, const std::string& key, const std::string& file, const std::string& field) {
  if (!node[key]) fail(file, field + "." + key, "missing");
  try {
    return node[key].as<T>();
  } catch (const YAML::Exception&) {
    fail(file, field + "." + key, "has the wrong type");
  }
}

// node[key] as T when present, else fallback; a value of the wrong type names the file and the field.
template <typename T>
T optional(const YAML::Node& node, const std::string& key, const std::string& file, const std::string& field, T fallback) {
  if (!node[key]) return fallback;
  try {
    return node[key].as<T>();
  } catch (const YAML::Exception&) {
    fail(file, field, "has the wrong type");
  }
}

}  // namespace

int World::floorIndex(const std::string& name) const {
  for (std::size_t f = 0; f < floors.size(); ++f)
    if (floors[f].name == name) return static_cast<int>(f);
  return -1;
}

void addFloor(World& world, std::string name, double elevation, OccupancyMap map, double max_distance) {
  Floor f;
  f.name = std::move(name);
  f.elevation = elevation;
  f.map = std::make_unique<OccupancyMap>(std::move(map));
  f.field = std::make_unique<DistanceField>(*f.map, max_distance);
  f.raycaster = std::make_unique<Raycaster>(*f.map, *f.field);
  world.floors.push_back(std::move(f));
}

void partitionScenes(World& world, double size) {
  if (!(size > 0.0)) throw std::invalid_argument("scene_size must be > 0");
  for (std::size_t f = 0; f < world.floors.size(); ++f) {
    bool has_scene = false;
    for (const Scene& s : world.scenes) has_scene |= s.floor == static_cast<int>(f);
    if (has_scene) continue;
    const OccupancyMap& map = *world.floors[f].map;
    const int nx = static_cast<int>(std::ceil((map.maxCorner().x() - map.minCorner().x()) / size));
    const int ny = static_cast<int>(std::ceil((map.maxCorner().y() - map.minCorner().y()) / size));
    std::vector<bool> has_free(static_cast<std::size_t>(nx) * ny, false);
    for (int cy = 0; cy < map.height(); ++cy)
      for (int cx = 0; cx < map.width(); ++cx) {
        if (map.at(cx, cy) != Cell::kFree) continue;
        const Eigen::Vector2d p = map.centerOf(cx, cy) - map.minCorner();
        has_free[static_cast<std::size_t>(std::floor(p.y() / size)) * nx + static_cast<int>(std::floor(p.x() / size))] = true;
      }
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (!has_free[static_cast<std::size_t>(j) * nx + i]) continue;
        const Eigen::Vector2d lo = map.minCorner() + size * Eigen::Vector2d(i, j);
        world.scenes.push_back({world.floors[f].name + "/" + std::to_string(i) + "_" + std::to_string(j), static_cast<int>(f),
                                Polygon::box(lo, lo + Eigen::Vector2d(size, size))});
      }
  }
}

World loadWorld(const std::string& file) {
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(file + ": cannot read world YAML: " + e.what());
  }
  World world;
  if (doc.IsMap() && doc["image"] && !doc["floors"]) {
    // A map_server YAML (what AMCL's map_server serves): a building of one floor, named after the
    // file, its places partitioned automatically.
    std::string name = file.substr(file.find_last_of('/') + 1);  // npos + 1: the whole name
    name = name.substr(0, name.find_last_of('.'));
    try {
      addFloor(world, name.empty() ? "map" : name, 0.0, loadMapServerMap(file), WorldOptions().max_distance);
    } catch (const std::exception& e) {
      fail(file, "image", e.what());
    }
    partitionScenes(world, WorldOptions().scene_size);
    return world;
  }
  world.frame = optional<std::string>(doc, "frame", file, "frame", world.frame);
  if (world.frame.empty()) fail(file, "frame", "must not be empty");
  world.laser_height = optional<double>(doc, "laser_height", file, "laser_height", world.laser_height);
  WorldOptions options;
  options.scene_size = optional<double>(doc, "scene_size", file, "scene_size", options.scene_size);
  options.max_distance = optional<double>(doc, "max_distance", file, "max_distance", options.max_distance);
  if (!(options.scene_size > 0.0) || !std::isfinite(options.scene_size)) fail(file, "scene_size", "must be > 0 and finite");
  if (!(options.max_distance > 0.0) || !std::isfinite(options.max_distance)) fail(file, "max_distance", "must be > 0 and finite");
  if (!std::isfinite(world.laser_height)) fail(file, "laser_height", "must be finite");

  const YAML::Node floors = doc["floors"];
  if (!floors || !floors.IsSequence() || floors.size() == 0) fail(file, "floors", "needs at least one floor");
  for (std::size_t k = 0; k < floors.size(); ++k) {
    const std::string field = "floors[" + std::to_string(k) + "]";
    const YAML::Node f = floors[k];
    const std::string name = get<std::string>(f, "name", file, field);
    if (world.floorIndex(name) >= 0) fail(file, field + ".name", "duplicate floor '" + name + "'");
    const double elevation = optional<double>(f, "elevation", file, field + ".elevation", 0.0);
    if (!std::isfinite(elevation)) fail(file, field + ".elevation", "must be finite");
    if (!f["map"] && !f["octomap"]) fail(file, field, "needs 'map' (map_server YAML) or 'octomap' (.bt/.ot)");
    try {
      OccupancyMap map =
          f["map"] ? loadMapServerMap(resolve(file, get<std::string>(f, "map", file, field)))
                   : sliceOctoMap(resolve(file, get<std::string>(f, "octomap", file, field)), elevation + world.laser_height);
      addFloor(world, name, elevation, std::move(map), options.max_distance);
    } catch (const std::exception& e) {
      fail(file, field, e.what());
    }
  }
  if (const YAML::Node scenes = doc["scenes"]) {
    for (std::size_t k = 0; k < scenes.size(); ++k) {
      const std::string field = "scenes[" + std::to_string(k) + "]";
      const YAML::Node s = scenes[k];
      const std::string name = get<std::string>(s, "name", file, field);
      const std::string floor = get<std::string>(s, "floor", file, field);
      const int index = world.floorIndex(floor);
      if (index < 0) fail(file, field + ".floor", "unknown floor '" + floor + "'");
      std::vector<Eigen::Vector2d> vertices;
      for (const auto& v : get<std::vector<std::vector<double>>>(s, "polygon", file, field)) {
        if (v.size() != 2) fail(file, field + ".polygon", "vertices must be [x, y]");
        vertices.emplace_back(v[0], v[1]);
      }
      try {
        world.scenes.push_back({name, index, Polygon(vertices)});
      } catch (const std::invalid_argument& e) {
        fail(file, field + ".polygon", e.what());
      }
    }
  }
  partitionScenes(world, options.scene_size);
  return world;
}

}  // namespace da_bsp
