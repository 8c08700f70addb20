// The event likelihood of a building: scene A_i is observed from the poses inside its region on its
// floor, weighted by how likely the map says the robot can be there (its presence prior): 1 on a free
// cell, `unknown_prior` on an unknown (grey) cell, `occupied_prior` on an occupied one, 0 off the map.
// A grey cell or a wall cell only lowers the prior: maps built from laser data leave doorways grey and
// draw walls a cell thick or a cell off, and a hypothesis forbidden there could never recover. E[P]
// under a Gaussian is taken at the sigma points of its position, so a component straddling a border
// shares its weight fairly.
#pragma once

#include "da_bsp_planner/core/models/event_likelihood.h"
#include "da_bsp_planner/core/world/world.h"

namespace da_bsp {

struct SceneEventsOptions {
  double unknown_prior = 0.1;    // presence prior of an unknown cell, relative to a free one, (0, 1]
  double occupied_prior = 0.01;  // of an occupied cell, (0, 1]

  void validate() const;
};

class SceneEvents final : public EventLikelihood {
 public:
  explicit SceneEvents(const World& world, SceneEventsOptions options = SceneEventsOptions());  // borrowed

  int numScenes() const override { return static_cast<int>(world_.scenes.size()); }
  int floorOf(int scene) const override { return world_.scenes.at(scene).floor; }
  double probability(int scene, const Eigen::VectorXd& x) const override;
  double expectedProbability(int scene, const Gaussian& g) const override;
  std::vector<int> candidateScenes(const Component& c, double n_sigma) const override;
  // The presence prior of position p on `floor` (see above).
  double presence(int floor, const Eigen::Vector2d& p) const;
  // The scene of `floor` whose region holds p, or -1.
  int sceneAt(int floor, const Eigen::Vector2d& p) const;
  const World& world() const { return world_; }
  const SceneEventsOptions& options() const { return options_; }

 private:
  const World& world_;
  SceneEventsOptions options_;
};

}  // namespace da_bsp
