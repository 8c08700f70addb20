// The linear-Gaussian measurement model z = H x + c_i + v, v ~ N(0, R), with a scene-dependent offset
// c_i. The abstract example's h_i(x) = (x - x_i) + s_i is H = I, c_i = s_i - x_i. The per-hypothesis
// posterior is the Kalman update, in closed form.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "da_bsp_planner/core/models/observation_model.h"

namespace da_bsp {

struct LinearGaussianSpec {
  Eigen::MatrixXd H;                     // measurement matrix, m x n
  std::vector<Eigen::VectorXd> offsets;  // c_i per scene, each of size m
  Eigen::MatrixXd R;                     // measurement noise covariance, m x m

  void validate() const;  // throws std::invalid_argument naming the field
};

class LinearGaussianLikelihood final : public ObservationLikelihood {
 public:
  LinearGaussianLikelihood(std::shared_ptr<const LinearGaussianSpec> spec, Eigen::VectorXd z);
  double logLikelihood(const Eigen::VectorXd& x, int scene) const override;
  LocalPosterior solve(const Gaussian& prior, int scene) const override;

 private:
  std::shared_ptr<const LinearGaussianSpec> spec_;
  Eigen::VectorXd z_;
};

class LinearGaussianModel final : public ObservationModel {
 public:
  explicit LinearGaussianModel(LinearGaussianSpec spec);
  Eigen::VectorXd predict(const Eigen::VectorXd& x, int scene) const;  // h(x, A_scene)
  std::unique_ptr<ObservationLikelihood> bind(const Eigen::VectorXd& z) const;
  std::unique_ptr<ObservationLikelihood> simulate(const Eigen::VectorXd& x, int scene, std::mt19937_64& rng) const override;
  const LinearGaussianSpec& spec() const { return *spec_; }

 private:
  std::shared_ptr<const LinearGaussianSpec> spec_;
};

}  // namespace da_bsp
