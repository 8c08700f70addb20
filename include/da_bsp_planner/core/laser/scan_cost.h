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

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double* x = parameters[0];
    const double c = std::cos(x[2]), s = std::sin(x[2]);
    double* J = (jacobians && jacobians[0]) ? jacobians[0] : nullptr;
    for (std::size_t k = 0; k < points_.size(); ++k) {
      const Eigen::Vector2d& p = points_[k];
      const double rx = c * p.x() - s * p.y(), ry = s * p.x() + c * p.y();
      double gx, gy;
      const double u = field_.distance(x[0] + rx, x[1] + ry, &gx, &gy) * inv_sigma_;
      // Cauchy: rho(s) = a^2 log(1 + s / a^2), rho'(s) = 1 / (1 + s / a^2).
      const double t = u * u * inv_a2_;
      const double q = 1.0 + t;
      // log(q) rather than log1p(t), which cost a quarter of a match; below 1e-3, where log(q) would
      // lose digits, three terms of log1p's series (error < t^4 / 4).
      const double rho = a2_ * (t < 1e-3 ? t * (1.0 - t * (0.5 - t / 3.0)) : std::log(q));
      // One sqrt for the residual and its derivative (with errno semantics the compiler keeps two).
      const double root = std::sqrt(rho);
      const double f = std::copysign(root, u);
      residuals[k] = scale_ * f;
      if (J) {
        // df/du = rho'(u^2) |u| / sqrt(rho(u^2)), which tends to 1 as u -> 0.
        const double dfdu = std::abs(u) > 1e-6 ? std::abs(u) / (q * root) : 1.0;
        const double w = scale_ * dfdu * inv_sigma_;
        J[3 * k + 0] = w * gx;
        J[3 * k + 1] = w * gy;
        J[3 * k + 2] = w * (-gx * ry + gy * rx);  // d(endpoint)/d(yaw) = (-ry, rx)
      }
    }
    return true;
  }

 private:
  const DistanceField& field_;
  std::vector<Eigen::Vector2d> points_;
  double inv_sigma_;
  double a2_;
  double inv_a2_;
  double scale_;
};

}  // namespace da_bsp
