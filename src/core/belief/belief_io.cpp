#include "da_bsp_planner/core/belief/belief_io.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace da_bsp {
namespace {

template <typename T>
T field(const YAML::Node& n, const std::string& key, const std::string& where, T fallback) {
  if (!n[key]) return fallback;
  try {
    return n[key].as<T>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(where + "." + key + " must be " + (std::is_same<T, int>::value ? "an integer" : "a number") +
                                " (got '" + (n[key].IsScalar() ? n[key].Scalar() : std::string("a list or map")) + "')");
  }
}

double positive(const YAML::Node& n, const std::string& key, const std::string& where, double fallback) {
  const double v = field<double>(n, key, where, fallback);
  if (!(v > 0.0) || !std::isfinite(v)) throw std::invalid_argument(where + "." + key + " must be positive and finite");
  return v;
}

double sigma(const YAML::Node& n, const std::string& key, const std::string& where, double fallback) {
  const double v = field<double>(n, key, where, fallback);
  if (!(v >= kMinSigma && v <= kMaxSigma))
    throw std::invalid_argument(where + "." + key + " must be a standard deviation in [1e-6, 1e6] (got " + std::to_string(v) +
                                ")");
  return v;
}

}  // namespace

void BeliefDefaults::validate() const {
  for (const auto& [name, v] :
       {std::pair<const char*, double>{"initial_sigma_xy", initial_sigma_xy}, {"initial_sigma_yaw", initial_sigma_yaw}})
    if (!(v >= kMinSigma && v <= kMaxSigma))
      throw std::invalid_argument(std::string(name) + " must be a standard deviation in [1e-6, 1e6] (got " + std::to_string(v) +
                                  ")");
}

Gmm parseBelief(const YAML::Node& list, int num_floors, const std::string& where, const BeliefDefaults& d) {
  if (!list || !list.IsSequence()) throw std::invalid_argument(where + " must be a list");
  Gmm out;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string name = where + "[" + std::to_string(k) + "]";
    const YAML::Node n = list[k];
    if (!n.IsMap()) throw std::invalid_argument(name + " must be a map");
    if (!n["x"] || !n["y"]) throw std::invalid_argument(name + " needs x and y");
    const double sxy = sigma(n, "sigma_xy", name, d.initial_sigma_xy);
    const double syaw = sigma(n, "sigma_yaw", name, d.initial_sigma_yaw);
    const double sx = sigma(n, "sigma_x", name, sxy);  // along-x drift, e.g. after a corridor
    const double sy = sigma(n, "sigma_y", name, sxy);
    Component c;
    c.mean =
        Eigen::Vector3d(field<double>(n, "x", name, NAN), field<double>(n, "y", name, NAN), field<double>(n, "yaw", name, 0.0));
    if (!c.mean.allFinite()) throw std::invalid_argument(name + ": x, y and yaw must be finite");
    c.cov = Eigen::Vector3d(sx * sx, sy * sy, syaw * syaw).asDiagonal();
    c.weight = positive(n, "weight", name, 1.0);
    c.floor = field<int>(n, "floor", name, 0);
    if (c.floor < 0 || c.floor >= num_floors)
      throw std::invalid_argument(name + ".floor " + std::to_string(c.floor) + " is not a floor of the world");
    out.components.push_back(c);
  }
  if (!out.empty()) normalize(out);
  return out;
}

Gmm loadBelief(const std::string& path, int num_floors, const BeliefDefaults& defaults) {
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": cannot read belief YAML: " + e.what());
  }
  try {
    return parseBelief(doc["initial_components"], num_floors, "initial_components", defaults);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace da_bsp
