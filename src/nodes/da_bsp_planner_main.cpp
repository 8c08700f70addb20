// da_bsp_planner: see include/da_bsp_planner/ros/planner_node.h.
#include <ros/ros.h>

#include "da_bsp_planner/ros/planner_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "da_bsp_planner");
  ros::NodeHandle nh, pnh("~");
  try {
    da_bsp_ros::PlannerNode node(nh, pnh, da_bsp_ros::PlannerNodeOptions::fromParams(pnh));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("da_bsp_planner: %s", e.what());
    return 1;
  }
  return 0;
}
