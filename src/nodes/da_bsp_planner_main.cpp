// da_bsp_planner: see include/da_bsp_planner/ros/da_bsp_planner_node.h.
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include "da_bsp_planner/ros/amcl_params.h"
#include "da_bsp_planner/ros/da_bsp_planner_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "da_bsp_planner");
  ros::NodeHandle nh, pnh("~");
  std::unique_ptr<da_bsp_ros::DaBspPlannerNode> node;
  da_bsp_ros::AmclNamesRead amcl;
  da_bsp_ros::DaBspPlannerOptions options;
  try {
    amcl = da_bsp_ros::readAmclNames(pnh);  // a launch file written for AMCL
    options = da_bsp_ros::DaBspPlannerOptions::fromParams(pnh);
    node = std::make_unique<da_bsp_ros::DaBspPlannerNode>(nh, pnh, options);
    node->setAmclNamesRead(amcl);
  } catch (const std::exception& e) {
    ROS_FATAL("da_bsp_planner: %s", e.what());
    return 1;
  }
  // ros::spin(), but a callback that throws (tf2's listener on a clock beyond a ros::Duration, say)
  // loses its message, not the node.
  while (ros::ok()) {
    try {
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.1));
    } catch (const std::exception& e) {
      node->callbackFailed(e.what());
    }
    // set_map: the node starts again on the new map, between callbacks (never under its own).
    if (std::optional<da_bsp_ros::MapSwitch> next = node->takeMapSwitch()) {
      node.reset();
      try {
        da_bsp_ros::DaBspPlannerOptions on_one_floor = options;
        on_one_floor.initialpose_floor = 0;  // set_map's world has one floor
        node = std::make_unique<da_bsp_ros::DaBspPlannerNode>(nh, pnh, on_one_floor, std::move(next));
        node->setAmclNamesRead(amcl);
      } catch (const std::exception& e) {
        ROS_FATAL("da_bsp_planner: set_map: %s", e.what());
        return 1;
      }
    }
  }
  return 0;
}
