// A multivariate Gaussian and the two closed forms the DA update rests on: its log density and the
// product of two Gaussian densities (the linear-Gaussian evidence of eq:wi_def).
#pragma once

#include <Eigen/Core>

#include "da_bsp_planner/core/common/state_space.h"

namespace da_bsp {

struct Gaussian {
  Eigen::VectorXd mean;
  Eigen::MatrixXd cov;
};

// log N(x; g.mean, g.cov); differences taken in `space`.
double logDensity(const Gaussian& g, const Eigen::VectorXd& x, const StateSpace& space);
// Squared Mahalanobis distance of x from g.
double mahalanobis2(const Gaussian& g, const Eigen::VectorXd& x, const StateSpace& space);
// log |2 pi cov|
double logDet2Pi(const Eigen::MatrixXd& cov);

// N(x; a) N(x; b) = exp(log_scale) N(x; product), with exp(log_scale) = N(a.mean; b.mean, A + B).
struct GaussianProduct {
  Gaussian product;
  double log_scale = 0.0;
};
GaussianProduct multiply(const Gaussian& a, const Gaussian& b, const StateSpace& space);

}  // namespace da_bsp
