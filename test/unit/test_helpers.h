// Shared checks for the unit tests.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>

#include "da_bsp_planner/core/belief/gmm.h"
#include "da_bsp_planner/core/common/validation.h"

namespace da_bsp {

// A figure the docs show (docs/design.md's accuracy table): kept in the test's JUnit XML as the property
// figure_<name>, collected by scripts/dev/test_figures.py, and compared with docs/figures/test.json at
// the docs' precision (make test's test_figures case), so that the table says what the tests measure.
inline void recordFigure(const std::string& name, double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  ::testing::Test::RecordProperty("figure_" + name, text);
}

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
