#include "da_bsp_planner/core/laser/scan_cost.h"

#include <algorithm>

#include "da_bsp_planner/core/common/vector_clones.h"

namespace da_bsp {

// Blocks of returns, each stage a loop of its own (the field's batch, then the Cauchy loss with `log`
// alone in its loop), so that the compiler vectorises the rest; every lane rounds as one return at a
// time did, so the residuals are the same to the bit. Evaluate is virtual and cannot be cloned.
void ScanCost::normalEquations(const double* x, NormalEquations* out) const {
  evaluate(x, nullptr, nullptr, out);
}

DA_BSP_VECTOR_CLONES
void ScanCost::evaluate(const double* x, double* residuals, double* J, NormalEquations* normal) const {
  const double c = std::cos(x[2]), s = std::sin(x[2]);
  constexpr std::size_t kBlock = 64;
  double rx[kBlock], ry[kBlock], ex[kBlock], ey[kBlock], u[kBlock], gx[kBlock], gy[kBlock], t[kBlock], rho[kBlock];
  double r_block[kBlock];
  // The normal equations' ten sums, each in four lanes (return k in lane k mod 4): lanes vectorise
  // where one running sum would not, and the order stays fixed.
  constexpr int kLanes = 4;
  double sums[10][kLanes] = {};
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
    double* r = residuals ? residuals + start : r_block;
    for (std::size_t k = 0; k < m; ++k) {
      const double root = std::sqrt(a2_ * rho[k]);
      r[k] = scale_ * std::copysign(root, u[k]);
      rho[k] = root;
    }
    if (!J && !normal) continue;
    // The Jacobian's rows: rx, ry and ex become its columns (x, y, yaw) in place.
    for (std::size_t k = 0; k < m; ++k) {
      // df/du = rho'(u^2) |u| / sqrt(rho(u^2)), which tends to 1 as u -> 0.
      const double ratio = std::abs(u[k]) / ((1.0 + t[k]) * rho[k]);  // 0 / 0 at u = 0, where the limit is taken
      const double dfdu = std::abs(u[k]) > 1e-6 ? ratio : 1.0;
      const double w = scale_ * dfdu * inv_sigma_;
      ex[k] = w * (-gx[k] * ry[k] + gy[k] * rx[k]);  // d(endpoint)/d(yaw) = (-ry, rx)
      rx[k] = w * gx[k];
      ry[k] = w * gy[k];
    }
    if (J) {
      double* Jk = J + 3 * start;
      for (std::size_t k = 0; k < m; ++k) {
        Jk[3 * k + 0] = rx[k];
        Jk[3 * k + 1] = ry[k];
        Jk[3 * k + 2] = ex[k];
      }
    }
    if (!normal) continue;
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t l = k % kLanes;  // blocks start at multiples of the lanes
      const double a = rx[k], b = ry[k], y = ex[k], f = r[k];
      sums[0][l] += a * a;
      sums[1][l] += a * b;
      sums[2][l] += a * y;
      sums[3][l] += b * b;
      sums[4][l] += b * y;
      sums[5][l] += y * y;
      sums[6][l] += a * f;
      sums[7][l] += b * f;
      sums[8][l] += y * f;
      sums[9][l] += f * f;
    }
  }
  if (!normal) return;
  double total[10];
  for (int i = 0; i < 10; ++i) total[i] = (sums[i][0] + sums[i][1]) + (sums[i][2] + sums[i][3]);
  normal->jtj << total[0], total[1], total[2], total[1], total[3], total[4], total[2], total[4], total[5];
  normal->jtr << total[6], total[7], total[8];
  normal->rtr = total[9];
}

bool ScanCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  evaluate(parameters[0], residuals, (jacobians && jacobians[0]) ? jacobians[0] : nullptr, nullptr);
  return true;
}

}  // namespace da_bsp
