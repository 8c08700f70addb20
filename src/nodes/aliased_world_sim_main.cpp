// aliased_world_sim: see include/da_bsp_planner/ros/aliased_world_sim_node.h.
#include <ros/ros.h>

#include "da_bsp_planner/ros/aliased_world_sim_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "aliased_world_sim");
  ros::NodeHandle nh, pnh("~");
  try {
    da_bsp_ros::AliasedWorldSimNode node(nh, pnh, da_bsp_ros::AliasedWorldSimOptions::fromParams(pnh));
    node.run();
  } catch (const std::exception& e) {
    ROS_FATAL("aliased_world_sim: %s", e.what());
    return 1;
  }
  return 0;
}
