// A motion primitive: a named sequence of increments, the unit the planner scores and an executive
// drives.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace da_bsp {

// A named sequence of increments (world-frame for linear models, body-frame for SE(2)).
struct Primitive {
  std::string name;
  std::vector<Eigen::VectorXd> steps;

  double controlCost() const;  // sum of the increments' Euclidean norms
};

}  // namespace da_bsp
