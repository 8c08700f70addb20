// The event likelihood of a building: scene A_i is observed from the free poses inside its region on
// its floor (poses in walls or unknown space see no scene). E[P] under a Gaussian is taken at the
// sigma points of its position, so a component straddling a border shares its weight fairly.
#pragma once

#include "da_bsp_planner/core/event_likelihood.h"
#include "da_bsp_planner/core/world.h"

namespace da_bsp {

class SceneEvents final : public EventLikelihood {
 public:
  explicit SceneEvents(const World& world);  // borrowed

  int numScenes() const override { return static_cast<int>(world_.scenes.size()); }
  int floorOf(int scene) const override { return world_.scenes.at(scene).floor; }
  double probability(int scene, const Eigen::VectorXd& x) const override;
  double expectedProbability(int scene, const Gaussian& g) const override;
  std::vector<int> candidateScenes(const Component& c, double n_sigma) const override;

 private:
  const World& world_;
};

}  // namespace da_bsp
