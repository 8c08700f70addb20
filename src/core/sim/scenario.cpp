#include "da_bsp_planner/core/sim/scenario.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>

#include "da_bsp_planner/core/belief/belief_io.h"

namespace da_bsp {

const TrueStart& Scenario::start(const std::string& name) const {
  if (name.empty()) return true_starts.front();
  std::string known;
  for (const TrueStart& s : true_starts) {
    if (s.name == name) return s;
    known += (known.empty() ? "" : ", ") + s.name;
  }
  throw std::invalid_argument(path + ": no true start '" + name + "' (it has " + known + ")");
}

Gmm Scenario::belief(int num_floors) const {
  return loadBelief(path, num_floors);
}

Scenario loadScenario(const std::string& path) {
  Scenario s;
  s.path = path;
  auto fail = [&](const std::string& what) { return std::runtime_error(path + ": " + what); };
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw fail(e.what());
  }
  if (!doc["world"] || !doc["world"].IsScalar()) throw fail("world (the world file, relative to the scenario) is required");
  const std::string world = doc["world"].as<std::string>();
  const std::size_t slash = path.find_last_of('/');
  s.world = (world.empty() || world[0] == '/' || slash == std::string::npos) ? world : path.substr(0, slash + 1) + world;
  const YAML::Node starts = doc["true_starts"];
  if (!starts || !starts.IsSequence() || starts.size() == 0)
    throw fail("true_starts (a list of {name, x, y, yaw, floor}) is required");
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const std::string where = "true_starts[" + std::to_string(k) + "]";
    const YAML::Node n = starts[k];
    TrueStart t;
    try {
      t.name = n["name"].as<std::string>();
      t.pose = Pose2{n["x"].as<double>(), n["y"].as<double>(), n["yaw"].as<double>()};
      t.floor = n["floor"] ? n["floor"].as<int>() : 0;
    } catch (const YAML::Exception&) {
      throw fail(where + ": needs name, x, y, yaw (numbers) and an integer floor");
    }
    if (!std::isfinite(t.pose.x) || !std::isfinite(t.pose.y) || !std::isfinite(t.pose.yaw))
      throw fail(where + ": the pose must be finite");
    if (t.floor < 0) throw fail(where + ": floor must be at least 0");
    for (const TrueStart& other : s.true_starts)
      if (other.name == t.name) throw fail(where + ": a second start named '" + t.name + "'");
    s.true_starts.push_back(t);
  }
  return s;
}

}  // namespace da_bsp
