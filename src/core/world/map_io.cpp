#include "da_bsp_planner/core/world/map_io.h"

#include <octomap/OcTree.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace da_bsp {
namespace {

constexpr double kMinResolution = 1e-3;    // [m] a finer cell is no building map
constexpr double kMaxMapCoordinate = 1e6;  // [m] as the belief's coordinates (input_checks.h)

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  throw std::runtime_error(file + ": " + what);
}

std::string directoryOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

// Next header token of a PNM file, skipping comments.
std::string pnmToken(std::istream& in) {
  std::string token;
  while (in >> token) {
    if (token[0] == '#') {
      std::string rest;
      std::getline(in, rest);
      continue;
    }
    return token;
  }
  return {};
}

struct Pgm {
  int width = 0, height = 0, maxval = 0;
  std::vector<int> pixels;  // row-major, row 0 at the top
};

Pgm readPgm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open image");
  Pgm pgm;
  const std::string magic = pnmToken(in);
  if (magic != "P5" && magic != "P2") fail(path, "not a PGM image (magic '" + magic + "')");
  try {
    pgm.width = std::stoi(pnmToken(in));
    pgm.height = std::stoi(pnmToken(in));
    pgm.maxval = std::stoi(pnmToken(in));
  } catch (const std::exception&) {
    fail(path, "bad PGM header");
  }
  if (pgm.width <= 0 || pgm.height <= 0 || pgm.maxval <= 0 || pgm.maxval > 65535) fail(path, "bad PGM header");
  const std::size_t n = static_cast<std::size_t>(pgm.width) * pgm.height;
  // The header's size against the file's, before allocating: a corrupt header must not claim gigabytes.
  const std::streampos data_start = in.tellg();
  in.seekg(0, std::ios::end);
  const std::streamoff left = in.tellg() - data_start;
  in.seekg(data_start);
  const std::size_t per_pixel = magic == "P5" ? (pgm.maxval > 255 ? 2 : 1) : 2;  // P2: a digit and a space at least
  if (left < 0 || static_cast<std::size_t>(left) / per_pixel + 1 < n)
    fail(path, "PGM header says " + std::to_string(pgm.width) + " x " + std::to_string(pgm.height) + " but the file holds " +
                   std::to_string(left) + " bytes of data (truncated)");
  pgm.pixels.resize(n);
  if (magic == "P5") {
    in.get();  // the single whitespace after maxval
    const int bytes = pgm.maxval > 255 ? 2 : 1;
    std::vector<unsigned char> raw(n * bytes);
    if (!in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size())))
      fail(path, "PGM data is truncated");
    for (std::size_t k = 0; k < n; ++k) pgm.pixels[k] = bytes == 1 ? raw[k] : (raw[2 * k] << 8) | raw[2 * k + 1];
  } else {
    for (std::size_t k = 0; k < n; ++k)
      if (!(in >> pgm.pixels[k])) fail(path, "PGM data is truncated");
  }
  return pgm;
}

template <typename T>
T required(const YAML::Node& node, const std::string& key, const std::string& file) {
  if (!node[key]) fail(file, "missing field '" + key + "'");
  try {
    return node[key].as<T>();
  } catch (const YAML::Exception&) {
    fail(file, "field '" + key + "' has the wrong type");
  }
}

}  // namespace

OccupancyMap loadMapServerMap(const std::string& yaml_path) {
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(yaml_path);
  } catch (const YAML::Exception& e) {
    fail(yaml_path, std::string("cannot read map YAML: ") + e.what());
  }
  std::string image = required<std::string>(doc, "image", yaml_path);
  if (image.empty()) fail(yaml_path, "field 'image' is empty");
  if (image[0] != '/') image = directoryOf(yaml_path) + "/" + image;
  const double resolution = required<double>(doc, "resolution", yaml_path);
  if (!(resolution > 0.0) || !std::isfinite(resolution)) fail(yaml_path, "field 'resolution' must be > 0");
  // A cell under a millimetre is no building map (1e-12 once passed, and its grids overflowed).
  if (resolution < kMinResolution)
    fail(yaml_path, "field 'resolution' " + std::to_string(resolution) + " m is below " + std::to_string(kMinResolution) + " m");
  const auto origin = required<std::vector<double>>(doc, "origin", yaml_path);
  if (origin.size() != 3 || !std::isfinite(origin[0]) || !std::isfinite(origin[1]))
    fail(yaml_path, "field 'origin' must be [x, y, yaw]");
  // Cell indices and distances are taken relative to the origin: 1e300 once crashed start-up.
  if (std::abs(origin[0]) > kMaxMapCoordinate || std::abs(origin[1]) > kMaxMapCoordinate)
    fail(yaml_path, "field 'origin' must lie within " + std::to_string(static_cast<long>(kMaxMapCoordinate)) + " m of 0");
  if (std::abs(origin[2]) > 1e-9) fail(yaml_path, "field 'origin': a rotated map (yaw != 0) is not supported");
  const int negate = doc["negate"] ? doc["negate"].as<int>() : 0;
  const double occupied = required<double>(doc, "occupied_thresh", yaml_path);
  const double free = required<double>(doc, "free_thresh", yaml_path);
  if (!(free >= 0.0 && free < occupied && occupied <= 1.0))
    fail(yaml_path, "fields 'free_thresh' and 'occupied_thresh' need 0 <= free_thresh < occupied_thresh <= 1");
  const std::string mode = doc["mode"] ? doc["mode"].as<std::string>() : "trinary";
  if (mode != "trinary" && mode != "scale") fail(yaml_path, "field 'mode' must be trinary or scale (got " + mode + ")");

  const Pgm pgm = readPgm(image);
  std::vector<Cell> cells(pgm.pixels.size());
  for (int row = 0; row < pgm.height; ++row)
    for (int col = 0; col < pgm.width; ++col) {
      const double v = static_cast<double>(pgm.pixels[static_cast<std::size_t>(row) * pgm.width + col]) / pgm.maxval;
      // map_server: occupancy probability is (1 - v), or v when negated. In scale mode the
      // intermediate values are probabilities; both modes classify by the same thresholds here.
      const double p = negate ? v : 1.0 - v;
      const Cell c = p > occupied ? Cell::kOccupied : (p < free ? Cell::kFree : Cell::kUnknown);
      cells[static_cast<std::size_t>(pgm.height - 1 - row) * pgm.width + col] = c;  // row 0 is the top
    }
  return OccupancyMap(pgm.width, pgm.height, resolution, Eigen::Vector2d(origin[0], origin[1]), std::move(cells));
}

