// Odometry-increment motion of an SE(2) Gaussian: mean (+) u, covariance transported through the
// composition plus the increment's noise, whose std. devs grow with the motion as AMCL's diff-drive
// alphas do. Motion primitives are sequences of such body-frame increments.
#pragma once

#include <string>
#include <vector>

#include "da_bsp_planner/core/common/se2.h"
#include "da_bsp_planner/core/models/motion_model.h"

namespace da_bsp {

struct Se2MotionOptions {
  double odom_alpha_rot_rot = 0.05;      // [rad/rad] rotation noise per unit of rotation
  double odom_alpha_rot_trans = 0.02;    // [rad/m]   rotation noise per unit of translation
  double odom_alpha_trans_trans = 0.05;  // [m/m]     translation noise per unit of translation
  double odom_alpha_trans_rot = 0.01;    // [m/rad]   translation noise per unit of rotation
  double min_sigma = 1e-3;               // [m, rad]  floor, so a standstill keeps the covariance proper

  void validate() const;
};

class Se2MotionModel final : public MotionModel {
 public:
  explicit Se2MotionModel(Se2MotionOptions options);
  // `step` is a body-frame increment (dx [m], dy [m], dyaw [rad]).
  Gaussian propagate(const Gaussian& g, const Eigen::VectorXd& step) const override;

 private:
  Se2MotionOptions options_;
};

// Motion primitives from a YAML file:
//   primitives:
//     - {name: fwd_1, steps: [[2.0, 0.0, 0.0]]}          # body-frame increments [m, m, rad]
// Throws std::runtime_error naming the file and the field; a step longer than kMaxStepLength or
// turning more than 2 pi is refused.
constexpr double kMaxStepLength = 20.0;  // [m]
std::vector<Primitive> loadPrimitives(const std::string& yaml_path);

}  // namespace da_bsp
