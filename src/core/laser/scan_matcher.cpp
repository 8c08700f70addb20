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
// without the general solver's per-solve set-up, which cost more than the 60 returns). TinySolver
// uses the residuals r and Jacobian J only through J^T J, J^T r and r^T r, so the scan's hundreds of
// rows come to it as four with the same three: R and g with R^T R = J^T J and R^T g = J^T r, and one
// row of r^T r - g^T g with no gradient. Then the whitened prior's three rows. Its J^T J on the full
// Jacobian (Eigen's general product, with packing) was an eighth of an update.
struct MatchProblem {
  using Scalar = double;
  enum { NUM_RESIDUALS = 7, NUM_PARAMETERS = 3 };

  MatchProblem(const ScanCost& scan, const Eigen::Vector3d& mean, const Eigen::Matrix3d& sqrt_info)
      : scan_(scan), mean_(mean), sqrt_info_(sqrt_info) {}

  int NumResiduals() const { return NUM_RESIDUALS; }

  // `jacobian`: column-major, 7 x 3 (TinySolver's layout). TinySolver evaluates an accepted step
  // twice, the cost and then the Jacobian at the same x, so each evaluation is kept for the second.
  bool operator()(const double* x, double* residuals, double* jacobian) const {
    if (!(valid_ && x[0] == x_[0] && x[1] == x_[1] && x[2] == x_[2])) {
      ScanCost::NormalEquations n;
      scan_.normalEquations(x, &n);
      compress(n);
      valid_ = true;
      std::copy(x, x + 3, x_);
    }
    std::copy(g_.data(), g_.data() + 3, residuals);
    residuals[3] = rest_;
    const Eigen::Vector3d d(x[0] - mean_.x(), x[1] - mean_.y(), wrapAngle(x[2] - mean_.z()));
    Eigen::Map<Eigen::Vector3d>(residuals + 4) = sqrt_info_ * d;
    if (jacobian) {
      Eigen::Map<Eigen::Matrix<double, 7, 3>> J(jacobian);
      J.topRows<3>() = R_;
      J.row(3).setZero();
      J.bottomRows<3>() = sqrt_info_;
    }
    return true;
  }

 private:
  // R and g from J^T J = P^T L D L^T P (pivoted, so a scan that leaves a direction free is exact): R =
  // D^1/2 L^T P, g = D^-1/2 L^-1 P J^T r, a pivot below 1e-12 of the largest dropped with its row.
  void compress(const ScanCost::NormalEquations& n) const {
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(n.jtj);
    const Eigen::Vector3d D = ldlt.vectorD();
    const Eigen::Vector3d c = ldlt.matrixL().solve(ldlt.transpositionsP() * n.jtr);
    const Eigen::Matrix3d LtP = Eigen::Matrix3d(ldlt.matrixU()) * (ldlt.transpositionsP() * Eigen::Matrix3d::Identity());
    const double floor = 1e-12 * D.maxCoeff();
    for (int i = 0; i < 3; ++i) {
      const bool kept = D[i] > floor && D[i] > 0.0;
      const double root = kept ? std::sqrt(D[i]) : 0.0;
      R_.row(i) = root * LtP.row(i);
      g_[i] = kept ? c[i] / root : 0.0;
    }
    rest_ = std::sqrt(std::max(0.0, n.rtr - g_.squaredNorm()));
  }

  const ScanCost& scan_;
  Eigen::Vector3d mean_;
  Eigen::Matrix3d sqrt_info_;
  // The last evaluation: one solve per problem object, not shared between threads.
  mutable bool valid_ = false;
  mutable double x_[3] = {0.0, 0.0, 0.0};
  mutable Eigen::Matrix3d R_;
  mutable Eigen::Vector3d g_;
  mutable double rest_ = 0.0;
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
