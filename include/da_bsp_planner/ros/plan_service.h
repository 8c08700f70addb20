// plan_action (da_bsp_planner/PlanAction) on its own queue and thread, so that scans keep flowing
// during a plan: the request through the core (plan_request.h), the answer, and for viewers its
// plan_markers (visualization_msgs/MarkerArray) and plan_result (da_bsp_planner/PlanResult, latched).
#pragma once

#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "da_bsp_planner/PlanAction.h"
#include "da_bsp_planner/core/belief/gmm.h"
#include "da_bsp_planner/core/laser/aliasing_map.h"
#include "da_bsp_planner/core/laser/laser_model.h"
#include "da_bsp_planner/core/models/event_likelihood.h"
#include "da_bsp_planner/core/models/motion_model.h"
#include "da_bsp_planner/core/models/primitive.h"
#include "da_bsp_planner/core/world/world.h"
#include "da_bsp_planner/ros/node_options.h"

namespace da_bsp_ros {

class PlanService {
 public:
  // What a plan starts from, taken under the node's lock: the belief and the laser model of the last
  // scan (kept alive for the plan if a new laser replaces it meanwhile), or why there is none.
  struct Start {
    da_bsp::Gmm belief;
    std::shared_ptr<const da_bsp::LaserModel> laser;
    std::string why_not;  // not empty: answered with success = false and this message
  };
  // Everything but `start` is borrowed for the service's lifetime.
  PlanService(ros::NodeHandle& nh, const da_bsp::World& world, const da_bsp::MotionModel& motion,
              const da_bsp::EventLikelihood& events, const std::vector<da_bsp::Primitive>& primitives,
              const std::vector<da_bsp::AliasingLayer>& aliasing, const DaBspPlannerOptions& options,
              std::function<Start()> start);
  ~PlanService();  // stops the thread before what it borrows goes

 private:
  bool onPlan(da_bsp_planner::PlanAction::Request& req, da_bsp_planner::PlanAction::Response& res);

  const da_bsp::World& world_;
  const da_bsp::MotionModel& motion_;
  const da_bsp::EventLikelihood& events_;
  const std::vector<da_bsp::Primitive>& primitives_;
  const std::vector<da_bsp::AliasingLayer>& aliasing_;
  const DaBspPlannerOptions& options_;
  std::function<Start()> start_;
  ros::Publisher markers_pub_, result_pub_;
  ros::CallbackQueue queue_;
  ros::ServiceServer server_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
};

}  // namespace da_bsp_ros
