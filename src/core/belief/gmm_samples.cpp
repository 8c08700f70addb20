#include "da_bsp_planner/core/belief/gmm_samples.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace da_bsp {

std::vector<PoseSample> samplePoses(const Gmm& gmm, std::size_t n, std::uint64_t seed) {
  std::vector<PoseSample> out;
  if (gmm.empty() || n == 0) return out;
  double total = 0.0;
  for (const Component& c : gmm.components) total += c.weight;
  if (!(total > 0.0)) return out;
  // Largest remainders: floor(w n) each, the rest to the largest fractional parts.
  const std::size_t k = gmm.size();
  std::vector<std::size_t> count(k);
  std::vector<double> rest(k);
  std::size_t given = 0;
  for (std::size_t i = 0; i < k; ++i) {
    const double share = gmm.components[i].weight / total * static_cast<double>(n);
    count[i] = static_cast<std::size_t>(std::floor(share));
    rest[i] = share - static_cast<double>(count[i]);
    given += count[i];
  }
  std::vector<std::size_t> order(k);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&rest](std::size_t a, std::size_t b) { return rest[a] > rest[b]; });
  for (std::size_t j = 0; given < n && j < k; ++j, ++given) ++count[order[j]];
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  out.reserve(n);
  for (std::size_t i = 0; i < k; ++i) {
    const Component& c = gmm.components[i];
    const Eigen::Matrix3d l = Eigen::Matrix3d(c.cov).llt().matrixL();
    for (std::size_t s = 0; s < count[i]; ++s) {
      const Eigen::Vector3d x = Eigen::Vector3d(c.mean) + l * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
      out.push_back({Pose2::fromVector(x), c.floor});
    }
  }
  return out;
}

}  // namespace da_bsp
