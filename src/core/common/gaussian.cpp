#include "da_bsp_planner/core/common/gaussian.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <limits>

namespace da_bsp {

double logDet2Pi(const Eigen::MatrixXd& cov) {
  Eigen::LLT<Eigen::MatrixXd> llt(cov);
  if (llt.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
  const Eigen::VectorXd diag = llt.matrixL().toDenseMatrix().diagonal();
  return cov.rows() * std::log(2.0 * M_PI) + 2.0 * diag.array().log().sum();
}

double mahalanobis2(const Gaussian& g, const Eigen::VectorXd& x, const StateSpace& space) {
  Eigen::LLT<Eigen::MatrixXd> llt(g.cov);
  if (llt.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
  const Eigen::VectorXd d = space.difference(x, g.mean);
  return d.dot(llt.solve(d));
}

double logDensity(const Gaussian& g, const Eigen::VectorXd& x, const StateSpace& space) {
  return -0.5 * (mahalanobis2(g, x, space) + logDet2Pi(g.cov));
}

GaussianProduct multiply(const Gaussian& a, const Gaussian& b, const StateSpace& space) {
  // Information form: C = (A^-1 + B^-1)^-1, c = C (A^-1 a + B^-1 b), with b taken relative to a so
  // that angular coordinates combine on the short arc.
  const Eigen::MatrixXd Ainv = a.cov.inverse();
  const Eigen::MatrixXd Binv = b.cov.inverse();
  GaussianProduct out;
  out.product.cov = (Ainv + Binv).inverse();
  out.product.cov = 0.5 * (out.product.cov + out.product.cov.transpose());
  const Eigen::VectorXd db = space.difference(b.mean, a.mean);
  out.product.mean = space.normalized(a.mean + out.product.cov * (Binv * db));
  out.log_scale = logDensity({b.mean, a.cov + b.cov}, a.mean, space);
  return out;
}

}  // namespace da_bsp
