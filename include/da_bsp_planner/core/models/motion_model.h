// A motion model, and belief propagation through a primitive (eq:PredictedBelief_step1GMM): every
// component moves with the primitive and grows by the process noise; the weights are unchanged.
#pragma once

#include <Eigen/Core>

#include "da_bsp_planner/core/belief/gmm.h"
#include "da_bsp_planner/core/common/gaussian.h"
#include "da_bsp_planner/core/models/primitive.h"

namespace da_bsp {

class MotionModel {
 public:
  virtual ~MotionModel() = default;
  virtual Gaussian propagate(const Gaussian& g, const Eigen::VectorXd& step) const = 0;
};

Gmm propagate(const Gmm& belief, const MotionModel& model, const Primitive& primitive);

}  // namespace da_bsp
