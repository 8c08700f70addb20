#include "da_bsp_planner/core/models/se2_motion_model.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>

#include "da_bsp_planner/core/common/validation.h"

namespace da_bsp {

void Se2MotionOptions::validate() const {
  requireNonNegative("odom_alpha_rot_rot", odom_alpha_rot_rot);
  requireNonNegative("odom_alpha_rot_trans", odom_alpha_rot_trans);
  requireNonNegative("odom_alpha_trans_trans", odom_alpha_trans_trans);
  requireNonNegative("odom_alpha_trans_rot", odom_alpha_trans_rot);
  requirePositive("min_sigma", min_sigma);
}

Se2MotionModel::Se2MotionModel(Se2MotionOptions options) : options_(options) {
  options_.validate();
}

Gaussian Se2MotionModel::propagate(const Gaussian& g, const Eigen::VectorXd& step) const {
  if (g.mean.size() != 3 || step.size() != 3) throw std::invalid_argument("SE(2) motion needs 3D states and steps");
  const Pose2 x = Pose2::fromVector(g.mean);
  const Pose2 u = Pose2::fromVector(step);
  const double trans = std::hypot(u.x, u.y), rot = std::abs(u.yaw);
  const double st = std::max(options_.min_sigma, options_.odom_alpha_trans_trans * trans + options_.odom_alpha_trans_rot * rot);
  const double sr = std::max(options_.min_sigma, options_.odom_alpha_rot_rot * rot + options_.odom_alpha_rot_trans * trans);
  const Eigen::Matrix3d Q = Eigen::Vector3d(st * st, st * st, sr * sr).asDiagonal();
  return {compose(x, u).vector(), composeCovariance(x, g.cov, u, Q)};
}

std::vector<Primitive> loadPrimitives(const std::string& path) {
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": cannot read primitives YAML: " + e.what());
  }
  const YAML::Node list = doc["primitives"];
  if (!list || !list.IsSequence() || list.size() == 0) throw std::runtime_error(path + ": primitives: needs at least one");
  std::vector<Primitive> out;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string field = path + ": primitives[" + std::to_string(k) + "]";
    Primitive a;
    try {
      a.name = list[k]["name"].as<std::string>();
      for (const auto& s : list[k]["steps"].as<std::vector<std::vector<double>>>()) {
        if (s.size() != 3 || !std::isfinite(s[0]) || !std::isfinite(s[1]) || !std::isfinite(s[2]))
          throw std::runtime_error(field + ".steps: each step is [dx, dy, dyaw], finite");
        // A step is one odometry increment of a ground robot: metres and one turn at most.
        if (std::hypot(s[0], s[1]) > kMaxStepLength || std::abs(s[2]) > 2.0 * M_PI)
          throw std::runtime_error(field + ".steps: a step moves at most " + std::to_string(kMaxStepLength) +
                                   " m and turns at most 2 pi rad");
        a.steps.push_back(Eigen::Vector3d(s[0], s[1], s[2]));
      }
    } catch (const YAML::Exception&) {
      throw std::runtime_error(field + ": needs a name and steps [[dx, dy, dyaw], ...]");
    }
    if (a.name.empty() || a.steps.empty()) throw std::runtime_error(field + ": needs a name and at least one step");
    for (const Primitive& b : out)
      if (b.name == a.name) throw std::runtime_error(field + ".name: duplicate '" + a.name + "'");
    out.push_back(a);
  }
  return out;
}

}  // namespace da_bsp
