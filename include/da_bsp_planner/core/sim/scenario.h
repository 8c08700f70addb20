// An evaluated situation in one file (config/scenarios/<name>.yaml): the world, the start belief the
// robot is given and where it truly is, one or more true starts. The simulator, the planner node,
// the evaluation tools and the tests all read it, so a situation is written once:
//   world: ../worlds/two_rooms.yaml        # relative to the scenario file
//   initial_components: [...]              # the start belief (core/belief/belief_io.h)
//   true_starts:
//     - {name: office_a, x: 2.5, y: 5.5, yaw: -1.5708, floor: 0}
#pragma once

#include <string>
#include <vector>

#include "da_bsp_planner/core/belief/gmm.h"
#include "da_bsp_planner/core/common/se2.h"

namespace da_bsp {

struct TrueStart {
  std::string name;
  Pose2 pose;
  int floor = 0;
};

struct Scenario {
  std::string path;   // the scenario file
  std::string world;  // the world file, as a path usable from here
  std::vector<TrueStart> true_starts;

  // The true start of that name (the first for ""); throws std::invalid_argument naming the known ones.
  const TrueStart& start(const std::string& name) const;
  // The start belief: the file's initial_components on the world's num_floors floors.
  Gmm belief(int num_floors) const;
};

// Throws std::runtime_error naming the file and the field (no world, no true start, a floor that is
// not an integer, a non-finite pose, two starts of one name).
Scenario loadScenario(const std::string& path);

}  // namespace da_bsp
