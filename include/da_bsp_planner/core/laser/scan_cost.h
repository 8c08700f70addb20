// The Ceres cost of a whole scan against a floor's likelihood field, with an analytic Jacobian: the
// scan matcher's measurement term.
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "da_bsp_planner/core/world/distance_field.h"

namespace da_bsp {

// A whole scan against the likelihood field, one residual per return: r_k = f(d(x (+) p_k) / sigma),
// with d the distance from the endpoint to the nearest obstacle, p_k the endpoint in the base frame and
// f(u) = sign(u) sqrt(rho(u^2)) the Cauchy-robustified residual, so the cost is 1/2 sum rho(u_k^2) and
// Gauss-Newton on it is iteratively reweighted least squares. One block for all beams, with the
// Jacobian analytic from the bicubic field's own gradient: per-beam blocks (and Jets through the
// interpolator) cost Ceres more in bookkeeping than the beams cost to evaluate.
class ScanCost final : public ceres::CostFunction {
 public:
  // `tempering` scales the cost (BeamModel::tempering): residuals and Jacobians by its square root.
  ScanCost(const DistanceField& field, std::vector<Eigen::Vector2d> points, double sigma, double robust_scale,
           double tempering = 1.0)
      : field_(field),
        points_(std::move(points)),
        inv_sigma_(1.0 / sigma),
        a2_(robust_scale * robust_scale),
        inv_a2_(1.0 / a2_),
        scale_(std::sqrt(tempering)) {
    set_num_residuals(static_cast<int>(points_.size()));
    mutable_parameter_block_sizes()->push_back(3);
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

  // J^T J, J^T r and r^T r at pose x, without storing J: all a Gauss-Newton step needs (the scan
  // matcher's TinySolver gets them as an equivalent problem of four rows).
  struct NormalEquations {
    Eigen::Matrix3d jtj;
    Eigen::Vector3d jtr;
    double rtr = 0.0;
  };
  void normalEquations(const double* x, NormalEquations* out) const;

 private:
  // Any of residuals, J (row-major) and normal may be null.
  void evaluate(const double* x, double* residuals, double* J, NormalEquations* normal) const;

  const DistanceField& field_;
  std::vector<Eigen::Vector2d> points_;
  double inv_sigma_;
  double a2_;
  double inv_a2_;
  double scale_;
};

}  // namespace da_bsp
