// The world's grids on ROS: map/<floor> and aliasing_map/<floor> (latched, once), and `map`, the one
// floor a one-floor viewer (RViz, move_base) shows, following the belief (shownFloor).
#pragma once

#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>

#include <string>
#include <vector>

#include "da_bsp_planner/core/belief/gmm.h"
#include "da_bsp_planner/core/laser/aliasing_map.h"
#include "da_bsp_planner/core/world/world.h"

namespace da_bsp_ros {

class MapPublisher {
 public:
  // `world_file`: the world's YAML ("" for a map from a topic or set_map: no aliasing map is looked
  // up next to it). `aliasing_map`: the layers' prefix when named (then required: throws
  // std::invalid_argument without one), else those the aliasing_map tool cached beside the world
  // file, unless the world changed after them. `publish_map`: whether to advertise `map` (not when
  // the map comes from that topic).
  MapPublisher(ros::NodeHandle& nh, const da_bsp::World& world, const std::string& world_file, const std::string& aliasing_map,
               bool publish_map);
  // `map` shows the floor the belief is most on.
  void follow(const da_bsp::Gmm& belief);
  // The aliasing map's layers found (plan_action's viewpoint paths prefer less aliased places).
  const std::vector<da_bsp::AliasingLayer>& aliasing() const { return aliasing_; }

 private:
  std::vector<nav_msgs::OccupancyGrid> floor_grids_;
  std::vector<ros::Publisher> floor_pubs_, aliasing_pubs_;
  std::vector<da_bsp::AliasingLayer> aliasing_;
  ros::Publisher map_pub_;
  int shown_ = -1;  // the floor `map` shows; -1: none yet
};

}  // namespace da_bsp_ros
