#include "da_bsp_planner/core/models/motion_model.h"

#include <stdexcept>

#include "da_bsp_planner/core/common/validation.h"

namespace da_bsp {

double Primitive::controlCost() const {
  double cost = 0.0;
  for (const Eigen::VectorXd& s : steps) cost += s.norm();
  return cost;
}

LinearMotionModel::LinearMotionModel(Eigen::MatrixXd Q) : Q_(std::move(Q)) { requireCovariance("process noise Q", Q_); }

Gaussian LinearMotionModel::propagate(const Gaussian& g, const Eigen::VectorXd& step) const {
  if (step.size() != g.mean.size() || Q_.rows() != g.mean.size())
    throw std::invalid_argument("motion step or Q does not match the state dimension");
  return {g.mean + step, g.cov + Q_};
}

Gmm propagate(const Gmm& belief, const MotionModel& model, const Primitive& primitive) {
  Gmm out = belief;
  for (Component& c : out.components) {
    Gaussian g = c.gaussian();
    for (const Eigen::VectorXd& step : primitive.steps) g = model.propagate(g, step);
    c.mean = g.mean;
    c.cov = g.cov;
  }
  return out;
}

}  // namespace da_bsp
