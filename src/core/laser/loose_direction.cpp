#include "da_bsp_planner/core/laser/loose_direction.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace da_bsp {

LooseProfile profileAlongLoosest(const std::function<double(const Eigen::Vector3d&)>& score, const Eigen::Vector3d& mean,
                                 const Eigen::Matrix3d& cov, double peak, const Eigen::Matrix3d& extent,
                                 const LooseSteps& steps) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d v = eig.eigenvectors().col(2);
  const double lambda = eig.eigenvalues()(2);
  const double reach = 3.0 * std::sqrt(std::max(0.0, v.dot(extent * v)));
  constexpr double kDrop = 12.0;  // [nats]: what lies beyond holds < 1e-5 of a step's weight
  const double h = std::max({steps.min_step, reach / steps.max_steps, steps.sigma_fraction * std::sqrt(lambda)});
  LooseProfile out;
  double mass = 1.0, first = 0.0, second = 0.0;  // of exp(score - peak), in steps of h; t = 0 counted
  for (const double dir : {-1.0, 1.0})
    for (double t = h; t <= reach; t += h) {
      const double w = std::exp(score(mean + dir * t * v) - peak);
      ++out.evaluations;
      if (!(w > std::exp(-kDrop))) break;
      mass += w;
      first += w * dir * t;
      second += w * t * t;
    }
  const double shift = first / mass, var = std::max(second / mass - shift * shift, h * h / 12.0);
  out.mean = mean + shift * v;
  out.cov = cov + (var - lambda) * v * v.transpose();
  out.log_correction = std::log(mass * h) - 0.5 * std::log(2.0 * M_PI * lambda);
  return out;
}

}  // namespace da_bsp
