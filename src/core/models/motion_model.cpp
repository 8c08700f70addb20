#include "da_bsp_planner/core/models/motion_model.h"

namespace da_bsp {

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
