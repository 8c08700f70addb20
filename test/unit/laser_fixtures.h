// Shared setup of the laser tests: the shipped worlds, a SICK-like layout, free-pose sampling.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <string>

#include "da_bsp_planner/core/laser/laser_model.h"
#include "da_bsp_planner/core/models/se2_motion_model.h"
#include "da_bsp_planner/core/world/scene_events.h"
#include "da_bsp_planner/core/world/world.h"
#include "da_bsp_planner/paper/calibration_trials.h"  // sampleFreePose

namespace da_bsp {

inline std::string sourcePath(const std::string& relative) {
  return std::string(DA_BSP_SOURCE_DIR) + "/" + relative;
}
// The shared data: $DA_BSP_SHARED_DATA (setup.bash sets it), else ../shared/data beside the repository.
inline std::string sharedDir() {
  const char* env = std::getenv("DA_BSP_SHARED_DATA");
  return env && *env ? std::string(env) : std::string(DA_BSP_SHARED_DATA);
}
inline std::string sharedPath(const std::string& relative) {
  return sharedDir() + "/" + relative;
}
inline bool sharedDataPresent() {
  return std::ifstream(sharedPath("PROVENANCE.md")).good();
}
// In CI the shared data is always there: a test that needs it fails without it.
inline bool sharedDataRequired() {
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

}  // namespace da_bsp

// Tests of real data (the shared maps and recordings) skip, saying why, when it is absent; in CI
// (CI=true), where it is always there, its absence is a failure.
#define SKIP_WITHOUT_SHARED_DATA()                                                                                    \
  do {                                                                                                                \
    if (!::da_bsp::sharedDataPresent()) {                                                                             \
      if (::da_bsp::sharedDataRequired()) GTEST_FAIL() << "CI=true and no shared data at " << ::da_bsp::sharedDir();  \
      GTEST_SKIP() << "no shared data at " << ::da_bsp::sharedDir() << " (set DA_BSP_SHARED_DATA to ../shared/data)"; \
    }                                                                                                                 \
    setenv("DA_BSP_SHARED_DATA", ::da_bsp::sharedDir().c_str(), 0);                                                   \
  } while (0)

namespace da_bsp {

// SICK LMS200: 181 beams over 180 degrees, 8 m.
inline LaserScan sickLayout() {
  return makeScanLayout(181, -M_PI / 2, M_PI / 2, 0.05, 8.0);
}

// A scan with Gaussian range noise from base pose x.
inline LaserScan noisyScan(const LaserModel& model, const Pose2& x, int floor, double sigma, std::mt19937_64& rng) {
  LaserScan scan = model.expectedScan(x, floor);
  std::normal_distribution<double> n(0.0, sigma);
  for (float& r : scan.ranges)
    if (std::isfinite(r)) r = static_cast<float>(r + n(rng));
  return scan;
}

// two_rooms with the simulated SICK laser 0.1 m ahead of the base, its scenes, odometry motion and the
// shipped primitives: the models the bad-input and plan-request tests run against.
struct TwoRoomsModels {
  World world = loadWorld(sourcePath("config/worlds/two_rooms.yaml"));
  LaserModel laser{world, Pose2{0.1, 0.0, 0.0}, sickLayout(), simulatedLaserOptions()};
  SceneEvents events{world};
  Se2MotionModel motion{Se2MotionOptions()};
  std::vector<Primitive> primitives = loadPrimitives(sourcePath("config/primitives.yaml"));
};

// A pose drawn uniformly over [x0, x1] x [y0, y1] and every heading, redrawn until on a free cell of floor 0.
inline Pose2 freePoseIn(const World& world, double x0, double x1, double y0, double y1, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> x(x0, x1), y(y0, y1), yaw(-M_PI, M_PI);
  for (;;) {
    const Pose2 p{x(rng), y(rng), yaw(rng)};
    if (world.floors[0].map->isFree(Eigen::Vector2d(p.x, p.y))) return p;
  }
}

}  // namespace da_bsp
