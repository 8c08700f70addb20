// Motion primitives and belief propagation through them (eq:PredictedBelief_step1GMM): every component
// moves with the primitive and grows by the process noise; the weights are unchanged.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "da_bsp_planner/core/common/gaussian.h"
#include "da_bsp_planner/core/belief/gmm.h"

namespace da_bsp {

// A named sequence of increments (world-frame for linear models, body-frame for SE(2)).
struct Primitive {
  std::string name;
  std::vector<Eigen::VectorXd> steps;

  double controlCost() const;  // sum of the increments' Euclidean norms
};

class MotionModel {
 public:
  virtual ~MotionModel() = default;
  virtual Gaussian propagate(const Gaussian& g, const Eigen::VectorXd& step) const = 0;
};

// x' = x + step + w, w ~ N(0, Q): the abstract example's f(x, u).
class LinearMotionModel final : public MotionModel {
 public:
  explicit LinearMotionModel(Eigen::MatrixXd Q);  // throws unless Q is a covariance
  Gaussian propagate(const Gaussian& g, const Eigen::VectorXd& step) const override;

 private:
  Eigen::MatrixXd Q_;
};

Gmm propagate(const Gmm& belief, const MotionModel& model, const Primitive& primitive);

}  // namespace da_bsp
