#include "da_bsp_planner/core/laser/scan_matcher.h"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "da_bsp_planner/core/common/se2_prior_residual.h"
#include "da_bsp_planner/core/common/validation.h"
#include "da_bsp_planner/core/laser/scan_cost.h"

namespace da_bsp {

void ScanMatcherOptions::validate() const {
  requirePositive("robust_scale", robust_scale);
  requireAtLeast("max_iterations", max_iterations, 1);
  requirePositive("degenerate_sigma", degenerate_sigma);
  requireAtLeast("min_returns", min_returns, 1);
  requireOpenUnit("function_tolerance", function_tolerance);
  requireOpenUnit("parameter_tolerance", parameter_tolerance);
}

ScanMatcher::ScanMatcher(const BeamModel& model, ScanMatcherOptions options) : model_(model), options_(options) {
  options_.validate();
}

ScanMatch ScanMatcher::match(const BeamSet& beams, const DistanceField& field, const Gaussian& prior,
                             const Pose2& initial) const {
  ScanMatch out;
  if (static_cast<int>(beams.points.size()) < options_.min_returns) return out;  // kNoInformation
  if (prior.mean.size() != 3 || !prior.mean.allFinite() || !isCovariance(prior.cov)) {
    out.status = SolveStatus::kFailed;
    return out;
  }
  const Eigen::Matrix3d prior_cov = prior.cov;
  const Eigen::Matrix3d prior_sqrt_info = Eigen::Matrix3d(prior_cov.llt().matrixL()).inverse();
  Eigen::Vector3d x = initial.vector();

  ceres::Problem problem;
  problem.AddResidualBlock(
      new ScanCost(field, beams.points, model_.options().sigma_hit, options_.robust_scale, model_.tempering(beams.points.size())),
      nullptr, x.data());
  problem.AddResidualBlock(Se2PriorResidual::create(prior.mean, prior_sqrt_info), nullptr, x.data());

  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = options_.max_iterations;
  solver.logging_type = ceres::SILENT;
  solver.num_threads = 1;
  // Scan matches need sub-millimetre, not Ceres' default 1e-8 relative, precision: the looser
  // tolerances halve the iterations on a likelihood field's plateaus.
  solver.function_tolerance = options_.function_tolerance;
  solver.parameter_tolerance = options_.parameter_tolerance;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  out.iterations = static_cast<int>(summary.iterations.size());

  // Laplace: J^T J of the (robustified) residuals at the optimum, the prior's block included.
  ceres::CRSMatrix jac;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), nullptr, nullptr, nullptr, &jac);
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (int r = 0; r < jac.num_rows; ++r) {
    Eigen::RowVector3d row = Eigen::RowVector3d::Zero();
    for (int k = jac.rows[r]; k < jac.rows[r + 1]; ++k) row[jac.cols[k]] = jac.values[k];
    H += row.transpose() * row;
  }
  const Eigen::LLT<Eigen::Matrix3d> llt(H);
  if (!x.allFinite() || !H.allFinite() || llt.info() != Eigen::Success) {
    out.status = SolveStatus::kFailed;
    return out;
  }
  x[2] = wrapAngle(x[2]);
  out.posterior.mean = x;
  Eigen::Matrix3d cov = llt.solve(Eigen::Matrix3d::Identity());
  out.posterior.cov = 0.5 * (cov + cov.transpose());
  // What the scan alone pins down in translation: the information it adds over the prior.
  const Eigen::Matrix2d scan_info = (H - prior_cov.inverse()).topLeftCorner<2, 2>();
  const double weakest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(scan_info).eigenvalues().minCoeff();
  if (weakest < 1.0 / (options_.degenerate_sigma * options_.degenerate_sigma))
    out.status = SolveStatus::kDegenerate;
  else if (summary.termination_type == ceres::CONVERGENCE)
    out.status = SolveStatus::kConverged;
  else
    out.status = SolveStatus::kNotConverged;
  return out;
}

}  // namespace da_bsp
