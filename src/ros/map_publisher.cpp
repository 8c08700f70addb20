#include "da_bsp_planner/ros/map_publisher.h"

#include <stdexcept>

#include "da_bsp_planner/core/belief/pose_report.h"
#include "da_bsp_planner/ros/msg_conversion.h"

namespace da_bsp_ros {

MapPublisher::MapPublisher(ros::NodeHandle& nh, const da_bsp::World& world, const std::string& world_file,
                           const std::string& aliasing_map, bool publish_map) {
  for (const da_bsp::Floor& f : world.floors) {
    floor_pubs_.push_back(nh.advertise<nav_msgs::OccupancyGrid>("map/" + f.name, 1, true));
    nav_msgs::OccupancyGrid grid = toOccupancyGridMsg(f, world.frame);
    grid.header.stamp = ros::Time::now();
    floor_pubs_.back().publish(grid);
    floor_grids_.push_back(std::move(grid));
  }
  if (publish_map) map_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
  if (aliasing_map.empty() && world_file.empty()) return;
  const bool named = !aliasing_map.empty();
  const std::string prefix = named ? aliasing_map : da_bsp::defaultAliasingPrefix(world_file);
  std::vector<std::string> floor_names, stale;
  for (const da_bsp::Floor& f : world.floors) floor_names.push_back(f.name);
  const std::vector<da_bsp::FoundLayer> layers = da_bsp::findAliasingLayers(prefix, floor_names, named ? "" : world_file, &stale);
  for (const std::string& p : stale)
    ROS_WARN("da_bsp_planner: aliasing map %s is older than the world file %s: not used (rerun aliasing_map)", p.c_str(),
             world_file.c_str());
  for (const da_bsp::FoundLayer& found : layers) {
    aliasing_.push_back(found.layer);
    const da_bsp::Floor& f = world.floors[found.layer.floor];
    nav_msgs::OccupancyGrid grid = toOccupancyGridMsg(found.layer, world.frame, f.elevation);
    grid.header.stamp = ros::Time::now();
    aliasing_pubs_.push_back(nh.advertise<nav_msgs::OccupancyGrid>("aliasing_map/" + f.name, 1, true));
    aliasing_pubs_.back().publish(grid);
    ROS_INFO("da_bsp_planner: aliasing map %s on aliasing_map/%s", found.path.c_str(), f.name.c_str());
  }
  if (named && aliasing_.empty())
    throw std::invalid_argument("aliasing_map: no layer " + aliasing_map + "_<floor>.yaml for any floor (run aliasing_map)");
}

void MapPublisher::follow(const da_bsp::Gmm& belief) {
  if (!map_pub_) return;
  const int floor = da_bsp::shownFloor(belief, static_cast<int>(floor_grids_.size()), shown_);
  if (floor == shown_ || floor < 0) return;
  shown_ = floor;
  map_pub_.publish(floor_grids_[floor]);
}

}  // namespace da_bsp_ros
