// A nonlinear measurement model: range and bearing from an SE(2) pose to one of several point
// landmarks (scene i = landmark i; identical-looking landmarks are aliased scenes). The per-hypothesis
// MAP is solved with Ceres and its covariance is the inverse Gauss-Newton Hessian (Laplace).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "da_bsp_planner/core/models/observation_model.h"

namespace da_bsp {

struct RangeBearingSpec {
  std::vector<Eigen::Vector2d> landmarks;                                        // [m], one per scene
  Eigen::Matrix2d R = (Eigen::Vector2d(0.05 * 0.05, 0.02 * 0.02)).asDiagonal();  // [m^2, rad^2]
  int max_iterations = 50;

  void validate() const;
};

class RangeBearingLikelihood final : public ObservationLikelihood {
 public:
  RangeBearingLikelihood(std::shared_ptr<const RangeBearingSpec> spec, Eigen::Vector2d z);
  double logLikelihood(const Eigen::VectorXd& x, int scene) const override;
  LocalPosterior solve(const Gaussian& prior, int scene) const override;

 private:
  std::shared_ptr<const RangeBearingSpec> spec_;
  Eigen::Vector2d z_;
  Eigen::Matrix2d sqrt_info_;
};

class RangeBearingModel final : public ObservationModel {
 public:
  explicit RangeBearingModel(RangeBearingSpec spec);
  Eigen::Vector2d predict(const Eigen::VectorXd& x, int scene) const;
  std::unique_ptr<ObservationLikelihood> bind(const Eigen::Vector2d& z) const;
  std::unique_ptr<ObservationLikelihood> simulate(const Eigen::VectorXd& x, int scene, std::mt19937_64& rng) const override;

 private:
  std::shared_ptr<const RangeBearingSpec> spec_;
};

}  // namespace da_bsp
