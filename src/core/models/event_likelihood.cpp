#include "da_bsp_planner/core/models/event_likelihood.h"

#include <stdexcept>

namespace da_bsp {

double EventLikelihood::expectedProbability(int scene, const Gaussian& g) const {
  return probability(scene, g.mean);
}

std::vector<int> EventLikelihood::candidateScenes(const Component& c, double) const {
  std::vector<int> all;
  for (int i = 0; i < numScenes(); ++i)
    if (floorOf(i) == kAnyFloor || floorOf(i) == c.floor) all.push_back(i);
  return all;
}

int EventLikelihood::sampleScene(const Eigen::VectorXd& x, int floor, std::mt19937_64& rng) const {
  double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
  for (int i = 0; i < numScenes(); ++i) {
    if (floorOf(i) != kAnyFloor && floorOf(i) != floor) continue;
    u -= probability(i, x);
    if (u < 0.0) return i;
  }
  return -1;
}

UniformEvents::UniformEvents(int num_scenes) : n_(num_scenes) {
  if (num_scenes < 1) throw std::invalid_argument("UniformEvents needs at least one scene");
}

}  // namespace da_bsp
