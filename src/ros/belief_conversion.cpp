#include "da_bsp_planner/ros/belief_conversion.h"

namespace da_bsp_ros {

da_bsp_planner::GmmBelief toBeliefMsg(const da_bsp::Gmm& belief, const da_bsp::World& world) {
  da_bsp_planner::GmmBelief msg;
  msg.header.frame_id = world.frame;
  for (const da_bsp::Component& c : belief.components) {
    da_bsp_planner::GaussianComponent m;
    m.weight = c.weight;
    m.mean.x = c.mean[0];
    m.mean.y = c.mean[1];
    m.mean.theta = c.mean[2];
    for (int i = 0; i < 9; ++i) m.covariance[i] = c.cov(i / 3, i % 3);
    m.floor = c.floor;
    m.floor_name = c.floor >= 0 && c.floor < static_cast<int>(world.floors.size()) ? world.floors[c.floor].name : "";
    m.scene = c.scene;
    m.scene_name = c.scene >= 0 && c.scene < static_cast<int>(world.scenes.size()) ? world.scenes[c.scene].name : "";
    msg.components.push_back(m);
  }
  msg.kl_u = belief.empty() ? 0.0 : da_bsp::klFromUniform(belief);
  msg.modes = static_cast<int>(belief.size());
  return msg;
}

da_bsp_planner::PrimitiveEvaluation toEvaluationMsg(const da_bsp::ActionEvaluation& e, const da_bsp::Gmm& belief) {
  da_bsp_planner::PrimitiveEvaluation m;
  m.name = e.action.name;
  m.J = e.J;
  m.control_cost = e.mean_terms.control;
  m.goal_cost = e.mean_terms.goal;
  m.uncertainty_cost = e.mean_terms.uncertainty;
  m.ambiguity_cost = e.mean_terms.ambiguity;
  m.expected_kl_u = e.kl_u;
  m.expected_modes = e.modes;
  m.eta_da = e.eta_da;
  m.truth_lost = e.truth_lost;
  if (!belief.empty()) {
    da_bsp::Pose2 p = da_bsp::Pose2::fromVector(da_bsp::heaviest(belief).mean);
    for (const Eigen::VectorXd& step : e.action.steps) {
      p = da_bsp::compose(p, da_bsp::Pose2::fromVector(step));
      geometry_msgs::Pose2D q;
      q.x = p.x;
      q.y = p.y;
      q.theta = p.yaw;
      m.predicted_path.push_back(q);
    }
  }
  return m;
}

}  // namespace da_bsp_ros
