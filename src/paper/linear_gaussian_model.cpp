#include "da_bsp_planner/paper/linear_gaussian_model.h"

#include <Eigen/Cholesky>
#include <stdexcept>
#include <string>

#include "da_bsp_planner/core/common/gaussian.h"
#include "da_bsp_planner/core/common/validation.h"

namespace da_bsp {

void LinearGaussianSpec::validate() const {
  if (H.size() == 0) throw std::invalid_argument("H must not be empty");
  requireFinite("H", H);
  if (R.rows() != H.rows()) throw std::invalid_argument("R must be square with the rows of H");
  requireCovariance("R", R);
  if (offsets.empty()) throw std::invalid_argument("offsets must give one vector per scene");
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    if (offsets[i].size() != H.rows()) throw std::invalid_argument("offsets[" + std::to_string(i) + "] must have the rows of H");
    requireFinite("offsets[" + std::to_string(i) + "]", offsets[i]);
  }
}

LinearGaussianLikelihood::LinearGaussianLikelihood(std::shared_ptr<const LinearGaussianSpec> spec, Eigen::VectorXd z)
    : spec_(std::move(spec)), z_(std::move(z)) {
  if (z_.size() != spec_->H.rows()) throw std::invalid_argument("observation size does not match H");
}

double LinearGaussianLikelihood::logLikelihood(const Eigen::VectorXd& x, int scene) const {
  const StateSpace obs = StateSpace::euclidean(static_cast<int>(z_.size()));
  return logDensity({spec_->H * x + spec_->offsets.at(scene), spec_->R}, z_, obs);
}

LocalPosterior LinearGaussianLikelihood::solve(const Gaussian& prior, int scene) const {
  LocalPosterior out;
  if (!z_.allFinite()) return out;  // kNoInformation
  const Eigen::MatrixXd& H = spec_->H;
  const Eigen::MatrixXd S = H * prior.cov * H.transpose() + spec_->R;
  const Eigen::LLT<Eigen::MatrixXd> llt(S);
  if (llt.info() != Eigen::Success) {
    out.status = SolveStatus::kFailed;
    return out;
  }
  const Eigen::MatrixXd K = llt.solve(H * prior.cov).transpose();  // Sigma H^T S^-1
  const Eigen::VectorXd innovation = z_ - (H * prior.mean + spec_->offsets.at(scene));
  out.posterior.mean = prior.mean + K * innovation;
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(prior.cov.rows(), prior.cov.cols());
  // Joseph form keeps the covariance symmetric positive definite under rounding.
  const Eigen::MatrixXd A = I - K * H;
  out.posterior.cov = A * prior.cov * A.transpose() + K * spec_->R * K.transpose();
  out.posterior.cov = 0.5 * (out.posterior.cov + out.posterior.cov.transpose());
  out.log_likelihood = logLikelihood(out.posterior.mean, scene);
  out.status = std::isfinite(out.log_likelihood) ? SolveStatus::kConverged : SolveStatus::kFailed;
  return out;
}

LinearGaussianModel::LinearGaussianModel(LinearGaussianSpec spec)
    : spec_(std::make_shared<const LinearGaussianSpec>(std::move(spec))) {
  spec_->validate();
}

Eigen::VectorXd LinearGaussianModel::predict(const Eigen::VectorXd& x, int scene) const {
  return spec_->H * x + spec_->offsets.at(scene);
}

std::unique_ptr<ObservationLikelihood> LinearGaussianModel::bind(const Eigen::VectorXd& z) const {
  return std::make_unique<LinearGaussianLikelihood>(spec_, z);
}

std::unique_ptr<ObservationLikelihood> LinearGaussianModel::simulate(const Eigen::VectorXd& x, int scene,
                                                                     std::mt19937_64& rng) const {
  const Eigen::MatrixXd L = spec_->R.llt().matrixL();
  std::normal_distribution<double> n01;
  Eigen::VectorXd e(spec_->R.rows());
  for (int k = 0; k < e.size(); ++k) e[k] = n01(rng);
  return bind(predict(x, scene) + L * e);
}

}  // namespace da_bsp
