#include "da_bsp_planner/core/common/state_space.h"

#include <stdexcept>

#include "da_bsp_planner/core/common/se2.h"

namespace da_bsp {

StateSpace StateSpace::euclidean(int dim) {
  if (dim <= 0) throw std::invalid_argument("StateSpace dimension must be positive");
  return StateSpace(std::vector<bool>(dim, false));
}

StateSpace StateSpace::se2() {
  return StateSpace({false, false, true});
}

Eigen::VectorXd StateSpace::difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  Eigen::VectorXd d = a - b;
  for (int i = 0; i < dim(); ++i)
    if (angular_[i]) d[i] = wrapAngle(d[i]);
  return d;
}

Eigen::VectorXd StateSpace::normalized(Eigen::VectorXd v) const {
  for (int i = 0; i < dim(); ++i)
    if (angular_[i]) v[i] = wrapAngle(v[i]);
  return v;
}

}  // namespace da_bsp
