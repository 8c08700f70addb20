#include "da_bsp_planner/core/common/validation.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace da_bsp {
namespace {

[[noreturn]] void fail(const std::string& name, const std::string& what, double value) {
  std::ostringstream s;
  s << name << " " << what << " (got " << value << ")";
  throw std::invalid_argument(s.str());
}

}  // namespace

std::string numberText(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

void requireFinite(const std::string& name, double value) {
  if (!std::isfinite(value)) fail(name, "must be finite", value);
}
void requirePositive(const std::string& name, double value) {
  if (!(std::isfinite(value) && value > 0.0)) fail(name, "must be positive and finite", value);
}
void requireNonNegative(const std::string& name, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) fail(name, "must be non-negative and finite", value);
}
void requireOpenUnit(const std::string& name, double value) {
  if (!(value > 0.0 && value < 1.0)) fail(name, "must lie in (0, 1)", value);
}
void requireAtLeast(const std::string& name, long value, long minimum) {
  if (value < minimum) fail(name, "must be at least " + std::to_string(minimum), static_cast<double>(value));
}
void requireAtMost(const std::string& name, double value, double maximum, const std::string& why) {
  if (!(std::isfinite(value) && value <= maximum)) {
    std::ostringstream m;
    m << "at most " << maximum << " (" << why << ")";
    fail(name, m.str(), value);
  }
}
void requireFinite(const std::string& name, const Eigen::MatrixXd& value) {
  if (!value.allFinite()) throw std::invalid_argument(name + " must be finite (has NaN or inf)");
}

bool isCovariance(const Eigen::MatrixXd& cov) {
  if (cov.rows() == 0 || cov.rows() != cov.cols() || !cov.allFinite()) return false;
  const double scale = std::max(1.0, cov.cwiseAbs().maxCoeff());
  if (!cov.isApprox(cov.transpose(), 1e-9) && (cov - cov.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) return false;
  Eigen::LLT<Eigen::MatrixXd> llt(0.5 * (cov + cov.transpose()));
  return llt.info() == Eigen::Success;
}

void requireCovariance(const std::string& name, const Eigen::MatrixXd& cov) {
  if (cov.rows() != cov.cols() || cov.rows() == 0) throw std::invalid_argument(name + " must be a non-empty square matrix");
  requireFinite(name, cov);
  if (!isCovariance(cov)) throw std::invalid_argument(name + " must be symmetric positive definite");
}

}  // namespace da_bsp