OccupancyMap sliceOctoMap(const std::string& path, double z) {
  std::unique_ptr<octomap::OcTree> tree;
  const bool binary = path.size() > 3 && path.compare(path.size() - 3, 3, ".bt") == 0;
  if (binary) {
    tree = std::make_unique<octomap::OcTree>(0.1);
    if (!tree->readBinary(path)) fail(path, "cannot read binary OctoMap");
  } else {
    std::unique_ptr<octomap::AbstractOcTree> any(octomap::AbstractOcTree::read(path));
    auto* as_tree = dynamic_cast<octomap::OcTree*>(any.get());
    if (!as_tree) fail(path, "not an OcTree (.ot) file");
    any.release();
    tree.reset(as_tree);
  }
  if (tree->size() == 0) fail(path, "the OctoMap is empty");
  double x0, y0, z0, x1, y1, z1;
  tree->getMetricMin(x0, y0, z0);
  tree->getMetricMax(x1, y1, z1);
  if (z < z0 || z > z1) {
    std::ostringstream s;
    s << "slice height " << z << " m lies outside the map's [" << z0 << ", " << z1 << "] m";
    fail(path, s.str());
  }
  const double res = tree->getResolution();
  const int width = static_cast<int>(std::ceil((x1 - x0) / res));
  const int height = static_cast<int>(std::ceil((y1 - y0) / res));
  std::vector<Cell> cells(static_cast<std::size_t>(width) * height, Cell::kUnknown);
  for (int cy = 0; cy < height; ++cy)
    for (int cx = 0; cx < width; ++cx) {
      const octomap::OcTreeNode* node = tree->search(x0 + (cx + 0.5) * res, y0 + (cy + 0.5) * res, z);
      if (node) cells[static_cast<std::size_t>(cy) * width + cx] = tree->isNodeOccupied(node) ? Cell::kOccupied : Cell::kFree;
    }
  return OccupancyMap(width, height, res, Eigen::Vector2d(x0, y0), std::move(cells));
}

void writeExtrudedOctoMap(const std::vector<ExtrudedFloor>& floors, double wall_height, const std::string& path) {
  if (floors.empty()) throw std::invalid_argument("no floors to extrude");
  if (!(wall_height > 0.0)) throw std::invalid_argument("wall_height must be > 0");
  const double res = floors.front().map->resolution();
  octomap::OcTree tree(res);
  for (const ExtrudedFloor& f : floors) {
    if (std::abs(f.map->resolution() - res) > 1e-9) throw std::invalid_argument("floors must share one resolution");
    for (int cy = 0; cy < f.map->height(); ++cy)
      for (int cx = 0; cx < f.map->width(); ++cx) {
        const Cell c = f.map->at(cx, cy);
        if (c == Cell::kUnknown) continue;
        const Eigen::Vector2d p = f.map->centerOf(cx, cy);
        for (double z = f.elevation + 0.5 * res; z < f.elevation + wall_height; z += res)
          tree.updateNode(octomap::point3d(p.x(), p.y(), z), c == Cell::kOccupied, true);
      }
  }
  tree.updateInnerOccupancy();
  const bool full = path.size() > 3 && path.compare(path.size() - 3, 3, ".ot") == 0;  // with probabilities
  if (!(full ? tree.write(path) : tree.writeBinary(path))) throw std::runtime_error(path + ": cannot write OctoMap");
}

void writeMapServerMap(const OccupancyMap& map, const std::string& yaml_path) {
  std::string stem = yaml_path;
  if (stem.size() > 5 && stem.compare(stem.size() - 5, 5, ".yaml") == 0) stem.resize(stem.size() - 5);
  const std::string pgm_path = stem + ".pgm";
  std::ofstream pgm(pgm_path, std::ios::binary);
  if (!pgm) throw std::runtime_error(pgm_path + ": cannot write");
  pgm << "P5\n" << map.width() << " " << map.height() << "\n255\n";
  for (int row = 0; row < map.height(); ++row)
    for (int cx = 0; cx < map.width(); ++cx) {
      const Cell c = map.at(cx, map.height() - 1 - row);
      pgm.put(static_cast<char>(c == Cell::kOccupied ? 0 : (c == Cell::kFree ? 254 : 205)));
    }
  std::ofstream yaml(yaml_path);
  if (!yaml) throw std::runtime_error(yaml_path + ": cannot write");
  const auto slash = pgm_path.find_last_of('/');
  yaml << "image: " << (slash == std::string::npos ? pgm_path : pgm_path.substr(slash + 1)) << "\n"
       << "resolution: " << map.resolution() << "\n"
       << "origin: [" << map.origin().x() << ", " << map.origin().y() << ", 0.0]\n"
       << "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n";
}

}  // namespace da_bsp
