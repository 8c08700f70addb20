#include "da_bsp_planner/core/laser/scan_matcher.h"

#include <ceres/tiny_solver.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>

#include "da_bsp_planner/core/common/se2.h"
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

namespace {

// The MAP problem of one match for Ceres' TinySolver (a dense Levenberg-Marquardt for small problems,
// without the general solver's per-solve set-up, which cost more than the 60 returns): the scan's
// robustified residuals, then the whitened prior's three.
struct MatchProblem {
  using Scalar = double;
  enum { NUM_RESIDUALS = Eigen::Dynamic, NUM_PARAMETERS = 3 };

  MatchProblem(const ScanCost& scan, const Eigen::Vector3d& mean, const Eigen::Matrix3d& sqrt_info)
      : scan_(scan), mean_(mean), sqrt_info_(sqrt_info), n_(scan.num_residuals()), residuals_(n_), row_major_(3 * n_) {}

  int NumResiduals() const { return n_ + 3; }

  // `jacobian`: column-major, NumResiduals() x 3 (TinySolver's layout; ScanCost's is row-major).
  // TinySolver evaluates an accepted step twice, the cost and then the Jacobian at the same x: the
  // Jacobian costs the scan little more than its residuals, so each evaluation keeps both and the
  // second is a copy (a third of a match's time).
  bool operator()(const double* x, double* residuals, double* jacobian) const {
    if (!(valid_ && x[0] == x_[0] && x[1] == x_[1] && x[2] == x_[2])) {
      double* row_major = row_major_.data();
      valid_ = scan_.Evaluate(&x, residuals_.data(), &row_major);
      if (!valid_) return false;
      std::copy(x, x + 3, x_);
    }
    std::copy(residuals_.begin(), residuals_.end(), residuals);
    const Eigen::Vector3d d(x[0] - mean_.x(), x[1] - mean_.y(), wrapAngle(x[2] - mean_.z()));
    Eigen::Map<Eigen::Vector3d>(residuals + n_) = sqrt_info_ * d;
    if (jacobian) {
      const int rows = n_ + 3;
      for (int k = 0; k < n_; ++k)
        for (int c = 0; c < 3; ++c) jacobian[c * rows + k] = row_major_[3 * k + c];
      for (int i = 0; i < 3; ++i)
        for (int c = 0; c < 3; ++c) jacobian[c * rows + n_ + i] = sqrt_info_(i, c);
    }
    return true;
  }

 private:
  const ScanCost& scan_;
  Eigen::Vector3d mean_;
  Eigen::Matrix3d sqrt_info_;
  int n_;
  // The last evaluation: one solve per problem object, not shared between threads.
  mutable bool valid_ = false;
  mutable double x_[3] = {0.0, 0.0, 0.0};
  mutable std::vector<double> residuals_;
  mutable std::vector<double> row_major_;
};

}  // namespace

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

  const ScanCost scan(field, beams.points, model_.options().sigma_hit, options_.robust_scale,
                      model_.tempering(beams.points.size()));
  const MatchProblem problem(scan, prior.mean, prior_sqrt_info);
  ceres::TinySolver<MatchProblem> solver;
  solver.options.max_num_iterations = options_.max_iterations;
  // Scan matches need sub-millimetre, not 1e-8 relative, precision: the looser tolerances halve the
  // iterations on a likelihood field's plateaus.
  // TinySolver stops on an absolute change of |f|^2 (twice the cost), where Ceres' solver takes the
  // tolerance relative to the cost it has reached: solve against the starting cost, then, if that is
  // what stopped it, polish against the cost reached (a start far from the optimum, as a global
  // search's lattice pose, would otherwise stop early).
  Eigen::VectorXd f0(problem.NumResiduals());
  problem(x.data(), f0.data(), nullptr);
  solver.options.function_tolerance = options_.function_tolerance * f0.squaredNorm();
  solver.options.parameter_tolerance = options_.parameter_tolerance;
  using Solver = ceres::TinySolver<MatchProblem>;
  Solver::Status status = solver.Solve(problem, &x).status;
  out.iterations = solver.summary.iterations;
  if (status == Solver::COST_CHANGE_TOO_SMALL && out.iterations < options_.max_iterations) {
    solver.options.function_tolerance = options_.function_tolerance * 2.0 * solver.summary.final_cost;
    solver.options.max_num_iterations = options_.max_iterations - out.iterations;
    status = solver.Solve(problem, &x).status;
    out.iterations += solver.summary.iterations;
  }

  // Laplace: J^T J of the (robustified) residuals at the optimum, the prior's block included.
  Eigen::Matrix<double, Eigen::Dynamic, 3> jac(problem.NumResiduals(), 3);
  Eigen::VectorXd residuals(problem.NumResiduals());
  problem(x.data(), residuals.data(), jac.data());
  const Eigen::Matrix3d H = jac.transpose() * jac;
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
  else if (status != Solver::HIT_MAX_ITERATIONS)
    out.status = SolveStatus::kConverged;
  else
    out.status = SolveStatus::kNotConverged;
  return out;
}

}  // namespace da_bsp
