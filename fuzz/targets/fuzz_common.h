// What the fuzz targets share: the two_rooms world and its models (built once), the robot's start
// belief, a byte reader, and the invariant every update must keep.
#pragma once

#include <unistd.h>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include "da_bsp_planner/core/belief/gmm.h"
#include "da_bsp_planner/core/common/validation.h"
#include "da_bsp_planner/core/inference/belief_tracker.h"
#include "da_bsp_planner/core/laser/laser_model.h"
#include "da_bsp_planner/core/models/se2_motion_model.h"
#include "da_bsp_planner/core/world/scene_events.h"
#include "da_bsp_planner/core/world/world.h"

namespace da_bsp_fuzz {

inline std::string sourcePath(const std::string& relative) {
  return std::string(DA_BSP_SOURCE_DIR) + "/" + relative;
}

struct Models {
  da_bsp::World world = da_bsp::loadWorld(sourcePath("config/worlds/two_rooms.yaml"));
  da_bsp::LaserModel laser{world, da_bsp::Pose2{0.1, 0.0, 0.0}, da_bsp::makeScanLayout(181, -M_PI / 2, M_PI / 2, 0.05, 8.0),
                           da_bsp::simulatedLaserOptions()};
  da_bsp::SceneEvents events{world};
  da_bsp::Se2MotionModel motion{da_bsp::Se2MotionOptions()};
};
inline Models& models() {
  static Models m;
  return m;
}

// The start of two_rooms_kidnap.bag: the robot in the corridor at (3.0, 1.8), facing +x.
inline da_bsp::Gmm startBelief() {
  da_bsp::Component c;
  c.mean = Eigen::Vector3d(3.0, 1.8, 0.0);
  c.cov = Eigen::Vector3d(0.04, 0.04, 0.01).asDiagonal();
  da_bsp::Gmm g;
  g.components = {c};
  return g;
}

// Reads fixed-size values off the input; past its end, zeros.
struct Reader {
  const std::uint8_t* data;
  std::size_t size, at = 0;
  template <typename T>
  T next() {
    T v{};
    if (at + sizeof(T) <= size) std::memcpy(&v, data + at, sizeof(T));
    at += sizeof(T);
    return v;
  }
  std::size_t left() const { return at < size ? size - at : 0; }
  // A pose (x, y, yaw) and a row-major 3x3 covariance, as the seeds lay them out.
  da_bsp::Pose2 pose() {
    da_bsp::Pose2 p;
    p.x = next<double>();
    p.y = next<double>();
    p.yaw = next<double>();
    return p;
  }
  Eigen::Matrix3d covariance() {
    Eigen::Matrix3d c;
    for (int i = 0; i < 9; ++i) c(i / 3, i % 3) = next<double>();
    return c;
  }
};

// The invariant: finite, normalised, valid covariances. A violation is a finding.
inline void requireValid(const da_bsp::Gmm& gmm) {
  if (gmm.empty()) return;
  double sum = 0.0;
  for (const da_bsp::Component& c : gmm.components) {
    if (!(c.weight >= 0.0) || !std::isfinite(c.weight) || !c.mean.allFinite() || !da_bsp::isCovariance(c.cov)) std::abort();
    sum += c.weight;
  }
  if (std::abs(sum - 1.0) > 1e-6) std::abort();
}

// The input as a file (for the loaders), in a directory of its own; `maps` links to the shipped maps
// so that a world file's relative map paths resolve.
inline std::string writeInput(const std::uint8_t* data, std::size_t size, const std::string& name) {
  static const std::string dir = [] {
    char tmpl[] = "/tmp/da_bsp_fuzz_XXXXXX";
    const std::string d = mkdtemp(tmpl);
    const int linked = symlink(sourcePath("config/worlds/maps").c_str(), (d + "/maps").c_str());
    (void)linked;
    return d;
  }();
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace da_bsp_fuzz
