#include "da_bsp_planner/core/belief/belief_io.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>

namespace da_bsp {

Gmm loadBelief(const std::string& path, int num_floors) {
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": cannot read belief YAML: " + e.what());
  }
  const YAML::Node list = doc["initial_components"];
  if (!list || !list.IsSequence()) throw std::runtime_error(path + ": initial_components: needs a list");
  Gmm out;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string field = path + ": initial_components[" + std::to_string(k) + "]";
    const YAML::Node n = list[k];
    if (!n["x"] || !n["y"]) throw std::runtime_error(field + ": needs x and y");
    try {
      const double sxy = n["sigma_xy"] ? n["sigma_xy"].as<double>() : 0.3;
      const double syaw = n["sigma_yaw"] ? n["sigma_yaw"].as<double>() : 0.1;
      const double sx = n["sigma_x"] ? n["sigma_x"].as<double>() : sxy;  // along-x drift, e.g. after a corridor
      const double sy = n["sigma_y"] ? n["sigma_y"].as<double>() : sxy;
      Component c;
      c.mean = Eigen::Vector3d(n["x"].as<double>(), n["y"].as<double>(), n["yaw"] ? n["yaw"].as<double>() : 0.0);
      c.cov = Eigen::Vector3d(sx * sx, sy * sy, syaw * syaw).asDiagonal();
      c.weight = n["weight"] ? n["weight"].as<double>() : 1.0;
      c.floor = n["floor"] ? n["floor"].as<int>() : 0;
      if (!c.mean.allFinite()) throw std::runtime_error(field + ": x, y and yaw must be finite");
      if (!(sx > 0.0) || !(sy > 0.0) || !(syaw > 0.0))
        throw std::runtime_error(field + ": sigma_xy (sigma_x, sigma_y) and sigma_yaw must be > 0");
      if (!(c.weight > 0.0) || !std::isfinite(c.weight)) throw std::runtime_error(field + ".weight must be > 0");
      if (c.floor < 0 || c.floor >= num_floors) throw std::runtime_error(field + ".floor " + std::to_string(c.floor) + " is not a floor");
      out.components.push_back(c);
    } catch (const YAML::Exception&) {
      throw std::runtime_error(field + ": a value has the wrong type");
    }
  }
  if (!out.empty()) normalize(out);
  return out;
}

}  // namespace da_bsp
