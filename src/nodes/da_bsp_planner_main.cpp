// da_bsp_planner: see include/da_bsp_planner/ros/da_bsp_planner_node.h.
#include <ros/ros.h>

#include "da_bsp_planner/ros/da_bsp_planner_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "da_bsp_planner");
  ros::NodeHandle nh, pnh("~");
  try {
    da_bsp_ros::DaBspPlannerNode node(nh, pnh, da_bsp_ros::DaBspPlannerOptions::fromParams(pnh));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("da_bsp_planner: %s", e.what());
    return 1;
  }
  return 0;
}
