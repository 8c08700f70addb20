// The abstract example's motion model.
#pragma once

#include <Eigen/Core>

#include "da_bsp_planner/core/models/motion_model.h"

namespace da_bsp {

// x' = x + step + w, w ~ N(0, Q): the abstract example's f(x, u).
class LinearMotionModel final : public MotionModel {
 public:
  explicit LinearMotionModel(Eigen::MatrixXd Q);  // throws unless Q is a covariance
  Gaussian propagate(const Gaussian& g, const Eigen::VectorXd& step) const override;

 private:
  Eigen::MatrixXd Q_;
};

}  // namespace da_bsp
