#include "da_bsp_planner/core/scene_events.h"

#include <Eigen/Cholesky>
#include <cmath>

namespace da_bsp {

SceneEvents::SceneEvents(const World& world) : world_(world) {}

double SceneEvents::probability(int scene, const Eigen::VectorXd& x) const {
  const Scene& s = world_.scenes.at(scene);
  const Eigen::Vector2d p = x.head<2>();
  return (s.region.contains(p) && world_.floors[s.floor].map->isFree(p)) ? 1.0 : 0.0;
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
    if (s.region.max().x() < lo.x() || s.region.min().x() > hi.x() || s.region.max().y() < lo.y() ||
        s.region.min().y() > hi.y())
      continue;
    out.push_back(i);
  }
  return out;
}

}  // namespace da_bsp
