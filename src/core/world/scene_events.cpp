#include "da_bsp_planner/core/world/scene_events.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>

#include "da_bsp_planner/core/common/validation.h"

namespace da_bsp {

void SceneEventsOptions::validate() const {
  requirePositive("unknown_prior", unknown_prior);
  requirePositive("occupied_prior", occupied_prior);
  if (unknown_prior > 1.0) throw std::invalid_argument("unknown_prior must be at most 1");
  if (occupied_prior > 1.0) throw std::invalid_argument("occupied_prior must be at most 1");
}

SceneEvents::SceneEvents(const World& world, SceneEventsOptions options) : world_(world), options_(options) {
  options_.validate();
}

double SceneEvents::presence(int floor, const Eigen::Vector2d& p) const {
  if (!p.allFinite()) return 0.0;
  const OccupancyMap& map = *world_.floors.at(floor).map;
  const Eigen::Vector2i c = map.cellOf(p);
  if (!map.contains(c.x(), c.y())) return 0.0;
  switch (map.at(c.x(), c.y())) {
    case Cell::kFree:
      return 1.0;
    case Cell::kUnknown:
      return options_.unknown_prior;
    case Cell::kOccupied:
      return options_.occupied_prior;
  }
  return 0.0;
}

int SceneEvents::sceneAt(int floor, const Eigen::Vector2d& p) const {
  for (int i = 0; i < numScenes(); ++i)
    if (world_.scenes[i].floor == floor && world_.scenes[i].region.contains(p)) return i;
  return -1;
}

double SceneEvents::probability(int scene, const Eigen::VectorXd& x) const {
  const Scene& s = world_.scenes.at(scene);
  const Eigen::Vector2d p = x.head<2>();
  return s.region.contains(p) ? presence(s.floor, p) : 0.0;
}

double SceneEvents::expectedProbability(int scene, const Gaussian& g) const {
  // Unscented points of the position marginal: the mean, and +-sqrt(2 + kappa) along each axis of
  // its Cholesky factor, with kappa = 1 (weights 1/3 and 1/6 each).
  const Eigen::Matrix2d L = Eigen::Matrix2d(g.cov.topLeftCorner<2, 2>()).llt().matrixL();
  const double spread = std::sqrt(3.0);
  Eigen::VectorXd x = g.mean;
  double p = probability(scene, x) / 3.0;
  for (int axis = 0; axis < 2; ++axis)
    for (double sign : {-1.0, 1.0}) {
      x.head<2>() = g.mean.head<2>() + sign * spread * L.col(axis);
      p += probability(scene, x) / 6.0;
    }
  return p;
}

std::vector<int> SceneEvents::candidateScenes(const Component& c, double n_sigma) const {
  const Eigen::Vector2d half(n_sigma * std::sqrt(c.cov(0, 0)), n_sigma * std::sqrt(c.cov(1, 1)));
  const Eigen::Vector2d lo = c.mean.head<2>() - half, hi = c.mean.head<2>() + half;
  std::vector<int> out;
  for (int i = 0; i < numScenes(); ++i) {
    const Scene& s = world_.scenes[i];
    if (s.floor != c.floor) continue;
    if (s.region.max().x() < lo.x() || s.region.min().x() > hi.x() || s.region.max().y() < lo.y() || s.region.min().y() > hi.y())
      continue;
    out.push_back(i);
  }
  return out;
}

}  // namespace da_bsp
