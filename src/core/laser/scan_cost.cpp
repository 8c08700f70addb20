#include "da_bsp_planner/core/laser/scan_cost.h"

#include <algorithm>

#include "da_bsp_planner/core/common/vector_clones.h"

namespace da_bsp {

// Blocks of returns, each stage a loop of its own (the field's batch, then the Cauchy loss with `log`
// alone in its loop), so that the compiler vectorises the rest; every lane rounds as one return at a
// time did, so the residuals are the same to the bit. Evaluate is virtual and cannot be cloned.
DA_BSP_VECTOR_CLONES
void ScanCost::evaluate(const double* x, double* residuals, double* J) const {
  const double c = std::cos(x[2]), s = std::sin(x[2]);
  constexpr std::size_t kBlock = 64;
  double rx[kBlock], ry[kBlock], ex[kBlock], ey[kBlock], u[kBlock], gx[kBlock], gy[kBlock], t[kBlock], rho[kBlock];
  const std::size_t n = points_.size();
  for (std::size_t start = 0; start < n; start += kBlock) {
    const std::size_t m = std::min(kBlock, n - start);
    const Eigen::Vector2d* p = points_.data() + start;
    for (std::size_t k = 0; k < m; ++k) {
      rx[k] = c * p[k].x() - s * p[k].y();
      ry[k] = s * p[k].x() + c * p[k].y();
      ex[k] = x[0] + rx[k];
      ey[k] = x[1] + ry[k];
    }
    field_.distances(m, ex, ey, u, gx, gy);
    // Cauchy: rho(s) = a^2 log(1 + s / a^2), rho'(s) = 1 / (1 + s / a^2).
    for (std::size_t k = 0; k < m; ++k) {
      u[k] *= inv_sigma_;
      t[k] = u[k] * u[k] * inv_a2_;
      // Below 1e-3, where log(1 + t) would lose digits, three terms of log1p's series (error < t^4 /
      // 4); log1p itself cost a quarter of a match.
      rho[k] = t[k] * (1.0 - t[k] * (0.5 - t[k] / 3.0));
    }
    for (std::size_t k = 0; k < m; ++k)
      if (!(t[k] < 1e-3)) rho[k] = std::log(1.0 + t[k]);
    double* r = residuals + start;
    for (std::size_t k = 0; k < m; ++k) {
      const double root = std::sqrt(a2_ * rho[k]);
      r[k] = scale_ * std::copysign(root, u[k]);
      rho[k] = root;
    }
    if (!J) continue;
    double* Jk = J + 3 * start;
    for (std::size_t k = 0; k < m; ++k) {
      // df/du = rho'(u^2) |u| / sqrt(rho(u^2)), which tends to 1 as u -> 0.
      const double ratio = std::abs(u[k]) / ((1.0 + t[k]) * rho[k]);  // 0 / 0 at u = 0, where the limit is taken
      const double dfdu = std::abs(u[k]) > 1e-6 ? ratio : 1.0;
      const double w = scale_ * dfdu * inv_sigma_;
      Jk[3 * k + 0] = w * gx[k];
      Jk[3 * k + 1] = w * gy[k];
      Jk[3 * k + 2] = w * (-gx[k] * ry[k] + gy[k] * rx[k]);  // d(endpoint)/d(yaw) = (-ry, rx)
    }
  }
}

bool ScanCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  evaluate(parameters[0], residuals, (jacobians && jacobians[0]) ? jacobians[0] : nullptr);
  return true;
}

}  // namespace da_bsp
