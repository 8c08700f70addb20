// Checks shared by every Options::validate(): each throws std::invalid_argument whose message names
// the offending field, so a bad option or parameter is reported by name at load time.
#pragma once

#include <Eigen/Core>
#include <string>

namespace da_bsp {

void requireFinite(const std::string& name, double value);
void requirePositive(const std::string& name, double value);     // > 0 and finite
void requireNonNegative(const std::string& name, double value);  // >= 0 and finite
void requireOpenUnit(const std::string& name, double value);     // in (0, 1)
void requireAtLeast(const std::string& name, long value, long minimum);
void requireAtMost(const std::string& name, double value, double maximum, const std::string& why);  // finite, <= maximum
void requireFinite(const std::string& name, const Eigen::MatrixXd& value);
// Symmetric, finite and positive definite (a Cholesky factorisation exists).
void requireCovariance(const std::string& name, const Eigen::MatrixXd& cov);
bool isCovariance(const Eigen::MatrixXd& cov);
// A number as the messages show it (6 significant digits, as a stream prints it).
std::string numberText(double value);

}  // namespace da_bsp
