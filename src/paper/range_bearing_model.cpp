#include "da_bsp_planner/paper/range_bearing_model.h"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

#include "da_bsp_planner/core/common/gaussian.h"
#include "da_bsp_planner/core/common/se2.h"
#include "da_bsp_planner/core/common/se2_prior_residual.h"
#include "da_bsp_planner/core/common/validation.h"
#include "da_bsp_planner/paper/range_bearing_residual.h"

namespace da_bsp {
namespace {

Eigen::Matrix2d sqrtInformation(const Eigen::Matrix2d& R) {
  return Eigen::Matrix2d(R.llt().matrixL()).inverse();
}

}  // namespace

void RangeBearingSpec::validate() const {
  if (landmarks.empty()) throw std::invalid_argument("landmarks must not be empty");
  for (const auto& l : landmarks) requireFinite("landmarks", l);
  requireCovariance("R", R);
  requireAtLeast("max_iterations", max_iterations, 1);
}

RangeBearingLikelihood::RangeBearingLikelihood(std::shared_ptr<const RangeBearingSpec> spec, Eigen::Vector2d z)
    : spec_(std::move(spec)), z_(std::move(z)), sqrt_info_(sqrtInformation(spec_->R)) {}

double RangeBearingLikelihood::logLikelihood(const Eigen::VectorXd& x, int scene) const {
  const RangeBearingResidual f(spec_->landmarks.at(scene), z_, sqrt_info_);
  Eigen::Vector2d r;
  f(x.data(), r.data());
  return -0.5 * (r.squaredNorm() + logDet2Pi(spec_->R));
}

LocalPosterior RangeBearingLikelihood::solve(const Gaussian& prior, int scene) const {
  LocalPosterior out;
  // A reading whose residual overflows (1e300, say) would only send Ceres into invalid steps.
  if (!z_.allFinite() || prior.mean.size() != 3 || !std::isfinite(logLikelihood(prior.mean, scene))) return out;
  const Eigen::Matrix3d prior_sqrt_info = Eigen::Matrix3d(Eigen::Matrix3d(prior.cov).llt().matrixL()).inverse();
  Eigen::Vector3d x = prior.mean;

  ceres::Problem::Options problem_options;
  ceres::Problem problem(problem_options);
  problem.AddResidualBlock(Se2PriorResidual::create(prior.mean, prior_sqrt_info), nullptr, x.data());
  problem.AddResidualBlock(RangeBearingResidual::create(spec_->landmarks.at(scene), z_, sqrt_info_), nullptr, x.data());
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = spec_->max_iterations;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  // Laplace: the covariance is the inverse Gauss-Newton Hessian J^T J of the whitened residuals.
  ceres::CRSMatrix jac;
  double cost = 0.0;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, &jac);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(jac.num_rows, jac.num_cols);
  for (int r = 0; r < jac.num_rows; ++r)
    for (int k = jac.rows[r]; k < jac.rows[r + 1]; ++k) J(r, jac.cols[k]) = jac.values[k];
  const Eigen::Matrix3d H = J.transpose() * J;
  const Eigen::LLT<Eigen::Matrix3d> llt(H);
  if (!x.allFinite() || llt.info() != Eigen::Success) {
    out.status = SolveStatus::kFailed;
    return out;
  }
  x[2] = wrapAngle(x[2]);
  out.posterior.mean = x;
  out.posterior.cov = llt.solve(Eigen::Matrix3d::Identity());
  out.posterior.cov = 0.5 * (out.posterior.cov + out.posterior.cov.transpose());
  out.log_likelihood = logLikelihood(out.posterior.mean, scene);
  out.status = summary.termination_type == ceres::CONVERGENCE ? SolveStatus::kConverged : SolveStatus::kNotConverged;
  return out;
}

RangeBearingModel::RangeBearingModel(RangeBearingSpec spec) : spec_(std::make_shared<const RangeBearingSpec>(std::move(spec))) {
  spec_->validate();
}

Eigen::Vector2d RangeBearingModel::predict(const Eigen::VectorXd& x, int scene) const {
  return RangeBearingResidual::predict(x.data(), spec_->landmarks.at(scene));
}

std::unique_ptr<ObservationLikelihood> RangeBearingModel::bind(const Eigen::Vector2d& z) const {
  return std::make_unique<RangeBearingLikelihood>(spec_, z);
}

std::unique_ptr<ObservationLikelihood> RangeBearingModel::simulate(const Eigen::VectorXd& x, int scene,
                                                                   std::mt19937_64& rng) const {
  const Eigen::Matrix2d L = spec_->R.llt().matrixL();
  std::normal_distribution<double> n01;
  Eigen::Vector2d z = predict(x, scene) + L * Eigen::Vector2d(n01(rng), n01(rng));
  z[1] = wrapAngle(z[1]);
  return bind(z);
}

}  // namespace da_bsp
