// Shared checks for the unit tests.
#pragma once

#include <gtest/gtest.h>

#include <random>

#include "da_bsp_planner/core/belief/gmm.h"
#include "da_bsp_planner/core/common/validation.h"

namespace da_bsp {

// The invariant every update must keep: finite, normalised, valid covariances.
inline ::testing::AssertionResult isValidBelief(const Gmm& gmm, int dim) {
  if (gmm.empty()) return ::testing::AssertionFailure() << "empty belief";
  double sum = 0.0;
  for (const Component& c : gmm.components) {
    if (!(c.weight >= 0.0) || !std::isfinite(c.weight)) return ::testing::AssertionFailure() << "bad weight " << c.weight;
    if (c.mean.size() != dim || !c.mean.allFinite()) return ::testing::AssertionFailure() << "bad mean " << c.mean.transpose();
    if (!isCovariance(c.cov)) return ::testing::AssertionFailure() << "bad covariance\n" << c.cov;
    sum += c.weight;
  }
  if (std::abs(sum - 1.0) > 1e-9) return ::testing::AssertionFailure() << "weights sum to " << sum;
  return ::testing::AssertionSuccess();
}

inline Component makeComponent(double w, Eigen::VectorXd mean, Eigen::MatrixXd cov, int floor = 0) {
  Component c;
  c.weight = w;
  c.mean = std::move(mean);
  c.cov = std::move(cov);
  c.floor = floor;
  return c;
}

}  // namespace da_bsp
