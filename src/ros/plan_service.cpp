#include "da_bsp_planner/ros/plan_service.h"

#include <visualization_msgs/MarkerArray.h>

#include <chrono>
#include <utility>

#include "da_bsp_planner/PlanResult.h"
#include "da_bsp_planner/core/planning/plan_request.h"
#include "da_bsp_planner/ros/markers.h"
#include "da_bsp_planner/ros/msg_conversion.h"

namespace da_bsp_ros {

PlanService::PlanService(ros::NodeHandle& nh, const da_bsp::World& world, const da_bsp::MotionModel& motion,
                         const da_bsp::EventLikelihood& events, const std::vector<da_bsp::Primitive>& primitives,
                         const std::vector<da_bsp::AliasingLayer>& aliasing, const DaBspPlannerOptions& options,
                         std::function<Start()> start)
    : world_(world),
      motion_(motion),
      events_(events),
      primitives_(primitives),
      aliasing_(aliasing),
      options_(options),
      start_(std::move(start)) {
  markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("plan_markers", 2, true);
  result_pub_ = nh.advertise<da_bsp_planner::PlanResult>("plan_result", 1, true);
  ros::AdvertiseServiceOptions service = ros::AdvertiseServiceOptions::create<da_bsp_planner::PlanAction>(
      "plan_action",
      [this](da_bsp_planner::PlanAction::Request& req, da_bsp_planner::PlanAction::Response& res) { return onPlan(req, res); },
      ros::VoidPtr(), &queue_);
  server_ = nh.advertiseService(service);
  spinner_ = std::make_unique<ros::AsyncSpinner>(1, &queue_);
  spinner_->start();
}

PlanService::~PlanService() {
  spinner_->stop();
}

bool PlanService::onPlan(da_bsp_planner::PlanAction::Request& req, da_bsp_planner::PlanAction::Response& res) {
  const auto started = std::chrono::steady_clock::now();
  res.success = false;
  const Start start = start_();
  if (!start.why_not.empty()) {
    res.message = start.why_not;
    return true;
  }
  const da_bsp::PlanContext context{world_,
                                    motion_,
                                    *start.laser,
                                    events_,
                                    primitives_,
                                    aliasing_,
                                    options_.viewpoints,
                                    options_.planner,
                                    options_.plan_limits};
  const da_bsp::PlanAnswer answer = da_bsp::planRequest(fromMsg(req), start.belief, context);
  res.horizon = answer.horizon;
  if (answer.outcome != da_bsp::PlanAnswer::Outcome::kPlanned) {
    res.message = answer.error;
    if (answer.outcome != da_bsp::PlanAnswer::Outcome::kRefused) ROS_WARN("da_bsp_planner: plan_action: %s", res.message.c_str());
    return true;
  }
  toPlanResponse(answer, start.belief, world_, res);
  res.planning_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  markers_pub_.publish(planMarkers(res.scores, res.best, start.belief, world_, ros::Time::now()));
  result_pub_.publish(toPlanResultMsg(res));
  ROS_INFO("da_bsp_planner: plan_action -> %s (%.0f ms)", res.best.c_str(), 1e3 * res.planning_time);
  return true;
}

}  // namespace da_bsp_ros
