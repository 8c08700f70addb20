// The state a belief lives in: its dimension and which coordinates are angles. Every mixture operation
// (Mahalanobis gates, moment matching, sampling) takes differences through it, so yaw wraps correctly.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace da_bsp {

class StateSpace {
 public:
  static StateSpace euclidean(int dim);
  static StateSpace se2();  // (x [m], y [m], yaw [rad])

  int dim() const { return static_cast<int>(angular_.size()); }
  bool isAngular(int i) const { return angular_[i]; }
  // a - b, with angular coordinates wrapped to [-pi, pi).
  Eigen::VectorXd difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;
  // Wraps the angular coordinates of v.
  Eigen::VectorXd normalized(Eigen::VectorXd v) const;

 private:
  explicit StateSpace(std::vector<bool> angular) : angular_(std::move(angular)) {}
  std::vector<bool> angular_;
};

}  // namespace da_bsp
