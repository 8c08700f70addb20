#include "da_bsp_planner/core/models/primitive.h"

namespace da_bsp {

double Primitive::controlCost() const {
  double cost = 0.0;
  for (const Eigen::VectorXd& s : steps) cost += s.norm();
  return cost;
}

}  // namespace da_bsp
