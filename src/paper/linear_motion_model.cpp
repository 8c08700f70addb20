#include "da_bsp_planner/paper/linear_motion_model.h"

#include <stdexcept>

#include "da_bsp_planner/core/common/validation.h"

namespace da_bsp {

LinearMotionModel::LinearMotionModel(Eigen::MatrixXd Q) : Q_(std::move(Q)) {
  requireCovariance("process noise Q", Q_);
}

Gaussian LinearMotionModel::propagate(const Gaussian& g, const Eigen::VectorXd& step) const {
  if (step.size() != g.mean.size() || Q_.rows() != g.mean.size())
    throw std::invalid_argument("motion step or Q does not match the state dimension");
  return {g.mean + step, g.cov + Q_};
}

}  // namespace da_bsp
